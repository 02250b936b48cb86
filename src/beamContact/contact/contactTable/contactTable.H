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
    Foam::contactTable

Description
    The rows of one converged step of contacts.dat, built in a buffer with
    the numbers as the streams write them at 12 digits (tableText: one
    stream call per step instead of one per number, the contacts of the
    8 pi twist are 100 000 rows), and the step's line of contactSummary.dat: the active
    contacts of every kind, their smallest gap and largest normal force,
    the multiplier updates and the largest tangential (friction) force.

\*---------------------------------------------------------------------------*/

#ifndef contactTable_H
#define contactTable_H

#include "tableText.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class contactTable Declaration
\*---------------------------------------------------------------------------*/

class contactTable
:
    public tableText
{
public:

    // Public Data (the summary of the step)

        label nActive;
        scalar minGap;
        scalar maxForce;
        label updates;
        scalar maxTangential;


    // Constructors

        //- Construct with the smallest gap where there is no contact
        explicit contactTable(const scalar noGap)
        :
            nActive(0),
            minGap(noGap),
            maxForce(0),
            updates(0),
            maxTangential(0)
        {}


    // Member Functions

        //- Count an active contact of gap g, normal force f and
        //- tangential force ft
        void count(const scalar g, const scalar f, const vector& ft)
        {
            ++nActive;
            minGap = min(minGap, g);
            maxForce = max(maxForce, f);
            maxTangential = max(maxTangential, mag(ft));
        }

        //- The friction columns of a row: ' ftx fty ftz slip' and the
        //- end of the row
        void endRow(const vector& ft, const bool slip)
        {
            *this << ft << ' ' << label(slip) << '\n';
        }

        //- Send the summary and the rows so far to another rank (a
        //- Pstream: the rows built on one rank, written on another)
        void send(Ostream& os) const
        {
            os  << nActive << minGap << maxForce << updates << maxTangential;
            os.writeQuoted(s_, true);
        }

        //- Receive what send() sent, in place of the summary and rows
        void receive(Istream& is)
        {
            string rows;
            is  >> nActive >> minGap >> maxForce >> updates >> maxTangential
                >> rows;
            s_.swap(rows);
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
