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

Namespace
    Foam::dictionaryChecks

Description
    Strict dictionary reading: unknown (e.g. misspelt) keywords are errors,
    and positive quantities are checked, each with a FatalIOError that names
    the dictionary file, the keyword and the valid choices.

SourceFiles
    dictionaryChecks.C

\*---------------------------------------------------------------------------*/

#ifndef dictionaryChecks_H
#define dictionaryChecks_H

#include "dictionary.H"
#include "Function1.H"
#include "IOobject.H"
#include "wordList.H"
#include "vector.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace dictionaryChecks
{

//- FatalIOError for any keyword of dict that is not in valid;
//- returns dict, so that it can be checked before anything is read
const dictionary& checkKeywords
(
    const dictionary& dict,
    const wordList& valid
);

//- The sub-dictionary key of dict; FatalIOError if it is missing or is
//- not a dictionary
const dictionary& subDict(const dictionary& dict, const word& key);

//- Read a scalar that must be > 0
scalar getPositive(const dictionary& dict, const word& key);

//- Read an optional scalar that must be > 0
scalar getPositiveOrDefault
(
    const dictionary& dict,
    const word& key,
    const scalar deflt
);

//- Read a label that must be > 0 (and at most maxValue)
label getPositiveLabel
(
    const dictionary& dict,
    const word& key,
    const label maxValue = labelMax
);

//- Read a vector that must be non-zero; returned normalised
vector getDirection(const dictionary& dict, const word& key);

//- Read a vector that must be a unit vector (|v| = 1 within 1e-6);
//- returned normalised to round-off
vector getUnitVector(const dictionary& dict, const word& key);

//- Read an optional word that must be one of valid
word getChoiceOrDefault
(
    const dictionary& dict,
    const word& key,
    const word& deflt,
    const wordList& valid
);

//- The Function1<vector> entry key of dict; an inline table (key table
//- ((t0 v0) (t1 v1) ..)) must be non-empty with strictly increasing times,
//- else a FatalIOError naming the file and the keyword (OpenFOAM's own
//- check names neither)
autoPtr<Function1<vector>> newFunction1
(
    const dictionary& dict,
    const word& key
);

//- Read the rest of is into dict; a keyword given twice in one dictionary
//- is a FatalIOError (OpenFOAM would merge or overwrite the two silently)
void readStrict(Istream& is, dictionary& dict);

//- FatalIOError for a keyword given twice in one dictionary of the file
//- of io, an object of type typeName (OpenFOAM would merge or overwrite
//- the two silently: a beam or a patch given twice would be one)
void checkDuplicates(const IOobject& io, const word& typeName);

} // End namespace dictionaryChecks
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
