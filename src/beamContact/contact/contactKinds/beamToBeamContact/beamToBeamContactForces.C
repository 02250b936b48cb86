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

#include "beamToBeamContact.H"
#include "rotationTools.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::beamToBeamContact::evaluatePair(const label i)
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
      ? (k.sinAngle() <= settings_.sinLineKeep())
      : (k.sinAngle() >= settings_.sinPointKeep());

    // Self-contact: points slid within the exclusion length are
    // neighbours, no longer a contact (the pair is dropped)
    if (excluded(p.beamA, p.beamB, s, u))
    {
        p.valid = false;
    }

    // The forces follow in addPair, for the active pairs only (every
    // evaluation is followed by addTo, which the output reads them from)
}


void Foam::beamToBeamContact::node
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


void Foam::beamToBeamContact::addPair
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

    FixedList<nodeMap, pointContact::maxNodes> map;
    nodeMaps(i, map);

    // Predictor (first iteration): the change of a prescribed end node
    // still to be applied, linearised as the beam faces do
    FixedList<vector, pointContact::maxNodes> dwPre, dpsiPre;
    bool predictor = false;
    for (label n = 0; n < k.nNodes; ++n)
    {
        dwPre[n] = Zero;
        dpsiPre[n] = Zero;
        if (map[n].end >= 0)
        {
            const bool onA = (n < k.a.size);
            const beam& b = beams_[onA ? p.beamA : p.beamB];
            dwPre[n] = b.end(map[n].end).dwPrescribed;
            dpsiPre[n] = b.end(map[n].end).dpsiPrescribed;
            predictor =
                predictor || (magSqr(dwPre[n]) + magSqr(dpsiPre[n]) > 0);
        }
    }

    for (label n = 0; n < nRows; ++n)
    {
        const nodeMap& r = map[n];
        const vector& Fn = k.Fnode[n];
        system.addResidual(r.cell, Fn, (r.arm ^ Fn) + k.Cnode[n]);
        if (jac && predictor)
        {
            vector dF(Zero), dC(Zero);
            for (label m = 0; m < k.nNodes; ++m)
            {
                const pointContact::nodeBlock& K = k.dNode[n][m];
                dF += (K.Fp & dwPre[m]) + (K.Fpsi & dpsiPre[m]);
                dC += (K.Cp & dwPre[m]) + (K.Cpsi & dpsiPre[m]);
            }
            system.addResidual
            (
                r.cell,
                dF,
                (r.arm ^ dF) + (dwPre[n] ^ Fn) + dC
            );
        }
        if (!jac)
        {
            continue;
        }
        // Interior nodes move with their cell (Pw = Qpsi = I, Ppsi = 0,
        // no arm): their blocks are the kernel's
        const bool endRow = (r.end >= 0);
        const tensor armx(rotation::spin(r.arm));
        for (label m = 0; m < k.nNodes; ++m)
        {
            const pointContact::nodeBlock& K = k.dNode[n][m];
            const nodeMap& c = map[m];
            beamSystem::block& B = system(r.cell, c.cell);
            if (c.end < 0 && !endRow)
            {
                B.nw += K.Fp;
                B.npsi += K.Fpsi;
                B.mw += K.Cp;
                B.mpsi += K.Cpsi;
                continue;
            }
            const tensor dFw = K.Fp & c.Pw;
            const tensor dFpsi = (K.Fp & c.Ppsi) + (K.Fpsi & c.Qpsi);
            B.nw += dFw;
            B.npsi += dFpsi;
            B.mw += (armx & dFw) + (K.Cp & c.Pw);
            B.mpsi += (armx & dFpsi) + (K.Cp & c.Ppsi) + (K.Cpsi & c.Qpsi);
        }
        if (r.end >= 0)
        {
            // d(arm) = (Gww - I) dw_C + Gwpsi dpsi_C
            const tensor Fx(rotation::spin(Fn));
            beamSystem::block& B = system(r.cell, r.cell);
            B.mw -= Fx & (r.Pw - tensor::I);
            B.mpsi -= Fx & r.Ppsi;
        }
    }
}


void Foam::beamToBeamContact::nodeMaps
(
    const label i,
    FixedList<nodeMap, pointContact::maxNodes>& map
) const
{
    const contactPair& p = pairs_[i];
    const pointContact& k = kernels_[i];
    for (label n = 0; n < k.nNodes; ++n)
    {
        const bool onA = (n < k.a.size);
        const label bi = onA ? p.beamA : p.beamB;
        const label j = onA ? k.a.first + n : k.b.first + n - k.a.size;
        nodeMap& r = map[n];
        node(bi, j, r.cell, r.end);
        r.Pw = tensor::I;
        r.Ppsi = Zero;
        r.Qpsi = tensor::I;
        r.arm = Zero;
        if (r.end >= 0)
        {
            const beam& b = beams_[bi];
            const beam::endNode& e = b.end(r.end);
            const label c = r.cell - b.start();
            r.Pw = e.Gww;
            r.Ppsi = e.Gwpsi;
            r.Qpsi = e.Gpsipsi;
            r.arm = e.r - (b.r0()[c] + b.w()[c]);
        }
    }
}


Foam::label Foam::beamToBeamContact::nodeCell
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


Foam::label Foam::beamToBeamContact::nForcedNodes(const label i) const
{
    const pointContact& k = kernels_[i];
    return
        (pairs_[i].line && settings_.twoHalfPass()) ? k.a.size : k.nNodes;
}


Foam::label Foam::beamToBeamContact::cellOf
(
    const label bi,
    const scalar s,
    scalar& xi
) const
{
    return beams_[bi].start() + curves_[bi].cell(s, xi);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::beamToBeamContact::evaluate(const scalar)
{
    if (!settings_.beamPairs())
    {
        return;
    }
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


void Foam::beamToBeamContact::addTo(beamSystem& system, const bool jac)
{
    forAll(pairs_, i)
    {
        if (pairs_[i].active && pairs_[i].valid)
        {
            addPair(i, system, jac);
        }
    }
}


void Foam::beamToBeamContact::sumCellValues
(
    vectorField& force,
    scalarField& gap,
    const bool linesOnly
) const
{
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


// ************************************************************************* //
