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
    Foam::fixedRotationFvPatchVectorField

Description
    Prescribed rotation of a beam end face (in 0/Theta): the rotation vector
    (rad) of the total rotation, Lambda_end = exp(rotation) Lambda0_end.

Usage
    \table
        Property     | Description                        | Required | Default
        type         | fixedRotation                     | yes      |
        rotation     | rotation vector (rad), Function1 of time | yes |
    \endtable

    Example of the boundary condition specification:
    \verbatim
    clamp
    {
        type            fixedRotation;
        rotation        constant (0 0 0);
    }
    \endverbatim

SeeAlso
    Foam::beamEndFvPatchVectorField
    Foam::Function1Types

SourceFiles
    fixedRotationFvPatchVectorField.C

\*---------------------------------------------------------------------------*/

#ifndef fixedRotationFvPatchVectorField_H
#define fixedRotationFvPatchVectorField_H

#include "beamEndFvPatchVectorField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
        Class fixedRotationFvPatchVectorField Declaration
\*---------------------------------------------------------------------------*/

class fixedRotationFvPatchVectorField
:
    public beamEndFvPatchVectorField
{
public:

    //- Runtime type information
    TypeName("fixedRotation");


    // Constructors

        //- Construct from patch and internal field
        fixedRotationFvPatchVectorField
        (
            const fvPatch& p,
            const DimensionedField<vector, volMesh>& iF
        )
        :
            beamEndFvPatchVectorField(p, iF)
        {}

        //- Construct from patch, internal field and dictionary
        fixedRotationFvPatchVectorField
        (
            const fvPatch& p,
            const DimensionedField<vector, volMesh>& iF,
            const dictionary& dict
        )
        :
            beamEndFvPatchVectorField(p, iF, dict, "rotation", role::rotation)
        {}

        //- Construct by mapping onto a new patch
        fixedRotationFvPatchVectorField
        (
            const fixedRotationFvPatchVectorField& ptf,
            const fvPatch& p,
            const DimensionedField<vector, volMesh>& iF,
            const fvPatchFieldMapper& mapper
        )
        :
            beamEndFvPatchVectorField(ptf, p, iF, mapper)
        {}

        //- Copy construct
        fixedRotationFvPatchVectorField
        (
            const fixedRotationFvPatchVectorField& ptf
        )
        :
            beamEndFvPatchVectorField(ptf)
        {}

        //- Copy construct setting internal field reference
        fixedRotationFvPatchVectorField
        (
            const fixedRotationFvPatchVectorField& ptf,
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
                new fixedRotationFvPatchVectorField(*this)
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
                new fixedRotationFvPatchVectorField(*this, iF)
            );
        }


    // Member Functions

        //- Does the condition prescribe the kinematic value?
        virtual bool fixesValue() const
        {
            return true;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
