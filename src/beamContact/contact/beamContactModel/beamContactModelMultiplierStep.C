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
    const labelUList& due,
    const multiplierStencil& stencil,
    const labelUList& kind,
    const scalarField& p,
    scalarField& stiff
)
{
    // The tangent of the set: the penalty of the kept contacts raised to
    // p' (the beams' stiffness at the shortest wave along the contact),
    // that of the released ones removed (they carry no force)
    scalarField raise(due.size(), scalar(0));
    stiff = 0;
    bool any = false;
    forAll(due, j)
    {
        if (kind[j] == kept)
        {
            // (an inactive contact has no penalty in the tangent)
            stiff[j] = max(p[j], shortWaveStiffness(due[j]));
            raise[j] = stiff[j] - (pairs_[due[j]].active ? p[j] : 0);
            any = any || raise[j] > 0;
        }
        else if (kind[j] == releasedSpring)
        {
            raise[j] = -p[j];
        }
    }
    if (!any)
    {
        stiff = 0;
        return nullptr;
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
        stiff = 0;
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
    const scalarField& b,
    beamLinearSolver& solver,
    beamLinearSolver* stiffSolver,
    const scalarField& stiff,
    scalarField& dLambda
) const
{
    const label n = due.size();

    // The Eq. 35 step (0 for the free rows, whose dlambda is 0) and the
    // residual to reach: a tenth of the smallest gap tolerance (the
    // linearisation error of the structure is what remains)
    scalarField step(n);
    scalar target = GREAT;
    forAll(due, j)
    {
        const beamContactLaw& L = law(pairs_[due[j]]);
        step[j] = kind[j] == releasedFree ? 0 : L.penalty();
        target = min(target, 0.1*L.gapTolerance());
    }

    // Right preconditioner P v = (p_n + p') v - p' S' (p' v) (see the
    // description; stiff = p' on the stiffened rows, else 0: there, and
    // without a second tangent, P = p_n, the Eq. 35 step)
    scalarField u, dg;
    const auto precondition = [&](const scalarField& v, scalarField& Pv)
    {
        Pv = step*v;
        if (stiffSolver)
        {
            const scalarField sv(stiff*v);
            gapChanges(stencil, sv, *stiffSolver, dg);
            Pv += sv - stiff*dg;
        }
    };

    // GMRES on (A P) z = b, dlambda = P z, A = S on the kept rows,
    // S - 1/p_n on the released ones, 1 on the free ones (b = 0 there:
    // z = 0); each product one substitution (two with P stiffened)
    const auto AP = [&](const scalarField& v, scalarField& w)
    {
        precondition(v, u);
        gapChanges(stencil, u, solver, w);
        forAll(kind, j)
        {
            if (kind[j] == releasedSpring)
            {
                w[j] -= u[j]/step[j];
            }
            else if (kind[j] != kept)
            {
                w[j] = v[j];
            }
        }
    };

    scalarField z;
    label iterations = 0;
    const bool ok = gmres(AP, b, target, label(60), z, iterations);
    if (!ok)
    {
        return false;
    }
    precondition(z, dLambda);
    return std::isfinite(sum(mag(dLambda)));
}


// ************************************************************************* //
