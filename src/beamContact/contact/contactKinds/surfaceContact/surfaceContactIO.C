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

#include "surfaceContact.H"
#include "contactTable.H"
#include "postProcessingFile.H"
#include "uniformState.H"
#include "OSspecific.H"
#include "HashSet.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::surfaceContact::writeRows
(
    const Time& runTime,
    contactTable& rows
) const
{
    const std::string kind(" surface ");
    for (const pair& p : pairs_)
    {
        if (!p.active || !p.valid)
        {
            continue;
        }
        const scalar f =
            beams_[p.beam].cellLength()
           *surfaces_[p.surface].law().force(p.gap, p.lambda);
        rows<< runTime.value() << kind
            << beams_[p.beam].name() << ' ' << p.cell << ' ' << 0.0 << ' '
            << surfaces_[p.surface].name() << ' ' << p.nearest.index << ' '
            << 0.0 << ' ' << p.gap << ' ' << f << p.F;
        rows.endRow(p.Ft, p.slip);
        rows.count(p.gap, f, p.Ft);
    }
    rows.updates += enforcement_.stepUpdates();
}


void Foam::surfaceContact::writeStep(const Time& runTime)
{
    if (!forcesFile_.valid())
    {
        forcesFile_ = postProcessingFile
        (
            runTime,
            "surfaceForces.dat",
            "# Per converged step: resultant force (N) and moment about the"
            " origin (N m) of the contacts on each surface\n"
            "# time surface fx fy fz mx my mz"
        );
    }
    List<vector> force(surfaces_.size(), Zero);
    List<vector> moment(surfaces_.size(), Zero);
    for (const pair& p : pairs_)
    {
        if (p.active && p.valid)
        {
            // The reaction -F at the nearest point of the surface (on the
            // line of action of F)
            const point x
            (
                p.nearest.p + shift_[p.surface]
            );
            force[p.surface] -= p.F;
            moment[p.surface] -= x ^ p.F;
        }
    }
    OFstream& os = forcesFile_();
    os.precision(12);
    forAll(surfaces_, si)
    {
        const vector& F = force[si];
        const vector& M = moment[si];
        os  << runTime.value() << ' ' << surfaces_[si].name() << ' '
            << F.x() << ' ' << F.y() << ' ' << F.z() << ' '
            << M.x() << ' ' << M.y() << ' ' << M.z() << nl;
    }
    os.flush();
}


Foam::scalar Foam::surfaceContact::energy() const
{
    scalar e = 0;
    for (const pair& p : pairs_)
    {
        if (p.active && p.valid)
        {
            e +=
                beams_[p.beam].cellLength()
               *surfaces_[p.surface].law().energy(p.gap, p.lambda);
        }
    }
    return e;
}


void Foam::surfaceContact::write(const Time& runTime) const
{
    if (!uniformState::writer())
    {
        return;
    }

    const label n = pairs_.size();
    wordList surface(n), beamName(n);
    labelList cell(n);
    List<vector> side(n), x0(n), ft0(n);
    scalarList lambda(n);
    boolList active(n);
    forAll(pairs_, i)
    {
        const pair& p = pairs_[i];
        surface[i] = surfaces_[p.surface].name();
        beamName[i] = beams_[p.beam].name();
        cell[i] = p.cell;
        side[i] = p.side;
        lambda[i] = p.lambda;
        active[i] = p.active;
        x0[i] = p.x0;
        ft0[i] = p.ft0;
    }
    const bool withFriction = friction();
    uniformState::write
    (
        uniformState::io(runTime, "surfaceContactState", false),
        [&](Ostream& os)
        {
            os.writeEntry("surface", surface);
            os.writeEntry("beam", beamName);
            os.writeEntry("cell", cell);
            os.writeEntry("side", side);
            os.writeEntry("lambda", lambda);
            os.writeEntry("active", active);
            if (withFriction)
            {
                // The stick points (in the surfaces' frames of rest) and
                // tangential forces of the pairs
                os.writeEntry("x0", x0);
                os.writeEntry("ft0", ft0);
            }
        }
    );

    // (once, by the master, in a parallel run)
    if (!Pstream::master())
    {
        return;
    }

    // The surfaces where they are, within the beams' box grown by a tenth
    // of its size
    boundBox bb;
    for (const beam& b : beams_)
    {
        bb.add(b.r0() + b.w());
    }
    bb.inflate(0.1);
    const fileName dir
    (
        runTime.globalPath()/"postProcessing"/"surfaces"/runTime.timeName()
    );
    mkDir(dir);
    for (const rigidSurface& S : surfaces_)
    {
        // (the box in the surface's frame of rest)
        const vector shift(S.translation(runTime.value()));
        OFstream os(dir/(S.name() + ".vtk"));
        S.geometry().writeVTK
        (
            os,
            shift,
            boundBox(bb.min() - shift, bb.max() - shift)
        );
    }
}


bool Foam::surfaceContact::readState(const Time& runTime)
{
    dictionary state;
    if (!uniformState::read(runTime, "surfaceContactState", state))
    {
        return false;
    }
    const wordList surface(state.get<wordList>("surface"));
    const wordList beam(state.get<wordList>("beam"));
    const labelList cell(state.get<labelList>("cell"));
    const List<vector> side(state.get<List<vector>>("side"));
    const scalarList lambda(state.get<scalarList>("lambda"));
    const boolList active(state.get<boolList>("active"));

    // Friction history (written with friction only; without it the pairs
    // stick from where they are)
    const bool history = state.found("x0") && state.found("ft0");
    const List<vector> x0
    (
        history ? state.get<List<vector>>("x0") : List<vector>()
    );
    const List<vector> ft0
    (
        history ? state.get<List<vector>>("ft0") : List<vector>()
    );

    wordList surfaceNames(surfaces_.size());
    forAll(surfaces_, si)
    {
        surfaceNames[si] = surfaces_[si].name();
    }
    const wordList beamNames(beams_.names());
    pairs_.clear();
    forAll(surface, i)
    {
        const label si = surfaceNames.find(surface[i]);
        const label bi = beamNames.find(beam[i]);
        if (si < 0 || bi < 0 || !surfaces_[si].touches(bi))
        {
            // A surface or a beam no longer in contact { surfaces }
            continue;
        }
        if (cell[i] < 0 || cell[i] >= beams_[bi].nCells())
        {
            FatalIOErrorInFunction(state)
                << "Surface contact state " << state.name()
                << " names cell " << cell[i] << " of beam " << beam[i]
                << ", which has " << beams_[bi].nCells() << " cells" << nl
                << exit(FatalIOError);
        }
        pair p(pair::make(si, bi, cell[i], side[i], lambda[i], active[i]));
        if (history)
        {
            p.x0 = x0[i];
            p.ft0 = ft0[i];
        }
        else
        {
            evaluate(p, GREAT);
            p.x0 = p.x;
        }
        pairs_.append(p);
    }
    evaluate(runTime.value());
    stored_ = pairs_;
    stateRead_ = true;
    return true;
}


Foam::wordList Foam::surfaceContact::linePartners(const label bi) const
{
    labelHashSet touching;
    for (const pair& p : pairs_)
    {
        if (p.active && p.valid && p.beam == bi)
        {
            touching.insert(p.surface);
        }
    }
    DynamicList<word> partners;
    forAll(surfaces_, si)
    {
        if (touching.found(si))
        {
            partners.append(surfaces_[si].name());
        }
    }
    return wordList(std::move(partners));
}


void Foam::surfaceContact::addPairLineValues
(
    const label bi,
    const word& partner,
    vectorField& force,
    scalarField& gap
) const
{
    forAll(surfaces_, si)
    {
        if (surfaces_[si].name() == partner)
        {
            addValues(force, gap, bi, si);
        }
    }
}


// ************************************************************************* //
