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
Application
    beamMesh

Group
    grpMeshGenerationUtilities

Description
    Builds constant/polyMesh from constant/beamProperties: per beam a chain
    of nCells cells along its reference centreline, each cell a prism over
    the cross-section polygon (crossSectionPoints points, the beam's radius),
    so that the tubes show in ParaView. Per beam a cellZone named after the
    beam and the end patches <beam>_start and <beam>_end; the lateral faces
    of all beams form the wall patch 'surface'.

Usage
    \b beamMesh [OPTION]

    Options: the standard ones (-case \<dir\>, -help, ...). Input: the
    dictionary constant/beamProperties (README.md and beamCollection.H,
    beam.H, beamSection.H and the centreline types list its entries).
    Output: constant/polyMesh, replacing an existing one.

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "polyMesh.H"
#include "wallPolyPatch.H"
#include "IOdictionary.H"
#include "sigFpe.H"
#include "dictionaryChecks.H"
#include "beamCollection.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Build the tube mesh of the beams of constant/beamProperties"
    );
    argList::noParallel();

    #include "setRootCase.H"
    #include "createTime.H"

    // Non-finite numbers are detected and reported (bad input, a failed
    // load step), not trapped as a signal that ends the run
    sigFpe::unset();

    const IOdictionary properties
    (
        IOobject
        (
            "beamProperties",
            runTime.constant(),
            runTime,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    );
    dictionaryChecks::checkDuplicates(properties, IOdictionary::typeName);
    const beamCollection beams(properties);
    const label nSides = beams.nSides();

    // Faces: inner cross-sections first (upper-triangular order), then the
    // end faces beam by beam, then the lateral faces of all beams
    DynamicList<face> faces;
    DynamicList<label> owner;
    DynamicList<label> neighbour;

    auto section = [&](const label bi, const label j, const bool reversed)
    {
        face f(nSides);
        forAll(f, k)
        {
            f[k] = beams.pointIndex(bi, j, reversed ? nSides - k : k);
        }
        return f;
    };

    forAll(beams, bi)
    {
        const beam& b = beams[bi];
        for (label j = 1; j < b.nCells(); ++j)
        {
            faces.append(section(bi, j, false));
            owner.append(b.start() + j - 1);
            neighbour.append(b.start() + j);
        }
    }

    const label nInternal = faces.size();
    forAll(beams, bi)
    {
        const beam& b = beams[bi];
        faces.append(section(bi, 0, true));
        owner.append(b.start());
        faces.append(section(bi, b.nCells(), false));
        owner.append(b.start() + b.nCells() - 1);
    }

    const label surfaceStart = faces.size();
    forAll(beams, bi)
    {
        const beam& b = beams[bi];
        for (label i = 0; i < b.nCells(); ++i)
        {
            for (label k = 0; k < nSides; ++k)
            {
                faces.append
                (
                    face
                    ({
                        beams.pointIndex(bi, i, k),
                        beams.pointIndex(bi, i, k + 1),
                        beams.pointIndex(bi, i + 1, k + 1),
                        beams.pointIndex(bi, i + 1, k)
                    })
                );
                owner.append(b.start() + i);
            }
        }
    }
    const label nSurface = faces.size() - surfaceStart;

    polyMesh mesh
    (
        IOobject
        (
            polyMesh::defaultRegion,
            runTime.constant(),
            runTime,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        pointField(beams.points()),
        faceList(std::move(faces)),
        labelList(std::move(owner)),
        labelList(std::move(neighbour))
    );

    List<polyPatch*> patches(2*beams.size() + 1);
    forAll(beams, bi)
    {
        for (label e = 0; e < 2; ++e)
        {
            const label patchi = 2*bi + e;
            patches[patchi] = new polyPatch
            (
                beams[bi].name() + (e == 0 ? "_start" : "_end"),
                1,
                nInternal + patchi,
                patchi,
                mesh.boundaryMesh(),
                polyPatch::typeName
            );
        }
    }
    patches.last() = new wallPolyPatch
    (
        "surface",
        nSurface,
        surfaceStart,
        patches.size() - 1,
        mesh.boundaryMesh(),
        wallPolyPatch::typeName
    );
    mesh.addPatches(patches);

    List<cellZone*> zones(beams.size());
    forAll(beams, bi)
    {
        const beam& b = beams[bi];
        zones[bi] = new cellZone
        (
            b.name(),
            identity(b.nCells(), b.start()),
            bi,
            mesh.cellZones()
        );
    }
    mesh.addZones(List<pointZone*>(), List<faceZone*>(), zones);

    mesh.removeFiles();
    mesh.write();

    Info<< "Wrote mesh of " << beams.size() << " beam(s): "
        << mesh.nCells() << " cells, " << mesh.nPoints() << " points" << nl
        << "\nEnd\n" << endl;

    return 0;
}


// ************************************************************************* //
