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

#include "beamModel.H"
#include "beamEndFvPatchVectorField.H"
#include "rotationTools.H"
#include "pointIOField.H"
#include "calculatedFvPatchFields.H"
#include "zeroGradientFvPatchFields.H"
#include "wallPolyPatch.H"
#include "OSspecific.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::volVectorField Foam::beamModel::readField
(
    const fvMesh& mesh,
    const word& name
)
{
    const IOobject io
    (
        name,
        mesh.time().timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    );
    beamEndFvPatchVectorField::checkFieldFile(io, mesh);
    return volVectorField(io, mesh);
}


Foam::volVectorField Foam::beamModel::outputField
(
    const fvMesh& mesh,
    const word& name,
    const dimensionSet& dims
)
{
    // End patches carry the end-face values; on the lateral surface (a
    // wall) the values are the cell values, so they are not written
    wordList patchTypes
    (
        mesh.boundary().size(),
        calculatedFvPatchVectorField::typeName
    );
    forAll(mesh.boundary(), patchi)
    {
        if (isA<wallPolyPatch>(mesh.boundaryMesh()[patchi]))
        {
            patchTypes[patchi] = zeroGradientFvPatchVectorField::typeName;
        }
    }

    return volVectorField
    (
        IOobject
        (
            name,
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedVector(dims, Zero),
        patchTypes
    );
}


void Foam::beamModel::checkMesh() const
{
    bool ok = (mesh_.nCells() == beams_.nCells());
    for (const beam& b : beams_)
    {
        const label zonei = mesh_.cellZones().findZoneID(b.name());
        ok = ok && zonei >= 0
          && mesh_.cellZones()[zonei].size() == b.nCells()
          && mesh_.cellZones()[zonei][0] == b.start();
    }
    if (!ok)
    {
        FatalIOErrorInFunction(properties_)
            << "The mesh does not match the beams of " << properties_.name()
            << " (cell numbers or cellZones differ)." << nl
            << "Run beamMesh after changing " << properties_.name() << nl
            << exit(FatalIOError);
    }
}


Foam::label Foam::beamModel::endPatch(const beam& b, const label e) const
{
    const word name(b.name() + (e == 0 ? "_start" : "_end"));
    const label patchi = mesh_.boundaryMesh().findPatchID(name);
    if (patchi < 0)
    {
        FatalIOErrorInFunction(properties_)
            << "Patch " << name << " of beam " << b.name() << " is missing"
            << " from the mesh. Run beamMesh after changing "
            << properties_.name() << nl << exit(FatalIOError);
    }
    return patchi;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::beamModel::beamModel(const fvMesh& mesh)
:
    mesh_(mesh),
    properties_
    (
        IOobject
        (
            "beamProperties",
            mesh.time().constant(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    ),
    beams_(properties_),
    W_(readField(mesh, "W")),
    Theta_(readField(mesh, "Theta")),
    force_(outputField(mesh, "beamForce", dimForce)),
    moment_(outputField(mesh, "beamMoment", dimForce*dimLength)),
    system_(beams_.nCells()),
    wStored_(beams_.size()),
    LambdaStored_(beams_.size()),
    thetaStored_(beams_.size()),
    thetaEndStored_(beams_.size()),
    endsFile_()
{
    checkMesh();

    forAll(beams_, bi)
    {
        beam& b = beams_[bi];
        const label s = endPatch(b, 0);
        const label e = endPatch(b, 1);
        typedef beamEndFvPatchVectorField bc;
        b.setEnds
        (
            refCast<const bc>(W_.boundaryField()[s]),
            refCast<const bc>(W_.boundaryField()[e]),
            refCast<const bc>(Theta_.boundaryField()[s]),
            refCast<const bc>(Theta_.boundaryField()[e])
        );

        // Initial (or restart) state from the cell values
        b.setState
        (
            vectorField(SubList<vector>(W_.primitiveField(), b.nCells(),
                b.start())),
            vectorField(SubList<vector>(Theta_.primitiveField(), b.nCells(),
                b.start()))
        );

        // The rotation vectors as read are the references for continuity
        thetaStored_[bi] =
            SubList<vector>(Theta_.primitiveField(), b.nCells(), b.start());
        thetaEndStored_[bi][0] = Theta_.boundaryField()[s][0];
        thetaEndStored_[bi][1] = Theta_.boundaryField()[e][0];
    }

    // End nodes of the initial state
    assemble(mesh.time().value(), false);
    storeState();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::beamSystem& Foam::beamModel::assemble
(
    const scalar t,
    const bool jac,
    const scalar tPrescribed
)
{
    system_.reset();
    for (beam& b : beams_)
    {
        b.assemble(t, system_, jac, tPrescribed);
    }
    return system_;
}


bool Foam::beamModel::endsConverged() const
{
    for (const beam& b : beams_)
    {
        if (!b.endsConverged())
        {
            return false;
        }
    }
    return true;
}


void Foam::beamModel::correct
(
    const UList<vector>& dw,
    const UList<vector>& dpsi
)
{
    for (beam& b : beams_)
    {
        b.correct(dw, dpsi);
    }
}


void Foam::beamModel::storeState()
{
    forAll(beams_, bi)
    {
        const beam& b = beams_[bi];
        wStored_[bi] = b.w();
        LambdaStored_[bi] = b.Lambda();

        vectorField& theta = thetaStored_[bi];
        forAll(theta, i)
        {
            theta[i] = rotation::unwrap
            (
                rotation::log(b.Lambda()[i] & b.Lambda0()[i].T()),
                theta[i]
            );
        }
        for (label e = 0; e < 2; ++e)
        {
            thetaEndStored_[bi][e] = rotation::unwrap
            (
                rotation::log(b.end(e).Lambda & b.Lambda0End(e).T()),
                thetaEndStored_[bi][e]
            );
        }
    }
}


void Foam::beamModel::restoreState()
{
    forAll(beams_, bi)
    {
        beams_[bi].wRef() = wStored_[bi];
        beams_[bi].LambdaRef() = LambdaStored_[bi];
    }
    // Re-evaluate end nodes and faces of the restored state
    assemble(mesh_.time().value(), false);
}


void Foam::beamModel::updateFields()
{
    vectorField& W = W_.primitiveFieldRef();
    vectorField& Theta = Theta_.primitiveFieldRef();
    vectorField& F = force_.primitiveFieldRef();
    vectorField& M = moment_.primitiveFieldRef();

    vectorField n, m;
    forAll(beams_, bi)
    {
        const beam& b = beams_[bi];
        b.cellResultants(n, m);
        for (label i = 0; i < b.nCells(); ++i)
        {
            const label c = b.start() + i;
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
        for (label e = 0; e < 2; ++e)
        {
            const label patchi = endPatch(b, e);
            const beam::endNode& node = b.end(e);
            const beamFace& f = b.faces()[e == 0 ? 0 : b.nCells()];

            W_.boundaryFieldRef()[patchi] == (node.r - b.r0End(e));
            Theta_.boundaryFieldRef()[patchi] == thetaEndStored_[bi][e];
            force_.boundaryFieldRef()[patchi] == f.n;
            moment_.boundaryFieldRef()[patchi] == f.m;
        }
    }
}


void Foam::beamModel::writeEnds()
{
    if (!endsFile_.valid())
    {
        const fileName dir
        (
            mesh_.time().globalPath()/"postProcessing"
           /mesh_.time().timeName(mesh_.time().startTime().value())
        );
        mkDir(dir);
        endsFile_.reset(new OFstream(dir/"beamEnds.dat"));
        OFstream& os = endsFile_();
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
        os  << nl;
    }

    OFstream& os = endsFile_();
    os.precision(12);
    os  << mesh_.time().value();
    forAll(beams_, bi)
    {
        const beam& b = beams_[bi];
        for (label e = 0; e < 2; ++e)
        {
            const beam::endNode& node = b.end(e);
            const beamFace& f = b.faces()[e == 0 ? 0 : b.nCells()];
            const vector v[4] =
            {
                node.r - b.r0End(e),
                thetaEndStored_[bi][e],
                f.n,
                f.m
            };
            for (const vector& q : v)
            {
                os  << ' ' << q.x() << ' ' << q.y() << ' ' << q.z();
            }
        }
    }
    os  << endl;
}


void Foam::beamModel::writePoints() const
{
    pointIOField points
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
        beams_.points()
    );
    points.write();
}


// ************************************************************************* //
