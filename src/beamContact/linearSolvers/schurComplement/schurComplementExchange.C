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
    The communication of schurComplement's factorisation: the owned cells
    of the ranks, the blocks to the ranks of their rows with the interface
    marks, and the master's interface system.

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

Foam::label Foam::beamLinearSolvers::schurComplement::owner
(
    const label cell
) const
{
    return label
    (
        std::upper_bound(offsets_.begin(), offsets_.end(), cell)
      - offsets_.begin()
    ) - 1;
}


void Foam::beamLinearSolvers::schurComplement::setOffsets
(
    const label nCells
)
{
    if (offsets_.size() == Pstream::nProcs() + 1 && offsets_.last() == nCells)
    {
        return;
    }
    // The owned cells as set by the Newton solver, else an even split
    const label me = Pstream::myProcNo();
    labelList starts(Pstream::nProcs());
    starts[me] =
        ownedSize() >= 0 ? ownedStart() : (nCells*me)/Pstream::nProcs();
    Pstream::gatherList(starts);
    Pstream::scatterList(starts);
    offsets_.setSize(Pstream::nProcs() + 1);
    SubList<label>(offsets_, Pstream::nProcs()) = starts;
    offsets_.last() = nCells;
    for (label p = 0; p < Pstream::nProcs(); ++p)
    {
        if (offsets_[p + 1] < offsets_[p])
        {
            FatalErrorInFunction
                << "The owned cells of the ranks are not contiguous in rank"
                << " order: first cells " << starts << abort(FatalError);
        }
    }
}


void Foam::beamLinearSolvers::schurComplement::exchange
(
    const beamSystem& system
)
{
    const label me = Pstream::myProcNo();
    const label nProcs = Pstream::nProcs();
    const label start = offsets_[me];
    const label n = offsets_[me + 1] - start;
    if (!local_.valid() || local_->nCells() != n)
    {
        local_.reset(new beamSystem(n));
        epoch_ = -1;
    }
    beamSystem& local = local_();
    local.reset();
    isInterface_.setSize(n);
    isInterface_ = false;
    crossPositions_.clear();
    crossValues_.clear();

    // A block of one of this rank's rows: into local_ or, in a column of
    // another rank, a cross-rank block (its row an interface cell)
    auto keep = [&](const labelPair& p, const tensor* v)
    {
        const label r = p.first() - start;
        if (owner(p.second()) == me)
        {
            addBlock(local, r, p.second() - start, v);
        }
        else
        {
            isInterface_[r] = true;
            crossPositions_.append(p);
            crossValues_.append(v[0]);
            crossValues_.append(v[1]);
            crossValues_.append(v[2]);
            crossValues_.append(v[3]);
        }
    };

    // Blocks of other ranks' rows to them; a column of another rank than
    // the row's makes the column an interface cell of its rank
    List<DynamicList<labelPair>> positions(nProcs);
    List<DynamicList<tensor>> values(nProcs);
    List<DynamicList<label>> marks(nProcs);
    const UList<labelPair>& pos = system.positions();
    const UList<beamSystem::block>& blocks = system.blocks();
    forAll(pos, b)
    {
        const tensor v[4] =
            {blocks[b].nw, blocks[b].npsi, blocks[b].mw, blocks[b].mpsi};
        const label pr = owner(pos[b].first());
        const label pc = owner(pos[b].second());
        if (pr == me)
        {
            keep(pos[b], v);
        }
        else
        {
            positions[pr].append(pos[b]);
            for (const tensor& t : v)
            {
                values[pr].append(t);
            }
        }
        if (pc != pr)
        {
            if (pc == me)
            {
                isInterface_[pos[b].second() - start] = true;
            }
            else
            {
                marks[pc].append(pos[b].second());
            }
        }
    }

    if (Pstream::parRun())
    {
        PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
        for (label p = 0; p < nProcs; ++p)
        {
            if (p != me)
            {
                UOPstream os(p, buffers);
                os << positions[p] << values[p] << marks[p];
            }
        }
        buffers.finishedSends();
        for (label p = 0; p < nProcs; ++p)
        {
            if (p != me)
            {
                UIPstream is(p, buffers);
                List<labelPair> P;
                List<tensor> V;
                labelList M;
                is >> P >> V >> M;
                forAll(P, b)
                {
                    keep(P[b], &V[4*b]);
                }
                for (const label c : M)
                {
                    isInterface_[c - start] = true;
                }
            }
        }
    }
}


void Foam::beamLinearSolvers::schurComplement::assembleInterface
(
    const List<labelList>& cells,
    const List<List<labelPair>>& schurPositions,
    const List<scalarList>& schurValues,
    const List<List<labelPair>>& crossPositions,
    const List<List<tensor>>& crossValues,
    const label epoch
)
{
    // The interface cells numbered rank by rank
    labelList first(cells.size() + 1, 0);
    forAll(cells, p)
    {
        first[p + 1] = first[p] + cells[p].size();
    }
    if (!interface_.valid() || cells != interfaceCells_)
    {
        interfaceCells_ = cells;
        interface_.reset(new beamSystem(first.last()));
    }
    beamSystem& S = interface_();
    S.reset();
    labelList index(offsets_.last(), -1);
    forAll(cells, p)
    {
        forAll(cells[p], k)
        {
            index[cells[p][k]] = first[p] + k;
        }
    }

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
            addBlock(S, first[p] + P[b].first(), first[p] + P[b].second(), t);
        }
        const List<labelPair>& C = crossPositions[p];
        forAll(C, b)
        {
            const label r = index[C[b].first()];
            const label c = index[C[b].second()];
            if (r < 0 || c < 0)
            {
                FatalErrorInFunction
                    << "Cross-rank block (" << C[b].first() << ' '
                    << C[b].second() << ") of rank " << p
                    << " between cells not both interface cells"
                    << abort(FatalError);
            }
            addBlock(S, r, c, &crossValues[p][4*b]);
        }
    }
    // The interface system follows the pattern epochs of the ranks'
    if (epoch != epoch_)
    {
        S.compact();
    }
}


// ************************************************************************* //
