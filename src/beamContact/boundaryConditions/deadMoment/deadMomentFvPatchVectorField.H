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
    Foam::deadMomentFvPatchVectorField

Description
    Dead (fixed axis) moment on a beam end face (in 0/Theta).

Usage
    \table
        Property     | Description                        | Required | Default
        type         | deadMoment                     | yes      |
        moment       | moment (N m), Function1 of time | yes      |
    \endtable

    Example of the boundary condition specification:
    \verbatim
    tip
    {
        type            deadMoment;
        moment          table ((0 (0 0 0)) (1 (0 0 62.83185307)));
    }
    \endverbatim

SeeAlso
    Foam::beamEndFvPatchVectorField
    Foam::Function1Types

SourceFiles
    deadMomentFvPatchVectorField.C

\*---------------------------------------------------------------------------*/

#ifndef deadMomentFvPatchVectorField_H
#define deadMomentFvPatchVectorField_H

#include "beamEndFvPatchVectorField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
         Class deadMomentFvPatchVectorField Declaration
\*---------------------------------------------------------------------------*/

class deadMomentFvPatchVectorField
:
    public beamEndFvPatchVectorField
{
public:

    //- Runtime type information
    TypeName("deadMoment");


    // Constructors

        //- Construct from patch and internal field
        deadMomentFvPatchVectorField
        (
            const fvPatch& p,
            const DimensionedField<vector, volMesh>& iF
        )
        :
            beamEndFvPatchVectorField(p, iF)
        {}

        //- Construct from patch, internal field and dictionary
        deadMomentFvPatchVectorField
        (
            const fvPatch& p,
            const DimensionedField<vector, volMesh>& iF,
            const dictionary& dict
        )
        :
            beamEndFvPatchVectorField(p, iF, dict, "moment", role::rotation)
        {}

        //- Construct by mapping onto a new patch
        deadMomentFvPatchVectorField
        (
            const deadMomentFvPatchVectorField& ptf,
            const fvPatch& p,
            const DimensionedField<vector, volMesh>& iF,
            const fvPatchFieldMapper& mapper
        )
        :
            beamEndFvPatchVectorField(ptf, p, iF, mapper)
        {}

        //- Copy construct
        deadMomentFvPatchVectorField(const deadMomentFvPatchVectorField& ptf)
        :
            beamEndFvPatchVectorField(ptf)
        {}

        //- Copy construct setting internal field reference
        deadMomentFvPatchVectorField
        (
            const deadMomentFvPatchVectorField& ptf,
            const DimensionedField<vector, volMesh>& iF
        )
        :
            beamEndFvPatchVectorField(ptf, iF)
        {}

        //- Construct and return a clone
        virtual tmp<fvPatchVectorField> clone() const
        {
            return tmp<fvPatchVectorField>
            (
                new deadMomentFvPatchVectorField(*this)
            );
        }

        //- Construct and return a clone setting internal field reference
        virtual tmp<fvPatchVectorField> clone
        (
            const DimensionedField<vector, volMesh>& iF
        ) const
        {
            return tmp<fvPatchVectorField>
            (
                new deadMomentFvPatchVectorField(*this, iF)
            );
        }


    // Member Functions

        //- Does the condition prescribe the kinematic value?
        virtual bool fixesValue() const
        {
            return false;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
