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
    The symbolic part of blockLU: approximate-minimum-degree order, fill-in
    pattern, the slot of each block of the system, and when an analysis is
    kept.

\*---------------------------------------------------------------------------*/

#include "blockLU.H"
#include "error.H"
#include "labelList.H"
#include "ListOps.H"
#include "boolList.H"

#include <vector>
#include <algorithm>
#include <type_traits>

#include <suitesparse/amd.h>
#include <suitesparse/camd.h>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- The approximate-minimum-degree order (SuiteSparse AMD; Amestoy, Davis
//- and Duff 1996) of a symmetric graph given by sorted neighbour lists in
//- compressed rows (row c: index[start[c]] ... index[start[c + 1] - 1])
Foam::labelList approximateMinimumDegree
(
    const Foam::labelList& start,
    const Foam::labelList& index
)
{
    using namespace Foam;
    static_assert
    (
        std::is_same<label, int32_t>::value,
        "amd_order takes 32-bit indices"
    );
    const label n = start.size() - 1;
    labelList order(n);
    if (index.empty())
    {
        // No edges (e.g. a single one-cell beam): every order is minimal,
        // and amd_order rejects the null pointer of an empty list
        forAll(order, c)
        {
            order[c] = c;
        }
        return order;
    }
    const int status = amd_order
    (
        n, start.cdata(), index.cdata(), order.data(), nullptr, nullptr
    );
    if (status != AMD_OK)
    {
        FatalErrorInFunction
            << "SuiteSparse amd_order failed with status " << status
            << " on a graph of " << n << " cells" << exit(FatalError);
    }
    return order;
}


//- The interior cells (not marked) in the constrained approximate-minimum-
//- degree order of the whole graph (SuiteSparse CAMD: the interior's order
//- minimises the fill that its elimination leaves in the interface rows
//- too), then the interface cells (marked) ascending
Foam::labelList interiorFirstOrder
(
    const Foam::labelList& start,
    const Foam::labelList& index,
    const Foam::boolList& isInterface
)
{
    using namespace Foam;
    const label n = start.size() - 1;
    labelList order(n);
    labelList constraint(n);
    forAll(constraint, c)
    {
        constraint[c] = isInterface[c] ? 1 : 0;
    }
    if (index.empty())
    {
        // No edges: the interior, then the interface, each ascending (and
        // camd_order rejects the null pointer of an empty list)
        label next = 0;
        for (const label set : {0, 1})
        {
            forAll(constraint, c)
            {
                if (constraint[c] == set)
                {
                    order[next++] = c;
                }
            }
        }
        return order;
    }
    const int status = camd_order
    (
        n, start.cdata(), index.cdata(), order.data(), nullptr, nullptr,
        constraint.cdata()
    );
    if (status != CAMD_OK)
    {
        FatalErrorInFunction
            << "SuiteSparse camd_order failed with status " << status
            << " on a graph of " << n << " cells" << exit(FatalError);
    }
    // The interface cells (not eliminated) ascending: the same cells, the
    // same order of the Schur complement's rows
    const label nInterior =
        std::count(constraint.begin(), constraint.end(), 0);
    std::sort(order.begin() + nInterior, order.end());
    return order;
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::beamLinearSolvers::blockLU::analyse(const beamSystem& system)
{
    const label n = system.nCells();
    const UList<labelPair>& pos = system.positions();

    // Symmetrised block graph without the diagonal, in compressed rows
    // (each row sorted, without duplicates)
    labelList start(n + 1, 0);
    for (const labelPair& p : pos)
    {
        if (p.first() != p.second())
        {
            ++start[p.first() + 1];
            ++start[p.second() + 1];
        }
    }
    for (label c = 0; c < n; ++c)
    {
        start[c + 1] += start[c];
    }
    labelList index(start[n]);
    {
        labelList next(SubList<label>(start, n));
        for (const labelPair& p : pos)
        {
            if (p.first() != p.second())
            {
                index[next[p.first()]++] = p.second();
                index[next[p.second()]++] = p.first();
            }
        }
        label end = 0;
        for (label c = 0; c < n; ++c)
        {
            label* first = index.data() + start[c];
            label* last = index.data() + start[c + 1];
            std::sort(first, last);
            last = std::unique(first, last);
            start[c] = end;
            std::copy(first, last, index.data() + end);
            end += label(last - first);
        }
        start[n] = end;
        index.setSize(end);
    }

    if (interface_.empty())
    {
        order_ = approximateMinimumDegree(start, index);
        nPivots_ = n;
    }
    else
    {
        if (interface_.size() != n)
        {
            FatalErrorInFunction
                << "Interface marks of " << interface_.size()
                << " cells for a system of " << n << abort(FatalError);
        }
        order_ = interiorFirstOrder(start, index, interface_);
        nPivots_ = n - std::count(interface_.begin(), interface_.end(), true);
    }
    labelList& rank = rank_;
    rank.setSize(n);
    forAll(order_, i)
    {
        rank[order_[i]] = i;
    }

    // Fill-in from the elimination tree (Liu): the columns j < i of row i
    // of L are the nodes on the tree paths from the columns of row i of A
    // up to i; the pattern is symmetric, so row i of U holds the rows k > i
    // whose L has column i
    labelList parent(n, -1), ancestor(n, -1), mark(n, -1);
    labelList lowerStart(n + 1, 0);
    DynamicList<label> lower(4*pos.size());
    labelList upperCount(n, 0);
    for (label i = 0; i < n; ++i)
    {
        mark[i] = i;
        const label row = order_[i];
        for (label a = start[row]; a < start[row + 1]; ++a)
        {
            const label c = index[a];
            label j = rank[c];
            if (j >= i)
            {
                continue;
            }
            // The tree (with path compression in ancestor)
            label r = j;
            while (ancestor[r] != -1 && ancestor[r] != i)
            {
                const label up = ancestor[r];
                ancestor[r] = i;
                r = up;
            }
            if (ancestor[r] == -1)
            {
                ancestor[r] = i;
                parent[r] = i;
            }
            // The path from j up to a node already in the row
            for (; mark[j] != i; j = parent[j])
            {
                mark[j] = i;
                lower.append(j);
                ++upperCount[j];
            }
        }
        lowerStart[i + 1] = lower.size();
    }

    // Rows of the factors: lower part, diagonal, upper part, each sorted
    rowStart_.setSize(n + 1);
    diag_.setSize(n);
    rowStart_[0] = 0;
    for (label i = 0; i < n; ++i)
    {
        rowStart_[i + 1] =
            rowStart_[i] + (lowerStart[i + 1] - lowerStart[i]) + 1
          + upperCount[i];
    }
    cols_.setSize(rowStart_[n]);
    labelList next(n);
    for (label i = 0; i < n; ++i)
    {
        label* row = cols_.data() + rowStart_[i];
        const label nLower = lowerStart[i + 1] - lowerStart[i];
        std::copy
        (
            lower.cdata() + lowerStart[i],
            lower.cdata() + lowerStart[i + 1],
            row
        );
        std::sort(row, row + nLower);
        diag_[i] = rowStart_[i] + nLower;
        cols_[diag_[i]] = i;
        next[i] = diag_[i] + 1;
    }
    pivotEnd_.setSize(n);
    for (label i = 0; i < n; ++i)
    {
        pivotEnd_[i] =
            i < nPivots_
          ? diag_[i]
          : label
            (
                std::lower_bound
                (
                    cols_.cdata() + rowStart_[i],
                    cols_.cdata() + diag_[i],
                    nPivots_
                )
              - cols_.cdata()
            );
    }
    // Row k > i lists i in its lower part: i's upper part gets k, in
    // increasing k
    for (label k = 0; k < n; ++k)
    {
        for (label s = lowerStart[k]; s < lowerStart[k + 1]; ++s)
        {
            const label i = lower[s];
            cols_[next[i]++] = k;
        }
    }
    mapBlocks(system);

    values_.setSize(36*cols_.size());
    pivotInverse_.setSize(36*n);
    slotOfColumn_.setSize(n);
    slotOfColumn_ = -1;
    x_.setSize(6*n);
    analysedVersion_ = system.patternVersion();
    analysedEpoch_ = system.epoch();
    exact_ = true;
    reorder_ = false;
    ++analyses_;

    if (debug)
    {
        Info<< type() << ": " << n << " block rows, " << pos.size()
            << " blocks of the system, " << cols_.size()
            << " blocks of the factors" << endl;
    }
}


bool Foam::beamLinearSolvers::blockLU::mapBlocks(const beamSystem& system)
{
    const UList<labelPair>& pos = system.positions();
    slotOfBlock_.setSize(pos.size());
    forAll(pos, b)
    {
        const label i = rank_[pos[b].first()];
        const label j = rank_[pos[b].second()];
        const label* first = cols_.cdata() + rowStart_[i];
        const label* last = cols_.cdata() + rowStart_[i + 1];
        const label* slot = std::lower_bound(first, last, j);
        if (slot == last || *slot != j)
        {
            return false;
        }
        slotOfBlock_[b] = label(slot - cols_.cdata());
    }

    // The blocks of each factor row
    const label n = diag_.size();
    rowBlockStart_.setSize(n + 1);
    rowBlockStart_ = 0;
    forAll(pos, b)
    {
        ++rowBlockStart_[rank_[pos[b].first()] + 1];
    }
    for (label i = 0; i < n; ++i)
    {
        rowBlockStart_[i + 1] += rowBlockStart_[i];
    }
    blocksOfRow_.setSize(pos.size());
    labelList next(SubList<label>(rowBlockStart_, n));
    forAll(pos, b)
    {
        blocksOfRow_[next[rank_[pos[b].first()]]++] = b;
    }
    return true;
}


void Foam::beamLinearSolvers::blockLU::prepare(const beamSystem& system)
{
    const bool sameEpoch = (system.epoch() == analysedEpoch_);
    if
    (
        reorder_
     || diag_.size() != system.nCells()
     || (!sameEpoch && !(exact_ && analysedVersion_ == system.patternVersion()))
    )
    {
        analyse(system);
    }
    else if (analysedVersion_ != system.patternVersion())
    {
        // The same epoch: the pattern has grown since it was analysed
        if (mapBlocks(system))
        {
            analysedVersion_ = system.patternVersion();
            exact_ = false;
        }
        else
        {
            analyse(system);
        }
    }
    analysedEpoch_ = system.epoch();
}



// ************************************************************************* //
