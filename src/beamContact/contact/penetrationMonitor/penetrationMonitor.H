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
    Foam::penetrationMonitor

Description
    The penetrations of the converged steps of a run, of every kind of
    contact: a warning once per run and pair (two beams, or a beam and a
    surface) when its penetration first exceeds a fraction of the smaller
    radius, with the time, the depth and the factor by which the penalty
    would have to grow to stay below it; and the largest penetration of
    the run, printed at its end. A penetration of tens of per cent of the
    radius is a penalty in the wrong units or of the wrong order (point
    contact N/m, line and surface contact N/m^2).

Usage
    Entry of contact { ... } in constant/beamProperties:
    \table
        Property           | Description                  | Required | Default
        penetrationWarning | fraction of the smaller      | no       | 0.1
                           | radius from which a          |          |
                           | penetration is warned of (> 0) |        |
    \endtable

SourceFiles
    penetrationMonitor.C

\*---------------------------------------------------------------------------*/

#ifndef penetrationMonitor_H
#define penetrationMonitor_H

#include "dictionary.H"
#include "HashSet.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class penetrationMonitor Declaration
\*---------------------------------------------------------------------------*/

class penetrationMonitor
{
    // Private Data

        //- Warn from this fraction of the smaller radius
        scalar fraction_;

        //- The pairs warned of (their keys)
        labelHashSet warned_;

        //- The largest penetration of the run (m), its fraction of the
        //- smaller radius, where and when
        scalar largest_;
        scalar largestFraction_;
        string largestWhere_;
        scalar largestTime_;


    // Private Member Functions

        //- Warn of the penetration of a pair
        void warning
        (
            const scalar t,
            const string& pair,
            const string& where,
            const scalar depth,
            const scalar R
        ) const;


public:

    // Constructors

        //- Construct from the contact dictionary
        explicit penetrationMonitor(const dictionary& contactDict);


    // Member Functions

        //- A contact of the pair of key (unique over the kinds) at time
        //- t, with gap g (< 0 penetrating) and the smaller radius R;
        //- names(pair, where) gives the pair ("beams beam1 and beam2")
        //- and where it is ("cell 3 of beam1"), called only when needed
        template<class Names>
        void record
        (
            const scalar t,
            const label key,
            const scalar g,
            const scalar R,
            const Names& names
        )
        {
            const scalar depth = -g;
            const bool larger = depth > largest_;
            const bool warn = depth > fraction_*R && !warned_.found(key);
            if (depth > 0 && (larger || warn))
            {
                string pair, where;
                names(pair, where);
                if (larger)
                {
                    largest_ = depth;
                    largestFraction_ = depth/R;
                    largestWhere_ = pair + ", " + where;
                    largestTime_ = t;
                }
                if (warn)
                {
                    warned_.insert(key);
                    warning(t, pair, where, depth, R);
                }
            }
        }

        //- The largest penetration of the run so far (m; 0 if none)
        scalar largest() const
        {
            return largest_;
        }

        //- Print the largest penetration of the run
        void report() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
