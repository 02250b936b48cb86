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
#include <mpi.h>
#include <vector>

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
    rankOffsets_ = cells.offsets();
    setRowsOfBeams();
}


void Foam::beamCollection::correct
(
    const UList<vector>& dw,
    const UList<vector>& dpsi
)
{
    forAll(*this, bi)
    {
        if (local_[bi])
        {
            operator[](bi).correct(dw, dpsi);
        }
    }
    if (!Pstream::parRun())
    {
        return;
    }

    // The 12 numbers of a cell: w, then Lambda by rows
    static const label nState = 12;
    states_.setSize(nState*nCells_);
    forAll(*this, bi)
    {
        if (local_[bi])
        {
            const beam& b = operator[](bi);
            scalar* s = &states_[nState*b.start()];
            forAll(b.w(), i)
            {
                s = std::copy(b.w()[i].cdata(), b.w()[i].cdata() + 3, s);
                s = std::copy
                (
                    b.Lambda()[i].cdata(), b.Lambda()[i].cdata() + 9, s
                );
            }
        }
    }
    const label nProcs = Pstream::nProcs();
    std::vector<int> counts(nProcs), displacements(nProcs);
    for (label p = 0; p < nProcs; ++p)
    {
        displacements[p] = nState*rankOffsets_[p];
        counts[p] = nState*(rankOffsets_[p + 1] - rankOffsets_[p]);
    }
    MPI_Allgatherv
    (
        MPI_IN_PLACE, 0, MPI_DATATYPE_NULL, states_.data(), counts.data(),
        displacements.data(), MPI_DOUBLE, MPI_COMM_WORLD
    );
    forAll(*this, bi)
    {
        if (!local_[bi])
        {
            beam& b = operator[](bi);
            const scalar* s = &states_[nState*b.start()];
            vectorField& w = b.wRef();
            tensorField& Lambda = b.LambdaRef();
            forAll(w, i)
            {
                std::copy(s, s + 3, w[i].data());
                std::copy(s + 3, s + nState, Lambda[i].data());
                s += nState;
            }
        }
    }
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
