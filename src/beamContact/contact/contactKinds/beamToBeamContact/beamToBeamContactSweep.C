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

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::string Foam::beamToBeamContact::sweptPassThrough(const scalar t) const
{
    // Broad phase: the boxes swept by the segments in the step (the hull
    // of their boxes at the last converged and the current state, grown
    // by the radius), of different beams that may touch
    DynamicList<boundBox> boxes;
    DynamicList<label> beamOf, segmentOf;
    forAll(beams_, bi)
    {
        if (!settings_.paired(bi))
        {
            continue;
        }
        const scalar R = beams_[bi].section().radius();
        for (label k = 0; k < curves_[bi].nSegments(); ++k)
        {
            boundBox bb(curves_[bi].segmentBox(k));
            bb.add(storedCurves_[bi].segmentBox(k));
            bb.min() -= vector::uniform(R);
            bb.max() += vector::uniform(R);
            boxes.append(bb);
            beamOf.append(bi);
            segmentOf.append(k);
        }
    }
    DynamicList<labelPair> candidates;
    contactSearch::overlappingPairs(boxes, beamOf, candidates);

    // Narrow phase: crossing segments (their tangents at least about six
    // degrees apart) whose centrelines are on the two sides of each other
    // at the start and at the end of the step: the signed distance
    // (r_A - r_B) . n, n = t_A x t_B, at the current closest points (s, u),
    // changed sign. A pair tracked there keeps its side in its kernel and
    // is checked by passThrough
    for (const labelPair& ij : candidates)
    {
        const label bA = beamOf[ij.first()], bB = beamOf[ij.second()];
        if (!settings_.allowed(bA, bB))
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
        bool tracked = false;
        for (const contactPair& p : pairs_)
        {
            const scalar h = 2*max(A.cellLength(), B.cellLength());
            tracked =
                tracked
             || (
                    ((p.beamA == bA && p.beamB == bB)
                  && mag(p.s - s) < h && mag(p.u - u) < h)
                 || ((p.beamA == bB && p.beamB == bA)
                  && mag(p.s - u) < h && mag(p.u - s) < h)
                );
        }
        if (tracked)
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
