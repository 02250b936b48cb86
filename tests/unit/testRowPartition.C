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
    rowPartition's bisection on the graph of a woven net: n beams along x
    and n along y, C cells each, every crossing coupling the two cells of
    each beam nearest to it (the stencil of a point contact). Into 2
    parts: no edge joins the interiors of two parts (the separator
    separates), the separator is n cells (a cut between two beams of one
    direction crosses each beam of the other once), the parts' weights
    (1 + edges per cell) within a tenth of the whole of each other's.
    Into 3 parts: the separator separates and every part has cells. The
    cell number as the coordinate (no centres): the separator separates.

\*---------------------------------------------------------------------------*/

#include "rowPartition.H"

#include <catch2/catch.hpp>
#include <cmath>
#include <set>

using namespace Foam;

namespace
{

//- The woven net's cell centres and edges (a < b, each once)
void wovenNet
(
    const label n,
    const label C,
    List<point>& centres,
    List<labelPair>& edges
)
{
    const scalar a = 1;
    const scalar L = a*(n + 1);
    const scalar h = L/C;
    centres.setSize(2*n*C);
    std::set<std::pair<label, label>> E;
    auto edge = [&](const label p, const label q)
    {
        E.insert({std::min(p, q), std::max(p, q)});
    };
    for (label b = 0; b < 2*n; ++b)
    {
        for (label i = 0; i < C; ++i)
        {
            const scalar s = (i + 0.5)*h;
            const scalar other = a*(b % n + 1);
            centres[b*C + i] =
                b < n ? point(s, other, 0) : point(other, s, 0);
            if (i > 0)
            {
                edge(b*C + i - 1, b*C + i);
            }
        }
    }
    // Crossing of x-beam j (y = a (j + 1)) and y-beam k (x = a (k + 1)):
    // the two cells of each nearest to it
    auto nearest = [&](const scalar s)
    {
        const label i = std::min(C - 2, label(std::floor(s/h - 0.5)));
        return std::max(label(0), i);
    };
    for (label j = 0; j < n; ++j)
    {
        for (label k = 0; k < n; ++k)
        {
            const label ix = nearest(a*(k + 1));
            const label iy = nearest(a*(j + 1));
            for (const label p : {j*C + ix, j*C + ix + 1})
            {
                for (const label q : {(n + k)*C + iy, (n + k)*C + iy + 1})
                {
                    edge(p, q);
                }
            }
        }
    }
    edges.setSize(E.size());
    label e = 0;
    for (const auto& pq : E)
    {
        edges[e++] = labelPair(pq.first, pq.second);
    }
}


//- Does the separator separate: no edge between the interiors of two
//- parts?
bool separates
(
    const List<labelPair>& edges,
    const labelList& rank,
    const boolList& separator
)
{
    for (const labelPair& e : edges)
    {
        const label p = e.first();
        const label q = e.second();
        if (!separator[p] && !separator[q] && rank[p] != rank[q])
        {
            return false;
        }
    }
    return true;
}

} // End anonymous namespace


TEST_CASE("rowPartition bisects a woven net", "[rowPartition]")
{
    const label n = 10;
    const label C = 51;
    List<point> centres;
    List<labelPair> edges;
    wovenNet(n, C, centres, edges);
    const label nCells = centres.size();

    SECTION("two parts: a separator of one cell per beam of a direction")
    {
        labelList rank(nCells);
        boolList separator;
        rowPartition::bisect(centres, edges, 2, rank, separator);
        CHECK(separates(edges, rank, separator));
        label nSeparator = 0;
        labelList weight(2, 0);
        labelList degree(nCells, 0);
        for (const labelPair& e : edges)
        {
            ++degree[e.first()];
            ++degree[e.second()];
        }
        forAll(rank, c)
        {
            REQUIRE(rank[c] >= 0);
            REQUIRE(rank[c] < 2);
            nSeparator += separator[c];
            weight[rank[c]] += 1 + degree[c];
        }
        CHECK(nSeparator == n);
        const label W = weight[0] + weight[1];
        INFO("weights " << weight[0] << " " << weight[1]);
        CHECK(std::abs(weight[0] - weight[1]) <= W/10);
    }

    SECTION("three parts")
    {
        labelList rank(nCells);
        boolList separator;
        rowPartition::bisect(centres, edges, 3, rank, separator);
        CHECK(separates(edges, rank, separator));
        labelList cells(3, 0);
        for (const label r : rank)
        {
            REQUIRE(r >= 0);
            REQUIRE(r < 3);
            ++cells[r];
        }
        CHECK(cells[0] > 0);
        CHECK(cells[1] > 0);
        CHECK(cells[2] > 0);
    }

    SECTION("no centres: the cell numbers")
    {
        labelList rank(nCells);
        boolList separator;
        rowPartition::bisect(List<point>(), edges, 2, rank, separator);
        CHECK(separates(edges, rank, separator));
    }
}


// ************************************************************************* //
