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
    contactSearch::overlappingPairs, the broad phase of the contact search,
    against the all-pairs check: two boxes overlap when their closed
    intervals overlap in all three directions, and a pair counts when the
    group labels differ.

    Cases here: random sets of crossing beams (2..30 straight or gently
    curved lines in the unit cube, 5..50 segments each, a segment's box
    being the bounding box of its end points grown by the beam's radius
    0.001..0.02, group = beam, in beam order or shuffled, with contiguous
    or scattered group labels), one set of 10^4 boxes, and boxes that
    touch exactly: at a face, an edge, a corner, a point on a face, on a
    lattice of 1/8; and a gap of one ulp. The search split into parts
    (the ranks of a parallel run). Degenerate sets:
    testContactSearchDegenerate.C; helpers: contactSearchTestTools.H.

    Checked for each: every pair (i, j) has 0 <= i < j < N, no pair is
    reported twice, and the set of pairs equals the all-pairs one
    exactly (no tolerance: both compare the same doubles).

\*---------------------------------------------------------------------------*/

#include "contactSearchTestTools.H"

#include <cmath>

using namespace Foam;
using namespace Foam::unitTest;

// * * * * * * * * * * * * * * * * * Tests * * * * * * * * * * * * * * * * * //

TEST_CASE("contact search on random crossing beams", "[contactSearch]")
{
    Random rnd(1234);
    for (label trial = 0; trial < 100; ++trial)
    {
        DynamicList<boundBox> boxes;
        DynamicList<label> group;
        const bool scattered = trial % 3 == 2;
        randomBeams(rnd, rnd.position<label>(2, 30), boxes, group,
            scattered ? 7 : 1);
        const bool shuffled = trial % 2 == 1;
        if (shuffled)
        {
            shuffleBoxes(rnd, boxes, group);
        }
        checkPairs
        (
            "trial " + std::to_string(trial)
          + (shuffled ? ", shuffled" : ", in beam order")
          + (scattered ? ", groups 0, 7, 14, ..." : ", groups 0, 1, 2, ..."),
            boxes,
            group
        );
    }

    DynamicList<boundBox> boxes;
    DynamicList<label> group;
    randomBeams(rnd, 400, boxes, group);
    shuffleBoxes(rnd, boxes, group);
    checkPairs("400 beams", boxes, group);
}


TEST_CASE("contact search in parts", "[contactSearch]")
{
    // Parts 0 ... n-1 of n: their pairs, in the order of the parts, are
    // those of the whole search in its order (a parallel run's ranks each
    // search their part and gather the pairs found in rank order), and
    // every part with boxes in it has pairs
    Random rnd(4321);
    for (label trial = 0; trial < 30; ++trial)
    {
        DynamicList<boundBox> boxes;
        DynamicList<label> group;
        randomBeams(rnd, rnd.position<label>(2, 30), boxes, group);
        if (trial % 2)
        {
            shuffleBoxes(rnd, boxes, group);
        }
        DynamicList<labelPair> whole;
        contactSearch::overlappingPairs(boxes, group, whole);
        for (const label nParts : {2, 3, 7})
        {
            DynamicList<labelPair> joined, part;
            label nonEmpty = 0;
            for (label k = 0; k < nParts; ++k)
            {
                contactSearch::overlappingPairs
                (
                    boxes, group, part, k, nParts
                );
                joined.append(part);
                nonEmpty += !part.empty();
            }
            INFO
            (
                "trial " << trial << ", " << nParts << " parts: "
             << whole.size() << " pairs, " << joined.size() << " joined"
            );
            CHECK(joined == whole);
            if (whole.size() > 100*nParts)
            {
                CHECK(nonEmpty == nParts);
            }
        }
    }
}


TEST_CASE("contact search: boxes that touch exactly", "[contactSearch]")
{
    const boundBox unit(point(0, 0, 0), point(1, 1, 1));
    const labelList twoGroups({0, 1});

    SECTION("a face, an edge, a corner, a gap of one ulp")
    {
        const scalar above = std::nextafter(scalar(1), scalar(2));
        const std::vector<std::pair<std::string, boundBox>> cases
        {
            {"face", boundBox(point(1, 0, 0), point(2, 1, 1))},
            {
                "face, smaller box",
                boundBox(point(0.25, 1, 0.25), point(0.5, 1.5, 0.5))
            },
            {"edge", boundBox(point(1, 1, 0), point(2, 2, 1))},
            {"corner", boundBox(point(-1, -1, -1), point(0, 0, 0))},
            {"point on the face", cube(point(0.5, 0.5, 1), 0)},
            {"gap of one ulp", boundBox(point(above, 0, 0), point(2, 1, 1))},
            {"point one ulp off", cube(point(0.5, above, 0.5), 0)}
        };
        for (const auto& c : cases)
        {
            checkPairs(c.first, List<boundBox>({unit, c.second}), twoGroups);
            checkPairs
            (
                c.first + ", reversed",
                List<boundBox>({c.second, unit}),
                twoGroups
            );
        }
    }

    SECTION("boxes on a lattice of 1/8")
    {
        // Corners on multiples of 1/8 (exact in binary), extents 0..3
        // lattice steps: many boxes touch at faces, edges and corners
        Random rnd(99);
        for (label trial = 0; trial < 20; ++trial)
        {
            List<boundBox> boxes(300);
            labelList group(boxes.size());
            forAll(boxes, i)
            {
                point lo, hi;
                for (direction d = 0; d < 3; ++d)
                {
                    const label k = rnd.position<label>(0, 8);
                    lo[d] = k/8.0;
                    hi[d] = (k + rnd.position<label>(0, 3))/8.0;
                }
                boxes[i] = boundBox(lo, hi);
                group[i] = rnd.position<label>(0, 4);
            }
            checkPairs("lattice, trial " + std::to_string(trial), boxes, group);
        }
    }
}


// ************************************************************************* //
