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
    Foam::beamEndFvPatchVectorField

Description
    Abstract base of the end conditions of a beam, given per end patch
    (\c <beam>_start, \c <beam>_end) in 0/W (translational condition) and
    0/Theta (rotational condition).

    A condition holds all, some or none of the components of its field at
    the end face: it prescribes the kinematic value (displacement, or
    rotation vector of the total rotation), holds some components and
    leaves the load-free rest (roller, fixedTwist), or prescribes the load
    (force, moment). Values and loads are Function1s of time. The patch
    value is the end-face displacement or rotation vector, written for
    output.

    The conditions register themselves with their field (role) when the
    library is loaded; the valid types of the error messages are that
    registry (beamEndCondition.H: fixedDisplacement, deadForce,
    followerForce, fixedRotation, fixedTwist, deadMoment, free; roller).
    The lateral \c surface patch takes \c free in both fields (any other
    type there is an error); its values are the cell values and are not
    written.

Usage
    Entries common to all end conditions (each type adds its own entries,
    see beamEndCondition.H and rollerFvPatchVectorField.H):
    \table
        Property     | Description                          | Required | Default
        type         | condition type (above)               | yes      |
        value        | end value of the last written state  | no       | cell
                     | (written by the solver; read back on |          | value
                     | restart)                             |          |
        patchType    | OpenFOAM's patch-type override       | no       |
        <entry>Coeffs| coefficients of a Function1 given in | no       |
                     | the dictionary form                  |          |
    \endtable

SourceFiles
    beamEndFvPatchVectorField.C

\*---------------------------------------------------------------------------*/

#ifndef beamEndFvPatchVectorField_H
#define beamEndFvPatchVectorField_H

#include "fvPatchFields.H"
#include "Function1.H"
#include "HashTable.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                  Class beamEndFvPatchVectorField Declaration
\*---------------------------------------------------------------------------*/

class beamEndFvPatchVectorField
:
    public fvPatchVectorField
{
public:

    //- Which field a condition belongs to
    enum class role { translation, rotation, any };

    //- What a condition holds of its field at the end face
    enum class hold
    {
        none,               //!< nothing: the load is prescribed
        all,                //!< every component: the value is prescribed
        allButDirection,    //!< every displacement component except the
                            //!< one along freeDirection() (zero force)
        twist               //!< the twist only (zero bending moment)
    };

    //- Registers an end condition type with its role (one static object
    //- per type, made by makeBeamEndCondition)
    class addCondition
    {
    public:

        addCondition(const word& typeName, const role r);
    };


private:

    // Private Data

        //- Name of the Function1 entry (empty: none)
        word entryName_;

        //- Prescribed value or load as a function of time
        autoPtr<Function1<vector>> function_;

        //- The function's entry as last formatted in ASCII, and the
        //- precision and indentation it was formatted with (functionText)
        mutable std::string functionText_;
        mutable label functionTextPrecision_;
        mutable label functionTextIndent_;


    // Private Member Functions

        //- The registered condition types and their roles
        static HashTable<role>& conditions();

        //- The function's entry as os writes it in ASCII: formatted once
        //- and kept, again only where os has another precision or
        //- indentation (the function does not change during a run, and a
        //- table of many rows, as the nets' paths, costs more to format
        //- than the rest of the patch; it is written at every write time
        //- for every patch on every rank)
        const std::string& functionText(const Ostream& os) const;

        //- Check the dictionary keywords and the field of this condition
        void checkInput
        (
            const dictionary& dict,
            const role r,
            const wordList& keywords
        ) const;


public:

    //- Runtime type information
    TypeName("beamEnd");


    // Static Member Functions

        //- Valid condition types for the field W (translation) or Theta
        //- (sorted)
        static wordList validTypes(const word& fieldName);

        //- Check the boundaryField of a field file before it is read:
        //- every entry names an existing patch (once) and a valid condition
        //- type
        static void checkFieldFile(const IOobject& io, const fvMesh& mesh);


    // Constructors

        //- Construct from patch and internal field
        beamEndFvPatchVectorField
        (
            const fvPatch&,
            const DimensionedField<vector, volMesh>&
        );

        //- Construct from patch, internal field, dictionary, the name of
        //- the Function1 entry (may be empty), the role and the keywords
        //- the derived type reads itself
        beamEndFvPatchVectorField
        (
            const fvPatch&,
            const DimensionedField<vector, volMesh>&,
            const dictionary&,
            const word& entryName,
            const role r,
            const wordList& keywords = wordList()
        );

        //- Construct by mapping onto a new patch
        beamEndFvPatchVectorField
        (
            const beamEndFvPatchVectorField&,
            const fvPatch&,
            const DimensionedField<vector, volMesh>&,
            const fvPatchFieldMapper&
        );

        //- Copy construct
        beamEndFvPatchVectorField(const beamEndFvPatchVectorField&);

        //- Copy construct setting internal field reference
        beamEndFvPatchVectorField
        (
            const beamEndFvPatchVectorField&,
            const DimensionedField<vector, volMesh>&
        );


    // Member Functions

        //- What the condition holds
        virtual hold holds() const = 0;

        //- Is the load a follower load (rotates with the end face)?
        virtual bool follower() const
        {
            return false;
        }

        //- The unit direction left free by hold::allButDirection (zero
        //- for the other conditions)
        virtual vector freeDirection() const
        {
            return Zero;
        }

        //- The held components as a projector: identity (all), I - d d
        //- (allButDirection), a a for the twist about the unit axis a, or
        //- zero (none)
        tensor held(const vector& axis) const;

        //- Prescribed value or load at time t (zero without a function)
        vector function(const scalar t) const;

        //- Write
        virtual void write(Ostream&) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
