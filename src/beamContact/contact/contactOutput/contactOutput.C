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

#include "contactOutput.H"
#include "IPstream.H"
#include "OPstream.H"
#include "contactTable.H"
#include "postProcessingFile.H"
#include "OSspecific.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::contactOutput::contactOutput
(
    const beamCollection& beams,
    const PtrList<contactKind>& kinds,
    const scalar noGap
)
:
    beams_(beams),
    kinds_(kinds),
    noGap_(noGap),
    contactsFile_(),
    summaryFile_()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::contactOutput::writeStep(const Time& runTime)
{
    // The rows are built on the last rank (every rank holds every
    // contact), which sends them to the master: in a parallel run the
    // master writes its other tables meanwhile
    const label builder = Pstream::nProcs() - 1;
    contactTable rows(noGap_);
    if (Pstream::myProcNo() == builder)
    {
        for (const contactKind& k : kinds_)
        {
            k.writeRows(runTime, rows);
        }
        if (!Pstream::master())
        {
            OPstream os(Pstream::commsTypes::scheduled, Pstream::masterNo());
            rows.send(os);
            return;
        }
    }
    else if (Pstream::master())
    {
        IPstream is(Pstream::commsTypes::scheduled, builder);
        rows.receive(is);
    }
    else
    {
        return;
    }

    if (!contactsFile_.valid())
    {
        contactsFile_ = postProcessingFile
        (
            runTime,
            "contacts.dat",
            "# Active contacts per converged step: cells from 0 along each"
            " beam, xi in [-1, 1] in the cell, gap (m, < 0 penetrating),"
            " normal force (N), force on beamA (N, with friction),"
            " its tangential (friction) part (N), slip 1 on the Coulomb"
            " cone else 0\n"
            "# time type beamA cellA xiA beamB cellB xiB gap force fx fy fz"
            " ftx fty ftz slip"
        );
        summaryFile_ = postProcessingFile
        (
            runTime,
            "contactSummary.dat",
            "# Per converged step: active contacts, smallest gap of the"
            " active contacts (m; searchDistance if none), largest normal"
            " force (N), multiplier updates, largest tangential force (N)\n"
            "# time active minGap maxForce updates maxTangentialForce"
        );
    }

    rows.writeTo(contactsFile_());

    OFstream& sum = summaryFile_();
    sum.precision(12);
    sum << runTime.value() << ' ' << rows.nActive << ' ' << rows.minGap
        << ' ' << rows.maxForce << ' ' << rows.updates << ' '
        << rows.maxTangential << endl;
}


void Foam::contactOutput::writeLineForces(const Time& runTime) const
{
    bool lines = false;
    for (const contactKind& k : kinds_)
    {
        lines = lines || k.lineContact();
    }
    if (!lines)
    {
        return;
    }

    // Line force per unit length on every cell (the node forces of the
    // line contacts and the forces of the surfaces), and the smallest gap
    // of its contacts
    vectorField force(beams_.nCells(), Zero);
    scalarField gap(beams_.nCells(), noGap_);
    for (const contactKind& k : kinds_)
    {
        if (k.lineContact())
        {
            k.addLineValues(force, gap);
        }
    }

    const fileName dir
    (
        runTime.globalPath()/"postProcessing"/"lineForce"/runTime.timeName()
    );
    mkDir(dir);
    for (const beam& b : beams_)
    {
        writeLineForce(dir/(b.name() + ".dat"), b, force, gap, runTime, "");
    }

    // Per pair: the line force of the contacts of each beam with each of
    // its partners (beams or surfaces), <beam>_<partner>.dat
    forAll(beams_, bi)
    {
        for (const contactKind& k : kinds_)
        {
            for (const word& partner : k.linePartners(bi))
            {
                vectorField pairForce(beams_.nCells(), Zero);
                scalarField pairGap(beams_.nCells(), noGap_);
                k.addPairLineValues(bi, partner, pairForce, pairGap);
                writeLineForce
                (
                    dir/(beams_[bi].name() + "_" + partner + ".dat"),
                    beams_[bi],
                    pairForce,
                    pairGap,
                    runTime,
                    partner
                );
            }
        }
    }
}


void Foam::contactOutput::writeLineForce
(
    const fileName& file,
    const beam& b,
    const vectorField& force,
    const scalarField& gap,
    const Time& runTime,
    const word& partner
)
{
    OFstream os(file);
    os.precision(12);
    os  << "# Line contact force (N/m) and gap (m; searchDistance where"
        << " none) of beam " << b.name();
    if (partner.size())
    {
        os  << " from its line contacts with " << partner;
    }
    os  << " at time " << runTime.timeName() << ", s the reference arc"
        << " length of the cell centre" << nl << "# s fx fy fz f gap" << nl;
    for (label i = 0; i < b.nCells(); ++i)
    {
        const label c = b.start() + i;
        const vector f(force[c]/b.cellLength());
        os  << (i + 0.5)*b.cellLength() << ' ' << f.x() << ' ' << f.y()
            << ' ' << f.z() << ' ' << mag(f) << ' ' << gap[c] << nl;
    }
}


// ************************************************************************* //
