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
#include "HashTable.H"
#include "Pair.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::beamToBeamContact::updateActiveSet(const bool release)
{
    bool changed = false;

    // Tracked pairs: drop those lost (off a beam end, angle too small) or
    // now farther than the search distance, and duplicates (two tracked
    // pairs that have converged to the same points)
    // (compared within buckets of the same kind, beams and, for line
    // contacts, slave cell)
    // (the kernels are those of the current state, which the caller has
    // evaluated: a kept pair keeps its kernel, from its index in pairs_)
    DynamicList<contactPair> kept(pairs_.size());
    DynamicList<label> keptFrom(pairs_.size());
    HashTable<DynamicList<label>, labelPair, Hash<labelPair>> pointBuckets;
    trackedLine_.clear();
    const auto slaveCell = [&](const contactPair& p)
    {
        scalar xi;
        return cellOf(p.beamA, p.s, xi);
    };
    const auto known = [&](const contactPair& p)
    {
        const auto same = [&](const label q)
        {
            return sameContact(p, kept[q]);
        };
        if (p.line)
        {
            return trackedLine_.any(slaveCell(p), p.beamB, same);
        }
        const auto iter = pointBuckets.cfind(labelPair(p.beamA, p.beamB));
        if (iter.found())
        {
            for (const label q : *iter)
            {
                if (same(q))
                {
                    return true;
                }
            }
        }
        return false;
    };
    const auto keep = [&](const contactPair& p, const label from)
    {
        if (p.line)
        {
            trackedLine_.insert(slaveCell(p), p.beamB, kept.size());
        }
        else
        {
            pointBuckets(labelPair(p.beamA, p.beamB)).append(kept.size());
        }
        kept.append(p);
        keptFrom.append(from);
    };

    // A new contact of the other kind within two cells of a kept one of
    // the same two beams would count the contact twice
    const auto otherKindNear = [&](const contactPair& p)
    {
        if (!p.line)
        {
            for (label pass = 0; pass < 2; ++pass)
            {
                const label a = pass ? p.beamB : p.beamA;
                const label b = pass ? p.beamA : p.beamB;
                const scalar h = curves_[a].cellLength();
                const label c = label((pass ? p.u : p.s)/h);
                for
                (
                    label k = max(c - 2, 0);
                    k <= min(c + 2, beams_[a].nCells() - 1);
                    ++k
                )
                {
                    if (trackedLine_.found(beams_[a].start() + k, b))
                    {
                        return true;
                    }
                }
            }
            return false;
        }
        const label a = min(p.beamA, p.beamB), b = max(p.beamA, p.beamB);
        const auto iter = pointBuckets.cfind(labelPair(a, b));
        if (iter.found())
        {
            for (const label q : *iter)
            {
                const contactPair& o = kept[q];
                const scalar sA = (o.beamA == p.beamA) ? o.s : o.u;
                const scalar h = curves_[p.beamA].cellLength();
                if (mag(sA - p.s) < 2*h)
                {
                    return true;
                }

                // Self-contact: the slave cell may be at either point
                if (o.beamA == o.beamB && mag(o.u - p.s) < 2*h)
                {
                    return true;
                }
            }
        }
        return false;
    };
    forAll(pairs_, i)
    {
        contactPair& p = pairs_[i];
        const bool far =
            !p.valid || kernels_[i].gap > settings_.searchDistance();
        if ((far && p.lambda == 0) || !p.valid || known(p))
        {
            changed = changed || p.active;
            continue;
        }
        const beamContactLaw& L = law(p);
        bool active =
            L.active(kernels_[i].gap, p.lambda) || (p.active && !release);

        // At a converged state the nested update decides the active state
        // of its contacts (its first updates of a step), else a contact
        // with multipliers keeps its state within the gap tolerance (it
        // would otherwise cycle between the two states at the threshold)
        if (release && nestedSwitching(L))
        {
            active = p.active;
        }
        else if (release && L.multipliers())
        {
            active = activeByLaw(p, kernels_[i].gap);
        }

        // At a converged state a penalty pair that has switched once in
        // this step is not released again: a contact at the threshold (on:
        // it opens by a hair; off: it penetrates by a hair) would otherwise
        // cycle between the two states, and so would sets of such
        // contacts. A penetrating pair is always switched on. (With
        // multipliers the nested updates move the threshold: the set
        // follows them, up to maxUpdates.)
        if (release && active != p.active && !L.multipliers())
        {
            if (p.switched && !active)
            {
                active = true;
            }
            p.switched = true;
        }
        changed = changed || (active != p.active);
        p.active = active;
        if (!active && L.multipliers())
        {
            p.lambda = 0;
        }
        keep(p, i);
    }

    // New pairs (not at the slave cells of tracked line contacts: those
    // in trackedLine_ now)
    const label nKept = kept.size();
    DynamicList<contactPair> found;
    search(found);
    for (const contactPair& p : found)
    {
        if (!known(p) && !otherKindNear(p))
        {
            changed = changed || p.active;
            keep(p, -1);
        }
    }

    pairs_.transfer(kept);
    forAll(keptFrom, n)
    {
        // (kept pairs keep their order: a kernel moves down, if at all)
        if (keptFrom[n] >= 0 && keptFrom[n] != n)
        {
            kernels_[n] = kernels_[keptFrom[n]];
        }
    }
    kernels_.setSize(pairs_.size());

    // Kernels of the new pairs (a kept pair's would be the same: its
    // closest points are converged at this state)
    for (label i = nKept; i < pairs_.size(); ++i)
    {
        evaluatePair(i);
        checkNew(pairs_[i], kernels_[i]);
    }
    return changed;
}


void Foam::beamToBeamContact::storeState()
{
    forAll(pairs_, i)
    {
        if (pairs_[i].valid)
        {
            pairs_[i].normal = kernels_[i].d;
        }
        pairs_[i].switched = false;
    }
    stored_ = pairs_;
    forAll(curves_, bi)
    {
        storedCurves_[bi] = curves_[bi];
    }
    newTooDeep_.clear();
    stepUpdates_ = updates_;
    updates_ = 0;
    switchingTrusted_ = true;
}


void Foam::beamToBeamContact::restoreState()
{
    pairs_ = stored_;
    newTooDeep_.clear();
    updates_ = 0;
    switchingTrusted_ = true;
}


// ************************************************************************* //
