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

#include "beamToBeamContact.H"
#include "contactSearch.H"
#include "HashSet.H"
#include "Pstream.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- The part of d across the unit vector along t
Foam::vector across(const Foam::vector& d, const Foam::vector& t)
{
    const Foam::vector e(t/Foam::mag(t));
    return d - (d & e)*e;
}


//- The least length of p(tau) = (1 - tau) p0 + tau p1 over tau in [0, 1]
Foam::scalar least(const Foam::vector& p0, const Foam::vector& p1)
{
    using namespace Foam;
    const vector dp(p1 - p0);
    const scalar tau =
        magSqr(dp) > 0 ? min(max(-(p0 & dp)/magSqr(dp), 0.0), 1.0) : 0.0;
    return mag(p0 + tau*dp);
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::string Foam::beamToBeamContact::sweptPassThrough(const scalar t) const
{
    // Broad phase: the boxes swept by the segments in the step (the hull
    // of their boxes at the last converged and the current state, grown
    // by the radius), of different beams that may touch, or of one beam
    // with self-contact (group: the segment, as in search())
    //
    // Only pairs with a fast segment can have crossed unseen: the search
    // at convergence tracks every pair within searchDistance, so an
    // untracked one is farther apart than R_A + R_B + searchDistance now
    // and was apart at the start; passing through each other in between
    // takes a motion of the two segments of at least that, so one of them
    // moved by more than its radius plus half the searchDistance. (Most
    // steps have none: the sweep then costs a pass over the nodes.)
    label nBoxes = 0;
    forAll(beams_, bi)
    {
        nBoxes += settings_.searched(bi) ? curves_[bi].nSegments() : 0;
    }
    DynamicList<boundBox> boxes(nBoxes);
    DynamicList<label> group(nBoxes), beamOf(nBoxes), segmentOf(nBoxes);
    DynamicList<bool> fast(nBoxes);
    bool anyFast = false;
    forAll(beams_, bi)
    {
        if (!settings_.searched(bi))
        {
            continue;
        }
        const bool self = settings_.self(bi);
        const scalar R = beams_[bi].section().radius();
        const scalar far = R + 0.5*settings_.searchDistance();
        for (label k = 0; k < curves_[bi].nSegments(); ++k)
        {
            const boundBox now(curves_[bi].segmentBox(k));
            const boundBox before(storedCurves_[bi].segmentBox(k));
            const bool moved =
                mag(now.min() - before.min()) > far
             || mag(now.max() - before.max()) > far;
            boundBox bb(now);
            bb.add(before);
            bb.min() -= vector::uniform(R);
            bb.max() += vector::uniform(R);
            group.append(self ? beams_.size() + boxes.size() : bi);
            boxes.append(bb);
            beamOf.append(bi);
            segmentOf.append(k);
            fast.append(moved);
            anyFast = anyFast || moved;
        }
    }
    if (!anyFast)
    {
        return string();
    }
    // (a parallel run: each rank the grid cells of its share, as in
    // search(), and the first pass-through of the lowest rank that finds
    // one is the serial run's first)
    DynamicList<labelPair> candidates;
    contactSearch::overlappingPairs
    (
        boxes,
        group,
        candidates,
        Pstream::parRun() ? Pstream::myProcNo() : 0,
        Pstream::parRun() ? Pstream::nProcs() : 1
    );

    // The segments of the pairs tracked since the last converged step
    // (their kernels keep the side: passThrough) and of those found in
    // this step (their side is that of where they were found), with their
    // neighbours
    labelList firstBox(beams_.size(), -1);
    forAll(beamOf, i)
    {
        if (firstBox[beamOf[i]] < 0)
        {
            firstBox[beamOf[i]] = i;
        }
    }
    typedef HashSet<labelPair, labelPair::Hash<>> segmentPairs;
    segmentPairs tracked, found;
    const auto insert = [&](const contactPair& p, segmentPairs& into)
    {
        if (firstBox[p.beamA] < 0 || firstBox[p.beamB] < 0)
        {
            return;
        }
        const label kA = curves_[p.beamA].segment(p.s);
        const label kB = curves_[p.beamB].segment(p.u);
        for (label i = max(kA - 1, 0); i <= kA + 1; ++i)
        {
            for (label j = max(kB - 1, 0); j <= kB + 1; ++j)
            {
                const label a = firstBox[p.beamA] + i;
                const label b = firstBox[p.beamB] + j;
                into.insert(labelPair(min(a, b), max(a, b)));
            }
        }
    };
    for (const contactPair& p : stored_)
    {
        insert(p, tracked);
    }
    for (const contactPair& p : pairs_)
    {
        insert(p, found);
    }

    // Narrow phase, per pair of segments with a fast one not tracked
    // since the last converged step, at the closest points (s, u) of the
    // current curves and the same points of the stored ones:
    //   - crossing segments (their tangents at least about six degrees
    //     apart): their centrelines are on the two sides of each other at
    //     the start and at the end of the step: the signed distance
    //     (r_A - r_B) . n, n = t_A x t_B, changed sign; or, untracked,
    //     they are closer than R_A + R_B at the end (in one plane, where
    //     that distance is zero);
    //   - nearly parallel segments (with line contact): the point of A
    //     at the midpoint of its segment and its projection on B; their
    //     relative position across the tangent of A, interpolated
    //     linearly over the step, came within R_A + R_B (untracked), or
    //     turned to the other side (found in this step)
    auto in = [](const segmentPairs& set, const label i, const label j)
    {
        return set.found(labelPair(min(i, j), max(i, j)));
    };
    string first;
    for (const labelPair& ij : candidates)
    {
        const label bA = beamOf[ij.first()], bB = beamOf[ij.second()];
        if
        (
            !settings_.allowed(bA, bB)
         || !(fast[ij.first()] || fast[ij.second()])
         || in(tracked, ij.first(), ij.second())
        )
        {
            continue;
        }
        const hermiteCentreline& A = curves_[bA];
        const hermiteCentreline& B = curves_[bB];
        scalar s = A.segmentMidpoint(segmentOf[ij.first()]);
        scalar u = B.segmentMidpoint(segmentOf[ij.second()]);
        if (self_.excluded(bA, bB, 0, mag(s - u) + A.cellLength()))
        {
            // (segments of one beam none of whose points are farther
            // apart along it than the exclusion)
            continue;
        }
        hermiteCentreline::point a, b;
        A.geometry(s, a);
        B.geometry(u, b);
        const bool parallel = mag(a.dr ^ b.dr) < 0.1*mag(a.dr)*mag(b.dr);
        bool endA, endB;    // (endA: also where A's point is held)
        if
        (
            (parallel && !settings_.line())
         || !pointContact::closestPoints(A, B, s, u, endA, endB, parallel)
         || (endA && !parallel) || endB || self_.excluded(bA, bB, s, u)
        )
        {
            continue;
        }

        // The boxes of the segments of the closest points, which may have
        // slid to a tracked pair
        const label kA = firstBox[bA] + A.segment(s);
        const label kB = firstBox[bB] + B.segment(u);
        if (in(tracked, kA, kB))
        {
            continue;
        }
        const bool fresh =
            in(found, ij.first(), ij.second()) || in(found, kA, kB);
        hermiteCentreline::point a0, b0;
        A.geometry(s, a);
        B.geometry(u, b);
        storedCurves_[bA].geometry(s, a0);
        storedCurves_[bB].geometry(u, b0);
        scalar before = 0, now = 0, closest = 0;
        const scalar RAB =
            beams_[bA].section().radius() + beams_[bB].section().radius();
        if (parallel)
        {
            const vector p0(across(a0.r - b0.r, a0.dr));
            const vector p1(across(a.r - b.r, a.dr));
            closest = least(p0, p1);
            if (fresh ? (p0 & p1) >= 0 : !(closest < RAB))
            {
                continue;
            }
        }
        else
        {
            vector n(a.dr ^ b.dr);
            if (mag(n) < 0.1*mag(a.dr)*mag(b.dr))
            {
                continue;
            }
            n /= mag(n);
            now = (a.r - b.r) & n;
            before = (a0.r - b0.r) & n;
            closest = mag(a.r - b.r);
            if (now*before >= 0 && (fresh || !(closest < RAB)))
            {
                continue;
            }
        }
        scalar xi;
        OStringStream os;
        os  << "Contact pass-through within the step to time " << t
            << ": beam" << (bA == bB ? " " : "s ") << beams_[bA].name()
            << " (cell " << A.cell(s, xi) << ") and "
            << (bA == bB ? word("itself") : beams_[bB].name())
            << " (cell " << B.cell(u, xi) << ") have passed through each"
            << " other";
        if (parallel)
        {
            os  << " side by side (nearly parallel: their centrelines, "
                << mag(a0.r - b0.r) << " m apart at the start of the step"
                << " and " << mag(a.r - b.r) << " m at its end, came within "
                << closest << " m of each other on the way, less than the"
                << " sum of the radii " << RAB << " m)";
        }
        else if (now*before < 0)
        {
            os  << " (their centrelines crossed from " << before << " m to "
                << now << " m apart across each other)";
        }
        else
        {
            os  << " (crossing, their centrelines are " << closest << " m"
                << " apart at the end of the step, less than the sum of the"
                << " radii " << RAB << " m)";
        }
        os  << (
                fresh
              ? " before the search saw them (it found them at the end of"
                " the step, on the other side)"
              : " without the search seeing them"
            )
            << ". Take smaller steps (deltaT, or adjustTimeStep), or a"
            << " larger searchDistance";
        if (!parallel && !settings_.point())
        {
            os  << " (beams that cross at an angle are held only by point"
                << " contact: add a pointToPoint dictionary to contact)";
        }
        os  << ".";
        first = os.str();
        break;
    }
    if (!Pstream::parRun())
    {
        return first;
    }
    List<string> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = first;
    Pstream::gatherList(all);
    Pstream::scatterList(all);
    for (const string& s : all)
    {
        if (!s.empty())
        {
            return s;
        }
    }
    return string();
}


// ************************************************************************* //
