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
Namespace
    Foam::uniformState

Description
    The restart state of the solver in <time>/uniform/<name> dictionaries
    (beamState, contactState, surfaceContactState, loadStep): not
    registered, read if present, written in ASCII whatever the writeFormat
    (a binary list in a dictionary entry cannot be read back), and to the
    last bit (17 digits, entry by entry straight to the file); the exact
    start time of a restart from OpenFOAM's uniform/time.

    The state is the same on every rank of a parallel run (each holds every
    beam and contact), so only the master writes it, in
    processor0/<time>/uniform (which reconstructPar copies to the case),
    and reads it at a restart, sending its text to the other ranks: one
    copy per written time, not one per rank. The entries of each beam
    (beamState) are formatted by the beam's rank and written by the master
    (writeParts), which would otherwise format every beam while the other
    ranks wait for it.

SourceFiles
    uniformState.C

\*---------------------------------------------------------------------------*/

#ifndef uniformState_H
#define uniformState_H

#include "IOdictionary.H"
#include "Pstream.H"
#include "Time.H"

#include <functional>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace uniformState
{

//- The IOobject of <time>/uniform/name of the current time (read: if
//- present)
IOobject io(const Time& runTime, const word& name, const bool read);

//- Read <time>/uniform/name of the current time into dict (named by the
//- file's path): on the master, its text sent to the other ranks of a
//- parallel run (every rank calls it); false, dict untouched, if the
//- master has no such file
bool read(const Time& runTime, const word& name, dictionary& dict);

//- Write the dictionary file of io in ASCII, its entries written by
//- entries(os) straight to the file with 17 digits (no round trip through
//- tokens, as adding a large list to a dictionary makes); true if written.
//- In a parallel run only by the master (true on the other ranks)
bool write
(
    const IOobject& io,
    const std::function<void(Ostream&)>& entries
);

//- Write the dictionary file of io as write does, each rank of a parallel
//- run writing its part of the entries (part(os): the entries of its own
//- beams), the master its own and then those of the other ranks in rank
//- order (their text sent to it), so that ranks holding contiguous runs
//- of the entries in rank order give the serial file; every rank calls
//- it. True if written
bool writeParts
(
    const IOobject& io,
    const std::function<void(Ostream&)>& part
);

//- Whether this rank writes the restart state: the master (a serial
//- run's only rank)
inline bool writer()
{
    return Pstream::master();
}

//- Set the start time of runTime to its exact value: OpenFOAM starts
//- from the time of the directory's name (timePrecision digits: 0.360504
//- for 0.360504090046 with adjustTimeStep) and keeps the exact one, which
//- it does not read back, in <time>/uniform/time (value, 18 digits). Left
//- as it is if that is missing or names another time
void exactStartTime(Time& runTime);

} // End namespace uniformState
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
