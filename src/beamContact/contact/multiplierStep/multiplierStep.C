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

#include "multiplierStep.H"
#include "gmres.H"

#include <cmath>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::multiplierStep::multiplierStep(const label nCells)
:
    nCells_(nCells),
    system_(),
    solver_()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::multiplierStep::response
(
    const multiplierStencil& stencil,
    const scalarField& dLambda,
    beamLinearSolver& solver,
    List<vector>& dw,
    List<vector>& dpsi
) const
{
    List<vector> Rn(nCells_, Zero), Rm(nCells_, Zero);
    stencil.forces(dLambda, Rn, Rm);
    solver.solveAgain(Rn, Rm, dw, dpsi);
}


void Foam::multiplierStep::gapChanges
(
    const multiplierStencil& stencil,
    const scalarField& dLambda,
    beamLinearSolver& solver,
    scalarField& dg
) const
{
    List<vector> dw, dpsi;
    response(stencil, dLambda, solver, dw, dpsi);
    stencil.gapChanges(dw, dpsi, dg);
}


Foam::beamLinearSolver* Foam::multiplierStep::secondTangent
(
    const beamSystem& system,
    const multiplierStencil& stencil,
    const scalarField& D,
    const scalarField& Dp,
    beamLinearSolver& solver
)
{
    // J' = J - (D' - D) B G: J itself if the penalties are the same
    const scalarField raise(Dp - D);
    if (max(mag(raise)) == 0)
    {
        return &solver;
    }
    if (!solver_.valid())
    {
        // A solver of the kind and options the user chose for the Newton
        // system
        solver_ = solver.sibling();
        system_.reset(new beamSystem(system));
    }
    else
    {
        system_() = system;
    }
    stencil.addProducts(raise, system_());
    return solver_->factorise(system_()) ? solver_.get() : nullptr;
}


bool Foam::multiplierStep::solve
(
    const multiplierStencil& stencil,
    const labelUList& kind,
    const scalarField& lambda0,
    const scalarField& g,
    const scalarField& D,
    const scalarField& Dp,
    const scalar target,
    beamLinearSolver& stiff,
    scalarField& dLambda,
    scalarField& dg
) const
{
    // mu where it is known: released rows (no penalty in J') carry no
    // force, lambda0 + mu - D g = 0; the others keep lambda0 or 0
    const label n = kind.size();
    scalarField mu(n, scalar(0));
    DynamicList<label> rows(n);
    forAll(kind, j)
    {
        if (kind[j] == kept)
        {
            rows.append(j);
        }
        else if (kind[j] == releasedSpring)
        {
            mu[j] = D[j]*g[j] - lambda0[j];
        }
        else if (kind[j] == releasedFixed)
        {
            mu[j] = -lambda0[j];
        }
    }

    // The kept rows: S'_kk mu_k = -g_k - S'_kf mu_f, by GMRES right
    // preconditioned by p' (mu_k = p' z), each product one substitution
    // with J'
    scalarField r(rows.size());
    gapChanges(stencil, mu, stiff, dg);
    forAll(rows, k)
    {
        r[k] = -g[rows[k]] - dg[rows[k]];
    }
    scalarField v(n);
    const auto SP = [&](const scalarField& z, scalarField& w)
    {
        v = 0;
        forAll(rows, k)
        {
            v[rows[k]] = Dp[rows[k]]*z[k];
        }
        gapChanges(stencil, v, stiff, dg);
        w.setSize(rows.size());
        forAll(rows, k)
        {
            w[k] = dg[rows[k]];
        }
    };
    scalarField z;
    label iterations = 0;
    if (!gmres(SP, r, target, label(60), z, iterations))
    {
        return false;
    }
    forAll(rows, k)
    {
        mu[rows[k]] = Dp[rows[k]]*z[k];
    }

    // The gap changes and dlambda = mu + (D - D') dg
    gapChanges(stencil, mu, stiff, dg);
    dLambda = mu + (D - Dp)*dg;
    return std::isfinite(sum(mag(dLambda)));
}


// ************************************************************************* //
