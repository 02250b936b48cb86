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
    Foam::beamCentrelines::circularArc

Description
    Circular-arc reference centreline

        r0(phi) = centre + radius*(cos(phi) e1 + sin(phi) e2),  e2 = n ^ e1

    from startAngle to endAngle (degrees, either sense). By default the
    cross-section axis d3 is the plane normal in the sense of the sweep
    (n, or -n when endAngle < startAngle; in-plane bending is about d3) and
    d2 = d3 ^ t; sectionAngle turns both about the tangent t.

Usage
    \table
        Property       | Description                        | Required | Default
        type           | circularArc                        | yes      |
        centre         | centre of the circle (m)           | yes      |
        radius         | radius > 0 (m)                     | yes      |
        normal         | normal n of the plane of the arc   | yes      |
        referenceDirection | in-plane direction e1 of angle 0 | yes    |
        startAngle     | angle of the start point (deg)     | yes      |
        endAngle       | angle of the end point (deg)       | yes      |
        sectionAngle   | rotation of d2, d3 about t (deg)   | no       | 0
    \endtable

    Example (quarter circle in the x-y plane from (R 0 0) to (0 R 0)):
    \verbatim
    centreline
    {
        type                circularArc;
        centre              (0 0 0);
        radius              100;
        normal              (0 0 1);
        referenceDirection  (1 0 0);
        startAngle          0;
        endAngle            90;
    }
    \endverbatim

SourceFiles
    circularArc.C

\*---------------------------------------------------------------------------*/

#ifndef beamCentrelines_circularArc_H
#define beamCentrelines_circularArc_H

#include "beamCentreline.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace beamCentrelines
{

/*---------------------------------------------------------------------------*\
                        Class circularArc Declaration
\*---------------------------------------------------------------------------*/

class circularArc
:
    public beamCentreline
{
    // Private Data

        vector centre_;
        scalar radius_;

        //- Plane normal and in-plane axes
        vector n_, e1_, e2_;

        //- Start angle and signed sweep (rad)
        scalar phi0_;
        scalar sweep_;

        //- Rotation of the cross-section axes about the tangent (rad)
        scalar sectionAngle_;


    // Private Member Functions

        scalar angle(const scalar s) const
        {
            return phi0_ + sweep_*s/length();
        }


public:

    //- Runtime type information
    TypeName("circularArc");


    // Constructors

        //- Construct from dictionary
        explicit circularArc(const dictionary& dict);


    //- Destructor
    virtual ~circularArc() = default;


    // Member Functions

        virtual scalar length() const
        {
            return radius_*mag(sweep_);
        }

        virtual vector position(const scalar s) const;

        virtual tensor triad(const scalar s) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace beamCentrelines
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
