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
    The linear solve of the nested multiplier update. S is dense (every
    contact feels every other through the beams), but its products are
    cheap: one substitution with the factorised tangent of the last Newton
    iteration and the gap gradients of the multiplier stencil. The step is
    solved by GMRES, never forming S, right preconditioned by P ~ S^-1:

    With M = -G K^-1 B the compliance of the structure without the
    penalties, S = M (1 + p_n M)^-1 and S^-1 = M^-1 + p_n. Eq. 35 (P = p_n)
    leaves the stiff short-wave modes (p_n M << 1) with eigenvalues
    p_n M of S P: tens of GMRES products per step. With S' the S of a
    second tangent whose penalty is p' >> p_n (the beams' stiffness at the
    shortest wave along the contact), S^-1 = S'^-1 - p' + p_n, and one
    Newton-Schulz step from p' gives S'^-1 ~ p' (2 - S' p'), so
        P v = (p_n + p') v - p' S' (p' v),
    one substitution with the second tangent (factorised once per set of
    kept contacts). In the eigenvalues a = p_n M, b = p' M,
    S P = 1 - 1/((1 + a)(1 + b)): near 1 in every mode where a or b is
    large. The second tangent is the Newton tangent plus (p' - p_n) B G at
    the kept contacts, minus p_n B G at those switched off.

\*---------------------------------------------------------------------------*/

#include "beamContactModel.H"
#include "gmres.H"
#include "mathematicalConstants.H"

#include <cmath>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::beamContactModel::multiplierStencils
(
    const labelUList& due,
    multiplierStencil& S
) const
{
    FixedList<nodeMap, pointContact::maxNodes> map;
    FixedList<vector, pointContact::maxNodes> dgdp, dgdpsi;
    S.clear();
    for (const label i : due)
    {
        const pointContact& k = kernels_[i];
        const scalar LC =
            pairs_[i].line ? curves_[pairs_[i].beamA].cellLength() : 1;
        nodeMaps(i, map);
        k.gapGradient(dgdp, dgdpsi);

        for (label n = 0; n < nForcedNodes(i); ++n)
        {
            const vector Fn((LC*k.W[n])*k.d);
            const vector Cn((LC*k.T[n])*(k.t[n] ^ k.d));
            S.addForce(map[n].cell, Fn, (map[n].arm ^ Fn) + Cn);
        }
        for (label n = 0; n < k.nNodes; ++n)
        {
            // dg = dgdp . (Pw dw + Ppsi dpsi) + dgdpsi . Qpsi dpsi
            const nodeMap& r = map[n];
            S.addGap
            (
                r.cell,
                dgdp[n] & r.Pw,
                (dgdp[n] & r.Ppsi) + (dgdpsi[n] & r.Qpsi)
            );
        }
        S.endContact();
    }
}


Foam::beamLinearSolver* Foam::beamContactModel::stiffTangent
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
    if (!stiffSolver_.valid())
    {
        stiffSolver_ = beamLinearSolver::New(dictionary());
        stiffSystem_.reset(new beamSystem(system));
    }
    else
    {
        stiffSystem_() = system;
    }
    stencil.addProducts(raise, stiffSystem_());
    List<vector> dw, dpsi;
    if (!stiffSolver_->solve(stiffSystem_(), dw, dpsi))
    {
        return nullptr;
    }
    return stiffSolver_.get();
}


Foam::scalar Foam::beamContactModel::shortWaveStiffness
(
    const label i
) const
{
    // Per beam 1/(1/(EI k^4) + 1/(GA k^2)), k = pi/h (h the slave cell
    // length), the two beams in series; per contact point times h
    const contactPair& p = pairs_[i];
    const scalar h = curves_[p.beamA].cellLength();
    const scalar k = constant::mathematical::pi/h;
    scalar compliance = 0;
    for (const label bi : {p.beamA, p.beamB})
    {
        const beamSection& S = beams_[bi].section();
        const scalar EI = min(S.CM().y(), S.CM().z());
        const scalar GA = min(S.CN().y(), S.CN().z());
        compliance += 1/(EI*pow4(k)) + 1/(GA*sqr(k));
    }
    return (p.line ? 1 : h)/compliance;
}


void Foam::beamContactModel::gapChanges
(
    const multiplierStencil& stencil,
    const scalarField& dLambda,
    beamLinearSolver& solver,
    scalarField& dg
) const
{
    List<vector> Rn(beams_.nCells(), Zero), Rm(beams_.nCells(), Zero);
    List<vector> dw, dpsi;
    stencil.forces(dLambda, Rn, Rm);
    solver.solveAgain(Rn, Rm, dw, dpsi);
    stencil.gapChanges(dw, dpsi, dg);
}


bool Foam::beamContactModel::multiplierCorrection
(
    const labelUList& due,
    const multiplierStencil& stencil,
    const labelUList& kind,
    const scalarField& lambda0,
    const scalarField& g,
    const scalarField& D,
    const scalarField& Dp,
    beamLinearSolver& stiff,
    scalarField& dLambda,
    scalarField& dg
) const
{
    // mu where it is known: released rows (no penalty in J') carry no
    // force, lambda0 + mu - D g = 0; the others keep lambda0 or 0
    const label n = due.size();
    scalarField mu(n, scalar(0));
    DynamicList<label> rows(n);
    scalar target = GREAT;
    forAll(due, j)
    {
        target = min(target, 0.1*law(pairs_[due[j]]).gapTolerance());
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
