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

#include "beamCollection.H"
#include "polyMesh.H"
#include "globalIndex.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::beamCollection::distribute(const polyMesh& mesh)
{
    const word advice
    (
        "Run beamDecompose, then decomposePar -force, with method manual"
        " and manualCoeffs { dataFile \"cellDecomposition\"; } in"
        " system/decomposeParDict"
    );

    // A beam is on this rank if its cellZone has cells here; all or none
    label first = -1;
    label last = -1;
    nLocalCells_ = 0;
    forAll(*this, bi)
    {
        const beam& b = operator[](bi);
        const label zonei = mesh.cellZones().findZoneID(b.name());
        const label n = zonei < 0 ? 0 : mesh.cellZones()[zonei].size();
        if (n != 0 && n != b.nCells())
        {
            FatalErrorInFunction
                << "Beam " << b.name() << " has " << n << " of its "
                << b.nCells() << " cells on processor " << Pstream::myProcNo()
                << ": every beam must be whole on one rank. " << advice
                << nl << exit(FatalError);
        }
        local_[bi] = (n != 0);
        if (local_[bi])
        {
            if (first < 0)
            {
                first = bi;
            }
            else if (last != bi - 1)
            {
                FatalErrorInFunction
                    << "Processor " << Pstream::myProcNo() << " holds beams "
                    << operator[](first).name() << " .. "
                    << operator[](last).name() << " and " << b.name()
                    << " but not the beams between them in "
                    << "constant/beamProperties: each rank must hold a"
                    << " contiguous run of beams. " << advice << nl
                    << exit(FatalError);
            }
            last = bi;
            nLocalCells_ += n;
        }
    }
    if (first < 0)
    {
        FatalErrorInFunction
            << "Processor " << Pstream::myProcNo() << " holds no beam: run"
            << " on at most as many ranks as there are beams (" << size()
            << "). " << advice << nl << exit(FatalError);
    }
    if (nLocalCells_ != mesh.nCells())
    {
        FatalErrorInFunction
            << "Processor " << Pstream::myProcNo() << " has "
            << mesh.nCells() << " cells, its beams " << nLocalCells_
            << ": the processor mesh is not one of the beams. " << advice
            << nl << exit(FatalError);
    }
    offset_ = operator[](first).start();

    // Rank r's cells must follow those of rank r - 1: the serial order
    const globalIndex cells(nLocalCells_);
    if (cells.offset(Pstream::myProcNo()) != offset_)
    {
        FatalErrorInFunction
            << "The beams of processor " << Pstream::myProcNo() << " start"
            << " with " << operator[](first).name() << " (cell " << offset_
            << " of the serial mesh), but the ranks before it hold "
            << cells.offset(Pstream::myProcNo()) << " cells: the ranks must"
            << " hold the beams in the order of constant/beamProperties. "
            << advice << nl << exit(FatalError);
    }
    setRowsOfBeams();
}


Foam::List<Foam::vector> Foam::beamCollection::allCells
(
    const UList<vector>& field
) const
{
    if (!Pstream::parRun())
    {
        return field;
    }
    // Each value comes from one rank: the sums are exact
    List<vector> all(nCells_, Zero);
    SubList<vector>(all, field.size(), offset_) = field;
    Pstream::listCombineGather(all, plusEqOp<vector>());
    Pstream::listCombineScatter(all);
    return all;
}


// ************************************************************************* //
