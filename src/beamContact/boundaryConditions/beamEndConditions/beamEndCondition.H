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
    Foam::beamEndCondition

Description
    An end condition that differs from the others only in its facts: the
    name of its Function1 entry (none: empty), its field (role), what it
    holds and whether its load follows the end section. The facts are a
    class with the static member functions entry(), field(), holds() and
    follower(); beamEndConditions.H lists them, one class per type name,
    with a Usage table each.

    makeBeamEndCondition(Name) gives the instantiation for the facts
    beamEndConditions::Name its type name "Name", adds it to the run-time
    selection of fvPatchVectorField and registers its role with
    beamEndFvPatchVectorField (the valid types of the error messages).

SeeAlso
    Foam::beamEndFvPatchVectorField
    beamEndConditions.H

SourceFiles
    beamEndConditions.C

\*---------------------------------------------------------------------------*/

#ifndef beamEndCondition_H
#define beamEndCondition_H

#include "beamEndFvPatchVectorField.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class beamEndCondition Declaration
\*---------------------------------------------------------------------------*/

template<class Facts>
class beamEndCondition
:
    public beamEndFvPatchVectorField
{
public:

    //- Runtime type information (the name is set per instantiation)
    TypeName("beamEndCondition");


    // Constructors

        //- Construct from patch and internal field
        beamEndCondition
        (
            const fvPatch& p,
            const DimensionedField<vector, volMesh>& iF
        )
        :
            beamEndFvPatchVectorField(p, iF)
        {}

        //- Construct from patch, internal field and dictionary
        beamEndCondition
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
                Facts::entry(),
                Facts::field()
            )
        {}

        //- Construct by mapping onto a new patch
        beamEndCondition
        (
            const beamEndCondition& ptf,
            const fvPatch& p,
            const DimensionedField<vector, volMesh>& iF,
            const fvPatchFieldMapper& mapper
        )
        :
            beamEndFvPatchVectorField(ptf, p, iF, mapper)
        {}

        //- Copy construct
        beamEndCondition(const beamEndCondition& ptf)
        :
            beamEndFvPatchVectorField(ptf)
        {}

        //- Copy construct setting internal field reference
        beamEndCondition
        (
            const beamEndCondition& ptf,
            const DimensionedField<vector, volMesh>& iF
        )
        :
            beamEndFvPatchVectorField(ptf, iF)
        {}

        //- Construct and return a clone
        virtual tmp<fvPatchVectorField> clone() const
        {
            return tmp<fvPatchVectorField>(new beamEndCondition(*this));
        }

        //- Construct and return a clone setting internal field reference
        virtual tmp<fvPatchVectorField> clone
        (
            const DimensionedField<vector, volMesh>& iF
        ) const
        {
            return tmp<fvPatchVectorField>(new beamEndCondition(*this, iF));
        }


    // Member Functions

        //- What the condition holds
        virtual hold holds() const
        {
            return Facts::holds();
        }

        //- Is the load a follower load?
        virtual bool follower() const
        {
            return Facts::follower();
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

//- Type name, run-time selection and role of the condition Name (in
//- namespace Foam)
#define makeBeamEndCondition(Name)                                            \
                                                                              \
    defineTemplateTypeNameAndDebugWithName                                    \
    (                                                                         \
        beamEndCondition<beamEndConditions::Name>,                            \
        #Name,                                                                \
        0                                                                     \
    );                                                                        \
    addToPatchFieldRunTimeSelection                                           \
    (                                                                         \
        fvPatchVectorField,                                                   \
        Name##FvPatchVectorField                                              \
    );                                                                        \
    static const beamEndFvPatchVectorField::addCondition                      \
        add##Name##Condition_(#Name, beamEndConditions::Name::field())


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
