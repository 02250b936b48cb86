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
\*---------------------------------------------------------------------------*/

#include "beamLinearSolver.H"

#include <cmath>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(beamLinearSolver, 0);
    defineRunTimeSelectionTable(beamLinearSolver, dictionary);
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

bool Foam::beamLinearSolver::finite
(
    const UList<vector>& dw,
    const UList<vector>& dpsi
)
{
    for (const UList<vector>* x : {&dw, &dpsi})
    {
        for (const vector& v : *x)
        {
            for (direction a = 0; a < 3; ++a)
            {
                if (!std::isfinite(v[a]))
                {
                    return false;
                }
            }
        }
    }
    return true;
}


bool Foam::beamLinearSolver::solve
(
    beamSystem& system,
    List<vector>& dw,
    List<vector>& dpsi
)
{
    if (!factorise(system))
    {
        return false;
    }
    solveAgain(system.Rn(), system.Rm(), dw, dpsi);
    return finite(dw, dpsi);
}


// ************************************************************************* //
