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
    Foam::fixedDisplacementFvPatchVectorField

Description
    Prescribed displacement of a beam end face (in 0/W). With fixedRotation in
    0/Theta it clamps the end; alone it pins it.

Usage
    \table
        Property     | Description                        | Required | Default
        type         | fixedDisplacement                     | yes      |
        displacement | end displacement (m), Function1 of time | yes |
    \endtable

    Example of the boundary condition specification:
    \verbatim
    tip
    {
        type            fixedDisplacement;
        displacement    table ((0 (0 0 0)) (1 (0 -0.12 0)));
    }
    \endverbatim

SeeAlso
    Foam::beamEndFvPatchVectorField
    Foam::Function1Types

SourceFiles
    fixedDisplacementFvPatchVectorField.C

\*---------------------------------------------------------------------------*/

#ifndef fixedDisplacementFvPatchVectorField_H
#define fixedDisplacementFvPatchVectorField_H

#include "beamEndFvPatchVectorField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
      Class fixedDisplacementFvPatchVectorField Declaration
\*---------------------------------------------------------------------------*/

class fixedDisplacementFvPatchVectorField
:
    public beamEndFvPatchVectorField
{
public:

    //- Runtime type information
    TypeName("fixedDisplacement");


    // Constructors

        //- Construct from patch and internal field
        fixedDisplacementFvPatchVectorField
        (
            const fvPatch& p,
            const DimensionedField<vector, volMesh>& iF
        )
        :
            beamEndFvPatchVectorField(p, iF)
        {}

        //- Construct from patch, internal field and dictionary
        fixedDisplacementFvPatchVectorField
        (
            const fvPatch& p,
            const DimensionedField<vector, volMesh>& iF,
            const dictionary& dict
        )
        :
            beamEndFvPatchVectorField
            (
                p,
                iF,
                dict,
                "displacement",
                role::translation
            )
        {}

        //- Construct by mapping onto a new patch
        fixedDisplacementFvPatchVectorField
        (
            const fixedDisplacementFvPatchVectorField& ptf,
            const fvPatch& p,
            const DimensionedField<vector, volMesh>& iF,
            const fvPatchFieldMapper& mapper
        )
        :
            beamEndFvPatchVectorField(ptf, p, iF, mapper)
        {}

        //- Copy construct
        fixedDisplacementFvPatchVectorField
        (
            const fixedDisplacementFvPatchVectorField& ptf
        )
        :
            beamEndFvPatchVectorField(ptf)
        {}

        //- Copy construct setting internal field reference
        fixedDisplacementFvPatchVectorField
        (
            const fixedDisplacementFvPatchVectorField& ptf,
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
                new fixedDisplacementFvPatchVectorField(*this)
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
                new fixedDisplacementFvPatchVectorField(*this, iF)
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
