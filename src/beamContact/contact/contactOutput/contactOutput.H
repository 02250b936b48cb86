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
Class
    Foam::contactOutput

Description
    The output that all kinds of contact share: per converged step the
    active contacts of every kind in postProcessing/<startTime>/contacts.dat
    and a summary line in contactSummary.dat; per written time the line
    force of all line-type contacts (beam-beam line contact and surfaces)
    on every cell in postProcessing/lineForce/<time>/<beam>.dat (f the
    magnitude of the resultant of all of them on the cell), and per pair
    in <beam>_<partner>.dat for each partner (beam or surface) it is in
    line contact with at that time (its contacts with that partner only:
    the forces that integrate to the pair's force).

    In a parallel run the rows of contacts.dat are built on the last rank
    (the state of every contact is on every rank) and sent to the master,
    which writes the files and its other tables meanwhile: the rows of the
    20 x 20 net are 26 MB, a sixth of a second of the master's time that
    the other ranks waited for.

SourceFiles
    contactOutput.C

\*---------------------------------------------------------------------------*/

#ifndef contactOutput_H
#define contactOutput_H

#include "contactKind.H"
#include "OFstream.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class contactOutput Declaration
\*---------------------------------------------------------------------------*/

class contactOutput
{
    // Private Data

        const beamCollection& beams_;

        //- The kinds of contact
        const PtrList<contactKind>& kinds_;

        //- searchDistance: the gap where there is no contact
        scalar noGap_;

        //- Output files (opened at the first writeStep)
        autoPtr<OFstream> contactsFile_;
        autoPtr<OFstream> summaryFile_;


    // Private Member Functions

        //- Write the line force and gap of the cells of beam b to file
        //- (of its contacts with partner, or of all if empty)
        static void writeLineForce
        (
            const fileName& file,
            const beam& b,
            const vectorField& force,
            const scalarField& gap,
            const Time& runTime,
            const word& partner
        );


public:

    // Constructors

        //- Construct for the kinds of contact; noGap: the gap written
        //- where there is no contact (searchDistance)
        contactOutput
        (
            const beamCollection& beams,
            const PtrList<contactKind>& kinds,
            const scalar noGap
        );


    // Member Functions

        //- The gap written where there is no contact
        scalar noGap() const
        {
            return noGap_;
        }

        //- Append the active contacts and the summary line of the step
        //- (called on every rank: the last builds the rows, the master
        //- writes them)
        void writeStep(const Time& runTime);

        //- Write postProcessing/lineForce/<time>/<beam>.dat (cases with
        //- a kind of line contact)
        void writeLineForces(const Time& runTime) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
