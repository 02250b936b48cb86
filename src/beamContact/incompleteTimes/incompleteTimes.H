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
    Foam::incompleteTimes

Description
    Each written time is complete or marked incomplete: before its first
    file the solver creates the time directory with the marker file
    <time>/incomplete in it (a new one as <time>.writing, renamed once
    the marker is in: a time directory is never seen without it), and
    removes the marker after the last file of the time is closed (fields,
    polyMesh/points, the uniform states, the function objects' state). A
    run killed while it writes a time leaves the marker (killed between
    making <time>.writing and renaming it, that directory with only the
    marker, which is not a time and is used again for that time).

    Before Time is created, a run with startFrom latestTime (OpenFOAM's
    default) moves every incomplete time directory of the case to
    <time>.incomplete (<time>.incomplete01, ... if taken; nothing is
    deleted) with a warning naming it, so that it starts from the last
    complete time. With startFrom startTime (or firstTime) a start time
    that is incomplete is a FatalError naming it.

    The files of a time are closed before the marker goes, so what a
    killed process wrote is in the operating system's hands; a power cut
    may still lose files whose data was not on the disk yet.

SourceFiles
    incompleteTimes.C

\*---------------------------------------------------------------------------*/

#ifndef incompleteTimes_H
#define incompleteTimes_H

#include "Time.H"
#include "argList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace incompleteTimes
{

//- The name of the marker file in a time directory being written
extern const word marker;

//- Whether the time directory dir is incomplete: it holds the marker
bool incomplete(const fileName& dir);

//- Begin writing the current time: create its directory with the marker
//- in it (or put the marker into the existing one); true if written
bool beginWrite(const Time& runTime);

//- End writing the current time (all its files closed): remove the
//- marker; true if removed
bool endWrite(const Time& runTime);

//- Before Time is created for the case of args: with startFrom
//- latestTime move every incomplete time aside (with a warning naming
//- it), else stop with a FatalError if the start time is incomplete;
//- the number of times moved
label skip(const argList& args);

} // End namespace incompleteTimes
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
