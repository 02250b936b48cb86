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

#include "uniformState.H"
#include "IFstream.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "Pstream.H"
#include "StringStream.H"

#include <iterator>

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::IOobject Foam::uniformState::io
(
    const Time& runTime,
    const word& name,
    const bool read
)
{
    return IOobject
    (
        name,
        runTime.timeName(),
        "uniform",
        runTime,
        read ? IOobject::READ_IF_PRESENT : IOobject::NO_READ,
        IOobject::NO_WRITE,
        false
    );
}


bool Foam::uniformState::read
(
    const Time& runTime,
    const word& name,
    dictionary& dict
)
{
    const fileName path(io(runTime, name, true).objectPath());
    bool present = false;
    string text;
    if (Pstream::master())
    {
        IFstream is(path);
        present = is.good();
        if (present)
        {
            text.assign
            (
                std::istreambuf_iterator<char>(is.stdStream()),
                std::istreambuf_iterator<char>()
            );
        }
    }
    if (Pstream::parRun())
    {
        Pstream::scatter(present);
        if (present)
        {
            Pstream::scatter(text);
        }
    }
    if (present)
    {
        IStringStream is(text);
        is.name() = path;
        dict.clear();
        dict.read(is);
        dict.name() = path;
    }
    return present;
}


bool Foam::uniformState::write
(
    const IOobject& io,
    const std::function<void(Ostream&)>& entries
)
{
    if (!writer())
    {
        return true;
    }
    mkDir(io.path());
    OFstream os(io.objectPath());
    os.precision(17);
    if (!io.writeHeader(os, IOdictionary::typeName))
    {
        return false;
    }
    entries(os);
    IOobject::writeEndDivider(os);
    return os.good();
}



bool Foam::uniformState::writeParts
(
    const IOobject& io,
    const std::function<void(Ostream&)>& part
)
{
    if (!Pstream::parRun())
    {
        return write(io, part);
    }
    if (!Pstream::master())
    {
        // The same format as the master's file: 17 digits, ASCII, the
        // entries at the top level
        OStringStream os;
        os.precision(17);
        part(os);
        OPstream toMaster
        (
            Pstream::commsTypes::scheduled,
            Pstream::masterNo()
        );
        toMaster << os.str();
        return true;
    }
    return write
    (
        io,
        [&part](Ostream& os)
        {
            part(os);
            for (label proci = 1; proci < Pstream::nProcs(); ++proci)
            {
                IPstream fromRank(Pstream::commsTypes::scheduled, proci);
                string text;
                fromRank >> text;
                os.writeRaw(text.data(), text.size());
            }
        }
    );
}


void Foam::uniformState::exactStartTime(Time& runTime)
{
    IOdictionary timeDict
    (
        IOobject
        (
            "time",
            runTime.timeName(),
            "uniform",
            runTime,
            IOobject::READ_IF_PRESENT,
            IOobject::NO_WRITE,
            false
        )
    );
    scalar value;
    if
    (
        timeDict.readIfPresent("value", value)
     && value != runTime.value()
     && Time::timeName(runTime.userTimeToTime(value)) == runTime.timeName()
    )
    {
        runTime.setTime(runTime.userTimeToTime(value), runTime.timeIndex());
    }
}


// ************************************************************************* //
