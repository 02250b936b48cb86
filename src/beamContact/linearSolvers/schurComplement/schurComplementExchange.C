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
    The communication of schurComplement's factorisation: the blocks to
    the ranks of the interiors they touch, with the separator cells that
    new blocks add, and the master's separator system.

\*---------------------------------------------------------------------------*/

#include "schurComplement.H"
#include "PstreamBuffers.H"
#include "UIPstream.H"
#include "UOPstream.H"

#include <algorithm>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Add the values (4 tensors) to the block (row, col) of a system
void addBlock
(
    Foam::beamSystem& system,
    const Foam::label row,
    const Foam::label col,
    const Foam::tensor* values
)
{
    Foam::beamSystem::block& b = system(row, col);
    b.nw += values[0];
    b.npsi += values[1];
    b.mw += values[2];
    b.mpsi += values[3];
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::beamLinearSolvers::schurComplement::exchange
(
    const beamSystem& system
)
{
    const label me = Pstream::myProcNo();
    const label nProcs = Pstream::nProcs();

    // The rank of each block: that of its interior cell, else (between
    // separator cells) this one. A block joining two ranks' interiors
    // stays here, its cells made separator cells
    const UList<labelPair>& pos = system.positions();
    const UList<beamSystem::block>& blocks = system.blocks();
    List<DynamicList<label>> toRank(nProcs);
    DynamicList<label> newSeparator;
    forAll(pos, b)
    {
        const label pr = part_[pos[b].first()];
        const label pc = part_[pos[b].second()];
        if (pr >= 0 && pc >= 0 && pr != pc)
        {
            newSeparator.append(pos[b].first());
            newSeparator.append(pos[b].second());
            toRank[me].append(b);
        }
        else
        {
            toRank[pr >= 0 ? pr : (pc >= 0 ? pc : me)].append(b);
        }
    }

    // This rank's blocks: its own and those the others send
    List<List<labelPair>> P(nProcs);
    List<List<tensor>> V(nProcs);
    auto pack = [&](const label p)
    {
        P[p].setSize(toRank[p].size());
        V[p].setSize(4*toRank[p].size());
        forAll(toRank[p], k)
        {
            const label b = toRank[p][k];
            P[p][k] = pos[b];
            V[p][4*k] = blocks[b].nw;
            V[p][4*k + 1] = blocks[b].npsi;
            V[p][4*k + 2] = blocks[b].mw;
            V[p][4*k + 3] = blocks[b].mpsi;
        }
    };
    if (Pstream::parRun())
    {
        PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
        for (label p = 0; p < nProcs; ++p)
        {
            if (p != me)
            {
                pack(p);
                UOPstream os(p, buffers);
                os << P[p] << V[p] << newSeparator;
            }
        }
        buffers.finishedSends();
        bool changed = !newSeparator.empty();
        for (const label c : newSeparator)
        {
            part_[c] = -1;
        }
        for (label p = 0; p < nProcs; ++p)
        {
            if (p != me)
            {
                UIPstream is(p, buffers);
                labelList S;
                is >> P[p] >> V[p] >> S;
                changed = changed || !S.empty();
                for (const label c : S)
                {
                    part_[c] = -1;
                }
            }
        }
        if (changed)
        {
            setParts();
        }
    }
    pack(me);

    // The cells of this rank's system: its interior and the separator
    // cells of its blocks, ascending
    localIndex_.setSize(system.nCells());
    localIndex_ = -1;
    for (const label c : solvedCells_[me])
    {
        if (part_[c] == me)
        {
            localIndex_[c] = 0;
        }
    }
    for (const List<labelPair>& Pp : P)
    {
        for (const labelPair& p : Pp)
        {
            localIndex_[p.first()] = 0;
            localIndex_[p.second()] = 0;
        }
    }
    label n = 0;
    forAll(localIndex_, c)
    {
        if (localIndex_[c] >= 0)
        {
            localIndex_[c] = n++;
        }
    }
    labelList cells(n);
    forAll(localIndex_, c)
    {
        if (localIndex_[c] >= 0)
        {
            cells[localIndex_[c]] = c;
        }
    }
    if (!local_.valid() || cells != localCells_)
    {
        localCells_.transfer(cells);
        local_.reset(new beamSystem(n));
        epoch_ = -1;
    }
    beamSystem& local = local_();
    local.reset();
    isInterface_.setSize(n);
    forAll(localCells_, l)
    {
        isInterface_[l] = part_[localCells_[l]] < 0;
    }
    forAll(P, p)
    {
        forAll(P[p], k)
        {
            addBlock
            (
                local,
                localIndex_[P[p][k].first()],
                localIndex_[P[p][k].second()],
                &V[p][4*k]
            );
        }
    }
}


void Foam::beamLinearSolvers::schurComplement::assembleInterface
(
    const List<labelList>& cells,
    const List<List<labelPair>>& schurPositions,
    const List<scalarList>& schurValues,
    const label epoch
)
{
    if (!interface_.valid() || cells != interfaceCells_)
    {
        interfaceCells_ = cells;
        interface_.reset(new beamSystem(separator_.size()));
    }
    beamSystem& S = interface_();
    S.reset();
    forAll(cells, p)
    {
        const List<labelPair>& P = schurPositions[p];
        forAll(P, b)
        {
            const scalar* v = &schurValues[p][36*b];
            tensor t[4];
            for (int a = 0; a < 3; ++a)
            {
                for (int c = 0; c < 3; ++c)
                {
                    t[0].component(3*a + c) = v[6*a + c];
                    t[1].component(3*a + c) = v[6*a + 3 + c];
                    t[2].component(3*a + c) = v[6*(3 + a) + c];
                    t[3].component(3*a + c) = v[6*(3 + a) + 3 + c];
                }
            }
            addBlock
            (
                S,
                separatorIndex_[cells[p][P[b].first()]],
                separatorIndex_[cells[p][P[b].second()]],
                t
            );
        }
    }
    // The separator system follows the pattern epochs of the ranks'
    if (epoch != epoch_)
    {
        S.compact();
    }
}


// ************************************************************************* //
