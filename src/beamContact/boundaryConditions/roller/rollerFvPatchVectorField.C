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
\*---------------------------------------------------------------------------*/

#include "rollerFvPatchVectorField.H"
#include "dictionaryChecks.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    makePatchTypeField(fvPatchVectorField, rollerFvPatchVectorField);

    static const beamEndFvPatchVectorField::addCondition addRollerCondition_
    (
        rollerFvPatchVectorField::typeName,
        beamEndFvPatchVectorField::role::translation
    );
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::rollerFvPatchVectorField::rollerFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF
)
:
    beamEndFvPatchVectorField(p, iF),
    direction_(Zero)
{}


Foam::rollerFvPatchVectorField::rollerFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const dictionary& dict
)
:
    beamEndFvPatchVectorField(p, iF, dict, word(), role::translation,
        wordList({"direction"})),
    direction_(dictionaryChecks::getUnitVector(dict, "direction"))
{}


Foam::rollerFvPatchVectorField::rollerFvPatchVectorField
(
    const rollerFvPatchVectorField& ptf,
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const fvPatchFieldMapper& mapper
)
:
    beamEndFvPatchVectorField(ptf, p, iF, mapper),
    direction_(ptf.direction_)
{}


Foam::rollerFvPatchVectorField::rollerFvPatchVectorField
(
    const rollerFvPatchVectorField& ptf
)
:
    beamEndFvPatchVectorField(ptf),
    direction_(ptf.direction_)
{}


Foam::rollerFvPatchVectorField::rollerFvPatchVectorField
(
    const rollerFvPatchVectorField& ptf,
    const DimensionedField<vector, volMesh>& iF
)
:
    beamEndFvPatchVectorField(ptf, iF),
    direction_(ptf.direction_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::rollerFvPatchVectorField::write(Ostream& os) const
{
    beamEndFvPatchVectorField::write(os);
    os.writeEntry("direction", direction_);
}


// ************************************************************************* //
