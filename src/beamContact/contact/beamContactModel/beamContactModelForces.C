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

#include "beamContactModel.H"
#include "rotationTools.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::beamContactModel::evaluatePair(const label i)
{
    contactPair& p = pairs_[i];
    scalar s = p.s, u = p.u;
    bool endA, endB;
    p.valid = pointContact::closestPoints
    (
        curves_[p.beamA], curves_[p.beamB], s, u, endA, endB, p.line
    );
    if (!p.valid)
    {
        return;
    }
    p.s = s;
    p.u = u;
    pointContact& k = kernels_[i];
    k.evaluate
    (
        curves_[p.beamA],
        curves_[p.beamB],
        s,
        u,
        beams_[p.beamA].section().radius(),
        beams_[p.beamB].section().radius(),
        p.normal,
        endA,
        endB
    );
    p.valid =
        p.line
      ? (k.sinAngle() <= sinLineKeep_)
      : (k.sinAngle() >= sinPointKeep_);

    // Forces of the current geometry (for the output; addPair adds the
    // derivatives)
    const scalar LC = p.line ? curves_[p.beamA].cellLength() : 1;
    k.forces
    (
        LC*law(p).force(k.gap, p.lambda),
        LC*law(p).stiffness(k.gap, p.lambda),
        false
    );
}


void Foam::beamContactModel::node
(
    const label bi,
    const label j,
    label& cell,
    label& end
) const
{
    const beam& b = beams_[bi];
    end = (j == 0) ? 0 : (j == b.nCells() + 1 ? 1 : -1);
    cell = b.start() + min(max(j - 1, 0), b.nCells() - 1);
}


void Foam::beamContactModel::addPair
(
    const label i,
    beamSystem& system,
    const bool jac
)
{
    const contactPair& p = pairs_[i];
    pointContact& k = kernels_[i];

    // Line contact: the discrete line force f L_C of the slave cell
    const scalar LC = p.line ? curves_[p.beamA].cellLength() : 1;
    const label nRows = nForcedNodes(i);
    k.forces
    (
        LC*law(p).force(k.gap, p.lambda),
        LC*law(p).stiffness(k.gap, p.lambda),
        jac,
        nRows
    );

    // Cell, end (or -1) and the derivatives dp/dw, dp/dpsi of every node;
    // the arm r_b - r_C of end nodes
    FixedList<label, pointContact::maxNodes> cell, end;
    FixedList<tensor, pointContact::maxNodes> Pw, Ppsi;
    FixedList<vector, pointContact::maxNodes> arm;
    nodeMaps(i, cell, end, Pw, Ppsi, arm);

    // Predictor (first iteration): the change of a prescribed end node
    // still to be applied, linearised as the beam faces do
    FixedList<vector, pointContact::maxNodes> dwPrescribed;
    bool predictor = false;
    for (label n = 0; n < k.nNodes; ++n)
    {
        dwPrescribed[n] = Zero;
        if (end[n] >= 0)
        {
            const bool onA = (n < k.a.size);
            const beam& b = beams_[onA ? p.beamA : p.beamB];
            dwPrescribed[n] = b.end(end[n]).dwPrescribed;
            predictor = predictor || (magSqr(dwPrescribed[n]) > 0);
        }
    }

    for (label n = 0; n < nRows; ++n)
    {
        const vector& Fn = k.Fnode[n];
        system.addResidual(cell[n], Fn, arm[n] ^ Fn);
        if (jac && predictor)
        {
            vector dF(Zero);
            for (label m = 0; m < k.nNodes; ++m)
            {
                dF += k.dFnode[n][m] & dwPrescribed[m];
            }
            system.addResidual
            (
                cell[n],
                dF,
                (arm[n] ^ dF) + (dwPrescribed[n] ^ Fn)
            );
        }
        if (!jac)
        {
            continue;
        }
        const tensor armx(rotation::spin(arm[n]));
        for (label m = 0; m < k.nNodes; ++m)
        {
            const tensor dFw = k.dFnode[n][m] & Pw[m];
            const tensor dFpsi = k.dFnode[n][m] & Ppsi[m];
            beamSystem::block& B = system(cell[n], cell[m]);
            B.nw += dFw;
            B.npsi += dFpsi;
            B.mw += armx & dFw;
            B.mpsi += armx & dFpsi;
        }
        if (end[n] >= 0)
        {
            // d(arm) = (Gww - I) dw_C + Gwpsi dpsi_C
            const tensor Fx(rotation::spin(Fn));
            beamSystem::block& B = system(cell[n], cell[n]);
            B.mw -= Fx & (Pw[n] - tensor::I);
            B.mpsi -= Fx & Ppsi[n];
        }
    }
}


void Foam::beamContactModel::nodeMaps
(
    const label i,
    FixedList<label, pointContact::maxNodes>& cell,
    FixedList<label, pointContact::maxNodes>& end,
    FixedList<tensor, pointContact::maxNodes>& Pw,
    FixedList<tensor, pointContact::maxNodes>& Ppsi,
    FixedList<vector, pointContact::maxNodes>& arm
) const
{
    const contactPair& p = pairs_[i];
    const pointContact& k = kernels_[i];
    for (label n = 0; n < k.nNodes; ++n)
    {
        const bool onA = (n < k.a.size);
        const label bi = onA ? p.beamA : p.beamB;
        const label j = onA ? k.a.first + n : k.b.first + n - k.a.size;
        node(bi, j, cell[n], end[n]);
        Pw[n] = tensor::I;
        Ppsi[n] = Zero;
        arm[n] = Zero;
        if (end[n] >= 0)
        {
            const beam& b = beams_[bi];
            const beam::endNode& e = b.end(end[n]);
            const label c = cell[n] - b.start();
            Pw[n] = e.Gww;
            Ppsi[n] = e.Gwpsi;
            arm[n] = e.r - (b.r0()[c] + b.w()[c]);
        }
    }
}


Foam::label Foam::beamContactModel::nodeCell
(
    const contactPair& p,
    const pointContact& k,
    const label n
) const
{
    const bool onA = (n < k.a.size);
    label c, e;
    node
    (
        onA ? p.beamA : p.beamB,
        onA ? k.a.first + n : k.b.first + n - k.a.size,
        c,
        e
    );
    return c;
}


Foam::label Foam::beamContactModel::nForcedNodes(const label i) const
{
    const pointContact& k = kernels_[i];
    return (pairs_[i].line && twoHalfPass_) ? k.a.size : k.nNodes;
}


Foam::label Foam::beamContactModel::cellOf
(
    const label bi,
    const scalar s,
    scalar& xi
) const
{
    return beams_[bi].start() + curves_[bi].cell(s, xi);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::beamContactModel::evaluate()
{
    forAll(beams_, bi)
    {
        curves_[bi].update(beams_[bi]);
    }
    kernels_.setSize(pairs_.size());
    forAll(pairs_, i)
    {
        evaluatePair(i);
    }
}


void Foam::beamContactModel::addTo(beamSystem& system, const bool jac)
{
    forAll(pairs_, i)
    {
        if (pairs_[i].active && pairs_[i].valid)
        {
            addPair(i, system, jac);
        }
    }
}


void Foam::beamContactModel::sumCellValues
(
    vectorField& force,
    scalarField& gap,
    const bool linesOnly
) const
{
    force.setSize(beams_.nCells());
    gap.setSize(beams_.nCells());
    force = Zero;
    gap = searchDistance_;
    forAll(pairs_, i)
    {
        const contactPair& p = pairs_[i];
        if (!p.active || !p.valid || (linesOnly && !p.line))
        {
            continue;
        }
        const pointContact& k = kernels_[i];
        for (label n = 0; n < nForcedNodes(i); ++n)
        {
            force[nodeCell(p, k, n)] += k.Fnode[n];
        }
        scalar xi;
        const label cA = cellOf(p.beamA, p.s, xi);
        gap[cA] = min(gap[cA], k.gap);
        if (!linesOnly)
        {
            const label cB = cellOf(p.beamB, p.u, xi);
            gap[cB] = min(gap[cB], k.gap);
        }
    }
}


void Foam::beamContactModel::cellValues
(
    vectorField& force,
    scalarField& gap
) const
{
    sumCellValues(force, gap, false);
}


// ************************************************************************* //
