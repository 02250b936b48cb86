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
    // evaluated: a kept pair keeps its kernel; the kept pairs are moved
    // down to the first nKept places, in their order)
    label nKept = 0;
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
            return sameContact(p, pairs_[q]);
        };
        if (line(p))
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
    const auto index = [&](const contactPair& p, const label i)
    {
        if (line(p))
        {
            trackedLine_.insert(slaveCell(p), p.beamB, i);
        }
        else
        {
            pointBuckets(labelPair(p.beamA, p.beamB)).append(i);
        }
    };

    // A new contact of the other kind within two cells of a kept one of
    // the same two beams would count the contact twice
    const auto otherKindNear = [&](const contactPair& p)
    {
        if (!line(p))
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
                const contactPair& o = pairs_[q];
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
        trackedPair& p = pairs_[i];
        const bool far =
            !p.valid || p.kernel.gap > settings_.searchDistance();
        if ((far && p.lambda == 0) || !p.valid || known(p))
        {
            changed = changed || p.active;
            continue;
        }
        // (the rules of the active set: multiplierUpdates::check)
        changed = enforcement_.check(*this, i, release, p.switched) || changed;
        index(p, nKept);
        if (i != nKept)
        {
            pairs_[nKept] = p;
        }
        ++nKept;
    }
    pairs_.setSize(nKept);

    // New pairs (not at the slave cells of tracked line contacts: those
    // in trackedLine_ now)
    DynamicList<contactPair> found;
    search(found);
    for (const contactPair& p : found)
    {
        if (!known(p) && !otherKindNear(p))
        {
            changed = changed || p.active;
            index(p, pairs_.size());
            track(p);
        }
    }

    // Kernels of the new pairs (a kept pair's would be the same: its
    // closest points are converged at this state)
    for (label i = nKept; i < pairs_.size(); ++i)
    {
        evaluatePair(i);
        checkNew(pairs_[i]);
    }
    return changed;
}


void Foam::beamToBeamContact::track(const contactPair& p)
{
    // (its kernel is evaluated before it is read)
    pairs_.setSize(pairs_.size() + 1);
    static_cast<contactPair&>(pairs_.last()) = p;
    pairs_.last().gap0 = GREAT;
}


void Foam::beamToBeamContact::storePairs()
{
    // (the pairs' states; their kernels are evaluated again from them)
    stored_.setSize(pairs_.size());
    storedGap_.setSize(pairs_.size());
    forAll(pairs_, i)
    {
        stored_[i] = pairs_[i];
        storedGap_[i] = pairs_[i].gap0;
    }
}


Foam::scalarField Foam::beamToBeamContact::endGaps()
{
    // The kernels are those of the evaluation state; the curves of the
    // beams at the state itself for the closest points of each pair from
    // its own (GREAT where a pair would not keep them), then back
    scalarField g(pairs_.size(), GREAT);
    forAll(curves_, bi)
    {
        storedCurves_[bi] = curves_[bi];
        curves_[bi].update(beams_[bi]);
    }
    forAll(pairs_, i)
    {
        const trackedPair& p = pairs_[i];
        scalar s = p.s, u = p.u;
        bool endA, endB;
        if
        (
            p.valid
         && pointContact::closestPoints
            (
                curves_[p.beamA], curves_[p.beamB], s, u, endA, endB,
                kind(p).holdsA()
            )
        )
        {
            pointContact k(p.kernel);
            k.evaluate
            (
                curves_[p.beamA], curves_[p.beamB], s, u,
                beams_[p.beamA].section().radius(),
                beams_[p.beamB].section().radius(), p.normal, endA, endB
            );
            g[i] = kind(p).keeps(k) ? k.gap : GREAT;
        }
    }
    forAll(curves_, bi)
    {
        curves_[bi] = storedCurves_[bi];
    }
    return g;
}


void Foam::beamToBeamContact::storeState()
{
    if (stateRead_)
    {
        // The start of a restart: the pairs as read (readState), their
        // kernels of the evaluations of the start
        stateRead_ = false;
        restoreState();
        forAll(curves_, bi)
        {
            storedCurves_[bi] = curves_[bi];
        }
        enforcement_.store();
        return;
    }

    // (the gaps of the step end, the targets of a dynamic run's
    // multipliers: multiplierUpdates::gapTarget)
    const scalarField gEnd(fraction_ < 1 ? endGaps() : scalarField());
    forAll(pairs_, i)
    {
        trackedPair& p = pairs_[i];
        p.gap0 =
            !p.valid ? GREAT
          : fraction_ < 1 ? gEnd[i]
          : p.kernel.gap;
        if (p.valid)
        {
            p.normal = p.kernel.d;
        }
        p.switched = false;

        // Friction: the stick point moves to the converged points with
        // the force there (on the cone when it slipped); an open contact
        // forgets it. (A state read or found before the first step has no
        // forces yet: it keeps the history it was given)
        if (!p.active || !p.valid)
        {
            p.s0 = p.s;
            p.u0 = p.u;
            p.D0 = p.valid ? p.kernel.D : vector::zero;
            p.ft0 = vector::zero;
        }
        else if (p.kernel.forced)
        {
            p.s0 = p.s;
            p.u0 = p.u;
            p.D0 = p.kernel.D;
            p.ft0 = p.kernel.Ft;
        }
    }
    storePairs();
    forAll(curves_, bi)
    {
        storedCurves_[bi] = curves_[bi];
    }
    newTooDeep_.clear();
    enforcement_.store();
}


void Foam::beamToBeamContact::restoreState()
{
    pairs_.setSize(stored_.size());
    forAll(stored_, i)
    {
        static_cast<contactPair&>(pairs_[i]) = stored_[i];
        pairs_[i].gap0 = storedGap_[i];
    }
    newTooDeep_.clear();
    enforcement_.restore();
}


// ************************************************************************* //
