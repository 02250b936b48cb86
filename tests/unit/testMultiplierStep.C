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
    multiplierStep: the nested update's step solved on the second tangent
    J' (penalty p' on the kept rows, none on those switched off) is the
    step of the Newton tangent J. On a beam-like block system K (two
    chains, unsymmetric, force rows ~1e8) with six contacts between the
    chains, J = K - p B G, S = dg/dlambda of J is formed column by column
    (one substitution each) and the result of multiplierStep::solve is
    checked row by row: a kept row closes its gap (g + S dlambda = 0), a
    row switched off carries no force (lambda + dlambda - p (g + S dlambda)
    = 0), a released row keeps its penalty with dlambda = -lambda, an open
    row has dlambda = 0, and the returned gap changes are S dlambda. The
    identity S = S' (1 + (D - D') S')^-1 is exact, so the limits are those
    of round-off (1e-9 of the gaps and forces; GMRES to 1e-13 m), with p'
    about the cells' stiffness, as the solver chooses it (p' = 1e11, a
    hundred times the cells', leaves errors of 4e-8 of the gaps: the
    conditioning of J', force rows 1e11 against moment rows 1e2). Without
    the term (D - D') dg of dlambda five of the checks fail.

\*---------------------------------------------------------------------------*/

#include "linearSolverTestTools.H"
#include "multiplierStep.H"

#include <catch2/catch.hpp>

using namespace Foam;
using namespace Foam::unitTest;

// * * * * * * * * * * * * * * * * * Tests * * * * * * * * * * * * * * * * * //

TEST_CASE
(
    "multiplierStep: the step on the second tangent is that of J",
    "[multiplierStep]"
)
{
    Random rnd(11);
    const label n = 12;
    beamSystem K(2*n);
    fillChains(K, rnd, n);
    randomResidual(K, rnd);

    // Six contacts, cell i of the first chain against cell 2n - 1 - i:
    // force d on cell i, gap d . (w_i - w_partner) plus a rotation term
    const label nc = 6;
    multiplierStencil stencil;
    for (label j = 0; j < nc; ++j)
    {
        const label a = 2*j, b = 2*n - 1 - 2*j;
        const vector d(randomVector(rnd, 1));
        const vector dn(d/mag(d));
        stencil.addForce(a, dn, 0.01*randomVector(rnd, 1));
        stencil.addGap(a, dn, 0.01*randomVector(rnd, 1));
        stencil.addGap(b, -dn, 0.01*randomVector(rnd, 1));
        stencil.endContact();
    }

    // Kinds, multipliers, gaps; the penalty of J (0 for the open row) and
    // of J' (p' about the cells' stiffness on the kept rows)
    const labelList kind
    ({
        multiplierStep::kept,
        multiplierStep::kept,
        multiplierStep::releasedSpring,
        multiplierStep::kept,
        multiplierStep::releasedFixed,
        multiplierStep::releasedFree
    });
    const scalar p = 1e7, pStiff = 1e9;
    const scalarField lambda0({1e3, 2e3, 5e2, 1.5e3, 7e2, 0});
    const scalarField g({-2e-5, 3e-5, -1e-5, -4e-5, 2e-5, 5e-5});
    scalarField D(nc, p), Dp(nc);
    D[5] = 0;
    forAll(kind, j)
    {
        Dp[j] =
            kind[j] == multiplierStep::kept ? pStiff
          : kind[j] == multiplierStep::releasedFixed ? p
          : 0;
    }

    // J = K - p B G, factorised
    beamSystem J(K);
    stencil.addProducts(D, J);
    autoPtr<beamLinearSolver> solver(newSolver("blockLU"));
    List<vector> dw, dpsi;
    REQUIRE(solver->solve(J, dw, dpsi));

    multiplierStep step(2*n);
    beamLinearSolver* stiff =
        step.secondTangent(J, stencil, D, Dp, solver());
    REQUIRE(stiff);
    CHECK(stiff != &solver());
    scalarField dLambda, dg;
    REQUIRE
    (
        step.solve
        (
            stencil, kind, lambda0, g, D, Dp, 1e-13, *stiff, dLambda, dg
        )
    );

    // S of J by columns, and S dlambda
    scalarField SdLambda(nc, scalar(0)), e(nc), col;
    for (label k = 0; k < nc; ++k)
    {
        e = 0;
        e[k] = 1;
        step.gapChanges(stencil, e, solver(), col);
        SdLambda += col*dLambda[k];
    }

    const scalar gScale = max(mag(g)), fScale = max(mag(lambda0));
    CHECK(max(mag(dg - SdLambda)) < 1e-9*gScale);
    forAll(kind, j)
    {
        INFO("row " << j << " kind " << kind[j]);
        if (kind[j] == multiplierStep::kept)
        {
            CHECK(mag(g[j] + SdLambda[j]) < 1e-9*gScale);
        }
        else if (kind[j] == multiplierStep::releasedSpring)
        {
            CHECK
            (
                mag(lambda0[j] + dLambda[j] - D[j]*(g[j] + SdLambda[j]))
              < 1e-9*fScale
            );
        }
        else if (kind[j] == multiplierStep::releasedFixed)
        {
            CHECK(dLambda[j] == -lambda0[j]);
        }
        else
        {
            CHECK(dLambda[j] == 0);
        }
    }

    // The same penalties: the step is solved on J itself
    CHECK(step.secondTangent(J, stencil, D, D, solver()) == &solver());
}


// ************************************************************************* //
