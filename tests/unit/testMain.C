/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | beamContact: finite volume beams in contact
   \\    /   O peration     |
    \\  /    A nd           | Copyright (C) 2026 beamContact developers
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of beamContact, built on OpenFOAM, and is distributed
    under the GNU General Public License version 3 or later.
Application
    beamUnitTests

Description
    Catch2 (v2) unit tests of the beamContact library: the rotation
    utilities (testRotation.C, testLeftJacobian.C), the objectivity and the
    Jacobian of the face interpolation (testBeamFace.C,
    testBeamFaceJacobian.C), the GCC 12 __restrict__ hazard of OpenFOAM
    v1912 field algebra (testFieldRestrict.C), the linear solvers
    (testLinearSolvers.C, testLinearSolversContact.C) and the broad phase
    of the contact search (testContactSearch.C,
    testContactSearchDegenerate.C).

    This file only provides main(): the Catch2 session, with doubles in
    failure messages printed to 20 decimals (default 10) so that errors
    of 1e-12..1e-16 show. Run beamUnitTests (all tests), or e.g.
    beamUnitTests "[rotation]" for one group.

\*---------------------------------------------------------------------------*/

#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

// * * * * * * * * * * * * * * * * * * Main  * * * * * * * * * * * * * * * * //

int main(int argc, char* argv[])
{
    Catch::StringMaker<double>::precision = 20;
    return Catch::Session().run(argc, argv);
}

// ************************************************************************* //
