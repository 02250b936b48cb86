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
#include "StringStream.H"
#include "Pstream.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

bool Foam::beamToBeamContact::sameContact
(
    const contactPair& p,
    const contactPair& q
) const
{
    if
    (
        p.kind == q.kind && p.beamA == q.beamA && p.beamB == q.beamB
     && mag(p.s - q.s) < 1e-6*curves_[p.beamA].cellLength()
     && mag(p.u - q.u) < 1e-6*curves_[p.beamB].cellLength()
    )
    {
        return true;
    }

    // A point contact of a beam with itself: (s, u) and (u, s) are one
    return
        !line(p) && !line(q)
     && selfContact::swapped(p, q, 1e-6*curves_[p.beamA].cellLength());
}


void Foam::beamToBeamContact::checkNew(const trackedPair& p)
{
    // Deeper than the radius: a pass-through within the step. A dynamic
    // run: the energy of a new contact's penetration was stored by no
    // motion (energy injected at once), so from the penetrationWarning
    // fraction of the radius the search has not seen the beams approach
    const pointContact& k = p.kernel;
    const scalar R = smallerRadius(p);
    const bool dynamic = enforcement_.dynamic();
    const scalar limit = dynamic ? settings_.penetrationWarning()*R : R;
    if (!p.valid || !(k.gap < -limit) || !newTooDeep_.empty())
    {
        return;
    }
    OStringStream os;
    os  << "A new " << kind(p).rowName() << " contact of "
        << pairName(p).c_str() << " (" << cells(p).c_str()
        << ") was found already penetrating by " << -k.gap << " m, "
        << -100*k.gap/R
        << " % of the smaller radius " << R << " m";
    if (dynamic)
    {
        os  << ", more than penetrationWarning "
            << settings_.penetrationWarning() << " of it, in a dynamic"
            << " run: its penetration energy "
            << kind(p).forceLength(p)*law(p).energy(k.gap, p.lambda)
            << " J would be injected at once. The search did not see the"
            << " beams approach: closest points at an angle between the"
            << " kinds' (lineToLine maxAngle, pointToPoint minAngle; in a"
            << " plane, point contacts exist only at parallel tangents), or"
            << " a kink of the centreline within a cell (shear of a soft"
            << " beam, or a penalty above what the beams resolve: see the"
            << " warning at the start)."
            << " Raise lineToLine maxAngle with pointToPoint minAngle above"
            << " the angle of the contact, lower the penalty, refine the"
            << " beams, or take smaller steps.";
    }
    else
    {
        os  << ", more than the radius: the beams have probably passed"
            << " through each other within the step (pass-through) before"
            << " the search saw them. Take smaller steps or a larger"
            << " searchDistance.";
    }
    newTooDeep_ = os.str();
}


void Foam::beamToBeamContact::search(DynamicList<contactPair>& found) const
{
    timer_.timeIncrement();
    // Broad phase: boxes of all segments of beams that may touch another
    // (group: the beam) or themselves (group: the segment, above the
    // beams' numbers)
    DynamicList<boundBox> boxes;
    DynamicList<label> group, beamOf, segmentOf;
    forAll(beams_, bi)
    {
        if (!settings_.searched(bi))
        {
            continue;
        }
        const bool self = settings_.self(bi);
        const scalar grow =
            beams_[bi].section().radius() + 0.5*settings_.searchDistance();
        const hermiteCentreline& c = curves_[bi];
        for (label k = 0; k < c.nSegments(); ++k)
        {
            boundBox bb(c.segmentBox(k));
            bb.min() -= vector::uniform(grow);
            bb.max() += vector::uniform(grow);
            group.append(self ? beams_.size() + boxes.size() : bi);
            boxes.append(bb);
            beamOf.append(bi);
            segmentOf.append(k);
        }
    }
    // (a parallel run: each rank the grid cells of its share, the pairs
    // found gathered in the ranks' order, which is the serial order)
    DynamicList<labelPair> candidates;
    contactSearch::overlappingPairs
    (
        boxes,
        group,
        candidates,
        Pstream::parRun() ? Pstream::myProcNo() : 0,
        Pstream::parRun() ? Pstream::nProcs() : 1
    );

    // Narrow phase: the kinds' (pointToPoint, lineToLine), of one beam
    // beyond the exclusion only
    for (const labelPair& ij : candidates)
    {
        label i = ij.first(), j = ij.second();
        if (!settings_.allowed(beamOf[i], beamOf[j]))
        {
            continue;
        }
        if (beamOf[i] > beamOf[j])
        {
            std::swap(i, j);
        }
        if
        (
            beamOf[i] == beamOf[j]
         && self_.excludedSegments
            (
                beamOf[i], curves_[beamOf[i]], segmentOf[i], segmentOf[j]
            )
        )
        {
            continue;
        }
        for (const beamPairKind& K : kinds_)
        {
            K.search(beamOf[i], segmentOf[i], beamOf[j], segmentOf[j], found);
        }
    }
    if (Pstream::parRun())
    {
        gatherFound(found);
    }
    searchTime_ += timer_.timeIncrement();
}


void Foam::beamToBeamContact::gatherFound
(
    DynamicList<contactPair>& found
) const
{
    const label me = Pstream::myProcNo();
    const label nProcs = Pstream::nProcs();
    const label n = contactPair::nScalars;
    scalarList mine(n*found.size());
    forAll(found, i)
    {
        found[i].pack(&mine[n*i]);
    }
    List<scalarList> parts(nProcs);
    parts[me].transfer(mine);
    Pstream::gatherList(parts);
    Pstream::scatterList(parts);
    found.clear();
    for (const scalarList& P : parts)
    {
        for (label i = 0; i < P.size()/n; ++i)
        {
            found.append(contactPair::unpack(&P[n*i]));
        }
    }
}


// ************************************************************************* //
