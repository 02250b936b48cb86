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
    rowPartition's partition of a run: kept while it holds, else the
    pattern gathered on the master, bisected there and scattered.

\*---------------------------------------------------------------------------*/

#include "rowPartition.H"
#include "Pstream.H"

#include <algorithm>
#include <cstdint>
#include <vector>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- The growth of the parts' imbalance (largest weight over the mean) since
//- the bisection up to which a partition is kept
const Foam::scalar imbalanceDrift = 0.05;

} // End anonymous namespace


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::rowPartition::imbalance(const UList<scalar>& weights)
{
    scalar W = 0;
    scalar Wmax = 0;
    for (const scalar w : weights)
    {
        W += w;
        Wmax = max(Wmax, w);
    }
    return W > 0 ? Wmax*weights.size()/W : 1;
}


Foam::List<Foam::scalar> Foam::rowPartition::weights
(
    const beamSystem& system,
    scalar& crossing
) const
{
    // The parts of this rank's cells, and the blocks of its system (each
    // block is in the system of one rank: that of its row when it was
    // assembled), the weight of the part of each block's row; the blocks
    // that join two parts with neither end a separator cell
    const label me = Pstream::myProcNo();
    List<scalar> sums(Pstream::nProcs() + 1, Zero);
    for (const label r : rank_)
    {
        sums[me] += r == me;
    }
    for (const labelPair& p : system.positions())
    {
        const label a = p.first();
        const label b = p.second();
        if (a != b)
        {
            sums[rank_[a]] += 1;
            if (rank_[a] != rank_[b] && !separator_[a] && !separator_[b])
            {
                sums.last() += 1;
            }
        }
    }
    Pstream::listCombineGather(sums, plusEqOp<scalar>());
    Pstream::listCombineScatter(sums);
    crossing = sums.last();
    sums.setSize(Pstream::nProcs());
    return sums;
}


bool Foam::rowPartition::holds(const beamSystem& system) const
{
    if (rank_.size() != system.nCells() || rank_.empty())
    {
        return false;
    }
    scalar crossing = 0;
    const List<scalar> w(weights(system, crossing));
    return crossing == 0 && imbalance(w) <= imbalance_ + imbalanceDrift;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::rowPartition::update
(
    const beamSystem& system,
    const UList<point>& centres
)
{
    if (Pstream::parRun() && holds(system))
    {
        return false;
    }
    const label nCells = system.nCells();
    rank_.setSize(nCells);
    rank_ = 0;
    separator_.setSize(nCells);
    separator_ = false;
    imbalance_ = 1;
    if (!Pstream::parRun())
    {
        return true;
    }
    ++nBisections_;

    // The pattern of every rank on the master
    List<List<labelPair>> positions(Pstream::nProcs());
    positions[Pstream::myProcNo()] = system.positions();
    Pstream::gatherList(positions);
    if (Pstream::master())
    {
        // The edges of the cells' graph, each once (a < b)
        const std::uint64_t N = nCells;
        std::vector<std::uint64_t> keys;
        for (const List<labelPair>& P : positions)
        {
            for (const labelPair& p : P)
            {
                const std::uint64_t a = std::min(p.first(), p.second());
                const std::uint64_t b = std::max(p.first(), p.second());
                if (a != b)
                {
                    keys.push_back(a*N + b);
                }
            }
        }
        std::sort(keys.begin(), keys.end());
        keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
        List<labelPair> edges(keys.size());
        forAll(edges, e)
        {
            edges[e] = labelPair(label(keys[e]/N), label(keys[e]%N));
        }
        bisect(centres, edges, Pstream::nProcs(), rank_, separator_);
    }
    Pstream::scatter(rank_);
    Pstream::scatter(separator_);

    // The parts' imbalance as holds() measures it (1 per cell and per
    // block of its row off the diagonal: the pattern need not be symmetric,
    // a line contact's slave rows reach the master's nodes, not the other
    // way)
    scalar crossing = 0;
    imbalance_ = imbalance(weights(system, crossing));
    return true;
}


// ************************************************************************* //
