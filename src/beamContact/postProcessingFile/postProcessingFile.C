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

#include "postProcessingFile.H"
#include "OSspecific.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::autoPtr<Foam::OFstream> Foam::postProcessingFile
(
    const Time& runTime,
    const word& name,
    const string& header
)
{
    const fileName dir
    (
        runTime.globalPath()/"postProcessing"
       /runTime.timeName(runTime.startTime().value())
    );
    mkDir(dir);
    autoPtr<OFstream> os(new OFstream(dir/name));
    os() << header.c_str() << nl;
    if (!os().good())
    {
        FatalErrorInFunction
            << "Cannot write " << runTime.relativePath(dir/name)
            << " in case " << runTime.globalPath()
            << " (is the directory writable?)" << nl << exit(FatalError);
    }
    return os;
}


// ************************************************************************* //
