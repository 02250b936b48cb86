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
\*---------------------------------------------------------------------------*/

#include "contactSearch.H"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Grid coordinates of a point (offset from the grid origin)
inline Foam::FixedList<Foam::label, 3> gridCell
(
    const Foam::point& p,
    const Foam::point& origin,
    const Foam::scalar spacing
)
{
    Foam::FixedList<Foam::label, 3> c;
    for (Foam::direction d = 0; d < 3; ++d)
    {
        c[d] = Foam::label(std::floor((p[d] - origin[d])/spacing));
    }
    return c;
}

//- One key for three grid coordinates of 21 bits each
inline std::uint64_t key(const Foam::FixedList<Foam::label, 3>& c)
{
    return
        (std::uint64_t(c[0]) << 42)
      | (std::uint64_t(c[1]) << 21)
      | std::uint64_t(c[2]);
}

inline bool overlap(const Foam::boundBox& a, const Foam::boundBox& b)
{
    for (Foam::direction d = 0; d < 3; ++d)
    {
        if (a.min()[d] > b.max()[d] || b.min()[d] > a.max()[d])
        {
            return false;
        }
    }
    return true;
}

} // End anonymous namespace


// * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * * //

void Foam::contactSearch::overlappingPairs
(
    const UList<boundBox>& boxes,
    const labelUList& group,
    DynamicList<labelPair>& pairs,
    const label part,
    const label nParts
)
{
    pairs.clear();
    if (boxes.size() < 2)
    {
        return;
    }

    // Grid origin, and a spacing of the mean largest extent, but no finer
    // than the whole extent / 2^20 (the key has 21 bits per direction)
    boundBox all(boundBox::invertedBox);
    scalar meanExtent = 0;
    for (const boundBox& bb : boxes)
    {
        all.add(bb);
        meanExtent += cmptMax(bb.span());
    }
    meanExtent /= boxes.size();
    const scalar spacing =
        max(meanExtent, max(cmptMax(all.span()), VSMALL)/(1 << 20));
    const point& origin = all.min();

    // The grid cells of each box, [lo, hi]
    List<FixedList<label, 3>> lo(boxes.size()), hi(boxes.size());
    forAll(boxes, i)
    {
        lo[i] = gridCell(boxes[i].min(), origin, spacing);
        hi[i] = gridCell(boxes[i].max(), origin, spacing);
    }

    // The first grid coordinates of this part, [x0, x1): the part's share
    // of the entries ordered by their first coordinate, counted in bins of
    // 2^shift grid columns, no more bins than boxes (the key orders by the
    // first coordinate first, so where the parts are cut changes which
    // part finds a pair, not the pairs nor their order over the parts)
    label x0 = labelMin;
    label x1 = labelMax;
    if (nParts > 1)
    {
        label xMin = labelMax, xMax = labelMin;
        forAll(boxes, i)
        {
            xMin = min(xMin, lo[i][0]);
            xMax = max(xMax, hi[i][0]);
        }
        label shift = 0;
        while (((xMax - xMin) >> shift) >= boxes.size())
        {
            ++shift;
        }
        std::vector<std::int64_t> count(((xMax - xMin) >> shift) + 1, 0);
        std::int64_t total = 0;
        forAll(boxes, i)
        {
            const label n =
                (hi[i][1] - lo[i][1] + 1)*(hi[i][2] - lo[i][2] + 1);
            for (label x = lo[i][0]; x <= hi[i][0]; ++x)
            {
                count[(x - xMin) >> shift] += n;
            }
            total += n*(hi[i][0] - lo[i][0] + 1);
        }
        // The first column of the bin that holds entry k total/nParts
        const auto cut = [&](const label k)
        {
            const std::int64_t at = (total*k)/nParts;
            std::int64_t before = 0;
            std::size_t b = 0;
            while (b + 1 < count.size() && before + count[b] <= at)
            {
                before += count[b++];
            }
            return xMin + label(b << shift);
        };
        if (part > 0)
        {
            x0 = cut(part);
        }
        if (part < nParts - 1)
        {
            x1 = cut(part + 1);
        }
    }

    // (grid cell, box) entries
    std::vector<std::pair<std::uint64_t, label>> entries;
    entries.reserve(8*boxes.size());
    forAll(boxes, i)
    {
        FixedList<label, 3> c;
        for
        (
            c[0] = max(lo[i][0], x0);
            c[0] <= min(hi[i][0], x1 - 1);
            ++c[0]
        )
        {
            for (c[1] = lo[i][1]; c[1] <= hi[i][1]; ++c[1])
            {
                for (c[2] = lo[i][2]; c[2] <= hi[i][2]; ++c[2])
                {
                    entries.emplace_back(key(c), i);
                }
            }
        }
    }
    std::sort(entries.begin(), entries.end());

    // Within each grid cell: every two boxes of different groups, reported
    // by the cell of the lower corner of their intersection only
    for (std::size_t first = 0; first < entries.size();)
    {
        std::size_t last = first + 1;
        const std::uint64_t cell = entries[first].first;
        while (last < entries.size() && entries[last].first == cell)
        {
            ++last;
        }
        for (std::size_t a = first; a < last; ++a)
        {
            const label i = entries[a].second;
            for (std::size_t b = a + 1; b < last; ++b)
            {
                const label j = entries[b].second;
                if (group[i] == group[j] || !overlap(boxes[i], boxes[j]))
                {
                    continue;
                }
                const point corner(max(boxes[i].min(), boxes[j].min()));
                if (key(gridCell(corner, origin, spacing)) == cell)
                {
                    pairs.append(labelPair(min(i, j), max(i, j)));
                }
            }
        }
        first = last;
    }
}


// ************************************************************************* //
