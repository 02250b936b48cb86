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
    contactSearch::overlappingPairs against the all-pairs check
    (contactSearchTestTools.H) on degenerate sets of boxes: empty input
    and a single box, zero-extent (point and flat) boxes, identical boxes,
    a single group, boxes of very different sizes (1e-9 to 1.2), two
    clusters 3 apart and outliers at distances up to 1e6.

    Checked for each: every pair (i, j) has 0 <= i < j < N, no pair is
    reported twice, and the set of pairs equals the all-pairs one
    exactly.

\*---------------------------------------------------------------------------*/

#include "contactSearchTestTools.H"

#include <cmath>

using namespace Foam;
using namespace Foam::unitTest;

// * * * * * * * * * * * * * * * * * Tests * * * * * * * * * * * * * * * * * //

TEST_CASE("contact search: degenerate sets of boxes", "[contactSearch]")
{
    Random rnd(4321);

    SECTION("empty input, a single box")
    {
        checkPairs("empty", List<boundBox>(), labelList());
        checkPairs
        (
            "one box",
            List<boundBox>({boundBox(point(0, 0, 0), point(1, 1, 1))}),
            labelList({3})
        );
    }

    SECTION("zero-extent boxes")
    {
        // Points on a coarse lattice (so that many coincide), and flat
        // boxes: segments along a lattice line, squares in a lattice plane
        for (label trial = 0; trial < 10; ++trial)
        {
            List<boundBox> boxes(200);
            labelList group(boxes.size());
            forAll(boxes, i)
            {
                point lo, hi;
                const label kind = i % 3;
                for (direction d = 0; d < 3; ++d)
                {
                    lo[d] = rnd.position<label>(0, 4)/4.0;
                    hi[d] = lo[d];
                }
                for (direction d = 0; d < kind; ++d)
                {
                    hi[d] = lo[d] + rnd.position<scalar>(0, 0.5);
                }
                boxes[i] = boundBox(lo, hi);
                group[i] = rnd.position<label>(0, 2);
            }
            checkPairs
            (
                "zero extent, trial " + std::to_string(trial), boxes, group
            );
        }

        // Identical points
        const boundBox pt(cube(point(0.3, 0.3, 0.3), 0));
        checkPairs
        (
            "two identical points", List<boundBox>({pt, pt}), labelList({0, 1})
        );
    }

    SECTION("identical boxes")
    {
        const label n = 60;
        labelList group(n);
        forAll(group, i)
        {
            group[i] = i % 3;
        }
        checkPairs
        (
            "identical boxes",
            List<boundBox>(n, cube(point(0.2, 0.3, 0.4), 0.1)),
            group
        );
        checkPairs
        (
            "identical points",
            List<boundBox>(n, cube(point(0.1, 0.2, 0.3), 0)),
            group
        );
    }

    SECTION("a single group")
    {
        DynamicList<boundBox> boxes;
        DynamicList<label> group;
        randomBeams(rnd, 20, boxes, group);
        group = 5;
        checkPairs("a single group", boxes, group);
        CHECK(!allPairs(boxes, identity(boxes.size())).empty());
    }

    SECTION("boxes of very different sizes")
    {
        DynamicList<boundBox> boxes;
        DynamicList<label> group;
        randomBeams(rnd, 15, boxes, group);
        const label nBeams = group.last() + 1;

        // A box around all, a few large ones, many tiny ones
        boxes.append(boundBox(point(-0.1, -0.1, -0.1), point(1.1, 1.1, 1.1)));
        group.append(nBeams);
        for (label i = 0; i < 5; ++i)
        {
            const point c(cmptMag(randomVector(rnd, 1)));
            boxes.append(cube(c, 0.3));
            group.append(nBeams + 1 + i);
        }
        for (label i = 0; i < 500; ++i)
        {
            const point c(cmptMag(randomVector(rnd, 1)));
            const scalar h = std::pow(10.0, rnd.position<scalar>(-9, -3));
            boxes.append(cube(c, h));
            group.append(nBeams + 6 + i % 4);
        }
        shuffleBoxes(rnd, boxes, group);
        checkPairs("very different sizes", boxes, group);
    }

    SECTION("clusters far apart")
    {
        // Two clusters of beams 3 apart, then outliers: a dense search grid
        // over the bounding box of all boxes with cells of the size of a
        // segment would have 10^14 cells and more
        DynamicList<boundBox> boxes;
        DynamicList<label> group;
        randomBeams(rnd, 10, boxes, group);
        randomBeams(rnd, 10, boxes, group, 1, point(3, 0, 0));
        checkPairs("two clusters", boxes, group);

        // Pairs of segments far away, touching at a point: at 1e3, then
        // also at -1e6 and 1e6 (with at most 2^20 grid cells per
        // direction, a cell is then larger than a cluster)
        for (const scalar x : {1e3, -1e6, 1e6})
        {
            const point far(x, x, x);
            boxes.append(boundBox(far, far + vector(0.01, 0, 0)));
            group.append(group.last() + 1);
            boxes.append(boundBox(far, far + vector(0, 0.01, 0)));
            group.append(group.last() + 1);
            std::ostringstream what;
            what << "two clusters and outliers up to " << x;
            checkPairs(what.str(), boxes, group);
        }
    }
}


// ************************************************************************* //
