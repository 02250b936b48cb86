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
#include "dictionaryChecks.H"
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
    splitBeams(mesh);
    beamEndFvPatchVectorField::checkFieldFile(io, mesh);
    volVectorField field(io, mesh);

    // W is a displacement (m), Theta a rotation vector (rad, dimensionless)
    const dimensionSet dims(name == "W" ? dimLength : dimless);
    if (field.dimensions() != dims)
    {
        FatalErrorInFunction
            << "Entry 'dimensions' " << field.dimensions() << " in file "
            << io.objectPath() << " must be " << dims << " ("
            << (name == "W" ? "a displacement in m" : "a rotation in rad")
            << ")" << nl << exit(FatalError);
    }
    return field;
}


template<class Type>
Foam::GeometricField<Type, Foam::fvPatchField, Foam::volMesh>
Foam::beamModel::outputField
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
        calculatedFvPatchField<Type>::typeName
    );
    forAll(mesh.boundary(), patchi)
    {
        if (isA<wallPolyPatch>(mesh.boundaryMesh()[patchi]))
        {
            patchTypes[patchi] = zeroGradientFvPatchField<Type>::typeName;
        }
    }

    return GeometricField<Type, fvPatchField, volMesh>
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
        dimensioned<Type>(dims, Zero),
        patchTypes
    );
}


void Foam::beamModel::findEndPatches()
{
    forAll(beams_, bi)
    {
        const beam& b = beams_[bi];
        for (label e = 0; e < 2; ++e)
        {
            const word name(b.name() + (e == 0 ? "_start" : "_end"));
            const label patchi = mesh_.boundaryMesh().findPatchID(name);
            if (patchi < 0)
            {
                FatalIOErrorInFunction(properties_)
                    << "Patch " << name << " of beam " << b.name()
                    << " is missing from the mesh. Run beamMesh after"
                    << " changing " << properties_.name() << nl
                    << exit(FatalIOError);
            }
            endPatches_[2*bi + e] = patchi;
        }
    }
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
            fileName::null,
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            true,
            true                // global: the case's, in a parallel run
        )
    ),
    beams_(properties_),
    W_(readField(mesh, "W")),
    Theta_(readField(mesh, "Theta")),
    force_(outputField<vector>(mesh, "beamForce", dimForce)),
    moment_(outputField<vector>(mesh, "beamMoment", dimForce*dimLength)),
    integrator_(timeIntegrator::New(mesh, beams_, properties_)),
    storedTime_(mesh.time().value()),
    wStored_(beams_.size()),
    LambdaStored_(beams_.size()),
    thetaStored_(beams_.size()),
    thetaEndStored_(beams_.size()),
    contact_(),
    contactOutput_(),
    penetrations_(),
    contactForce_(),
    contactGap_(),
    endsFile_(),
    reactionsFile_(),
    evaluatedEnds_(),
    pointAddressing_(),
    endPatches_(2*beams_.size()),
    largestResultant_(0),
    endsConverged_(true),
    timer_(),
    communicationTime_(0)
{
    dictionaryChecks::checkDuplicates(properties_, IOdictionary::typeName);
    startParallel();
    checkMesh();
    findEndPatches();
    const bool referencePoints =
        mesh.pointsInstance() == mesh.time().constant();
    if (referencePoints)
    {
        checkPoints();
    }

    if (properties_.found("contact"))
    {
        const dictionary& contactDict =
            dictionaryChecks::subDict(properties_, "contact");
        contact_ = contactKind::New(contactDict, beams_, mesh.time());
        penetrations_.reset(new penetrationMonitor(contactDict));
        contactOutput_.reset
        (
            new contactOutput
            (
                beams_,
                contact_,
                contactKind::searchDistance(contactDict, beams_)
            )
        );
        contactForce_.reset
        (
            new volVectorField
            (
                outputField<vector>(mesh, "contactForce", dimForce)
            )
        );
        contactGap_.reset
        (
            new volScalarField
            (
                outputField<scalar>(mesh, "contactGap", dimLength)
            )
        );
    }

    // The state of every beam, also of the other ranks' beams (whose
    // curves the contact reads); the rotation vectors as read are the
    // references for continuity
    const List<vector> W(beams_.allCells(W_.primitiveField()));
    const List<vector> Theta(beams_.allCells(Theta_.primitiveField()));
    const List<vector> ThetaEnds(allEnds(Theta_));
    forAll(beams_, bi)
    {
        beam& b = beams_[bi];
        const label s = endPatch(bi, 0);
        const label e = endPatch(bi, 1);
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
            vectorField(SubList<vector>(W, b.nCells(), b.start())),
            vectorField(SubList<vector>(Theta, b.nCells(), b.start()))
        );
        thetaStored_[bi] = SubList<vector>(Theta, b.nCells(), b.start());
        thetaEndStored_[bi][0] = ThetaEnds[2*bi];
        thetaEndStored_[bi][1] = ThetaEnds[2*bi + 1];
    }

    readExactState();

    // A beam that cannot be held through contact must be held by its ends
    // (in a quasi-static run: with inertia a free beam moves as it should)
    for (label bi = 0; bi < beams_.size() && !integrator_->dynamic(); ++bi)
    {
        bool held = false;
        for (const contactKind& k : contact_)
        {
            held = held || k.holds(bi);
        }
        if (!held)
        {
            beams_[bi].checkSupports();
        }
    }

    // End nodes of the initial state (the points of a restart are of
    // that); the contacts of a restart, or of a search
    evaluate(mesh.time().value());
    if (!referencePoints)
    {
        checkPoints();
    }
    if (contact_.size())
    {
        for (contactKind& k : contact_)
        {
            if (integrator_->dynamic())
            {
                k.setDynamic();
            }
        }
        startContact(properties_.subDict("contact"));
    }
    if (integrator_->dynamic())
    {
        // The forces of the start state (no inertia at the start time)
        // give the accelerations of the start
        beamSystem forces(beams_.nCells());
        assemble(forces, mesh.time().value(), false);
        integrator_->start(forces);
    }
    storeState();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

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


void Foam::beamModel::orthonormaliseRotations()
{
    for (beam& b : beams_)
    {
        b.orthonormaliseRotations();
    }
}


void Foam::beamModel::storeState()
{
    const scalar t = mesh_.time().value();
    if (integrator_->evaluationTime(t) != t)
    {
        evaluateStepEnd(t);
    }
    else
    {
        evaluatedEnds_.clear();
    }
    integrator_->storeState(t);
    if (integrator_->dynamic())
    {
        for (beam& b : beams_)
        {
            b.viscous().keepStrains(b.faces());
        }

        // The reactions of the contact constraints of a step are its
        // impulses (not those of the start: a restart has them removed)
        if (t > storedTime_)
        {
            List<vector> Fn(beams_.nCells(), Zero), Fm(Fn);
            for (const contactKind& k : contact_)
            {
                k.addReactions(Fn, Fm);
            }
            integrator_->removeReactions(Fn, Fm);
        }
    }
    storedTime_ = t;
    forAll(beams_, bi)
    {
        const beam& b = beams_[bi];
        wStored_[bi] = b.w();
        LambdaStored_[bi] = b.Lambda();

        // (the cells' rotation vectors only of this rank's beams: its
        // fields; the end nodes' of every beam, the master's beamEnds.dat)
        vectorField& theta = thetaStored_[bi];
        for (label i = 0; i < theta.size() && beams_.local(bi); ++i)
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
    for (contactKind& k : contact_)
    {
        k.storeState();
    }
}


void Foam::beamModel::restoreState()
{
    forAll(beams_, bi)
    {
        beams_[bi].wRef() = wStored_[bi];
        beams_[bi].LambdaRef() = LambdaStored_[bi];
    }
    for (contactKind& k : contact_)
    {
        k.restoreState();
    }
    integrator_->restoreState();
    // Re-evaluate end nodes and faces of the restored state
    evaluate(mesh_.time().value());
}


// ************************************************************************* //
