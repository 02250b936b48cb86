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
InNamespace
    Foam

Description
    Open a per-step output file postProcessing/<startTime>/<name> of the
    case and write its header.

SourceFiles
    postProcessingFile.C

\*---------------------------------------------------------------------------*/

#ifndef postProcessingFile_H
#define postProcessingFile_H

#include "Time.H"
#include "OFstream.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- A new postProcessing/<startTime>/name with the header line(s) written
autoPtr<OFstream> postProcessingFile
(
    const Time& runTime,
    const word& name,
    const string& header
);

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
