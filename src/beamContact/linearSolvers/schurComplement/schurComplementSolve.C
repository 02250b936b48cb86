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
    schurComplement's solves: the right-hand side reduced to the interface,
    the master's interface solution, the back substitution and the
    corrections of all cells on every rank.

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
    const label start = offsets_[Pstream::myProcNo()];
    const labelList& order = interior_.order();
    forAll(order, i)
    {
        const label c = start + order[i];
        for (int a = 0; a < 3; ++a)
        {
            x_[6*i + a] = -Rn[c][a];
            x_[6*i + 3 + a] = -Rm[c][a];
        }
    }
    interior_.forwardSubstitute(x_);
}


void Foam::beamLinearSolvers::schurComplement::solveInterface
(
    List<scalarList>& g
)
{
    const label nG = interface_->nCells();
    if (nG == 0)
    {
        return;
    }
    List<vector> rn(nG), rm(nG), xw, xpsi;
    label k = 0;
    for (const scalarList& gp : g)
    {
        for (label j = 0; j < gp.size()/6; ++j, ++k)
        {
            rn[k] = -vector(gp[6*j], gp[6*j + 1], gp[6*j + 2]);
            rm[k] = -vector(gp[6*j + 3], gp[6*j + 4], gp[6*j + 5]);
        }
    }
    interfaceSolver_->solveAgain(rn, rm, xw, xpsi);
    k = 0;
    for (scalarList& gp : g)
    {
        for (label j = 0; j < gp.size()/6; ++j, ++k)
        {
            for (int a = 0; a < 3; ++a)
            {
                gp[6*j + a] = xw[k][a];
                gp[6*j + 3 + a] = xpsi[k][a];
            }
        }
    }
}


void Foam::beamLinearSolvers::schurComplement::finish
(
    List<vector>& dw,
    List<vector>& dpsi
)
{
    phaseTimer timer;
    interior_.backSubstitute(x_);
    const label start = offsets_[Pstream::myProcNo()];
    const labelList& order = interior_.order();
    const label nCells = offsets_.last();
    scalarList all(6*nCells);
    forAll(order, i)
    {
        std::copy(&x_[6*i], &x_[6*i] + 6, &all[6*(start + order[i])]);
    }
    interiorTime_ += timer.cpu();

    // The corrections of all cells on every rank: one MPI_Allgatherv
    if (Pstream::parRun())
    {
        const label nProcs = Pstream::nProcs();
        std::vector<int> counts(nProcs), displacements(nProcs);
        for (label p = 0; p < nProcs; ++p)
        {
            counts[p] = 6*(offsets_[p + 1] - offsets_[p]);
            displacements[p] = 6*offsets_[p];
        }
        MPI_Allgatherv
        (
            MPI_IN_PLACE, 0, MPI_DATATYPE_NULL, all.data(), counts.data(),
            displacements.data(), MPI_DOUBLE, MPI_COMM_WORLD
        );
    }
    dw.setSize(nCells);
    dpsi.setSize(nCells);
    for (label c = 0; c < nCells; ++c)
    {
        const scalar* xc = &all[6*c];
        dw[c] = vector(xc[0], xc[1], xc[2]);
        dpsi[c] = vector(xc[3], xc[4], xc[5]);
    }
    commTime_ += timer.wall();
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
    // The residuals of the factorised system (replicated: the same answer
    // on every rank): its interface solution is in x_ already
    if (pending_ && Rn == Rn_ && Rm == Rm_)
    {
        pending_ = false;
        finish(dw, dpsi);
        return;
    }
    pending_ = false;

    phaseTimer timer;
    reduce(Rn, Rm);
    interiorTime_ += timer.cpu();

    // The reduced right-hand sides to the master, its interface solution
    // of each rank's cells back
    const label n = local_->nCells();
    const label nPivots = interior_.nPivots();
    SubList<scalar> xG(x_, 6*(n - nPivots), 6*nPivots);
    if (!Pstream::master())
    {
        {
            OPstream os(Pstream::commsTypes::scheduled, Pstream::masterNo());
            os << xG;
        }
        IPstream is(Pstream::commsTypes::scheduled, Pstream::masterNo());
        scalarList solution;
        is >> solution;
        xG = solution;
    }
    else
    {
        const label nProcs = Pstream::nProcs();
        List<scalarList> g(nProcs);
        g[0] = xG;
        for (label p = 1; p < nProcs; ++p)
        {
            IPstream is(Pstream::commsTypes::scheduled, p);
            is >> g[p];
        }
        commTime_ += timer.wall();
        solveInterface(g);
        interfaceTime_ += timer.cpu();
        for (label p = 1; p < nProcs; ++p)
        {
            OPstream os(Pstream::commsTypes::scheduled, p);
            os << g[p];
        }
        xG = g[0];
    }
    commTime_ += timer.wall();
    finish(dw, dpsi);
}


// ************************************************************************* //
