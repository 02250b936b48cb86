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

#include "incompleteTimes.H"
#include "IFstream.H"
#include "OFstream.H"
#include "OSspecific.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::word Foam::incompleteTimes::marker("incomplete");


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// The time directories of a case, in the order of their values
Foam::instantList timeDirectories(const Foam::fileName& casePath)
{
    using namespace Foam;

    DynamicList<instant> times;
    for (const fileName& d : readDir(casePath, fileName::DIRECTORY))
    {
        scalar t;
        if (readScalar(d, t))
        {
            times.append(instant(t, d));
        }
    }
    instantList sorted(times);
    Foam::sort(sorted);
    return sorted;
}


// A name for the incomplete time dir that does not exist yet:
// <dir>.incomplete, <dir>.incomplete01, ...
Foam::fileName asideName(const Foam::fileName& dir)
{
    using namespace Foam;

    const fileName base(dir + "." + incompleteTimes::marker);
    fileName aside(base);
    for (label n = 1; exists(aside, false); ++n)
    {
        aside = base + (n < 10 ? "0" : "") + Foam::name(n);
    }
    return aside;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

bool Foam::incompleteTimes::incomplete(const fileName& dir)
{
    return isDir(dir) && isFile(dir/marker, false);
}


bool Foam::incompleteTimes::beginWrite(const Time& runTime)
{
    // A new time directory appears with the marker in it: made under
    // another name and renamed (atomic), never empty
    const fileName dir(runTime.timePath());
    const fileName made(isDir(dir) ? dir : fileName(dir + ".writing"));
    mkDir(made);
    {
        OFstream os(made/marker);
        os  << "beamContactFoam creates this file before the first file of"
            << " this time and removes" << nl
            << "it after the last one. Where it is left, the run was stopped"
            << " while writing the" << nl
            << "time: a restart with startFrom latestTime moves the time to"
            << " <time>." << marker << "." << nl;
        if (!os.good())
        {
            return false;
        }
    }
    return made == dir || mv(made, dir);
}


bool Foam::incompleteTimes::endWrite(const Time& runTime)
{
    return rm(runTime.timePath()/marker);
}


Foam::label Foam::incompleteTimes::skip(const argList& args)
{
    const fileName casePath(args.path());
    IFstream is(casePath/"system"/Time::controlDictName);
    if (!is.good())
    {
        // Time reports it
        return 0;
    }
    const dictionary controlDict(is);
    const word startFrom
    (
        controlDict.getOrDefault<word>("startFrom", "latestTime")
    );
    const instantList times(timeDirectories(casePath));

    if (startFrom == "latestTime")
    {
        label moved = 0;
        for (const instant& t : times)
        {
            const fileName dir(casePath/t.name());
            if (!incomplete(dir))
            {
                continue;
            }
            const fileName aside(asideName(dir));
            if (!mv(dir, aside))
            {
                FatalErrorInFunction
                    << "Time " << t.name() << " of case " << casePath
                    << " is incomplete and cannot be moved to "
                    << aside.name() << " (is the case writable?)" << nl
                    << exit(FatalError);
            }
            WarningInFunction
                << "Time " << t.name() << " is incomplete (" << t.name()
                << '/' << marker.c_str() << "): the run writing it was"
                << " stopped before its last file."
                << nl << "    Moved to " << aside.name() << " and not used:"
                << " the run starts from the last complete time." << endl;
            ++moved;
        }
        return moved;
    }

    // The start time that Time will select (it reports other errors)
    const instant* start = nullptr;
    if (startFrom == "firstTime" && times.size())
    {
        start = &times.first();
    }
    else if (startFrom == "startTime")
    {
        const scalar t0 = controlDict.getOrDefault<scalar>("startTime", 0);
        for (const instant& t : times)
        {
            if (t.equal(t0))
            {
                start = &t;
            }
        }
    }
    if (start && incomplete(casePath/start->name()))
    {
        FatalErrorInFunction
            << "The start time " << start->name() << " (startFrom "
            << startFrom << ") of case " << casePath << " is incomplete ("
            << start->name() << '/' << marker.c_str() << "): the run"
            << " writing it was stopped before its last file." << nl
            << "Start from an earlier time, or with startFrom latestTime,"
            << " which moves incomplete times aside." << nl
            << exit(FatalError);
    }
    return 0;
}


// ************************************************************************* //
