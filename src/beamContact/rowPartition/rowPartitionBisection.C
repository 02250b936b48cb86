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
    rowPartition's recursive coordinate bisection (bisect: no
    communication).

\*---------------------------------------------------------------------------*/

#include "rowPartition.H"

#include <algorithm>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using Foam::label;
using Foam::labelList;
using Foam::labelPair;

//- The cost of an edge across a cut, in weight of imbalance (that of four
//- cells of a beam without contact)
const label blockCost = 12;

//- Recursive bisection of cells into the parts [p0, p1), each cut with
//- its separator (part -1)
class bisection
{
    //- Centres of the cells (empty: the cell number is the coordinate)
    const Foam::UList<Foam::point>& centres_;

    //- The weight of each cell: 1 + its edges (the blocks of its row)
    const labelList& weight_;

    //- The part of each cell, and is it a separator cell?
    labelList& part_;
    Foam::boolList& separator_;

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
        const Foam::UList<Foam::point>& centres,
        const labelList& weight,
        labelList& part,
        Foam::boolList& separator
    )
    :
        centres_(centres),
        weight_(weight),
        part_(part),
        separator_(separator),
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

        // The cut: the first k of the cells sorted along an axis, their
        // weight within a tenth of the whole from the parts' share, at the
        // least cost: the weight it is off the share plus blockCost per
        // edge crossing it (a separator cell costs the factorisation more)
        const label pL = (p1 - p0)/2;
        label W = 0;
        for (const label c : cells)
        {
            W += weight_[c];
        }
        const label target = label((Foam::scalar(W)*pL)/(p1 - p0));
        labelList bestOrder;
        label bestK = -1;
        label bestCost = -1;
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
            label w = 0;
            for (label k = 1; k < n; ++k)
            {
                cut += diff[k];
                w += weight_[order[k - 1]];
                const label off = std::abs(w - target);
                const label cost = off + blockCost*cut;
                if
                (
                    (10*off <= W || k == 1 || k == n - 1)
                 && (bestK < 0 || cost < bestCost)
                )
                {
                    bestCost = cost;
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
                const label c = takeA ? a : b;
                separator_[c] = true;
                part_[c] = side_[c] == 0 ? p0 : p0 + pL;
                side_[c] = 2;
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


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::rowPartition::bisect
(
    const UList<point>& centres,
    const List<labelPair>& edges,
    const label nParts,
    labelList& rank,
    boolList& separator
)
{
    const label nCells = rank.size();
    rank = -1;
    separator.setSize(nCells);
    separator = false;
    labelList weight(nCells, 1);
    for (const labelPair& e : edges)
    {
        ++weight[e.first()];
        ++weight[e.second()];
    }
    const UList<point>& c =
        centres.size() == nCells ? centres : UList<point>();
    bisection(c, weight, rank, separator).split
    (
        identity(nCells),
        edges,
        0,
        nParts
    );
}


// ************************************************************************* //
