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
    Foam::rollerFvPatchVectorField

Description
    Roller support of a beam end face (in 0/W): the end-face displacement
    is held at zero except along one fixed (spatial) unit direction d, along
    which the end is free and carries no force: w_end = s d with
    d . n_end = 0. The rotation is given in 0/Theta as for any end (free for
    a plain roller, fixedTwist to hold the twist too).

Usage
    \table
        Property     | Description                          | Required | Default
        type         | roller                               | yes      |
        direction    | the free direction d, a unit vector  | yes      |
                     | (|d| = 1 within 1e-6)                |          |
    \endtable

    Example of the boundary condition specification (a beam along x that
    may slide along its axis at this end):
    \verbatim
    beam_end
    {
        type            roller;
        direction       (1 0 0);
    }
    \endverbatim

SeeAlso
    Foam::beamEndFvPatchVectorField
    beamEndConditions.H

SourceFiles
    rollerFvPatchVectorField.C

\*---------------------------------------------------------------------------*/

#ifndef rollerFvPatchVectorField_H
#define rollerFvPatchVectorField_H

#include "beamEndFvPatchVectorField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                  Class rollerFvPatchVectorField Declaration
\*---------------------------------------------------------------------------*/

class rollerFvPatchVectorField
:
    public beamEndFvPatchVectorField
{
    // Private Data

        //- The free unit direction
        vector direction_;


public:

    //- Runtime type information
    TypeName("roller");


    // Constructors

        //- Construct from patch and internal field
        rollerFvPatchVectorField
        (
            const fvPatch& p,
            const DimensionedField<vector, volMesh>& iF
        );

        //- Construct from patch, internal field and dictionary
        rollerFvPatchVectorField
        (
            const fvPatch& p,
            const DimensionedField<vector, volMesh>& iF,
            const dictionary& dict
        );

        //- Construct by mapping onto a new patch
        rollerFvPatchVectorField
        (
            const rollerFvPatchVectorField& ptf,
            const fvPatch& p,
            const DimensionedField<vector, volMesh>& iF,
            const fvPatchFieldMapper& mapper
        );

        //- Copy construct
        rollerFvPatchVectorField(const rollerFvPatchVectorField& ptf);

        //- Copy construct setting internal field reference
        rollerFvPatchVectorField
        (
            const rollerFvPatchVectorField& ptf,
            const DimensionedField<vector, volMesh>& iF
        );

        //- Construct and return a clone
        virtual tmp<fvPatchVectorField> clone() const
        {
            return tmp<fvPatchVectorField>
            (
                new rollerFvPatchVectorField(*this)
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
                new rollerFvPatchVectorField(*this, iF)
            );
        }


    // Member Functions

        //- Holds every displacement component but the free one
        virtual hold holds() const
        {
            return hold::allButDirection;
        }

        //- The free unit direction
        virtual vector freeDirection() const
        {
            return direction_;
        }

        //- Write
        virtual void write(Ostream&) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
