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
    Foam::followerForceFvPatchVectorField

Description
    Follower force on a beam end face (in 0/W): the force is given in the
    reference configuration and rotates with the end cross-section,
    n_end = Lambda_end Lambda0_end^T force.

Usage
    \table
        Property     | Description                        | Required | Default
        type         | followerForce                     | yes      |
        force        | force in the reference frame (N),  | yes      |
                     | Function1 of time                  |          |
    \endtable

    Example of the boundary condition specification:
    \verbatim
    tip
    {
        type            followerForce;
        force           table ((0 (0 0 0)) (1 (0 0 134e3)));
    }
    \endverbatim

SeeAlso
    Foam::beamEndFvPatchVectorField
    Foam::Function1Types

SourceFiles
    followerForceFvPatchVectorField.C

\*---------------------------------------------------------------------------*/

#ifndef followerForceFvPatchVectorField_H
#define followerForceFvPatchVectorField_H

#include "beamEndFvPatchVectorField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
        Class followerForceFvPatchVectorField Declaration
\*---------------------------------------------------------------------------*/

class followerForceFvPatchVectorField
:
    public beamEndFvPatchVectorField
{
public:

    //- Runtime type information
    TypeName("followerForce");


    // Constructors

        //- Construct from patch and internal field
        followerForceFvPatchVectorField
        (
            const fvPatch& p,
            const DimensionedField<vector, volMesh>& iF
        )
        :
            beamEndFvPatchVectorField(p, iF)
        {}

        //- Construct from patch, internal field and dictionary
        followerForceFvPatchVectorField
        (
            const fvPatch& p,
            const DimensionedField<vector, volMesh>& iF,
            const dictionary& dict
        )
        :
            beamEndFvPatchVectorField(p, iF, dict, "force", role::translation)
        {}

        //- Construct by mapping onto a new patch
        followerForceFvPatchVectorField
        (
            const followerForceFvPatchVectorField& ptf,
            const fvPatch& p,
            const DimensionedField<vector, volMesh>& iF,
            const fvPatchFieldMapper& mapper
        )
        :
            beamEndFvPatchVectorField(ptf, p, iF, mapper)
        {}

        //- Copy construct
        followerForceFvPatchVectorField
        (
            const followerForceFvPatchVectorField& ptf
        )
        :
            beamEndFvPatchVectorField(ptf)
        {}

        //- Copy construct setting internal field reference
        followerForceFvPatchVectorField
        (
            const followerForceFvPatchVectorField& ptf,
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
                new followerForceFvPatchVectorField(*this)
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
                new followerForceFvPatchVectorField(*this, iF)
            );
        }


    // Member Functions

        //- Does the condition prescribe the kinematic value?
        virtual bool fixesValue() const
        {
            return false;
        }

        //- The load rotates with the end cross-section
        virtual bool follower() const
        {
            return true;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
