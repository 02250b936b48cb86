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

#include "contactSettings.H"
#include "contactKind.H"
#include "dictionaryChecks.H"
#include "unitConversion.H"
#include "Pair.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

bool Foam::contactSettings::readPairs
(
    const dictionary& dict,
    const beamCollection& beams
)
{
    const label n = nBeams_;
    allowed_.setSize(n*n, false);
    slave_.setSize(n*n, false);

    if (!dict.found("pairs"))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'pairs' is missing in dictionary " << dict.name()
            << nl << "Valid forms: 'pairs all;', a list of beam pairs,"
            << " 'pairs ((beam1 beam2) (beam1 beam3));', or 'pairs none;'"
            << " (only surfaces)" << nl
            << exit(FatalIOError);
    }

    ITstream& is = dict.lookup("pairs");
    const token first(is);
    if (first.isWord() && first.wordToken() == "none")
    {
        return true;
    }
    if (first.isWord() && first.wordToken() == "all")
    {
        for (label i = 0; i < n; ++i)
        {
            for (label j = 0; j < n; ++j)
            {
                allowed_[i*n + j] = (i != j);
                slave_[i*n + j] = (i < j);
            }
        }
        return false;
    }
    if (!first.isPunctuation() || first.pToken() != token::BEGIN_LIST)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'pairs' in dictionary " << dict.name() << " must be"
            << " 'all', 'none' or a list of beam pairs ((beam1 beam2) ...),"
            << " found "
            << first.info() << nl << exit(FatalIOError);
    }
    is.putBack(first);
    const List<Pair<word>> pairs(is);

    const wordList names(beams.names());
    for (const Pair<word>& p : pairs)
    {
        label ij[2];
        for (label k = 0; k < 2; ++k)
        {
            ij[k] = names.find(p[k]);
            if (ij[k] < 0)
            {
                FatalIOErrorInFunction(dict)
                    << "Entry 'pairs' in dictionary " << dict.name()
                    << " names beam '" << p[k] << "', which does not exist"
                    << nl << "Valid beams are " << names << nl
                    << exit(FatalIOError);
            }
        }
        if (ij[0] == ij[1])
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'pairs' in dictionary " << dict.name()
                << " pairs beam '" << p[0] << "' with itself: a pair is two"
                << " different beams; contact of a beam with itself is"
                << " given by 'self (" << p[0] << ");' (or 'self all;')"
                << nl << exit(FatalIOError);
        }
        allowed_[ij[0]*n + ij[1]] = true;
        allowed_[ij[1]*n + ij[0]] = true;
        slave_[ij[0]*n + ij[1]] = true;
        slave_[ij[1]*n + ij[0]] = false;
    }
    return false;
}


void Foam::contactSettings::readSelf
(
    const dictionary& dict,
    const beamCollection& beams,
    const bool noPairs
)
{
    const label n = nBeams_;
    if (dict.found("self"))
    {
        ITstream& is = dict.lookup("self");
        const token first(is);
        const wordList names(beams.names());
        wordList self;
        if (first.isWord() && first.wordToken() == "all")
        {
            self = names;
        }
        else if (first.isPunctuation() && first.pToken() == token::BEGIN_LIST)
        {
            is.putBack(first);
            is >> self;
        }
        else
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'self' in dictionary " << dict.name() << " must be"
                << " 'all' or a list of beams (beam1 beam3), found "
                << first.info() << nl << exit(FatalIOError);
        }
        for (const word& w : self)
        {
            const label i = names.find(w);
            if (i < 0)
            {
                FatalIOErrorInFunction(dict)
                    << "Entry 'self' in dictionary " << dict.name()
                    << " names beam '" << w << "', which does not exist"
                    << nl << "Valid beams are " << names << nl
                    << exit(FatalIOError);
            }
            allowed_[i*n + i] = true;
        }
    }

    bool any = false;
    for (label i = 0; i < n; ++i)
    {
        any = any || allowed_[i*n + i];
    }
    if (noPairs && !any)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'pairs' is none in dictionary " << dict.name()
            << " and there are no 'surfaces' and no 'self': nothing can"
            << " touch. Give beam pairs ('pairs all;' or a list), surfaces,"
            << " or the beams that touch themselves ('self (beam1 ...);' or"
            << " 'self all;'), or remove 'contact'" << nl
            << exit(FatalIOError);
    }

    // Two points closer along the beam than pi R can be less than 2 R
    // apart in space (a beam bent to the radius of its own section) and
    // are no contact
    selfExclusion_ =
        dictionaryChecks::getPositiveOrDefault(dict, "selfExclusion", 4.0);
    if (!(selfExclusion_ > constant::mathematical::pi))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'selfExclusion' " << selfExclusion_ << " in dictionary "
            << dict.name() << " must be above pi (in beam radii): two"
            << " points of a beam bent to its own radius that are closer"
            << " along it than pi R would count as a contact" << nl
            << exit(FatalIOError);
    }
}


void Foam::contactSettings::readKinds(const dictionary& dict)
{
    const auto angle = [](const dictionary& d, const word& key,
        const scalar deflt, const bool ninety)
    {
        const scalar a = d.getOrDefault<scalar>(key, deflt);
        if (!(a > 0 && (ninety ? a <= 90 : a < 90)))
        {
            FatalIOErrorInFunction(d)
                << "Entry '" << key << "' " << a << " in dictionary "
                << d.name() << " must be in (0, " << (ninety ? "90]" : "90)")
                << " degrees" << nl << exit(FatalIOError);
        }
        return a;
    };

    scalar minAngle = 90, maxAngle = 0;
    if (dict.found("pointToPoint"))
    {
        const dictionary& d = dictionaryChecks::subDict(dict, "pointToPoint");
        pointFriction_ = frictionLaw::New(d);
        pointLaw_ = beamContactLaw::New(d, {"minAngle", "friction"});
        minAngle = angle(d, "minAngle", 20, true);
    }
    if (dict.found("lineToLine"))
    {
        const dictionary& d = dictionaryChecks::subDict(dict, "lineToLine");
        lineFriction_ = frictionLaw::New(d);
        lineLaw_ =
            beamContactLaw::New(d, {"maxAngle", "passes", "friction"});
        maxAngle = angle(d, "maxAngle", 10, false);
        twoHalfPass_ =
            dictionaryChecks::getChoiceOrDefault
            (
                d, "passes", "twoHalfPass", {"singlePass", "twoHalfPass"}
            ) == "twoHalfPass";
    }
    if (!pointLaw_.valid() && !lineLaw_.valid() && beamPairs_)
    {
        FatalIOErrorInFunction(dict)
            << "Dictionary " << dict.name() << " needs a contact kind:"
            << " sub-dictionary 'pointToPoint' (crossing beams) or"
            << " 'lineToLine' (nearly parallel beams), or both" << nl
            << exit(FatalIOError);
    }
    if (pointLaw_.valid() && lineLaw_.valid() && maxAngle > minAngle)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'maxAngle' " << maxAngle << " of lineToLine in"
            << " dictionary " << dict.name() << " is above 'minAngle' "
            << minAngle << " of pointToPoint: a crossing angle would be"
            << " both a point and a line contact" << nl
            << exit(FatalIOError);
    }

    // Hysteresis: with both kinds, a tracked contact keeps its kind over
    // the band between maxAngle and minAngle
    const bool both = pointLaw_.valid() && lineLaw_.valid();
    const scalar mid = 0.5*(minAngle + maxAngle);
    sinPointNew_ = std::sin(degToRad(both ? mid : minAngle));
    sinLineNew_ = std::sin(degToRad(both ? mid : maxAngle));
    sinPointKeep_ = std::sin(degToRad(both ? maxAngle : minAngle));
    sinLineKeep_ = std::sin(degToRad(both ? minAngle : maxAngle));
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::contactSettings::contactSettings
(
    const dictionary& dict,
    const beamCollection& beams
)
:
    nBeams_(beams.size()),
    allowed_(),
    slave_(),
    selfExclusion_(4),
    searchDistance_(0),
    penetrationWarning_(0.1),
    everyIteration_(false),
    pointLaw_(),
    lineLaw_(),
    pointFriction_(),
    lineFriction_(),
    sinPointNew_(1),
    sinLineNew_(0),
    sinPointKeep_(1),
    sinLineKeep_(0),
    twoHalfPass_(true),
    beamPairs_(false)
{
    dictionaryChecks::checkKeywords
    (
        dict,
        {
            "pairs", "self", "selfExclusion", "searchDistance", "search",
            "pointToPoint", "lineToLine", "surfaces", "penetrationWarning",
            "allowInitialOverlap"
        }
    );
    readSelf(dict, beams, readPairs(dict, beams) && !dict.found("surfaces"));
    beamPairs_ = false;
    for (const bool a : allowed_)
    {
        beamPairs_ = beamPairs_ || a;
    }

    searchDistance_ = contactKind::searchDistance(dict, beams);
    penetrationWarning_ =
        dictionaryChecks::getPositiveOrDefault
        (
            dict, "penetrationWarning", penetrationWarning_
        );

    everyIteration_ =
        dictionaryChecks::getChoiceOrDefault
        (
            dict, "search", "everyStep", {"everyIteration", "everyStep"}
        ) == "everyIteration";

    readKinds(dict);

    // Too few cells to resolve a contact on (contactKind::minCells)
    forAll(beams, a)
    {
        if (paired(a))
        {
            contactKind::checkCells(dict, beams[a], "is paired in 'pairs'");
        }
        else if (allowed(a, a))
        {
            contactKind::checkCells(dict, beams[a], "is listed in 'self'");
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::contactSettings::paired(const label a) const
{
    for (label b = 0; b < nBeams_; ++b)
    {
        if (b != a && allowed(a, b))
        {
            return true;
        }
    }
    return false;
}


// ************************************************************************* //
