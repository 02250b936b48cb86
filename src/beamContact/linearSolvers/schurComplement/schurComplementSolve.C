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
    schurComplement's solves: the right-hand side reduced to the separator,
    the back substitution and the corrections of all cells on every rank.

\*---------------------------------------------------------------------------*/

#include "schurComplement.H"
#include "IPstream.H"
#include "OPstream.H"

#include <mpi.h>
#include <vector>
#include <algorithm>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::beamLinearSolvers::schurComplement::reduce
(
    const UList<vector>& Rn,
    const UList<vector>& Rm
)
{
    const label me = Pstream::myProcNo();
    const labelList& order = interior_.order();
    forAll(order, i)
    {
        const label c = localCells_[order[i]];
        const bool own = part_[c] == me;
        for (int a = 0; a < 3; ++a)
        {
            x_[6*i + a] = own ? -Rn[c][a] : 0;
            x_[6*i + 3 + a] = own ? -Rm[c][a] : 0;
        }
    }
    interior_.forwardSubstitute(x_);
}


void Foam::beamLinearSolvers::schurComplement::finish
(
    List<vector>& dw,
    List<vector>& dpsi
)
{
    clockTime timer;
    interior_.backSubstitute(x_);

    // This rank's corrections: its interior cells ascending (the separator
    // rank's followed by the separator)
    const label me = Pstream::myProcNo();
    const label nProcs = Pstream::nProcs();
    const labelList& order = interior_.order();
    labelList at(order.size());
    forAll(order, i)
    {
        at[order[i]] = i;
    }
    std::vector<int> counts(nProcs), displacements(nProcs + 1, 0);
    for (label p = 0; p < nProcs; ++p)
    {
        counts[p] = 6*solvedCells_[p].size();
        displacements[p + 1] = displacements[p] + counts[p];
    }
    scalarList all(displacements[nProcs]);
    scalar* mine = &all[displacements[me]];
    for (const label c : solvedCells_[me])
    {
        if (part_[c] == me)
        {
            const label i = at[localIndex_[c]];
            mine = std::copy(&x_[6*i], &x_[6*i] + 6, mine);
        }
    }
    if (solvesSeparator())
    {
        std::copy(xS_.begin(), xS_.begin() + 6*separator_.size(), mine);
    }
    interiorTime_ += timer.timeIncrement();

    // The corrections of all cells on every rank: one MPI_Allgatherv
    if (Pstream::parRun())
    {
        MPI_Allgatherv
        (
            MPI_IN_PLACE, 0, MPI_DATATYPE_NULL, all.data(), counts.data(),
            displacements.data(), MPI_DOUBLE, MPI_COMM_WORLD
        );
    }
    const label nCells = part_.size();
    dw.setSize(nCells);
    dpsi.setSize(nCells);
    for (label p = 0; p < nProcs; ++p)
    {
        const scalar* xp = &all[displacements[p]];
        for (const label c : solvedCells_[p])
        {
            dw[c] = vector(xp[0], xp[1], xp[2]);
            dpsi[c] = vector(xp[3], xp[4], xp[5]);
            xp += 6;
        }
    }
    commTime_ += timer.timeIncrement();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::beamLinearSolvers::schurComplement::solveAgain
(
    const UList<vector>& Rn,
    const UList<vector>& Rm,
    List<vector>& dw,
    List<vector>& dpsi
)
{
    if (fellBack_)
    {
        fallback_->solveAgain(Rn, Rm, dw, dpsi);
        return;
    }
    // The residuals of the factorised system (its lists: the same answer
    // on every rank): its separator solution is in x_ already
    if (pending_ && Rn.cdata() == pendingRn_ && Rm.cdata() == pendingRm_)
    {
        pending_ = false;
        finish(dw, dpsi);
        return;
    }
    pending_ = false;

    clockTime timer;
    reduce(Rn, Rm);
    interiorTime_ += timer.timeIncrement();

    // The reduced right-hand sides to the separator rank, its separator
    // solution of each rank's cells back
    const label n = local_->nCells();
    const label nPivots = interior_.nPivots();
    SubList<scalar> xG(x_, 6*(n - nPivots), 6*nPivots);
    const label me = Pstream::myProcNo();
    if (!solvesSeparator())
    {
        {
            OPstream os(Pstream::commsTypes::scheduled, separatorRank());
            os << xG << ownSeparatorRows(Rn, Rm);
        }
        IPstream is(Pstream::commsTypes::scheduled, separatorRank());
        scalarList solution;
        is >> solution;
        xG = solution;
    }
    else
    {
        const label nProcs = Pstream::nProcs();
        List<scalarList> g(nProcs);
        List<List<vector>> rows(nProcs);
        g[me] = xG;
        for (label p = 0; p < nProcs; ++p)
        {
            if (p != me)
            {
                IPstream is(Pstream::commsTypes::scheduled, p);
                is >> g[p] >> rows[p];
            }
        }
        commTime_ += timer.timeIncrement();
        solveInterface(g, rows, Rn, Rm);
        interfaceTime_ += timer.timeIncrement();
        for (label p = 0; p < nProcs; ++p)
        {
            if (p != me)
            {
                OPstream os(Pstream::commsTypes::scheduled, p);
                os << g[p];
            }
        }
        xG = g[me];
    }
    commTime_ += timer.timeIncrement();
    finish(dw, dpsi);
}


// ************************************************************************* //
