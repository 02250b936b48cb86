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
    Foam::beamCentrelines::straightLine

Description
    Straight reference centreline from a start point along a direction.

Usage
    \table
        Property     | Description                 | Required | Default
        type         | straightLine                | yes      |
        start        | start point (m)             | yes      |
        direction    | direction of the beam       | yes      |
                     | (normalised)                |          |
        length       | length L > 0 (m)            | yes      |
        orientation  | direction of the            | no       | least aligned
                     | cross-section axis d2       |          | global axis
    \endtable

    Example:
    \verbatim
    centreline
    {
        type        straightLine;
        start       (0 0 0);
        direction   (1 0 0);
        length      10;
        orientation (0 1 0);
    }
    \endverbatim

SourceFiles
    straightLine.C

\*---------------------------------------------------------------------------*/

#ifndef beamCentrelines_straightLine_H
#define beamCentrelines_straightLine_H

#include "beamCentreline.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace beamCentrelines
{

/*---------------------------------------------------------------------------*\
                        Class straightLine Declaration
\*---------------------------------------------------------------------------*/

class straightLine
:
    public beamCentreline
{
    // Private Data

        //- Start point
        vector start_;

        //- Unit tangent
        vector direction_;

        //- Length
        scalar length_;

        //- Constant reference triad
        tensor triad_;


public:

    //- Runtime type information
    TypeName("straightLine");


    // Constructors

        //- Construct from dictionary
        explicit straightLine(const dictionary& dict);


    //- Destructor
    virtual ~straightLine() = default;


    // Member Functions

        virtual scalar length() const
        {
            return length_;
        }

        virtual vector position(const scalar s) const
        {
            return start_ + s*direction_;
        }

        virtual tensor triad(const scalar) const
        {
            return triad_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace beamCentrelines
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
