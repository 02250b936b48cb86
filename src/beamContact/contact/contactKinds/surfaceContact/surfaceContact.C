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

#include "surfaceContact.H"
#include "dictionaryChecks.H"
#include "addToRunTimeSelectionTable.H"


// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(surfaceContact, 0);
    addToRunTimeSelectionTable(contactKind, surfaceContact, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::surfaceContact::surfaceContact
(
    const dictionary& contactDict,
    const beamCollection& beams,
    const Time& runTime
)
:
    beams_(beams),
    surfaces_(),
    searchDistance_(searchDistance(contactDict, beams)),
    everyIteration_
    (
        contactDict.getOrDefault<word>("search", "everyStep")
     == "everyIteration"
    ),
    pairs_(),
    stored_(),
    time_(runTime.value()),
    shift_(),
    enforcement_(beams.nCells()),
    forcesFile_(),
    timer_(),
    searchTime_(0),
    storedX_(),
    storedTime_(runTime.value()),
    newTooDeep_(),
    stateRead_(false)
{
    const dictionary& dict =
        dictionaryChecks::subDict(contactDict, "surfaces");
    for (const entry& e : dict)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(dict)
                << "Entry '" << e.keyword() << "' in dictionary "
                << dict.name() << " must be a surface's sub-dictionary"
                << " (" << e.keyword() << " { type plane; ... })" << nl
                << "Valid surface types are "
                << contactSurface::dictionaryConstructorTablePtr_->sortedToc()
                << nl << exit(FatalIOError);
        }
        surfaces_.append
        (
            new rigidSurface(e.keyword(), e.dict(), beams, runTime)
        );
    }
    shift_.setSize(surfaces_.size());
    setTime(time_);
    if (surfaces_.empty())
    {
        FatalIOErrorInFunction(dict)
            << "Dictionary " << dict.name() << " lists no surface: give one"
            << " (floor { type plane; point (0 0 0); normal (0 0 1); law"
            << " linearPenalty; penalty 1e7; }) or remove 'surfaces'" << nl
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::surfaceContact::evaluate(pair& p, const scalar maxDistance) const
{
    const rigidSurface& S = surfaces_[p.surface];
    const beam& b = beams_[p.beam];
    const point x(b.r0()[p.cell] + b.w()[p.cell] - shift_[p.surface]);
    p.x = x;
    p.valid = S.geometry().nearest(x, maxDistance, p.side, p.nearest);
    if (p.valid)
    {
        p.gap = p.nearest.distance - b.section().radius();
    }
    p.F = Zero;
    p.Ft = Zero;
    p.slip = false;
}


void Foam::surfaceContact::setForce(pair& p) const
{
    const beamContactLaw& L = surfaces_[p.surface].law();
    p.F =
        beams_[p.beam].cellLength()*L.force(p.gap, p.lambda)*p.nearest.n;
    const frictionLaw* fr = surfaces_[p.surface].friction();
    if (fr)
    {
        vector v;
        frictionLaw::result r;
        stick(p, *fr, v, r);
        p.Ft = r.ft;
        p.slip = r.slip;
        p.F += p.Ft;
    }
}


std::vector<char> Foam::surfaceContact::trackedCells() const
{
    const std::size_t nCells = beams_.nCells();
    std::vector<char> tracked(surfaces_.size()*nCells, 0);
    for (const pair& p : pairs_)
    {
        tracked[p.surface*nCells + beams_[p.beam].start() + p.cell] = 1;
    }
    return tracked;
}


void Foam::surfaceContact::setTime(const scalar t)
{
    time_ = t;
    forAll(surfaces_, si)
    {
        shift_[si] = surfaces_[si].translation(t);
    }
}


void Foam::surfaceContact::addValues
(
    vectorField& force,
    scalarField& gap,
    const label beam,
    const label surface
) const
{
    for (const pair& p : pairs_)
    {
        if
        (
            p.active && p.valid
         && (beam < 0 || p.beam == beam)
         && (surface < 0 || p.surface == surface)
        )
        {
            const label c = beams_[p.beam].start() + p.cell;
            force[c] += p.F;
            gap[c] = min(gap[c], p.gap);
        }
    }
}


bool Foam::surfaceContact::search()
{
    timer_.timeIncrement();

    // Tracked cells per surface (global cell numbering)
    const std::size_t nCells = beams_.nCells();
    const std::vector<char> tracked(trackedCells());

    bool found = false;
    forAll(surfaces_, si)
    {
        forAll(beams_, bi)
        {
            if (!surfaces_[si].touches(bi))
            {
                continue;
            }
            const beam& b = beams_[bi];
            const scalar reach = b.section().radius() + searchDistance_;
            for (label c = 0; c < b.nCells(); ++c)
            {
                if (tracked[si*nCells + b.start() + c])
                {
                    continue;
                }
                pair p(pair::make(si, bi, c, Zero, 0, false));
                evaluate(p, reach);
                p.x0 = p.x;
                if (p.valid && p.gap <= searchDistance_)
                {
                    pairs_.append(p);
                    found = true;
                    if (p.nearest.distance < 0 && newTooDeep_.empty())
                    {
                        // Found with its centreline beyond the surface:
                        // it crossed within the step, unseen
                        OStringStream os;
                        os  << "A new contact of cell " << c << " of beam "
                            << b.name() << " with surface "
                            << surfaces_[si].name() << " was found with its"
                            << " centreline " << -p.nearest.distance
                            << " m beyond the surface: it has crossed it"
                            << " within the step (pass-through) before the"
                            << " search saw it. Take smaller steps or a"
                            << " larger searchDistance";
                        newTooDeep_ = os.str();
                    }
                }
            }
        }
    }
    searchTime_ += timer_.timeIncrement();
    return found;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::surfaceContact::nActive() const
{
    label n = 0;
    for (const pair& p : pairs_)
    {
        n += (p.active && p.valid);
    }
    return n;
}


bool Foam::surfaceContact::holds(const label bi) const
{
    for (const rigidSurface& S : surfaces_)
    {
        if (S.touches(bi))
        {
            return true;
        }
    }
    return false;
}


void Foam::surfaceContact::evaluate(const scalar t)
{
    setTime(t);
    for (pair& p : pairs_)
    {
        // A tracked pair follows its nearest point wherever it goes
        evaluate(p, GREAT);
        if (p.active && p.valid)
        {
            setForce(p);
        }
    }
}


void Foam::surfaceContact::addTo(beamSystem& system, const bool jac)
{
    // (a parallel run: the pairs of the cells whose rows this rank
    // assembles)
    for (const pair& p : pairs_)
    {
        const label c = beams_[p.beam].start() + p.cell;
        if (!p.active || !p.valid || !beams_.ownsRow(c))
        {
            continue;
        }
        system.addResidual(c, p.F, Zero);
        if (jac)
        {
            const beamContactLaw& L = surfaces_[p.surface].law();
            const scalar LC = beams_[p.beam].cellLength();
            const vector& n = p.nearest.n;
            tensor& dFdw = system(c, c).nw;
            dFdw +=
                LC
               *(
                    L.stiffness(p.gap, p.lambda)*(n*n)
                  + L.force(p.gap, p.lambda)*p.nearest.H
                );
            addFrictionBlock(p, dFdw);
        }
    }
}


bool Foam::surfaceContact::updateActiveSet(const bool release)
{
    search();

    bool changed = false;
    label kept = 0;
    forAll(pairs_, i)
    {
        pair& p = pairs_[i];
        if (p.valid)
        {
            // (the rules of the active set: multiplierUpdates::check; it
            // sets the force of an active pair)
            changed = enforcement_.check(*this, i, release, p.switched)
             || changed;
        }

        // Inactive pairs that have moved beyond the search are forgotten
        if (p.active || (p.valid && p.gap <= searchDistance_))
        {
            if (kept != i)
            {
                pairs_[kept] = p;
            }
            ++kept;
        }
    }
    pairs_.setSize(kept);
    return changed;
}


void Foam::surfaceContact::storeState()
{
    forAll(pairs_, i)
    {
        pair& p = pairs_[i];
        p.switched = false;
        if (stateRead_)
        {
            // The start of a restart: the sides and the friction history
            // as read (the straight run's, of its last evaluation: at the
            // step midpoint in a dynamic run), not of the start's
            // evaluations at the step end
            p.side = stored_[i].side;
            p.x0 = stored_[i].x0;
            p.ft0 = stored_[i].ft0;
            continue;
        }
        if (p.valid)
        {
            p.side = p.nearest.n;
        }

        // Friction: the stick point moves to the converged centre with the
        // force there; an open contact forgets it
        p.x0 = p.x;
        p.ft0 = (p.active && p.valid) ? p.Ft : vector::zero;
    }
    stateRead_ = false;
    stored_ = pairs_;
    enforcement_.store();
    newTooDeep_.clear();

    // The cell centres and the time of the step, for the sweep of the next
    storedX_.setSize(beams_.nCells());
    for (const beam& b : beams_)
    {
        for (label c = 0; c < b.nCells(); ++c)
        {
            storedX_[b.start() + c] = b.r0()[c] + b.w()[c];
        }
    }
    storedTime_ = time_;
}


void Foam::surfaceContact::restoreState()
{
    pairs_ = stored_;
    enforcement_.restore();
    newTooDeep_.clear();
}


void Foam::surfaceContact::addCellValues
(
    vectorField& force,
    scalarField& gap
) const
{
    addValues(force, gap, -1, -1);
}


// ************************************************************************* //
