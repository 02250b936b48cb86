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

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::string Foam::beamToBeamContact::sweptPassThrough(const scalar t) const
{
    // Broad phase: the boxes swept by the segments in the step (the hull
    // of their boxes at the last converged and the current state, grown
    // by the radius), of different beams that may touch
    //
    // Only pairs with a fast segment can have crossed unseen: the search
    // at convergence tracks every crossing pair within searchDistance, so
    // an untracked one is farther apart than R_A + R_B + searchDistance
    // now and was apart at the start; crossing in between takes a motion
    // of the two segments of at least that, so one of them moved by more
    // than its radius plus half the searchDistance. (Most steps have none:
    // the sweep then costs a pass over the nodes.)
    DynamicList<boundBox> boxes;
    DynamicList<label> beamOf, segmentOf;
    DynamicList<bool> fast;
    bool anyFast = false;
    forAll(beams_, bi)
    {
        if (!settings_.paired(bi))
        {
            continue;
        }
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
    DynamicList<labelPair> candidates;
    contactSearch::overlappingPairs(boxes, beamOf, candidates);

    // The segments of the tracked pairs and their neighbours: their kernels
    // keep the side (passThrough)
    labelList firstBox(beams_.size(), -1);
    forAll(beamOf, i)
    {
        if (firstBox[beamOf[i]] < 0)
        {
            firstBox[beamOf[i]] = i;
        }
    }
    HashSet<labelPair, labelPair::Hash<>> tracked;
    for (const contactPair& p : pairs_)
    {
        if (firstBox[p.beamA] < 0 || firstBox[p.beamB] < 0)
        {
            continue;
        }
        const label kA = curves_[p.beamA].segment(p.s);
        const label kB = curves_[p.beamB].segment(p.u);
        for (label i = max(kA - 1, 0); i <= kA + 1; ++i)
        {
            for (label j = max(kB - 1, 0); j <= kB + 1; ++j)
            {
                const label a = firstBox[p.beamA] + i;
                const label b = firstBox[p.beamB] + j;
                tracked.insert(labelPair(min(a, b), max(a, b)));
            }
        }
    }

    // Narrow phase: crossing segments (their tangents at least about six
    // degrees apart) whose centrelines are on the two sides of each other
    // at the start and at the end of the step: the signed distance
    // (r_A - r_B) . n, n = t_A x t_B, at the current closest points (s, u),
    // changed sign
    for (const labelPair& ij : candidates)
    {
        const label bA = beamOf[ij.first()], bB = beamOf[ij.second()];
        if
        (
            !settings_.allowed(bA, bB)
         || !(fast[ij.first()] || fast[ij.second()])
         || tracked.found
            (
                labelPair
                (
                    min(ij.first(), ij.second()),
                    max(ij.first(), ij.second())
                )
            )
        )
        {
            continue;
        }
        const hermiteCentreline& A = curves_[bA];
        const hermiteCentreline& B = curves_[bB];
        scalar s = A.segmentMidpoint(segmentOf[ij.first()]);
        scalar u = B.segmentMidpoint(segmentOf[ij.second()]);
        {
            // Nearly parallel segments (line contact) are left out before
            // their closest points are sought
            hermiteCentreline::point a, b;
            A.geometry(s, a);
            B.geometry(u, b);
            if (mag(a.dr ^ b.dr) < 0.1*mag(a.dr)*mag(b.dr))
            {
                continue;
            }
        }
        bool endA, endB;
        if (!pointContact::closestPoints(A, B, s, u, endA, endB) || endA
         || endB)
        {
            continue;
        }
        hermiteCentreline::point a, b, a0, b0;
        A.geometry(s, a);
        B.geometry(u, b);
        storedCurves_[bA].geometry(s, a0);
        storedCurves_[bB].geometry(u, b0);
        vector n(a.dr ^ b.dr);
        if (mag(n) < 0.1*mag(a.dr)*mag(b.dr))
        {
            continue;
        }
        n /= mag(n);
        const scalar now = (a.r - b.r) & n;
        const scalar before = (a0.r - b0.r) & n;
        if (now*before >= 0)
        {
            continue;
        }
        scalar xi;
        OStringStream os;
        os  << "Contact pass-through within the step to time " << t
            << ": beams " << beams_[bA].name() << " (cell "
            << A.cell(s, xi) << ") and " << beams_[bB].name() << " (cell "
            << B.cell(u, xi) << ") have passed through each other (their"
            << " centrelines crossed from " << before << " m to " << now
            << " m apart across each other) without the search seeing"
            << " them. Take smaller steps (deltaT, or adjustTimeStep), or a"
            << " larger searchDistance.";
        return os.str();
    }
    return string();
}


// ************************************************************************* //
