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
    Multipliers of the augmented Lagrangian law: the update inside Newton
    (Eq. 35 at every iteration) and the nested update, a Newton step on the
    multipliers: with the structure linearised at the converged state, the
    gaps respond to multiplier changes dlambda as dg = S dlambda,
    S = G dx/dlambda, dx/dlambda = -J^-1 B (B the forces of unit
    multipliers, G = dg/dx the gap gradients, J the Newton tangent with the
    penalty stiffness). The update solves S dlambda = -g. Eq. 35
    (dlambda = -p_n g, i.e. S = 1/p_n, a rigid structure) contracts the gaps
    only by K/(K + p_n) per update, K the stiffness of the structure at the
    contact, which for a line of contacts between stiff beams is >> p_n in
    its short-wave modes: hundreds of updates per step. S is dense (every
    contact feels every other through the beams) but its products are
    cheap: one substitution with the factorised tangent of the last Newton
    iteration and the gap gradients. So S dlambda = -g is solved by GMRES
    (right preconditioned by the Eq. 35 step p_n, so that it starts as
    Eq. 35 would and mixed point and line contacts are scaled alike), never
    forming S. The fixed point is the same, g = 0.

\*---------------------------------------------------------------------------*/

#include "beamContactModel.H"
#include "gmres.H"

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


bool Foam::beamContactModel::multiplierCorrection
(
    const labelUList& due,
    const multiplierStencil& stencil,
    const scalarField& g,
    beamLinearSolver& solver,
    scalarField& dLambda
) const
{
    const label n = due.size();
    dLambda.setSize(n);

    // Preconditioner (the Eq. 35 step) and the residual to reach: a tenth
    // of the smallest gap tolerance (the linearisation error of the
    // structure is what remains)
    scalarField step(n);
    scalar target = GREAT;
    forAll(due, j)
    {
        const beamContactLaw& L = law(pairs_[due[j]]);
        step[j] = L.penalty();
        target = min(target, 0.1*L.gapTolerance());
    }

    // GMRES on (S P) z = -g, dlambda = P z; each product one substitution
    List<vector> Rn(beams_.nCells()), Rm(beams_.nCells()), dw, dpsi;
    const auto SP = [&](const scalarField& v, scalarField& w)
    {
        Rn = Zero;
        Rm = Zero;
        stencil.forces(step*v, Rn, Rm);
        solver.solveAgain(Rn, Rm, dw, dpsi);
        stencil.gapChanges(dw, dpsi, w);
    };
    scalarField z;
    label iterations = 0;
    if (!gmres(SP, -g, target, label(60), z, iterations))
    {
        return false;
    }
    dLambda = step*z;
    return std::isfinite(sum(mag(dLambda)));
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::beamContactModel::updateMultipliersInside(const label iteration)
{
    if (iteration < 3)
    {
        return;
    }
    bool any = false;
    forAll(pairs_, i)
    {
        contactPair& p = pairs_[i];
        const beamContactLaw& L = law(p);
        if
        (
            p.active && p.valid && L.multipliers() && L.insideNewton()
         && updates_ < L.maxUpdates()
        )
        {
            p.lambda = L.updated(kernels_[i].gap, p.lambda);
            any = true;
        }
    }
    updates_ += any;
}


void Foam::beamContactModel::warnUpdates() const
{
    // A converged step whose multipliers ran out of updates with a gap
    // still beyond the tolerance
    scalar worst = 0;
    forAll(pairs_, i)
    {
        const contactPair& p = pairs_[i];
        const beamContactLaw& L = law(p);
        if (p.active && p.valid && L.multipliers())
        {
            const scalar g = mag(kernels_[i].gap);
            if (g >= L.gapTolerance())
            {
                worst = max(worst, g);
            }
        }
    }
    if (worst > 0)
    {
        WarningInFunction
            << "The augmented Lagrangian multipliers used all maxUpdates ("
            << updates_ << ") of the step with a gap |g| = " << worst
            << " m still above gapTolerance: the step is accepted as a"
            << " penalty solution; raise maxUpdates or take smaller steps"
            << endl;
    }
}


bool Foam::beamContactModel::updateMultipliersNested
(
    beamLinearSolver& solver,
    List<vector>& dwPredicted,
    List<vector>& dpsiPredicted
)
{
    dwPredicted.clear();
    dpsiPredicted.clear();

    // Contacts whose law has multipliers and whose gap is not yet within
    // its tolerance (while updates are left)
    bool insideDue = false;
    bool nestedDue = false;
    forAll(pairs_, i)
    {
        const contactPair& p = pairs_[i];
        const beamContactLaw& L = law(p);
        if
        (
            p.active && p.valid && L.multipliers()
         && mag(kernels_[i].gap) >= L.gapTolerance()
         && updates_ < L.maxUpdates()
        )
        {
            (L.insideNewton() ? insideDue : nestedDue) = true;
        }
    }
    if (!nestedDue)
    {
        // Inside Newton: not converged until the gaps are
        if (!insideDue)
        {
            warnUpdates();
        }
        return insideDue;
    }

    // The contacts with nested multipliers
    DynamicList<label> due;
    forAll(pairs_, i)
    {
        const contactPair& p = pairs_[i];
        const beamContactLaw& L = law(p);
        if (p.active && p.valid && L.multipliers() && !L.insideNewton())
        {
            due.append(i);
        }
    }

    // The Newton step on the multipliers, as an active-set method: a
    // contact whose multiplier the step would make negative (its
    // neighbours lift it) leaves the set with lambda = 0, and the step is
    // solved again for the others, with the gap change of that release
    scalarField dLambda;
    labelList set(due);
    DynamicList<label> released;
    scalarField dgReleased(set.size(), 0);
    // The stencil of all due (also that of the set before any release),
    // of the kept set after a release, and of the released
    multiplierStencil dueStencil, keptStencil, releasedStencil;
    multiplierStencils(due, dueStencil);
    const multiplierStencil* stencil = &dueStencil;
    List<vector> Rn(beams_.nCells()), Rm(beams_.nCells()), dw, dpsi;
    for (label pass = 0; pass < 10; ++pass)
    {
        scalarField g(set.size());
        forAll(set, j)
        {
            g[j] = kernels_[set[j]].gap + dgReleased[j];
        }
        if (!multiplierCorrection(set, *stencil, g, solver, dLambda))
        {
            // Eq. 35 if GMRES broke down
            forAll(set, j)
            {
                dLambda[j] = -law(pairs_[set[j]]).penalty()*g[j];
            }
            break;
        }

        DynamicList<label> kept;
        const label nReleased = released.size();
        forAll(set, j)
        {
            if (pairs_[set[j]].lambda + dLambda[j] > 0)
            {
                kept.append(set[j]);
            }
            else
            {
                released.append(set[j]);
            }
        }
        if (released.size() == nReleased || kept.empty())
        {
            break;
        }
        set = kept;
        multiplierStencils(set, keptStencil);
        stencil = &keptStencil;

        // Gap change of the kept contacts from the released multipliers
        scalarField v(released.size());
        forAll(released, j)
        {
            v[j] = -pairs_[released[j]].lambda;
        }
        Rn = Zero;
        Rm = Zero;
        multiplierStencils(released, releasedStencil);
        releasedStencil.forces(v, Rn, Rm);
        solver.solveAgain(Rn, Rm, dw, dpsi);
        stencil->gapChanges(dw, dpsi, dgReleased);
    }
    scalarField lambda0(due.size());
    forAll(due, j)
    {
        lambda0[j] = pairs_[due[j]].lambda;
    }
    for (const label i : released)
    {
        pairs_[i].lambda = 0;
    }
    forAll(set, j)
    {
        contactPair& p = pairs_[set[j]];
        p.lambda = max(scalar(0), p.lambda + dLambda[j]);
    }

    // The predictor of the next Newton solve: the structure's linear
    // response to the multiplier change, dx = dx/dlambda dlambda (one more
    // substitution), so that Newton starts where the step on the
    // multipliers assumed the structure to be
    scalarField change(due.size());
    forAll(due, j)
    {
        change[j] = pairs_[due[j]].lambda - lambda0[j];
    }
    Rn = Zero;
    Rm = Zero;
    dueStencil.forces(change, Rn, Rm);
    solver.solveAgain(Rn, Rm, dwPredicted, dpsiPredicted);

    ++updates_;
    return true;
}


// ************************************************************************* //
