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

#include "beam.H"
#include "rotationTools.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class NodeList, class BlockList>
void Foam::beam::addNodeLoad
(
    beamSystem& system,
    const nodeMap& r,
    const vector& F,
    const vector& C,
    const NodeList& nodes,
    const BlockList& dFC,
    const label nNodes,
    const bool jac
)
{
    // The load of an end node goes to the end cell with its moment arm
    system.addResidual(r.cell, F, r.moment(F, C));
    if (!jac)
    {
        return;
    }

    // Predictor (first iteration): the change of prescribed end nodes
    // still to be applied, linearised as the beam faces do
    bool predictor = false;
    for (label m = 0; m < nNodes; ++m)
    {
        const nodeMap& c = nodes[m];
        predictor =
            predictor
         || (magSqr(c.dwPrescribed) + magSqr(c.dpsiPrescribed) > 0);
    }
    if (predictor)
    {
        vector dF(Zero), dC(Zero);
        for (label m = 0; m < nNodes; ++m)
        {
            const nodeMap& c = nodes[m];
            const auto& K = dFC[m];
            dF += (K.Fp & c.dwPrescribed) + (K.Fpsi & c.dpsiPrescribed);
            dC += (K.Cp & c.dwPrescribed) + (K.Cpsi & c.dpsiPrescribed);
        }
        system.addResidual
        (
            r.cell,
            dF,
            (r.arm ^ dF) + (r.dwPrescribed ^ F) + dC
        );
    }

    // Cell centres move with their cell (Pw = Qpsi = I, Ppsi = 0, no
    // arm): between two of them the blocks are the derivatives
    const tensor armx(rotation::spin(r.arm));
    for (label m = 0; m < nNodes; ++m)
    {
        const nodeMap& c = nodes[m];
        const auto& K = dFC[m];
        beamSystem::block& B = system(r.cell, c.cell);
        if (!c.isEnd() && !r.isEnd())
        {
            B.nw += K.Fp;
            B.npsi += K.Fpsi;
            B.mw += K.Cp;
            B.mpsi += K.Cpsi;
            continue;
        }
        tensor dFw, dFpsi;
        c.chain(K.Fp, K.Fpsi, dFw, dFpsi);
        B.nw += dFw;
        B.npsi += dFpsi;
        B.mw += (armx & dFw) + (K.Cp & c.Pw);
        B.mpsi += (armx & dFpsi) + (K.Cp & c.Ppsi) + (K.Cpsi & c.Qpsi);
    }
    if (r.isEnd())
    {
        // d(arm) = (Gww - I) dw_C + Gwpsi dpsi_C
        const tensor Fx(rotation::spin(F));
        beamSystem::block& B = system(r.cell, r.cell);
        B.mw -= Fx & (r.Pw - tensor::I);
        B.mpsi -= Fx & r.Ppsi;
    }
}


// ************************************************************************* //
