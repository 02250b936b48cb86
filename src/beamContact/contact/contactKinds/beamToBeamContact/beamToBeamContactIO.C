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

#include "beamToBeamContact.H"
#include "uniformState.H"
#include "postProcessingFile.H"
#include "IOdictionary.H"
#include "OSspecific.H"
#include "contactTable.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::beamToBeamContact::writeRows
(
    const Time& runTime,
    contactTable& rows
) const
{
    forAll(pairs_, i)
    {
        const trackedPair& p = pairs_[i];
        if (!p.active || !p.valid)
        {
            continue;
        }
        const pointContact& k = pairs_[i].kernel;
        scalar xiA, xiB;
        const label cA = curves_[p.beamA].cell(p.s, xiA);
        const label cB = curves_[p.beamB].cell(p.u, xiB);
        const scalar f = kind(p).forceLength(p)*law(p).force(k.gap, p.lambda);
        rows<< runTime.value() << ' ' << kind(p).rowName() << ' ' 
            << beams_[p.beamA].name() << ' ' << cA << ' ' << xiA << ' '
            << beams_[p.beamB].name() << ' ' << cB << ' ' << xiB << ' '
            << k.gap << ' ' << f << k.F;
        rows.endRow(k.Ft, k.slip);
        rows.count(k.gap, f, k.Ft);
    }
    rows.updates += enforcement_.stepUpdates();
}


Foam::scalar Foam::beamToBeamContact::energy() const
{
    // At the converged state itself, as the beams' energies: kernels
    // evaluated within the step (the midpoint rule) have the end gaps in
    // gap0 (storeState; GREAT where a pair would not keep its points)
    scalar e = 0;
    for (const trackedPair& p : pairs_)
    {
        if (p.active && p.valid)
        {
            const scalar g = fraction_ < 1 ? p.gap0 : p.kernel.gap;
            e += kind(p).forceLength(p)*law(p).energy(g, p.lambda);
        }
    }
    return e;
}


void Foam::beamToBeamContact::write(const Time& runTime) const
{
    if (!uniformState::writer())
    {
        return;
    }

    // Multipliers to the last digit whatever the writePrecision (where the
    // nested update stops within gapTolerance depends on them)
    const label n = pairs_.size();
    wordList kind(n), beamA(n), beamB(n);
    scalarList s(n), u(n), lambda(n);
    List<vector> normal(n), D0(n), ft0(n);
    scalarList s0(n), u0(n), gap0(n);
    boolList active(n);
    forAll(pairs_, i)
    {
        const trackedPair& p = pairs_[i];
        kind[i] = this->kind(p).rowName();
        beamA[i] = beams_[p.beamA].name();
        beamB[i] = beams_[p.beamB].name();
        s[i] = p.s;
        u[i] = p.u;
        normal[i] = p.normal;
        lambda[i] = p.lambda;
        active[i] = p.active;
        s0[i] = p.s0;
        u0[i] = p.u0;
        D0[i] = p.D0;
        ft0[i] = p.ft0;
        gap0[i] = p.gap0;
    }
    const bool friction =
        settings_.friction(false) || settings_.friction(true);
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
            if (friction)
            {
                // The stick points and forces (pointContact::stick)
                os.writeEntry("s0", s0);
                os.writeEntry("u0", u0);
                os.writeEntry("D0", D0);
                os.writeEntry("ft0", ft0);
            }
            if (enforcement_.dynamic())
            {
                // The gaps of the last step end, the targets of the
                // multipliers of a dynamic run (multiplierUpdates::gapTarget)
                os.writeEntry("gap0", gap0);
            }
        }
    );
}


bool Foam::beamToBeamContact::readState(const Time& runTime)
{
    dictionary state;
    if (!uniformState::read(runTime, "contactState", state))
    {
        return false;
    }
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

    // Friction history (written with friction only; a start without it
    // sticks from the points read and their D)
    const scalarList s0(state.getOrDefault<scalarList>("s0", s));
    const scalarList u0(state.getOrDefault<scalarList>("u0", u));
    const bool hasD0 = state.found("D0");
    const List<vector> D0
    (
        hasD0 ? state.get<List<vector>>("D0") : List<vector>(s.size(), Zero)
    );
    const List<vector> ft0
    (
        state.getOrDefault<List<vector>>
        (
            "ft0", List<vector>(s.size(), vector::zero)
        )
    );

    const bool hasGap0 = state.found("gap0");
    const scalarList gap0
    (
        hasGap0 ? state.get<scalarList>("gap0") : scalarList(s.size(), GREAT)
    );

    const wordList names(beams_.names());
    pairs_.clear();
    forAll(beamA, i)
    {
        const label a = names.find(beamA[i]);
        const label b = names.find(beamB[i]);
        if (a < 0 || b < 0)
        {
            FatalIOErrorInFunction(state)
                << "Contact state " << state.name() << " names beam "
                << (a < 0 ? beamA[i] : beamB[i]) << ", which is not in"
                << " constant/beamProperties" << nl << exit(FatalIOError);
        }
        label k = 0;
        while (k < kinds_.size() && kinds_[k].rowName() != kind[i])
        {
            ++k;
        }
        if (!settings_.allowed(a, b) || k == kinds_.size())
        {
            // A pair no longer listed in 'pairs', or of a kind no longer
            // given
            continue;
        }
        contactPair p
        (
            contactPair::make
            (
                k, a, b, s[i], u[i], normal[i], lambda[i], active[i], D0[i]
            )
        );
        p.s0 = s0[i];
        p.u0 = u0[i];
        p.ft0 = ft0[i];
        track(p);
        pairs_.last().gap0 = gap0[i];
    }

    // The pairs as read are the stored state, which storeState keeps at
    // the start (the straight run's state: a dynamic run's closest points
    // and normals are of its last evaluation, at the step's midpoint, not
    // of the start's evaluations at the step end); what the file does not
    // hold is taken from the evaluation of the state read
    storePairs();
    stateRead_ = true;
    evaluate(runTime.value());
    forAll(pairs_, i)
    {
        trackedPair& p = pairs_[i];
        if (!hasD0)
        {
            p.D0 = p.kernel.D;
            stored_[i].D0 = p.D0;
        }
        if (!hasGap0)
        {
            storedGap_[i] = p.valid ? p.kernel.gap : GREAT;
        }
    }
    return true;
}


// ************************************************************************* //
