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
Description
    Unit test of the Jacobian of Foam::beamFace
    (src/beamContact/beamFace/beamFace.H): the blocks dn, dm, drxn against
    central finite differences with the perturbations w <- w + dw and
    Lambda <- exp(spin(dpsi)) & Lambda, at random strongly deformed states.

\*---------------------------------------------------------------------------*/

#include "beamFaceTestTools.H"

#include <catch2/catch.hpp>

using namespace Foam;
using namespace Foam::unitTest;

// * * * * * * * * * * * * * * * * * Tests * * * * * * * * * * * * * * * * * //

TEST_CASE("beamFace Jacobian matches finite differences", "[beamFace]")
{
    // Central differences with h = 1e-6 (positions are O(1), Lf = 0.4):
    // truncation ~h^2 = 1e-12 relative, round-off ~eps/h = 2e-10 relative
    // to the largest entry of each quantity's blocks. Tolerance 1e-6 (as
    // for the assembled tangent, tests/tangentCheck): a missing or wrong
    // term (e.g. the geometric -spin(n), or J instead of J^-1) is O(1e-2)
    // relative or more at this strongly deformed state.
    const scalar h = 1e-6;
    const scalar tol = 1e-6;
    Random rnd(23);

    for (const scalar gamma : gammas)
    {
        for (label i = 0; i < 5; ++i)
        {
            const faceSetup s(randomSetup(rnd, gamma));
            // relative rotation of about 1 rad
            const faceState x
            (
                randomState(rnd, s, rnd.position<scalar>(0.9, 1.1))
            );
            const beamFace f(evaluate(s, x, true));

            FixedList<tensor, 4> dnFd, dmFd, drxnFd;
            for (label k = 0; k < 4; ++k)
            {
                for (direction j = 0; j < 3; ++j)
                {
                    vector d(Zero);
                    d.component(j) = h;
                    const beamFace fp(evaluate(s, perturbed(x, k, d), false));
                    const beamFace fm(evaluate(s, perturbed(x, k, -d), false));

                    setColumn(dnFd[k], j, (fp.n - fm.n)/(2*h));
                    setColumn(dmFd[k], j, (fp.m - fm.m)/(2*h));
                    setColumn
                    (
                        drxnFd[k], j,
                        ((fp.dr ^ fp.n) - (fm.dr ^ fm.n))/(2*h)
                    );
                }
            }

            const scalar en = maxDiff(f.dn, dnFd)/maxAbs(f.dn);
            const scalar em = maxDiff(f.dm, dmFd)/maxAbs(f.dm);
            const scalar erxn = maxDiff(f.drxn, drxnFd)/maxAbs(f.drxn);
            INFO
            (
                "gamma = " << gamma << ", sample " << i
             << ": relative differences dn " << en << ", dm " << em
             << ", drxn " << erxn
            );
            CHECK(en < tol);
            CHECK(em < tol);
            CHECK(erxn < tol);
        }
    }
}


// ************************************************************************* //
