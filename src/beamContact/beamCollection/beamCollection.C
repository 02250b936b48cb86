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

#include "beamCollection.H"
#include "dictionaryChecks.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::beamCollection::beamCollection(const dictionary& dict)
:
    PtrList<beam>(),
    nSides_
    (
        dictionaryChecks::checkKeywords
        (
            dict,
            {"beams", "crossSectionPoints", "contact"}
        ).getOrDefault<label>("crossSectionPoints", 16)
    ),
    nCells_(0),
    local_(),
    offset_(0),
    nLocalCells_(0),
    ownRows_(),
    assembles_(),
    assemblesAll_(),
    rowsOfBeams_(true),
    rowsVersion_(0)
{
    if (nSides_ < 3 || nSides_ > 1000)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'crossSectionPoints' in dictionary " << dict.name()
            << " must be at least 3 and at most 1000, found " << nSides_
            << nl << exit(FatalIOError);
    }

    const dictionary& beamsDict = dictionaryChecks::subDict(dict, "beams");

    // Every entry is a beam, except '_' variables
    DynamicList<word> names;
    for (const entry& e : beamsDict)
    {
        const keyType& key = e.keyword();
        if (key[0] == '_')
        {
            continue;
        }
        bool valid = !key.isPattern() && !key.empty();
        for (const char c : key)
        {
            valid = valid && word::valid(c);
        }
        if (!valid)
        {
            FatalIOErrorInFunction(beamsDict)
                << "Beam name \"" << key.c_str() << "\" in dictionary "
                << beamsDict.name() << " is not a valid OpenFOAM word (no"
                << " spaces, quotes, braces or regular expressions): its"
                << " patches and cellZone are named after it" << nl
                << exit(FatalIOError);
        }
        names.append(word(key));
    }
    if (names.empty())
    {
        FatalIOErrorInFunction(beamsDict)
            << "No beams in dictionary " << beamsDict.name() << nl
            << exit(FatalIOError);
    }

    setSize(names.size());
    local_.setSize(names.size(), true);
    forAll(names, bi)
    {
        set
        (
            bi,
            new beam
            (
                names[bi],
                dictionaryChecks::subDict(beamsDict, names[bi]),
                nCells_
            )
        );
        nCells_ += operator[](bi).nCells();

        // The tube mesh within memory: about 1e8 points
        if (scalar(nCells_ + size())*nSides_ > 1e8)
        {
            FatalIOErrorInFunction(dict)
                << "The beams of " << dict.name() << " up to "
                << names[bi] << " have " << nCells_ << " cells: with"
                << " crossSectionPoints " << nSides_ << " their mesh would"
                << " have more than 1e8 points. Reduce 'nCells' or"
                << " 'crossSectionPoints'" << nl << exit(FatalIOError);
        }
    }
    nLocalCells_ = nCells_;
    setRowsOfBeams();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::beamCollection::names() const
{
    wordList n(size());
    forAll(*this, bi)
    {
        n[bi] = operator[](bi).name();
    }
    return n;
}


Foam::label Foam::beamCollection::pointStart(const label bi) const
{
    label start = 0;
    for (label i = 0; i < bi; ++i)
    {
        start += (operator[](i).nCells() + 1)*nSides_;
    }
    return start;
}


Foam::tmp<Foam::pointField> Foam::beamCollection::points() const
{
    label nPoints = 0;
    forAll(*this, bi)
    {
        nPoints += (operator[](bi).nCells() + 1)*nSides_;
    }

    tmp<pointField> tpts(new pointField(nPoints, Zero));
    pointField& pts = tpts.ref();

    // The sections' polygon: cos and sin of its angles, once
    List<FixedList<scalar, 2>> polygon(nSides_);
    forAll(polygon, k)
    {
        const scalar phi = constant::mathematical::twoPi*k/nSides_;
        polygon[k] = FixedList<scalar, 2>({::cos(phi), ::sin(phi)});
    }

    // (a parallel run: of this rank's beams, the others' left zero; each
    // beam's first point kept, pointStart being a sum over the beams)
    vectorField centres;
    tensorField triads;
    label start = 0;
    forAll(*this, bi)
    {
        const beam& b = operator[](bi);
        const label first = start;
        start += (b.nCells() + 1)*nSides_;
        if (!local(bi))
        {
            continue;
        }
        const scalar R = b.section().radius();
        b.sections(centres, triads);

        forAll(centres, j)
        {
            const vector d2 = triads[j] & vector(0, 1, 0);
            const vector d3 = triads[j] & vector(0, 0, 1);
            for (label k = 0; k < nSides_; ++k)
            {
                pts[first + j*nSides_ + k] =
                    centres[j] + R*(polygon[k][0]*d2 + polygon[k][1]*d3);
            }
        }
    }

    return tpts;
}


// ************************************************************************* //
