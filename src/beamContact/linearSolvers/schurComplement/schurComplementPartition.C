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
    The partition of schurComplement's solve: the interiors of the ranks
    and the separator (rowPartition's), and the cells each rank solves for.

\*---------------------------------------------------------------------------*/

#include "schurComplement.H"
#include "rowPartition.H"
#include "Pstream.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::beamLinearSolvers::schurComplement::partition
(
    const beamSystem& system
)
{
    // The system's (the rows' partition of the run, made by the Newton
    // solver), else one of its pattern alone
    rowPartition own;
    const bool given = system.rowRanks().size() == system.nCells();
    if (!given)
    {
        own.update(system, UList<point>());
    }
    const labelList& rank = given ? system.rowRanks() : own.rank();
    const boolList& separator = given ? system.separator() : own.separator();
    rowRank_ = rank;
    part_.setSize(system.nCells());
    forAll(part_, c)
    {
        part_[c] = separator[c] ? -1 : rank[c];
    }
    setParts();
}


void Foam::beamLinearSolvers::schurComplement::setParts()
{
    ++partVersion_;
    const label nProcs = Pstream::nProcs();
    labelList counts(nProcs + 1, 0);
    for (const label p : part_)
    {
        ++counts[p < 0 ? nProcs : p];
    }
    solvedCells_.setSize(nProcs);
    forAll(solvedCells_, p)
    {
        solvedCells_[p].setSize
        (
            counts[p] + (p == separatorRank() ? counts[nProcs] : 0)
        );
    }
    separator_.setSize(counts[nProcs]);
    separatorIndex_.setSize(part_.size());
    separatorIndex_ = -1;
    labelList fill(nProcs + 1, 0);
    forAll(part_, c)
    {
        if (part_[c] < 0)
        {
            separatorIndex_[c] = fill[nProcs];
            separator_[fill[nProcs]++] = c;
        }
        else
        {
            solvedCells_[part_[c]][fill[part_[c]]++] = c;
        }
    }
    // The separator rank also gives the separator's corrections
    const label s = separatorRank();
    forAll(separator_, k)
    {
        solvedCells_[s][counts[s] + k] = separator_[k];
    }
}


// ************************************************************************* //
