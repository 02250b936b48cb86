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
#include "labelIOList.H"
#include "processorPolyPatch.H"

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::beamModel::splitBeams(const fvMesh& mesh)
{
    for (const polyPatch& pp : mesh.boundaryMesh())
    {
        const processorPolyPatch* proc = isA<processorPolyPatch>(pp);
        if (!proc || pp.empty())
        {
            continue;
        }
        const label zonei = mesh.cellZones().whichZone(pp.faceCells()[0]);
        FatalErrorInFunction
            << "Beam "
            << (zonei < 0 ? word("?") : mesh.cellZones()[zonei].name())
            << " is split across ranks: processor " << proc->myProcNo()
            << " shares faces with processor " << proc->neighbProcNo()
            << " (patch " << pp.name() << "), but every beam must be whole"
            << " on one rank. Run beamDecompose, then decomposePar -force,"
            << " with method manual and manualCoeffs { dataFile"
            << " \"cellDecomposition\"; } in system/decomposeParDict" << nl
            << exit(FatalError);
    }
}


void Foam::beamModel::startParallel()
{
    if (!Pstream::parRun())
    {
        return;
    }
    beams_.distribute(mesh_);

    pointAddressing_ = labelIOList
    (
        IOobject
        (
            "pointProcAddressing",
            mesh_.facesInstance(),
            polyMesh::meshSubDir,
            mesh_,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    );
}


Foam::List<Foam::vector> Foam::beamModel::allEnds
(
    const volVectorField& field
) const
{
    List<vector> ends(2*beams_.size(), Zero);
    forAll(beams_, bi)
    {
        if (beams_.local(bi))
        {
            for (label e = 0; e < 2; ++e)
            {
                ends[2*bi + e] =
                    field.boundaryField()[endPatch(bi, e)][0];
            }
        }
    }
    if (Pstream::parRun())
    {
        Pstream::listCombineGather(ends, plusEqOp<vector>());
        Pstream::listCombineScatter(ends);
    }
    return ends;
}


Foam::tmp<Foam::pointField> Foam::beamModel::meshPoints
(
    const tmp<pointField>& tubePoints
) const
{
    if (!Pstream::parRun())
    {
        return tubePoints;
    }
    return tmp<pointField>
    (
        new pointField(UIndirectList<point>(tubePoints(), pointAddressing_))
    );
}


// ************************************************************************* //
