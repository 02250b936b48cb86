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

#include "beamEndFvPatchVectorField.H"
#include "fvMesh.H"
#include "dictionaryChecks.H"
#include "volFields.H"
#include "IFstream.H"
#include "wallPolyPatch.H"
#include "OSspecific.H"
#include "OStringStream.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(beamEndFvPatchVectorField, 0);
}


// * * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * //

Foam::HashTable<Foam::beamEndFvPatchVectorField::role>&
Foam::beamEndFvPatchVectorField::conditions()
{
    // Constructed on first use: the types register during static
    // initialisation, in any order of the translation units
    static HashTable<role> table;
    return table;
}


Foam::wordList Foam::beamEndFvPatchVectorField::validTypes
(
    const word& fieldName
)
{
    const role own =
        (fieldName == "Theta") ? role::rotation : role::translation;
    wordList types;
    forAllConstIters(conditions(), iter)
    {
        if (iter.val() == own || iter.val() == role::any)
        {
            types.append(iter.key());
        }
    }
    Foam::sort(types);
    return types;
}


void Foam::beamEndFvPatchVectorField::checkFieldFile
(
    const IOobject& io,
    const fvMesh& mesh
)
{
    // Found as OpenFOAM finds it: the time directory may be named in
    // another timeFormat ("0" for the start time 0.000 of timeFormat fixed)
    const fileName path(io.localFilePath(volVectorField::typeName));
    if (path.empty())
    {
        FatalErrorInFunction
            << "Cannot find the field file " << io.objectPath() << nl
            << exit(FatalError);
    }

    // The header sets the stream format (ascii or binary); a patch given
    // twice is an error
    IFstream is(path);
    IOobject header(io);
    header.readHeader(is);
    dictionary fieldDict;
    dictionaryChecks::readStrict(is, fieldDict);
    const dictionary& bf = fieldDict.subDict("boundaryField");
    const wordList valid(validTypes(io.name()));
    const wordList patchNames(mesh.boundaryMesh().names());

    for (const entry& e : bf)
    {
        if (!e.isDict())
        {
            continue;
        }
        if (!e.keyword().isPattern() && !patchNames.found(e.keyword()))
        {
            FatalIOErrorInFunction(bf)
                << "Patch '" << e.keyword() << "' in boundaryField of "
                << bf.name() << " does not exist in the mesh" << nl
                << "Valid patches are " << patchNames << nl
                << exit(FatalIOError);
        }
        const word type(e.dict().get<word>("type"));
        const label patchi = mesh.boundaryMesh().findPatchID(e.keyword());
        if
        (
            patchi >= 0
         && isA<wallPolyPatch>(mesh.boundaryMesh()[patchi])
         && type != "free"
        )
        {
            FatalIOErrorInFunction(e.dict())
                << "Condition '" << type << "' for entry 'type' of the"
                << " lateral surface patch " << e.keyword() << " in "
                << e.dict().name() << ": end conditions act on the end"
                << " patches only" << nl
                << "Valid type for " << e.keyword() << ": free" << nl
                << exit(FatalIOError);
        }
        if (!valid.found(type))
        {
            FatalIOErrorInFunction(e.dict())
                << "Unknown condition '" << type << "' for entry 'type' of"
                << " patch " << e.keyword() << " in " << e.dict().name() << nl
                << "Valid types for " << io.name() << " are " << valid << nl
                << exit(FatalIOError);
        }
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::beamEndFvPatchVectorField::checkInput
(
    const dictionary& dict,
    const role r,
    const wordList& keywords
) const
{
    const word& fieldName = internalField().name();
    const bool ok =
        r == role::any
     || (r == role::rotation && fieldName == "Theta")
     || (r == role::translation && fieldName != "Theta");

    if (!ok)
    {
        FatalIOErrorInFunction(dict)
            << "Condition '" << dict.get<word>("type") << "' for entry 'type'"
            << " of patch " << patch().name() << " is not valid for field "
            << fieldName << nl
            << "Valid types for " << fieldName << " are "
            << validTypes(fieldName) << nl
            << exit(FatalIOError);
    }

    wordList valid({"type", "value", "patchType"});
    valid.append(keywords);
    if (!entryName_.empty())
    {
        valid.append(entryName_);
        valid.append(entryName_ + "Coeffs");
    }
    for (const entry& e : dict)
    {
        if (!valid.found(e.keyword()))
        {
            FatalIOErrorInFunction(dict)
                << "Unknown keyword '" << e.keyword() << "' for patch "
                << patch().name() << " in " << dict.name() << nl
                << "Valid keywords are " << valid << nl
                << exit(FatalIOError);
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::beamEndFvPatchVectorField::addCondition::addCondition
(
    const word& typeName,
    const role r
)
{
    conditions().set(typeName, r);
}


Foam::beamEndFvPatchVectorField::beamEndFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF
)
:
    fvPatchVectorField(p, iF),
    entryName_(),
    function_(),
    functionText_(),
    functionTextPrecision_(0),
    functionTextIndent_(0)
{}


Foam::beamEndFvPatchVectorField::beamEndFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const dictionary& dict,
    const word& entryName,
    const role r,
    const wordList& keywords
)
:
    fvPatchVectorField(p, iF, dict, false),
    entryName_(entryName),
    function_(),
    functionText_(),
    functionTextPrecision_(0),
    functionTextIndent_(0)
{
    checkInput(dict, r, keywords);

    if (!entryName_.empty())
    {
        function_ = dictionaryChecks::newFunction1(dict, entryName_);
    }

    if (dict.found("value"))
    {
        fvPatchVectorField::operator=(vectorField("value", dict, p.size()));
    }
    else
    {
        // The cell values (the internal field is read before the patches)
        fvPatchVectorField::operator=(patchInternalField());
    }
}


Foam::beamEndFvPatchVectorField::beamEndFvPatchVectorField
(
    const beamEndFvPatchVectorField& ptf,
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const fvPatchFieldMapper& mapper
)
:
    fvPatchVectorField(ptf, p, iF, mapper),
    entryName_(ptf.entryName_),
    function_(ptf.function_.clone()),
    functionText_(),
    functionTextPrecision_(0),
    functionTextIndent_(0)
{}


Foam::beamEndFvPatchVectorField::beamEndFvPatchVectorField
(
    const beamEndFvPatchVectorField& ptf
)
:
    fvPatchVectorField(ptf),
    entryName_(ptf.entryName_),
    function_(ptf.function_.clone()),
    functionText_(),
    functionTextPrecision_(0),
    functionTextIndent_(0)
{}


Foam::beamEndFvPatchVectorField::beamEndFvPatchVectorField
(
    const beamEndFvPatchVectorField& ptf,
    const DimensionedField<vector, volMesh>& iF
)
:
    fvPatchVectorField(ptf, iF),
    entryName_(ptf.entryName_),
    function_(ptf.function_.clone()),
    functionText_(),
    functionTextPrecision_(0),
    functionTextIndent_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tensor Foam::beamEndFvPatchVectorField::held(const vector& axis) const
{
    switch (holds())
    {
        case hold::all:
            return tensor::I;
        case hold::allButDirection:
            return tensor::I - sqr(freeDirection());
        case hold::twist:
            return sqr(axis);
        case hold::none:
            break;
    }
    return Zero;
}


Foam::vector Foam::beamEndFvPatchVectorField::function(const scalar t) const
{
    return function_.valid() ? function_->value(t) : vector(Zero);
}


const std::string& Foam::beamEndFvPatchVectorField::functionText
(
    const Ostream& os
) const
{
    if
    (
        functionText_.empty()
     || functionTextPrecision_ != label(os.precision())
     || functionTextIndent_ != label(os.indentLevel())
    )
    {
        OStringStream text(IOstream::ASCII);
        text.precision(os.precision());
        text.indentLevel() = os.indentLevel();
        function_->writeData(text);
        functionText_ = text.str();
        functionTextPrecision_ = os.precision();
        functionTextIndent_ = os.indentLevel();
    }
    return functionText_;
}


void Foam::beamEndFvPatchVectorField::write(Ostream& os) const
{
    fvPatchVectorField::write(os);
    if (function_.valid() && os.format() == IOstream::ASCII)
    {
        os.writeQuoted(functionText(os), false);
    }
    else if (function_.valid())
    {
        function_->writeData(os);
    }

    // On the lateral surface (a wall) the values are the cell values and
    // are not written; they are rebuilt from the cells when read
    if (!isA<wallPolyPatch>(patch().patch()))
    {
        writeEntry("value", os);
    }
}


// ************************************************************************* //
