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
    new blocks add, and the local system of each rank.

\*---------------------------------------------------------------------------*/

#include "schurComplement.H"
#include "PstreamBuffers.H"
#include "UIPstream.H"
#include "UOPstream.H"

#include <algorithm>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::beamLinearSolvers::schurComplement::setLocalCells
(
    const label nCells
)
{
    // Its interior and the separator cells of its blocks, ascending
    const label me = Pstream::myProcNo();
    localIndex_.setSize(nCells);
    localIndex_ = -1;
    for (const label c : solvedCells_[me])
    {
        if (part_[c] == me)
        {
            localIndex_[c] = 0;
        }
    }
    for (const List<labelPair>& Pp : received_)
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
    if (!local_.valid() || renewLocal_ || cells != localCells_)
    {
        localCells_.transfer(cells);
        if (local_.valid())
        {
            local_->clear(n);
        }
        else
        {
            local_.reset(new beamSystem(n));
        }
        renewLocal_ = false;
        for (labelList& s : slots_)
        {
            s.clear();
        }
        for (List<labelPair>& P : slotsFor_)
        {
            P.clear();
        }
    }
    isInterface_.setSize(n);
    forAll(localCells_, l)
    {
        isInterface_[l] = part_[localCells_[l]] < 0;
    }
}


void Foam::beamLinearSolvers::schurComplement::exchange
(
    const beamSystem& system
)
{
    const label me = Pstream::myProcNo();
    const label nProcs = Pstream::nProcs();

    // A new epoch (a load step): the local system (in its storage) and
    // every message's positions anew
    if (system.epoch() != epoch_)
    {
        renewLocal_ = true;
        sentFor_ = labelPair(-1, -1);
    }
    sentFor_.setSize(nProcs, labelPair(-1, -1));
    received_.setSize(nProcs);
    slots_.setSize(nProcs);
    slotsFor_.setSize(nProcs);
    slotsStale_.setSize(nProcs, true);

    // The rank of each block: that of its interior cell, else (between
    // separator cells) this one. A block joining two ranks' interiors
    // stays here, its cells made separator cells (which changes the parts:
    // a routing kept is one without such blocks)
    const UList<labelPair>& pos = system.positions();
    const UList<beamSystem::block>& blocks = system.blocks();
    const FixedList<label, 3> routing
    ({
        system.epoch(), system.patternVersion(), partVersion_
    });
    DynamicList<label> newSeparator;
    if (routing != routedFor_)
    {
        routedFor_ = routing;
        List<DynamicList<label>> to(nProcs);
        forAll(pos, b)
        {
            const label pr = part_[pos[b].first()];
            const label pc = part_[pos[b].second()];
            if (pr >= 0 && pc >= 0 && pr != pc)
            {
                newSeparator.append(pos[b].first());
                newSeparator.append(pos[b].second());
                to[me].append(b);
            }
            else
            {
                to[pr >= 0 ? pr : (pc >= 0 ? pc : me)].append(b);
            }
        }
        toRank_.setSize(nProcs);
        forAll(to, p)
        {
            toRank_[p].transfer(to[p]);
        }
    }
    const List<labelList>& toRank = toRank_;

    // The values of the blocks to a rank (36 per block, as they are laid
    // out), their positions only if the pattern or the parts changed
    static_assert(sizeof(beamSystem::block) == 36*sizeof(scalar), "block");
    const labelPair version(system.patternVersion(), partVersion_);
    List<scalarList>& values = values_;
    values.setSize(nProcs);
    auto pack = [&](const label p)
    {
        values[p].setSize(36*toRank[p].size());
        scalar* v = values[p].data();
        for (const label b : toRank[p])
        {
            const scalar* x = &blocks[b].nw.xx();
            v = std::copy(x, x + 36, v);
        }
    };
    auto positionsTo = [&](const label p)
    {
        List<labelPair> P(toRank[p].size());
        forAll(P, k)
        {
            P[k] = pos[toRank[p][k]];
        }
        return P;
    };
    bool newPositions = false;
    if (sentFor_[me] != version)
    {
        received_[me] = positionsTo(me);
        slotsStale_[me] = true;
        newPositions = true;
    }
    if (Pstream::parRun())
    {
        PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
        for (label p = 0; p < nProcs; ++p)
        {
            if (p != me)
            {
                pack(p);
                UOPstream os(p, buffers);
                const bool resend = sentFor_[p] != version;
                os << resend;
                if (resend)
                {
                    os << positionsTo(p);
                }
                os << values[p] << newSeparator;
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
                bool resent;
                is >> resent;
                if (resent)
                {
                    is >> received_[p];
                    slotsStale_[p] = true;
                    newPositions = true;
                }
                labelList S;
                is >> values[p] >> S;
                changed = changed || !S.empty();
                for (const label c : S)
                {
                    part_[c] = -1;
                }
            }
        }
        sentFor_ = version;
        if (changed)
        {
            setParts();
            newPositions = true;
        }
    }
    sentFor_[me] = version;

    // The cells of this rank's system
    bool sourcesHold = true;
    if (newPositions || !local_.valid() || renewLocal_)
    {
        setLocalCells(system.nCells());
        sourcesHold = false;
    }

    // The values of its blocks: the slot of each received block found once
    // per positions received; a block of one part (most) read where it is
    // (this rank's system, the message), one of several parts summed into
    // the local system in the ranks' order
    beamSystem& local = local_();
    forAll(received_, p)
    {
        const List<labelPair>& P = received_[p];
        labelList& slot = slots_[p];
        if (slotsStale_[p] || slot.size() != P.size())
        {
            // The positions as before keep their slots: blocks are appended
            // to the systems, so new positions mostly follow the old ones
            sourcesHold = false;
            const List<labelPair>& before = slotsFor_[p];
            const label n = min(before.size(), P.size());
            label same = 0;
            while (same < n && before[same] == P[same])
            {
                ++same;
            }
            slot.setSize(P.size());
            for (label k = same; k < P.size(); ++k)
            {
                const beamSystem::block& b = local
                (
                    localIndex_[P[k].first()],
                    localIndex_[P[k].second()]
                );
                slot[k] = label(&b - local.blocks().cdata());
            }
            slotsFor_[p] = P;
            slotsStale_[p] = false;
        }
    }
    // While the slots and the storage of the values hold (most Newton
    // iterations), so do the sources: only the sums are made again, in
    // the same order
    UList<beamSystem::block>& B = local.blocks();
    List<const void*> storage(nProcs + 1, nullptr);
    storage[nProcs] = blocks.cdata();
    forAll(values_, p)
    {
        storage[p] = p == me ? nullptr : values_[p].cdata();
    }
    if (sourcesHold && storage == sourcesFor_ && sources_.size() == B.size())
    {
        addParts(B);
        return;
    }
    sourcesFor_ = storage;
    sums_.clear();
    zeros_.clear();
    sources_.setSize(B.size());
    sources_ = nullptr;
    forAll(received_, p)
    {
        const labelList& slot = slots_[p];
        forAll(slot, k)
        {
            const beamSystem::block* v =
                p == me
              ? &blocks[toRank[me][k]]
              : reinterpret_cast<const beamSystem::block*>
                (
                    &values_[p][36*k]
                );
            const label l = slot[k];
            if (!sources_[l])
            {
                sources_[l] = v;
                continue;
            }
            if (sources_[l] != &B[l])
            {
                sums_.append(sumPart(-1 - l, sources_[l]));
                sources_[l] = &B[l];
            }
            sums_.append(sumPart(l, v));
        }
    }
    forAll(sources_, l)
    {
        if (!sources_[l])
        {
            zeros_.append(l);
            sources_[l] = &B[l];
        }
    }
    addParts(B);
}


void Foam::beamLinearSolvers::schurComplement::addParts
(
    UList<beamSystem::block>& B
) const
{
    for (const sumPart& s : sums_)
    {
        if (s.first < 0)
        {
            B[-1 - s.first] = *s.second;
            continue;
        }
        scalar* x = &B[s.first].nw.xx();
        const scalar* y = &s.second->nw.xx();
        for (int j = 0; j < 36; ++j)
        {
            x[j] += y[j];
        }
    }
    for (const label l : zeros_)
    {
        B[l] = beamSystem::block{Zero, Zero, Zero, Zero};
    }
}


// ************************************************************************* //
