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
    Foam::contactSettings

Description
    The contact dictionary of constant/beamProperties, read and checked:
    which beams may touch (and, in a single pass, which of a pair is
    slave), the search distance and frequency, and the contact kinds with
    their constraint laws and angles. With one kind: point contact from
    minAngle, line contact below maxAngle. With both: a tracked contact
    keeps its kind over the band between maxAngle and minAngle (the
    hysteresis band); a new one in the band is a point contact from the
    band's middle angle up, else a line contact.

    Self-contact (the beams in \c self): two parts of one beam touch with
    the same kinds and laws as two beams, as a pair (beam1 beam1). Its
    points s and u must lie farther apart along the beam than
    selfExclusion radii: a beam bent to the smallest radius of curvature
    it can take, its own radius R (a hairpin whose legs touch), brings
    two points within 2 R of each other (the distance of touching
    centrelines) only at an arc distance of pi R or more (half a circle
    of radius R), so every closer pair is a neighbour, not a contact;
    the default 4 R keeps a margin of about a quarter of that. With
    singlePass the part of lower arc length is slave.

Usage
    Optional sub-dictionary \c contact of constant/beamProperties:
    \table
        Property       | Description                     | Required | Default
        pairs          | all, none, or a list of pairs   | yes      |
                       | of different beams              |          |
                       | ((beam1 beam2) (beam1 beam3))   |          |
        self           | the beams that may touch        | no       | none
                       | themselves: all, or a list      |          |
                       | (beam1 beam3) (self-contact)    |          |
        selfExclusion  | self-contact: points closer     | no       | 4
                       | along the beam than this times  |          |
                       | its radius are no contact; > pi |          |
        searchDistance | margin added to the radii in    | no       | largest
                       | the search (> 0), m             |          | radius
        search         | everyStep or everyIteration     | no       | everyStep
        pointToPoint   | point contact (below)           | one of   |
        lineToLine     | line contact (\c lineToLine     | the two  |
                       | below)                          | (with pairs) |
        penetrationWarning | fraction of the smaller radius | no  | 0.1
                       | from which a penetration is     |          |
                       | warned of, once per pair        |          |
                       | (penetrationMonitor.H); a       |          |
                       | dynamic run stops at a new beam |          |
                       | contact found deeper than it    |          |
        allowInitialOverlap | accept contacts that overlap | no     | no
                       | at the start by more than the   |          |
                       | law's gapTolerance or 1 % of    |          |
                       | the smaller radius (else an     |          |
                       | error): a prestressed assembly  |          |
        surfaces       | rigid surfaces, one             | no       |
                       | sub-dictionary each             |          |
                       | (rigidSurface.H)                |          |
    \endtable
    \c pointToPoint:
    \table
        Property       | Description                     | Required | Default
        minAngle       | smallest crossing angle,        | no       | 20
                       | degrees, in (0, 90]             |          |
        law            | linearPenalty, quadraticPenalty | yes      |
                       | or augmentedLagrangian          |          |
        penalty        | p_n (> 0), N/m                  | yes      |
        regularisation | quadraticPenalty: g-bar (> 0), m | quadraticPenalty |
        gapTolerance   | augmentedLagrangian: g_lim      | augmentedLagrangian |
                       | (> 0), m                        |          |
        update         | augmentedLagrangian: nested or  | no       | nested
                       | insideNewton                    |          |
        maxUpdates     | augmentedLagrangian: updates    | no       | 50
                       | per step (> 0)                  |          |
        friction       | Coulomb friction (coulomb.H):   | no       | none
                       | law, mu, penalty eps_T (N/m)    |          |
    \endtable
    \c lineToLine (the same laws; penalty in N/m^2, force per length):
    \table
        Property       | Description                     | Required | Default
        maxAngle       | largest angle of a line contact, | no      | 10
                       | degrees, in (0, 90); at most    |          |
                       | minAngle with pointToPoint      |          |
        law, penalty, ... | as for pointToPoint          | yes      |
        passes         | twoHalfPass or singlePass (the  | no       | two-
                       | first beam of a pair is slave)  |          | HalfPass
        friction       | as for pointToPoint, eps_T in   | no       | none
                       | N/m^2 (per unit length)         |          |
    \endtable
    Self-contact takes the laws and friction of the kinds.
    Example:
    \verbatim
    contact
    {
        pairs           all;
        searchDistance  2e-3;
        search          everyStep;
        pointToPoint
        {
            minAngle    20;
            law         linearPenalty;
            penalty     1e8;
        }
    }
    \endverbatim
    Self-contact only (a hairpin pressing its legs together):
    \verbatim
    contact
    {
        pairs           none;
        self            (beam1);
        selfExclusion   4;
        lineToLine
        {
            law         linearPenalty;
            penalty     1e5;
        }
    }
    \endverbatim
    A beam paired in \c pairs or listed in \c self needs at least
    contactKind::minCells (13) cells, else the start is a FatalIOError from
    its entry in constant/beamProperties: with fewer the contact force is
    off by more than 5 % of the converged one (perpendicular beams: +76 %
    at 5 cells, +11 % at 9, +6.7 % at 11, +4.8 % at 13; 1 cell cannot bend,
    2 and 4 cells meet the contact by turning their cells; README, Contact).

SourceFiles
    contactSettings.C

\*---------------------------------------------------------------------------*/

#ifndef contactSettings_H
#define contactSettings_H

#include "beamCollection.H"
#include "beamContactLaw.H"
#include "frictionLaw.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class contactSettings Declaration
\*---------------------------------------------------------------------------*/

class contactSettings
{
    // Private Data

        //- Number of beams
        label nBeams_;

        //- May beams i and j touch? (nBeams x nBeams)
        boolList allowed_;

        //- Single pass: is beam i the slave of the pair (i, j)?
        boolList slave_;

        //- Self-contact: the exclusion length in radii
        scalar selfExclusion_;

        scalar searchDistance_;

        //- The penetrationWarning fraction of the smaller radius
        scalar penetrationWarning_;

        bool everyIteration_;

        //- Constraint laws of point and line contact (either may be
        //- absent)
        autoPtr<beamContactLaw> pointLaw_;
        autoPtr<beamContactLaw> lineLaw_;

        //- Their friction laws (none: frictionless)
        autoPtr<frictionLaw> pointFriction_;
        autoPtr<frictionLaw> lineFriction_;

        //- sin of the angles: new and tracked point and line contacts
        scalar sinPointNew_, sinLineNew_;
        scalar sinPointKeep_, sinLineKeep_;

        //- Line contact: each beam slave in turn (else the slave of a pair
        //- is slave_ and the master cells take the reaction)
        bool twoHalfPass_;

        //- May any beams touch each other or themselves?
        bool beamPairs_;


    // Private Member Functions

        //- Read pairs into allowed_ and slave_; true for 'pairs none'
        bool readPairs(const dictionary& dict, const beamCollection& beams);

        //- Read self and selfExclusion (allowed_ of (i, i))
        void readSelf
        (
            const dictionary& dict,
            const beamCollection& beams,
            const bool noPairs
        );

        //- Read the pointToPoint and lineToLine sub-dictionaries
        void readKinds(const dictionary& dict);


public:

    // Constructors

        //- Construct from the contact dictionary
        contactSettings(const dictionary& dict, const beamCollection& beams);


    // Member Functions

        //- May beams a and b touch?
        bool allowed(const label a, const label b) const
        {
            return allowed_[a*nBeams_ + b];
        }

        //- Single pass: is beam a the slave of the pair (a, b)?
        bool slave(const label a, const label b) const
        {
            return slave_[a*nBeams_ + b];
        }

        //- Does beam a pair with any other beam?
        bool paired(const label a) const;

        //- May any beams touch each other or themselves (else only
        //- surfaces)?
        bool beamPairs() const
        {
            return beamPairs_;
        }

        //- May beam a touch itself?
        bool self(const label a) const
        {
            return allowed_[a*nBeams_ + a];
        }

        //- Does beam a take part in the search (paired or self)?
        bool searched(const label a) const
        {
            return self(a) || paired(a);
        }

        //- Self-contact: the exclusion length in radii
        scalar selfExclusion() const
        {
            return selfExclusion_;
        }

        scalar searchDistance() const
        {
            return searchDistance_;
        }

        //- The fraction of the smaller radius from which a penetration is
        //- warned of (and a new contact of a dynamic run is an error)
        scalar penetrationWarning() const
        {
            return penetrationWarning_;
        }

        //- Is the active set updated at every iteration?
        bool everyIteration() const
        {
            return everyIteration_;
        }

        //- Is there point (line) contact?
        bool point() const
        {
            return pointLaw_.valid();
        }

        bool line() const
        {
            return lineLaw_.valid();
        }

        //- The law of line or point contacts
        const beamContactLaw& law(const bool line) const
        {
            return line ? lineLaw_() : pointLaw_();
        }

        //- The friction law of line or point contacts, or nullptr
        const frictionLaw* friction(const bool line) const
        {
            return line ? lineFriction_.get() : pointFriction_.get();
        }

        //- sin of the smallest angle of a new point contact, and of the
        //- angle a new line contact is below
        scalar sinPointNew() const
        {
            return sinPointNew_;
        }

        scalar sinLineNew() const
        {
            return sinLineNew_;
        }

        //- The same for tracked contacts (the hysteresis band)
        scalar sinPointKeep() const
        {
            return sinPointKeep_;
        }

        scalar sinLineKeep() const
        {
            return sinLineKeep_;
        }

        //- Line contact: each beam slave in turn?
        bool twoHalfPass() const
        {
            return twoHalfPass_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
