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
#include "addToRunTimeSelectionTable.H"
#include "HashSet.H"
#include "StringStream.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(beamToBeamContact, 0);
    addToRunTimeSelectionTable(contactKind, beamToBeamContact, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::beamToBeamContact::beamToBeamContact
(
    const dictionary& dict,
    const beamCollection& beams,
    const Time&
)
:
    beams_(beams),
    settings_(dict, beams),
    curves_(beams.size()),
    storedCurves_(beams.size()),
    pairs_(),
    stored_(),
    storedGap_(),
    fraction_(1),
    stateRead_(false),
    timer_(),
    searchTime_(0),
    enforcement_(beams.nCells()),
    trackedLine_(beams.nCells()),
    self_(beams, settings_),
    context_{beams_, settings_, curves_, self_, trackedLine_},
    kinds_(beamPairKind::New(context_))
{
    forAll(beams_, bi)
    {
        curves_.set(bi, new hermiteCentreline(beams_[bi]));
        storedCurves_.set(bi, new hermiteCentreline(curves_[bi]));
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::beamToBeamContact::nActive() const
{
    label n = 0;
    for (const trackedPair& p : pairs_)
    {
        n += (p.active && p.valid);
    }
    return n;
}


bool Foam::beamToBeamContact::holds(const label bi) const
{
    return settings_.paired(bi);
}


bool Foam::beamToBeamContact::everyIteration() const
{
    return settings_.everyIteration();
}


Foam::scalar Foam::beamToBeamContact::searchTime() const
{
    return searchTime_;
}


void Foam::beamToBeamContact::addCellValues
(
    vectorField& force,
    scalarField& gap
) const
{
    sumCellValues(force, gap, false);
}


bool Foam::beamToBeamContact::lineContact() const
{
    return settings_.line();
}


void Foam::beamToBeamContact::addLineValues
(
    vectorField& force,
    scalarField& gap
) const
{
    sumCellValues(force, gap, true);
}


Foam::wordList Foam::beamToBeamContact::linePartners(const label bi) const
{
    // The beams in active line contact with bi now
    labelHashSet touching;
    for (const trackedPair& p : pairs_)
    {
        if
        (
            line(p) && p.active && p.valid
         && (p.beamA == bi || p.beamB == bi)
        )
        {
            touching.insert(p.beamA == bi ? p.beamB : p.beamA);
        }
    }
    DynamicList<word> partners;
    forAll(beams_, bj)
    {
        if (touching.found(bj))
        {
            partners.append(beams_[bj].name());
        }
    }
    return wordList(std::move(partners));
}


void Foam::beamToBeamContact::addPairLineValues
(
    const label bi,
    const word& partner,
    vectorField& force,
    scalarField& gap
) const
{
    const label bj = beams_.names().find(partner);
    if (bj >= 0)
    {
        sumCellValues
        (
            force, gap, true, labelPair(min(bi, bj), max(bi, bj))
        );
    }
}


Foam::string Foam::beamToBeamContact::diagnosis() const
{
    if (!undefined_.empty() || enforcement_.dynamic())
    {
        return undefined_;
    }

    // Quasi-static: an active point contact held at a beam end is sliding
    // off it; past the end the beams may have no equilibrium near this one
    // (a snap), which a quasi-static run cannot follow. (Not a line
    // contact: its slave point is held at a cell centre, and the end cells
    // of wires that end together project onto the ends of their masters;
    // not at the start: the search takes pairs with both points inside)
    for (const trackedPair& p : pairs_)
    {
        if
        (
            !line(p) && p.active && p.valid
         && (p.kernel.endA || p.kernel.endB)
        )
        {
            OStringStream os;
            os  << "The contact of " << pairName(p).c_str() << " ("
                << cells(p).c_str() << ") is at the end of beam "
                << beams_[p.kernel.endA ? p.beamA : p.beamB].name()
                << " and slides off it: there may be no equilibrium further"
                << " along the prescribed path (the beams released by the"
                << " contact snap to another state, which a quasi-static run"
                << " cannot follow; a dynamic run, d2dt2Schemes Newmark,"
                << " can)";
            return os.str();
        }
    }
    return string();
}


// ************************************************************************* //
