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
    beamModel's output at write times: the fields of its beams and the
    state to the last bit for a restart (uniform/beamState), and the
    reading of that state. The tables of every step: beamModelTables.C.

\*---------------------------------------------------------------------------*/

#include "beamModel.H"
#include "uniformState.H"
#include "asciiIOField.H"
#include "pointField.H"
#include "charconvNumPut.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace
{
    // Every stream opened once this library is loaded writes its numbers
    // with to_chars: the characters of printf, about four times faster
    // (charconvNumPut.H); output is most of the time of many runs
    const bool charconvNumPutInstalled = (Foam::useCharconvNumPut(), true);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::beamModel::updateFields()
{
    integrator_->updateFields();

    vectorField& W = W_.primitiveFieldRef();
    vectorField& Theta = Theta_.primitiveFieldRef();
    vectorField& F = force_.primitiveFieldRef();
    vectorField& M = moment_.primitiveFieldRef();

    // (the beams of this rank: cells from its offset in a parallel run)
    vectorField n, m;
    forAll(beams_, bi)
    {
        const beam& b = beams_[bi];
        if (!beams_.local(bi))
        {
            continue;
        }
        b.cellResultants(n, m);
        for (label i = 0; i < b.nCells(); ++i)
        {
            const label c = b.start() - beams_.offset() + i;
            W[c] = b.w()[i];
            Theta[c] = thetaStored_[bi][i];
            F[c] = n[i];
            M[c] = m[i];
        }
    }

    // Lateral surface and other patches: the cell values
    forAll(mesh_.boundary(), patchi)
    {
        for (volVectorField* fld : {&W_, &Theta_, &force_, &moment_})
        {
            fvPatchVectorField& pf = fld->boundaryFieldRef()[patchi];
            pf == pf.patchInternalField();
        }
    }

    // End patches: the end-node values
    forAll(beams_, bi)
    {
        const beam& b = beams_[bi];
        for (label e = 0; e < 2 && beams_.local(bi); ++e)
        {
            const label patchi = endPatch(bi, e);
            const beam::endNode& node = b.end(e);
            const beamFace& f = b.faces()[e == 0 ? 0 : b.nCells()];

            W_.boundaryFieldRef()[patchi] == (node.r - b.r0End(e));
            Theta_.boundaryFieldRef()[patchi] == thetaEndStored_[bi][e];
            force_.boundaryFieldRef()[patchi] == f.n;
            moment_.boundaryFieldRef()[patchi] == f.m;
        }
    }

    if (contactForce_.valid())
    {
        // (of all cells: the contact state is that of every rank; this
        // rank's cells in a parallel run)
        vectorField force(beams_.nCells(), Zero);
        scalarField gap(beams_.nCells(), contactOutput_->noGap());
        for (const contactKind& k : contact_)
        {
            k.addCellValues(force, gap);
        }
        contactForce_->primitiveFieldRef() = SubField<vector>
        (
            force, beams_.nLocalCells(), beams_.offset()
        );
        contactGap_->primitiveFieldRef() = SubField<scalar>
        (
            gap, beams_.nLocalCells(), beams_.offset()
        );
        contactForce_->correctBoundaryConditions();
        contactGap_->correctBoundaryConditions();
        forAll(mesh_.boundary(), patchi)
        {
            fvPatchVectorField& pf = contactForce_->boundaryFieldRef()[patchi];
            pf == pf.patchInternalField();
            fvPatchScalarField& pg = contactGap_->boundaryFieldRef()[patchi];
            pg == pg.patchInternalField();
        }
    }
}


void Foam::beamModel::readExactState()
{
    dictionary state;
    if (!uniformState::read(mesh_.time(), "beamState", state))
    {
        return;
    }
    for (beam& b : beams_)
    {
        const dictionary* dictPtr = state.findDict(b.name());
        if (!dictPtr)
        {
            continue;
        }
        const vectorField w(dictPtr->get<vectorField>("w"));
        const tensorField Lambda(dictPtr->get<tensorField>("Lambda"));

        // Used where it is the state of the fields to their written
        // digits (at least 6); fields edited since are the user's state
        bool same = w.size() == b.nCells() && Lambda.size() == b.nCells();
        const scalar tol = 1e-5*(b.length() + max(mag(b.w())));
        for (label i = 0; same && i < b.nCells(); ++i)
        {
            same =
                mag(w[i] - b.w()[i]) <= tol
             && mag(Lambda[i] - b.Lambda()[i]) <= 1e-5;
        }
        if (same)
        {
            b.wRef() = w;
            b.LambdaRef() = Lambda;
        }
        else
        {
            Info<< "beam " << b.name() << ": "
                << mesh_.time().relativePath(state.name())
                << " does not match W and Theta: starting from the fields"
                << endl;
        }
    }
}


void Foam::beamModel::write() const
{
    const asciiIOField<point> points
    (
        IOobject
        (
            "points",
            mesh_.time().timeName(),
            polyMesh::meshSubDir,
            mesh_,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        meshPoints(beams_.points())()
    );
    points.write();

    // The state to the last bit, whatever the writePrecision: a restart
    // from W and Theta alone rebuilds Lambda = exp(Theta) Lambda0, which
    // differs from the multiplicatively updated rotations in the last bits.
    // Each rank formats its own beams (contiguous, in rank order)
    uniformState::writeParts
    (
        uniformState::io(mesh_.time(), "beamState", false),
        [this](Ostream& os)
        {
            forAll(beams_, bi)
            {
                if (!beams_.local(bi))
                {
                    continue;
                }
                const beam& b = beams_[bi];
                os.beginBlock(b.name());
                os.writeKeyword("w");
                if (!asciiIOField<vector>::writeList(os, b.w()))
                {
                    os << b.w();
                }
                os.endEntry();
                os.writeKeyword("Lambda");
                if (!asciiIOField<tensor>::writeList(os, b.Lambda()))
                {
                    os << b.Lambda();
                }
                os.endEntry();
                integrator_->write(os, bi);
                os.endBlock() << nl;
            }
        }
    );

    for (const contactKind& k : contact_)
    {
        k.write(mesh_.time());
    }
    if (contactOutput_.valid() && Pstream::master())
    {
        contactOutput_->writeLineForces(mesh_.time());
    }
}


// ************************************************************************* //
