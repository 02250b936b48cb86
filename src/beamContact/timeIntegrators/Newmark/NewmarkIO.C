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

#include "Newmark.H"
#include "uniformState.H"
#include "postProcessingFile.H"
#include "asciiIOField.H"
#include "calculatedFvPatchFields.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::volVectorField Foam::timeIntegrators::Newmark::readField
(
    const fvMesh& mesh,
    const word& name,
    const dimensionSet& dims
)
{
    // Read if present (the patch types of the file), else zero
    volVectorField field
    (
        IOobject
        (
            name,
            mesh.time().timeName(),
            mesh,
            IOobject::READ_IF_PRESENT,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensioned<vector>(dims, Zero),
        calculatedFvPatchField<vector>::typeName
    );
    if (field.dimensions() != dims)
    {
        FatalErrorInFunction
            << "Entry 'dimensions' " << field.dimensions() << " in file "
            << field.objectPath() << " must be " << dims << " ("
            << (name == "U" ? "a velocity in m/s" : "an angular velocity in"
                " rad/s") << ")" << nl << exit(FatalError);
    }
    return field;
}


void Foam::timeIntegrators::Newmark::readState(const fvMesh& mesh)
{
    dictionary state;
    if (!uniformState::read(mesh.time(), "beamState", state))
    {
        return;
    }
    const wordList names{"v", "vDot", "a", "W", "WDot", "A"};
    vectorField* fields[] = {&v_, &vDot_, &a_, &W_, &WDot_, &A_};

    // All of them for every beam (a restart of a dynamic run), or none
    // (of a quasi-static one: the fields and the forces of the start)
    bool complete = true;
    for (const beam& b : beams_)
    {
        const dictionary* dictPtr = state.findDict(b.name());
        for (const word& key : names)
        {
            complete =
                complete && dictPtr && dictPtr->found(key)
             && dictPtr->get<vectorField>(key).size() == b.nCells();
        }
    }
    if (!complete)
    {
        return;
    }
    for (const beam& b : beams_)
    {
        const dictionary& dict = state.subDict(b.name());
        forAll(names, k)
        {
            const vectorField values(dict.get<vectorField>(names[k]));
            SubList<vector>(*fields[k], b.nCells(), b.start()) = values;
        }
    }
    restarted_ = true;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::timeIntegrators::Newmark::updateFields()
{
    // (the cells of this rank's beams: from its offset in a parallel run)
    vectorField& U = U_.primitiveFieldRef();
    vectorField& Omega = Omega_.primitiveFieldRef();
    forAll(beams_, bi)
    {
        const beam& b = beams_[bi];
        for (label i = 0; i < b.nCells() && beams_.local(bi); ++i)
        {
            const label c = b.start() + i;
            U[c - beams_.offset()] = v_[c];
            Omega[c - beams_.offset()] = b.Lambda()[i] & W_[c];
        }
    }
    forAll(U_.boundaryField(), patchi)
    {
        for (volVectorField* fld : {&U_, &Omega_})
        {
            fvPatchVectorField& pf = fld->boundaryFieldRef()[patchi];
            pf == pf.patchInternalField();
        }
    }
}


void Foam::timeIntegrators::Newmark::write(Ostream& os, const label bi) const
{
    const beam& b = beams_[bi];
    const wordList names{"v", "vDot", "a", "W", "WDot", "A"};
    const vectorField* fields[] = {&v_, &vDot_, &a_, &W_, &WDot_, &A_};
    forAll(names, k)
    {
        const SubList<vector> values(*fields[k], b.nCells(), b.start());
        os.writeKeyword(names[k]);
        if (!asciiIOField<vector>::writeList(os, values))
        {
            os << values;
        }
        os.endEntry();
    }
}


void Foam::timeIntegrators::Newmark::writeStep
(
    const Time& runTime,
    const scalar contact
)
{
    // Each rank's cells and beams: the momenta p, h per cell (n of them),
    // then the kinetic energy per cell and the strain energy per beam as
    // the x components of n + nBeams more (zero where another rank's),
    // summed on the master, which adds them up in the serial order
    const label n = beams_.nCells();
    List<vector> parts(3*n + beams_.size(), Zero);
    forAll(beams_, bi)
    {
        const beam& b = beams_[bi];
        if (!beams_.local(bi))
        {
            continue;
        }
        parts[3*n + bi].x() = b.strainEnergy();
        for (label i = 0; i < b.nCells(); ++i)
        {
            const label c = b.start() + i;
            const vector JW = cmptMultiply(inertia_[c], W_[c]);
            const vector pc = mass_[c]*v_[c];
            parts[c] = pc;
            parts[n + c] =
                ((b.r0()[i] + b.w()[i]) ^ pc) + (b.Lambda()[i] & JW);
            parts[2*n + c].x() = 0.5*(pc & v_[c]) + 0.5*(W_[c] & JW);
        }
    }
    if (Pstream::parRun())
    {
        Pstream::listCombineGather(parts, plusEqOp<vector>());
    }
    if (!Pstream::master())
    {
        return;
    }

    scalar kinetic = 0;
    scalar strain = 0;
    vector p(Zero);
    vector h(Zero);
    forAll(beams_, bi)
    {
        const beam& b = beams_[bi];
        strain += parts[3*n + bi].x();
        for (label c = b.start(); c < b.start() + b.nCells(); ++c)
        {
            kinetic += parts[2*n + c].x();
            p += parts[c];
            h += parts[n + c];
        }
    }

    if (!energyFile_.valid())
    {
        energyFile_ = postProcessingFile
        (
            runTime,
            "energy.dat",
            "# Energies (J) and momenta of all beams: kinetic, strain,"
            " stored in penalty contacts; linear momentum p (N s), angular"
            " momentum h about the origin (N m s)\n"
            "# time kinetic strain contact px py pz hx hy hz"
        );
    }
    OFstream& os = energyFile_();
    os.precision(16);
    os  << runTime.value() << ' ' << kinetic << ' ' << strain << ' '
        << contact << ' ' << p.x() << ' ' << p.y() << ' ' << p.z() << ' '
        << h.x() << ' ' << h.y() << ' ' << h.z() << endl;
}


// ************************************************************************* //
