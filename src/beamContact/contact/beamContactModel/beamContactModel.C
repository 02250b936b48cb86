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

#include "beamContactModel.H"
#include "dictionaryChecks.H"
#include "rotationTools.H"
#include "unitConversion.H"
#include "Pair.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::beamContactModel::readPairs(const dictionary& dict)
{
    const label n = beams_.size();
    allowed_.setSize(n*n, false);

    if (!dict.found("pairs"))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'pairs' is missing in dictionary " << dict.name()
            << nl << "Valid forms: 'pairs all;' or a list of beam pairs,"
            << " 'pairs ((beam1 beam2) (beam1 beam3));'" << nl
            << exit(FatalIOError);
    }

    ITstream& is = dict.lookup("pairs");
    const token first(is);
    if (first.isWord() && first.wordToken() == "all")
    {
        for (label i = 0; i < n; ++i)
        {
            for (label j = 0; j < n; ++j)
            {
                allowed_[i*n + j] = (i != j);
            }
        }
        return;
    }
    if (!first.isPunctuation() || first.pToken() != token::BEGIN_LIST)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'pairs' in dictionary " << dict.name() << " must be"
            << " 'all' or a list of beam pairs ((beam1 beam2) ...), found "
            << first.info() << nl << exit(FatalIOError);
    }
    is.putBack(first);
    const List<Pair<word>> pairs(is);

    const wordList names(beams_.names());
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
                << " different beams (self-contact is not supported)" << nl
                << exit(FatalIOError);
        }
        allowed_[ij[0]*n + ij[1]] = true;
        allowed_[ij[1]*n + ij[0]] = true;
    }
}


void Foam::beamContactModel::evaluatePair(const label i)
{
    contactPair& p = pairs_[i];
    scalar s = p.s, u = p.u;
    bool endA, endB;
    p.valid = pointContact::closestPoints
    (
        curves_[p.beamA], curves_[p.beamB], s, u, endA, endB
    );
    if (!p.valid)
    {
        return;
    }
    p.s = s;
    p.u = u;
    pointContact& k = kernels_[i];
    k.evaluate
    (
        curves_[p.beamA],
        curves_[p.beamB],
        s,
        u,
        beams_[p.beamA].section().radius(),
        beams_[p.beamB].section().radius(),
        p.normal,
        endA,
        endB
    );
    p.valid = (k.sinAngle() >= sinMinAngle_);

}


void Foam::beamContactModel::node
(
    const label bi,
    const label j,
    label& cell,
    label& end
) const
{
    const beam& b = beams_[bi];
    end = (j == 0) ? 0 : (j == b.nCells() + 1 ? 1 : -1);
    cell = b.start() + min(max(j - 1, 0), b.nCells() - 1);
}


void Foam::beamContactModel::addPair
(
    const label i,
    beamSystem& system,
    const bool jac
)
{
    const contactPair& p = pairs_[i];
    pointContact& k = kernels_[i];
    k.forces
    (
        law_->force(k.gap, p.lambda),
        law_->stiffness(k.gap, p.lambda),
        jac
    );

    // Cell, end (or -1) and the derivatives dp/dw, dp/dpsi of every node;
    // the arm r_b - r_C of end nodes
    FixedList<label, pointContact::maxNodes> cell, end;
    FixedList<tensor, pointContact::maxNodes> Pw, Ppsi;
    FixedList<vector, pointContact::maxNodes> arm;
    for (label n = 0; n < k.nNodes; ++n)
    {
        const bool onA = (n < k.a.size);
        const label bi = onA ? p.beamA : p.beamB;
        const label j = onA ? k.a.first + n : k.b.first + n - k.a.size;
        node(bi, j, cell[n], end[n]);
        Pw[n] = tensor::I;
        Ppsi[n] = Zero;
        arm[n] = Zero;
        if (end[n] >= 0)
        {
            const beam& b = beams_[bi];
            const beam::endNode& e = b.end(end[n]);
            const label c = cell[n] - b.start();
            Pw[n] = e.Gww;
            Ppsi[n] = e.Gwpsi;
            arm[n] = e.r - (b.r0()[c] + b.w()[c]);
        }
    }

    for (label n = 0; n < k.nNodes; ++n)
    {
        const vector& Fn = k.Fnode[n];
        system.addResidual(cell[n], Fn, arm[n] ^ Fn);
        if (!jac)
        {
            continue;
        }
        const tensor armx(rotation::spin(arm[n]));
        for (label m = 0; m < k.nNodes; ++m)
        {
            const tensor dFw = k.dFnode[n][m] & Pw[m];
            const tensor dFpsi = k.dFnode[n][m] & Ppsi[m];
            beamSystem::block& B = system(cell[n], cell[m]);
            B.nw += dFw;
            B.npsi += dFpsi;
            B.mw += armx & dFw;
            B.mpsi += armx & dFpsi;
        }
        if (end[n] >= 0)
        {
            // d(arm) = (Gww - I) dw_C + Gwpsi dpsi_C
            const tensor Fx(rotation::spin(Fn));
            beamSystem::block& B = system(cell[n], cell[n]);
            B.mw -= Fx & (Pw[n] - tensor::I);
            B.mpsi -= Fx & Ppsi[n];
        }
    }
}


Foam::label Foam::beamContactModel::cellOf
(
    const label bi,
    const scalar s,
    scalar& xi
) const
{
    return beams_[bi].start() + curves_[bi].cell(s, xi);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::beamContactModel::beamContactModel
(
    const dictionary& dict,
    const beamCollection& beams
)
:
    beams_(beams),
    allowed_(),
    searchDistance_(0),
    everyIteration_(false),
    sinMinAngle_(0),
    law_(),
    curves_(beams.size()),
    pairs_(),
    kernels_(),
    stored_(),
    updates_(0),
    stepUpdates_(0),
    timer_(),
    searchTime_(0),
    contactsFile_(),
    summaryFile_()
{
    dictionaryChecks::checkKeywords
    (
        dict,
        {"pairs", "searchDistance", "search", "pointToPoint"}
    );
    readPairs(dict);

    scalar Rmax = 0;
    for (const beam& b : beams_)
    {
        Rmax = max(Rmax, b.section().radius());
    }
    searchDistance_ =
        dictionaryChecks::getPositiveOrDefault(dict, "searchDistance", Rmax);

    const word search(dict.getOrDefault<word>("search", "everyStep"));
    if (search != "everyStep" && search != "everyIteration")
    {
        FatalIOErrorInFunction(dict)
            << "Unknown search '" << search << "' for entry 'search' in"
            << " dictionary " << dict.name() << nl
            << "Valid searches are (everyIteration everyStep)" << nl
            << exit(FatalIOError);
    }
    everyIteration_ = (search == "everyIteration");

    const dictionary& p2p = dictionaryChecks::subDict(dict, "pointToPoint");
    law_ = beamContactLaw::New(p2p, {"minAngle"});
    const scalar minAngle = p2p.getOrDefault<scalar>("minAngle", 20);
    if (!(minAngle > 0 && minAngle <= 90))
    {
        FatalIOErrorInFunction(p2p)
            << "Entry 'minAngle' " << minAngle << " in dictionary "
            << p2p.name() << " must be in (0, 90] degrees" << nl
            << exit(FatalIOError);
    }
    sinMinAngle_ = std::sin(degToRad(minAngle));

    forAll(beams_, bi)
    {
        curves_.set(bi, new hermiteCentreline(beams_[bi]));
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::beamContactModel::evaluate()
{
    forAll(beams_, bi)
    {
        curves_[bi].update(beams_[bi]);
    }
    kernels_.setSize(pairs_.size());
    forAll(pairs_, i)
    {
        evaluatePair(i);
    }
}


void Foam::beamContactModel::addTo(beamSystem& system, const bool jac)
{
    forAll(pairs_, i)
    {
        if (pairs_[i].active && pairs_[i].valid)
        {
            addPair(i, system, jac);
        }
    }
}


Foam::label Foam::beamContactModel::nActive() const
{
    label n = 0;
    for (const contactPair& p : pairs_)
    {
        n += (p.active && p.valid);
    }
    return n;
}


void Foam::beamContactModel::cellValues
(
    vectorField& force,
    scalarField& gap
) const
{
    force = Zero;
    gap = searchDistance_;
    forAll(pairs_, i)
    {
        const contactPair& p = pairs_[i];
        if (!p.active || !p.valid)
        {
            continue;
        }
        const pointContact& k = kernels_[i];
        for (label n = 0; n < k.nNodes; ++n)
        {
            const bool onA = (n < k.a.size);
            label c, e;
            node
            (
                onA ? p.beamA : p.beamB,
                onA ? k.a.first + n : k.b.first + n - k.a.size,
                c,
                e
            );
            force[c] += k.Fnode[n];
        }
        scalar xi;
        for
        (
            const label c
          : {cellOf(p.beamA, p.s, xi), cellOf(p.beamB, p.u, xi)}
        )
        {
            gap[c] = min(gap[c], k.gap);
        }
    }
}


// ************************************************************************* //
