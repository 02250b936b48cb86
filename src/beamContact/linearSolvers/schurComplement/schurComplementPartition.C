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
    The partition of schurComplement's solve: recursive coordinate
    bisection of the cells with a vertex separator.

\*---------------------------------------------------------------------------*/

#include "schurComplement.H"
#include "Pstream.H"

#include <algorithm>
#include <cstdint>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using Foam::label;
using Foam::labelList;
using Foam::labelPair;

//- Recursive bisection of cells into the parts [p0, p1), each cut with
//- its separator (part -1)
class bisection
{
    //- Centres of the cells (empty: the cell number is the coordinate)
    const Foam::List<Foam::point>& centres_;

    //- The part of each cell (-1 until a leaf assigns it)
    labelList& part_;

    //- Work arrays per cell: position in the sorted cells of a cut, side
    //- of the cut (0, 1; 2: separator)
    labelList pos_;
    labelList side_;

    Foam::scalar coordinate(const label c, const int axis) const
    {
        return centres_.empty() ? Foam::scalar(c) : centres_[c][axis];
    }

public:

    bisection
    (
        const Foam::List<Foam::point>& centres,
        labelList& part
    )
    :
        centres_(centres),
        part_(part),
        pos_(part.size(), -1),
        side_(part.size(), -1)
    {}

    //- Split cells (with the edges between them) into the parts [p0, p1)
    void split
    (
        const labelList& cells,
        const Foam::List<labelPair>& edges,
        const label p0,
        const label p1
    )
    {
        const label n = cells.size();
        if (p1 - p0 == 1 || n < 2)
        {
            for (const label c : cells)
            {
                part_[c] = p0;
            }
            return;
        }

        // The cut: the first k of the cells sorted along an axis, k in the
        // middle fifth around the parts' share, crossed by the fewest edges
        const label pL = (p1 - p0)/2;
        const label target = (n*pL)/(p1 - p0);
        const label lo = std::max(label(1), target - n/10);
        const label hi = std::max(lo, std::min(n - 1, target + n/10));
        labelList bestOrder;
        label bestK = -1;
        label bestCut = -1;
        labelList order(cells);
        labelList diff(n + 2);
        for (int axis = 0; axis < (centres_.empty() ? 1 : 3); ++axis)
        {
            std::stable_sort
            (
                order.begin(),
                order.end(),
                [&](const label a, const label b)
                {
                    return coordinate(a, axis) < coordinate(b, axis);
                }
            );
            forAll(order, i)
            {
                pos_[order[i]] = i;
            }
            // cut(k), the edges with one end in the first k: those with
            // positions a < k <= b
            diff = 0;
            for (const labelPair& e : edges)
            {
                const label a = std::min(pos_[e.first()], pos_[e.second()]);
                const label b = std::max(pos_[e.first()], pos_[e.second()]);
                ++diff[a + 1];
                --diff[b + 1];
            }
            label cut = 0;
            for (label k = 1; k <= hi; ++k)
            {
                cut += diff[k];
                if
                (
                    k >= lo
                 && (
                        bestK < 0 || cut < bestCut
                     || (
                            cut == bestCut
                         && std::abs(k - target) < std::abs(bestK - target)
                        )
                    )
                )
                {
                    bestCut = cut;
                    bestK = k;
                    bestOrder = order;
                }
            }
        }

        // The separator: a greedy vertex cover of the crossing edges, the
        // end that more of them share first
        forAll(bestOrder, i)
        {
            side_[bestOrder[i]] = i < bestK ? 0 : 1;
        }
        labelList crossings(n, 0);
        forAll(bestOrder, i)
        {
            pos_[bestOrder[i]] = i;
        }
        for (const labelPair& e : edges)
        {
            if (side_[e.first()] != side_[e.second()])
            {
                ++crossings[pos_[e.first()]];
                ++crossings[pos_[e.second()]];
            }
        }
        for (const labelPair& e : edges)
        {
            const label a = e.first();
            const label b = e.second();
            if (side_[a] != 2 && side_[b] != 2 && side_[a] != side_[b])
            {
                const bool takeA =
                    crossings[pos_[a]] > crossings[pos_[b]]
                 || (crossings[pos_[a]] == crossings[pos_[b]] && a < b);
                side_[takeA ? a : b] = 2;
            }
        }

        // The two sides without the separator, with their own edges
        labelList cellsOf[2];
        Foam::List<labelPair> edgesOf[2];
        for (const int s : {0, 1})
        {
            label m = 0;
            for (const label c : bestOrder)
            {
                m += side_[c] == s;
            }
            cellsOf[s].setSize(m);
            m = 0;
            for (const label c : cells)
            {
                if (side_[c] == s)
                {
                    cellsOf[s][m++] = c;
                }
            }
            m = 0;
            for (const labelPair& e : edges)
            {
                m += side_[e.first()] == s && side_[e.second()] == s;
            }
            edgesOf[s].setSize(m);
            m = 0;
            for (const labelPair& e : edges)
            {
                if (side_[e.first()] == s && side_[e.second()] == s)
                {
                    edgesOf[s][m++] = e;
                }
            }
        }
        split(cellsOf[0], edgesOf[0], p0, p0 + pL);
        split(cellsOf[1], edgesOf[1], p0 + pL, p1);
    }
};

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::beamLinearSolvers::schurComplement::partition
(
    const beamSystem& system
)
{
    const label nCells = system.nCells();
    part_.setSize(nCells);
    part_ = 0;
    if (Pstream::parRun())
    {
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
            labelList cells(identity(nCells));
            part_ = -1;
            bisection(system.centres(), part_).split
            (
                cells,
                edges,
                0,
                Pstream::nProcs()
            );
        }
        Pstream::scatter(part_);
    }
    setParts();
}


void Foam::beamLinearSolvers::schurComplement::setParts()
{
    ++partVersion_;
    const label nProcs = Pstream::nProcs();
    labelList counts(nProcs + 1, 0);
    for (const label p : part_)
    {
        ++counts[p < 0 ? nProcs : p];
    }
    solvedCells_.setSize(nProcs);
    forAll(solvedCells_, p)
    {
        solvedCells_[p].setSize(counts[p] + (p == 0 ? counts[nProcs] : 0));
    }
    separator_.setSize(counts[nProcs]);
    separatorIndex_.setSize(part_.size());
    separatorIndex_ = -1;
    labelList fill(nProcs + 1, 0);
    forAll(part_, c)
    {
        if (part_[c] < 0)
        {
            separatorIndex_[c] = fill[nProcs];
            separator_[fill[nProcs]++] = c;
        }
        else
        {
            solvedCells_[part_[c]][fill[part_[c]]++] = c;
        }
    }
    // The master also gives the separator's corrections
    forAll(separator_, k)
    {
        solvedCells_[0][counts[0] + k] = separator_[k];
    }
}


// ************************************************************************* //
