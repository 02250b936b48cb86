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

Description
    beamModel's output of every converged step: the postProcessing tables
    reactions.dat (the supports' forces and moments) and beamEnds.dat
    (the end values of every beam), the integrator's energies and the
    contact kinds' rows, all written by the master; each row built in a
    buffer and written in one call (tableText).

\*---------------------------------------------------------------------------*/

#include "beamModel.H"
#include "postProcessingFile.H"
#include "tableText.H"
#include "beamEndFvPatchVectorField.H"
#include "StringStream.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::beamModel::endHolds
(
    const label bi,
    const label e,
    const bool rotation
) const
{
    const volVectorField& fld = rotation ? Theta_ : W_;
    return
        refCast<const beamEndFvPatchVectorField>
        (
            fld.boundaryField()[endPatch(bi, e)]
        ).holds() != beamEndFvPatchVectorField::hold::none;
}


void Foam::beamModel::writeReactions()
{
    if (!Pstream::master())
    {
        return;
    }
    if (!reactionsFile_.valid())
    {
        OStringStream os;
        os  << "# Reactions of the supports: force R (N) and moment M (N m)"
            << " that the support exerts on the beam at each end that holds"
            << " a displacement or rotation component; R = -n at the start,"
            << " +n at the end (n, m of beamEnds.dat), zero where the"
            << " condition of W (R) or Theta (M) holds nothing" << nl
            << "# time";
        forAll(beams_, bi)
        {
            const beam& b = beams_[bi];
            for (label e = 0; e < 2; ++e)
            {
                if (!endHolds(bi, e, false) && !endHolds(bi, e, true))
                {
                    continue;
                }
                for (const word q : {"R", "M"})
                {
                    for (const char c : {'x', 'y', 'z'})
                    {
                        os  << ' ' << b.name() << '_'
                            << (e == 0 ? "start" : "end") << '_' << q << c;
                    }
                }
            }
        }
        reactionsFile_ =
            postProcessingFile(mesh_.time(), "reactions.dat", os.str());
    }

    tableText row;
    row << mesh_.time().value();
    forAll(beams_, bi)
    {
        const beam& b = beams_[bi];
        for (label e = 0; e < 2; ++e)
        {
            const bool holdsW = endHolds(bi, e, false);
            const bool holdsTheta = endHolds(bi, e, true);
            if (!holdsW && !holdsTheta)
            {
                continue;
            }

            // The end face's resultants are those of the part beyond the
            // face on the part before it: the support at the start exerts
            // -n, -m on the beam, the support at the end +n, +m
            // (of the state where the step evaluated its forces, if inside
            // the step: the reactions that acted over it)
            const beamFace& f = b.faces()[e == 0 ? 0 : b.nCells()];
            const bool inside = evaluatedEnds_.size();
            const vector n = inside ? evaluatedEnds_[bi][2*e] : f.n;
            const vector m = inside ? evaluatedEnds_[bi][2*e + 1] : f.m;
            const scalar sign = e == 0 ? -1 : 1;
            const vector v[2] =
            {
                holdsW ? vector(sign*n) : vector(Zero),
                holdsTheta ? vector(sign*m) : vector(Zero)
            };
            row << v[0] << v[1];
        }
    }
    row << '\n';
    row.writeTo(reactionsFile_());
}


void Foam::beamModel::writeStep()
{
    // The files are written once, by the master, which holds the state of
    // every beam (the faces of the converged state: beamModel::assemble);
    // the rows of contacts.dat are built on the last rank meanwhile
    if (Pstream::master())
    {
        writeEnds();
    }
    writeReactions();
    if (integrator_->dynamic())
    {
        scalar contactEnergy = 0;
        for (const contactKind& k : contact_)
        {
            contactEnergy += k.energy();
        }
        integrator_->writeStep(mesh_.time(), contactEnergy);
    }

    if (contactOutput_.valid())
    {
        contactOutput_->writeStep(mesh_.time());
    }
    for (contactKind& k : contact_)
    {
        if (Pstream::master())
        {
            k.writeStep(mesh_.time());
        }
        k.recordPenetrations(*penetrations_, mesh_.time().value());
    }
}


void Foam::beamModel::writeEnds()
{
    if (!endsFile_.valid())
    {
        OStringStream os;
        os  << "# End values of the beams: displacement W (m), rotation"
            << " vector Theta (rad), force n and moment m (spatial) on the"
            << " end face" << nl << "# time";
        for (const beam& b : beams_)
        {
            for (const word end : {"start", "end"})
            {
                for (const word q : {"W", "Theta", "n", "m"})
                {
                    for (const char c : {'x', 'y', 'z'})
                    {
                        os  << ' ' << b.name() << '_' << end << '_' << q << c;
                    }
                }
            }
        }
        endsFile_ = postProcessingFile(mesh_.time(), "beamEnds.dat", os.str());
    }

    tableText row;
    row << mesh_.time().value();
    forAll(beams_, bi)
    {
        const beam& b = beams_[bi];
        for (label e = 0; e < 2; ++e)
        {
            const beam::endNode& node = b.end(e);
            const beamFace& f = b.faces()[e == 0 ? 0 : b.nCells()];
            row << vector(node.r - b.r0End(e)) << thetaEndStored_[bi][e]
                << f.n << f.m;
        }
    }
    row << '\n';
    row.writeTo(endsFile_());
}


// ************************************************************************* //
