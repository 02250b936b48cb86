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
    Helpers of the contact search unit tests (testContactSearch.C,
    testContactSearchDegenerate.C): the all-pairs check (closed boxes,
    different groups), the comparison of contactSearch::overlappingPairs
    with it (pairs 0 <= i < j < N, no duplicates, the same set), and
    random beams as boxes of their segments.

\*---------------------------------------------------------------------------*/

#ifndef contactSearchTestTools_H
#define contactSearchTestTools_H

#include "contactSearch.H"
#include "boundBox.H"
#include "DynamicList.H"
#include "labelPair.H"
#include "testTools.H"

#include <catch2/catch.hpp>

#include <algorithm>
#include <iterator>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace unitTest
{

typedef std::vector<std::pair<label, label>> pairVector;


//- Do the closed boxes a and b overlap?
inline bool boxesOverlap(const boundBox& a, const boundBox& b)
{
    for (direction d = 0; d < 3; ++d)
    {
        if (a.max()[d] < b.min()[d] || b.max()[d] < a.min()[d])
        {
            return false;
        }
    }
    return true;
}


//- All pairs i < j of overlapping boxes of different groups, sorted
inline pairVector allPairs
(
    const UList<boundBox>& boxes,
    const labelUList& group
)
{
    pairVector pairs;
    for (label i = 0; i < boxes.size(); ++i)
    {
        for (label j = i + 1; j < boxes.size(); ++j)
        {
            if (group[i] != group[j] && boxesOverlap(boxes[i], boxes[j]))
            {
                pairs.emplace_back(i, j);
            }
        }
    }
    return pairs;
}


//- Text form of a pair and its boxes and groups
inline std::string describe
(
    const std::pair<label, label>& p,
    const UList<boundBox>& boxes,
    const labelUList& group
)
{
    std::ostringstream os;
    os << '(' << p.first << ' ' << p.second << ')';
    for (const label i : {p.first, p.second})
    {
        if (i >= 0 && i < boxes.size())
        {
            os << " box " << i << " group " << group[i] << ' '
               << str(boxes[i].min()) << ' ' << str(boxes[i].max());
        }
    }
    return os.str();
}


//- overlappingPairs against allPairs
inline void checkPairs
(
    const std::string& what,
    const UList<boundBox>& boxes,
    const labelUList& group
)
{
    DynamicList<labelPair> found;
    contactSearch::overlappingPairs(boxes, group, found);

    pairVector got;
    label nInvalid = 0;
    std::string invalid;
    for (const labelPair& p : found)
    {
        if
        (
            p.first() < 0 || p.first() >= p.second()
         || p.second() >= boxes.size()
        )
        {
            if (!nInvalid)
            {
                invalid = describe({p.first(), p.second()}, boxes, group);
            }
            ++nInvalid;
        }
        got.emplace_back(p.first(), p.second());
    }
    std::sort(got.begin(), got.end());
    const label nFound = got.size();
    got.erase(std::unique(got.begin(), got.end()), got.end());
    const label nDuplicates = nFound - label(got.size());

    const pairVector expected(allPairs(boxes, group));
    pairVector missing, extra;
    std::set_difference
    (
        expected.begin(), expected.end(), got.begin(), got.end(),
        std::back_inserter(missing)
    );
    std::set_difference
    (
        got.begin(), got.end(), expected.begin(), expected.end(),
        std::back_inserter(extra)
    );

    INFO
    (
        what << ": " << boxes.size() << " boxes, " << expected.size()
     << " overlapping pairs of different groups, " << nFound
     << " reported"
    );
    INFO(nInvalid << " not 0 <= i < j < N, e.g. " << invalid);
    CHECK(nInvalid == 0);
    INFO(nDuplicates << " duplicates");
    CHECK(nDuplicates == 0);
    INFO
    (
        missing.size() << " missing, e.g. "
     << (missing.empty() ? "-" : describe(missing[0], boxes, group))
    );
    CHECK(missing.empty());
    INFO
    (
        extra.size() << " extra, e.g. "
     << (extra.empty() ? "-" : describe(extra[0], boxes, group))
    );
    CHECK(extra.empty());
}


//- Box of the points a and b grown by r
inline boundBox segmentBox(const point& a, const point& b, const scalar r)
{
    return boundBox
    (
        min(a, b) - point::uniform(r),
        max(a, b) + point::uniform(r)
    );
}


//- Cube of half-width h about c
inline boundBox cube(const point& c, const scalar h)
{
    return segmentBox(c, c, h);
}


//- Append nBeams random beams in the box [x0, x0 + 1]^3: straight or
//- gently curved (quadratic Bezier curve, control point off the chord by
//- up to 0.15), 5..50 segments, radius 0.001..0.02; group: the beam's
//- number (counted from the beams already in the list) times groupStep
inline void randomBeams
(
    Random& rnd,
    const label nBeams,
    DynamicList<boundBox>& boxes,
    DynamicList<label>& group,
    const label groupStep = 1,
    const point& x0 = Zero
)
{
    const label first = group.empty() ? 0 : group.last()/groupStep + 1;
    for (label beam = 0; beam < nBeams; ++beam)
    {
        const point a(x0 + cmptMag(randomVector(rnd, 1)));
        const point b(x0 + cmptMag(randomVector(rnd, 1)));
        const point c
        (
            0.5*(a + b)
          + (
                rnd.sample01<scalar>() < 0.5
              ? vector::zero
              : randomVector(rnd, 0.15)
            )
        );
        const label nSeg = rnd.position<label>(5, 50);
        const scalar r = rnd.position<scalar>(0.001, 0.02);

        point p0(a);
        for (label s = 1; s <= nSeg; ++s)
        {
            const scalar t = scalar(s)/nSeg;
            const point p1(sqr(1 - t)*a + 2*t*(1 - t)*c + sqr(t)*b);
            boxes.append(segmentBox(p0, p1, r));
            group.append((first + beam)*groupStep);
            p0 = p1;
        }
    }
}


//- Shuffle boxes and groups alike
inline void shuffleBoxes
(
    Random& rnd,
    DynamicList<boundBox>& boxes,
    DynamicList<label>& group
)
{
    for (label i = boxes.size() - 1; i > 0; --i)
    {
        const label j = rnd.position<label>(0, i);
        std::swap(boxes[i], boxes[j]);
        std::swap(group[i], group[j]);
    }
}

} // End namespace unitTest
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
