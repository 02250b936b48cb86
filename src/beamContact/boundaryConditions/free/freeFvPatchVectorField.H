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
    Foam::freeFvPatchVectorField

Description
    Free (unloaded) beam end in 0/W or 0/Theta; also the condition of the
    lateral surface patch.

Usage
    \table
        Property     | Description                        | Required | Default
        type         | free                     | yes      |

    \endtable

    Example of the boundary condition specification:
    \verbatim
    surface
    {
        type            free;
    }
    \endverbatim

SeeAlso
    Foam::beamEndFvPatchVectorField
    Foam::Function1Types

SourceFiles
    freeFvPatchVectorField.C

\*---------------------------------------------------------------------------*/

#ifndef freeFvPatchVectorField_H
#define freeFvPatchVectorField_H

#include "beamEndFvPatchVectorField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
            Class freeFvPatchVectorField Declaration
\*---------------------------------------------------------------------------*/

class freeFvPatchVectorField
:
    public beamEndFvPatchVectorField
{
public:

    //- Runtime type information
    TypeName("free");


    // Constructors

        //- Construct from patch and internal field
        freeFvPatchVectorField
        (
            const fvPatch& p,
            const DimensionedField<vector, volMesh>& iF
        )
        :
            beamEndFvPatchVectorField(p, iF)
        {}

        //- Construct from patch, internal field and dictionary
        freeFvPatchVectorField
        (
            const fvPatch& p,
            const DimensionedField<vector, volMesh>& iF,
            const dictionary& dict
        )
        :
            beamEndFvPatchVectorField(p, iF, dict, "", role::any)
        {}

        //- Construct by mapping onto a new patch
        freeFvPatchVectorField
        (
            const freeFvPatchVectorField& ptf,
            const fvPatch& p,
            const DimensionedField<vector, volMesh>& iF,
            const fvPatchFieldMapper& mapper
        )
        :
            beamEndFvPatchVectorField(ptf, p, iF, mapper)
        {}

        //- Copy construct
        freeFvPatchVectorField(const freeFvPatchVectorField& ptf)
        :
            beamEndFvPatchVectorField(ptf)
        {}

        //- Copy construct setting internal field reference
        freeFvPatchVectorField
        (
            const freeFvPatchVectorField& ptf,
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
                new freeFvPatchVectorField(*this)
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
                new freeFvPatchVectorField(*this, iF)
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
