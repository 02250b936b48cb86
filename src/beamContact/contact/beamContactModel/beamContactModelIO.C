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
#include "uniformState.H"
#include "postProcessingFile.H"
#include "IOdictionary.H"
#include "OSspecific.H"
#include "charconvNumPut.H"

#include <string>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- A line of a table built in a buffer, numbers as the streams write them
//- at 12 digits (one stream call per row instead of one per number: the
//- contacts of the 8 pi twist are 100 000 rows)
class tableRow
{
    std::string s_;

public:

    tableRow& operator<<(const double v)
    {
        char buf[64];
        char* end = Foam::writeGeneral(buf, buf + sizeof(buf), v, 12);
        s_.append(buf, end);
        return *this;
    }

    tableRow& operator<<(const Foam::label v)
    {
        char buf[32];
        char* end = Foam::writeInteger(buf, buf + sizeof(buf), v);
        s_.append(buf, end);
        return *this;
    }

    tableRow& operator<<(const std::string& text)
    {
        s_ += text;
        return *this;
    }

    tableRow& operator<<(const char c)
    {
        s_ += c;
        return *this;
    }

    //- Write the rows so far to os and start again
    void writeTo(Foam::OFstream& os)
    {
        os.stdStream().write(s_.data(), s_.size());
        s_.clear();
    }
};

} // End anonymous namespace


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::beamContactModel::writeStep(const Time& runTime)
{
    if (!contactsFile_.valid())
    {
        contactsFile_ = postProcessingFile
        (
            runTime,
            "contacts.dat",
            "# Active contacts per converged step: cells from 0 along each"
            " beam, xi in [-1, 1] in the cell, gap (m, < 0 penetrating),"
            " normal force (N), force on beamA (N)\n"
            "# time type beamA cellA xiA beamB cellB xiB gap force fx fy fz"
        );
        summaryFile_ = postProcessingFile
        (
            runTime,
            "contactSummary.dat",
            "# Per converged step: active contacts, smallest gap of the"
            " active contacts (m; searchDistance if none), largest normal"
            " force (N), multiplier updates\n"
            "# time active minGap maxForce updates"
        );
    }

    tableRow rows;
    const std::string line(" line "), point(" point ");
    label nActive = 0;
    scalar minGap = settings_.searchDistance();
    scalar maxForce = 0;
    forAll(pairs_, i)
    {
        const contactPair& p = pairs_[i];
        if (!p.active || !p.valid)
        {
            continue;
        }
        const pointContact& k = kernels_[i];
        scalar xiA, xiB;
        const label cA = curves_[p.beamA].cell(p.s, xiA);
        const label cB = curves_[p.beamB].cell(p.u, xiB);
        const scalar f =
            (p.line ? curves_[p.beamA].cellLength() : 1)
           *law(p).force(k.gap, p.lambda);
        rows<< runTime.value() << (p.line ? line : point)
            << beams_[p.beamA].name() << ' ' << cA << ' ' << xiA << ' '
            << beams_[p.beamB].name() << ' ' << cB << ' ' << xiB << ' '
            << k.gap << ' ' << f << ' '
            << k.F.x() << ' ' << k.F.y() << ' ' << k.F.z() << '\n';
        ++nActive;
        minGap = min(minGap, k.gap);
        maxForce = max(maxForce, f);
    }
    OFstream& os = contactsFile_();
    rows.writeTo(os);
    os.flush();

    OFstream& sum = summaryFile_();
    sum.precision(12);
    sum << runTime.value() << ' ' << nActive << ' ' << minGap << ' '
        << maxForce << ' ' << stepUpdates_ << endl;
}


void Foam::beamContactModel::writeState(const Time& runTime) const
{
    // Multipliers to the last digit whatever the writePrecision (where the
    // nested update stops within gapTolerance depends on them)
    const label n = pairs_.size();
    wordList kind(n), beamA(n), beamB(n);
    scalarList s(n), u(n), lambda(n);
    List<vector> normal(n);
    boolList active(n);
    forAll(pairs_, i)
    {
        const contactPair& p = pairs_[i];
        kind[i] = p.line ? "line" : "point";
        beamA[i] = beams_[p.beamA].name();
        beamB[i] = beams_[p.beamB].name();
        s[i] = p.s;
        u[i] = p.u;
        normal[i] = p.normal;
        lambda[i] = p.lambda;
        active[i] = p.active;
    }
    uniformState::write
    (
        uniformState::io(runTime, "contactState", false),
        [&](Ostream& os)
        {
            os.writeEntry("kind", kind);
            os.writeEntry("beamA", beamA);
            os.writeEntry("beamB", beamB);
            os.writeEntry("s", s);
            os.writeEntry("u", u);
            os.writeEntry("normal", normal);
            os.writeEntry("lambda", lambda);
            os.writeEntry("active", active);
        }
    );
}


void Foam::beamContactModel::writeLineForces(const Time& runTime) const
{
    if (!settings_.line())
    {
        return;
    }

    // Line force per unit length on every cell (the node forces of the
    // line contacts), and the smallest gap of its slave cell contacts
    vectorField force;
    scalarField gap;
    sumCellValues(force, gap, true);

    const fileName dir
    (
        runTime.globalPath()/"postProcessing"/"lineForce"/runTime.timeName()
    );
    mkDir(dir);
    for (const beam& b : beams_)
    {
        OFstream os(dir/(b.name() + ".dat"));
        os.precision(12);
        os  << "# Line contact force (N/m) and gap (m; searchDistance where"
            << " none) of beam " << b.name() << " at time "
            << runTime.timeName() << ", s the reference arc length of the"
            << " cell centre" << nl << "# s fx fy fz f gap" << nl;
        for (label i = 0; i < b.nCells(); ++i)
        {
            const label c = b.start() + i;
            const vector f(force[c]/b.cellLength());
            os  << (i + 0.5)*b.cellLength() << ' ' << f.x() << ' ' << f.y()
                << ' ' << f.z() << ' ' << mag(f) << ' ' << gap[c] << nl;
        }
    }
}


bool Foam::beamContactModel::readState(const Time& runTime)
{
    IOobject io(uniformState::io(runTime, "contactState", true));
    if (!io.typeHeaderOk<IOdictionary>(true))
    {
        return false;
    }
    const IOdictionary state(io);
    const wordList beamA(state.get<wordList>("beamA"));
    const wordList kind
    (
        state.getOrDefault<wordList>("kind", wordList(beamA.size(), "point"))
    );
    const wordList beamB(state.get<wordList>("beamB"));
    const scalarList s(state.get<scalarList>("s"));
    const scalarList u(state.get<scalarList>("u"));
    const List<vector> normal(state.get<List<vector>>("normal"));
    const scalarList lambda(state.get<scalarList>("lambda"));
    const boolList active(state.get<boolList>("active"));

    const wordList names(beams_.names());
    pairs_.clear();
    forAll(beamA, i)
    {
        const label a = names.find(beamA[i]);
        const label b = names.find(beamB[i]);
        if (a < 0 || b < 0)
        {
            FatalIOErrorInFunction(state)
                << "Contact state " << state.objectPath() << " names beam "
                << (a < 0 ? beamA[i] : beamB[i]) << ", which is not in"
                << " constant/beamProperties" << nl << exit(FatalIOError);
        }
        const bool line = (kind[i] == "line");
        if
        (
            !settings_.allowed(a, b)
         || !(line ? settings_.line() : settings_.point())
        )
        {
            // A pair no longer listed in 'pairs', or of a kind no longer
            // given
            continue;
        }
        pairs_.append
        (
            contactPair
            {
                line, a, b, s[i], u[i], normal[i], lambda[i],
                active[i], true, false
            }
        );
    }
    evaluate();
    stored_ = pairs_;
    return true;
}


// ************************************************************************* //
