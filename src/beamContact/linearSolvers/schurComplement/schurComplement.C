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

#include "schurComplement.H"
#include "IPstream.H"
#include "OPstream.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace beamLinearSolvers
{
    defineTypeNameAndDebug(schurComplement, 0);
    addToRunTimeSelectionTable(beamLinearSolver, schurComplement, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

bool Foam::beamLinearSolvers::schurComplement::fallBack(beamSystem& system)
{
    if (!fallback_.valid())
    {
        WarningInFunction
            << "Singular interior pivot block: the system needs pivoting"
            << " across cells. Solving it, and any later one with a singular"
            << " pivot block, by blockLU on the master (gathered)" << endl;

        dictionary dict;
        dict.add("linearSolver", "blockLU");
        fallback_ = beamLinearSolver::New(dict);
    }
    fellBack_ = true;
    system.shareRows();
    const bool ok = fallback_->factorise(system);
    sign_ = ok ? fallback_->determinantSign() : 0;
    return ok;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::beamLinearSolvers::schurComplement::schurComplement
(
    const dictionary& dict
)
:
    beamLinearSolver(),
    part_(),
    partitionEpoch_(-1),
    partVersion_(0),
    rowRank_(),
    local_(),
    renewLocal_(false),
    epoch_(-1),
    sentFor_(),
    toRank_(),
    routedFor_(-1),
    received_(),
    slots_(),
    slotsFor_(),
    slotsStale_(),
    values_(),
    sources_(),
    sums_(),
    zeros_(),
    sourcesFor_(),
    interior_(dictionary()),
    pending_(false),
    pendingRn_(nullptr),
    pendingRm_(nullptr),
    fellBack_(false),
    sign_(0),
    commTime_(0),
    interiorTime_(0),
    interfaceTime_(0)
{
    // No coefficients: an entry in schurComplementCoeffs is an error
    coeffs(dict, typeName, wordList());
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::beamLinearSolvers::schurComplement::~schurComplement()
{
    if (debug)
    {
        Pout<< type() << ": interior factorisation and substitutions "
            << interiorTime_ << " s, interface system " << interfaceTime_
            << " s, communication " << commTime_ << " s, "
            << nInterface() << " separator cells of "
            << (local_.valid() ? local_->nCells() : 0) << ", "
            << interior_.analyses() << " analyses";
        if (interface_.valid())
        {
            Pout<< "; separator system " << interface_->nCells()
                << " cells, " << interface_->blocks().size() << " blocks, "
                << interfaceSolver_->analyses() << " analyses";
        }
        Pout<< endl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::beamLinearSolvers::schurComplement::factorise(beamSystem& system)
{
    clockTime timer;
    fellBack_ = false;
    pending_ = false;
    sign_ = 0;
    if (system.epoch() != partitionEpoch_ || part_.size() != system.nCells())
    {
        partition(system);
        partitionEpoch_ = system.epoch();
        commTime_ += timer.timeIncrement();
    }
    exchange(system);
    commTime_ += timer.timeIncrement();

    // The interior of this rank, and the system's own right-hand side
    // reduced to the separator (the solve that follows, most of the time)
    interior_.setInterface(isInterface_);
    const bool ok = interior_.factorise(local_(), sources_);
    const label n = local_->nCells();
    const label nPivots = interior_.nPivots();
    labelList cells(n - nPivots);
    forAll(cells, k)
    {
        cells[k] = localCells_[interior_.order()[nPivots + k]];
    }
    DynamicList<labelPair> schurPositions;
    DynamicList<scalar> schurValues;
    x_.setSize(6*n);
    x_ = 0;
    if (ok)
    {
        interior_.schurBlocks(schurPositions, schurValues);
        reduce(system.Rn(), system.Rm());
    }
    SubList<scalar> xG(x_, 6*(n - nPivots), 6*nPivots);
    interiorTime_ += timer.timeIncrement();

    // To the separator rank: the interior's success and sign, the
    // separator cells, the Schur complement, the reduced right-hand side.
    // Back: (0 failed, 1 factorised, 2 fall back; the sign) and the
    // separator solution of the rank's cells
    labelPair result(0, 0);
    const label me = Pstream::myProcNo();
    if (!solvesSeparator())
    {
        {
            OPstream os(Pstream::commsTypes::scheduled, separatorRank());
            os  << ok << interior_.determinantSign() << cells
                << schurPositions << schurValues << xG
                << ownSeparatorRows(system.Rn(), system.Rm());
        }
        IPstream is(Pstream::commsTypes::scheduled, separatorRank());
        scalarList solution;
        is >> result >> solution;
        if (result.first() == 1)
        {
            xG = solution;
        }
    }
    else
    {
        const label nProcs = Pstream::nProcs();
        bool allOk = ok;
        label sign = interior_.determinantSign();
        List<labelList> C(nProcs);
        List<List<labelPair>> SP(nProcs);
        List<scalarList> SV(nProcs), g(nProcs);
        List<List<vector>> rows(nProcs);
        C[me] = cells;
        SP[me] = schurPositions;
        SV[me] = schurValues;
        g[me] = xG;
        for (label p = 0; p < nProcs; ++p)
        {
            if (p == me)
            {
                continue;
            }
            IPstream is(Pstream::commsTypes::scheduled, p);
            bool okP;
            label signP;
            is >> okP >> signP >> C[p] >> SP[p] >> SV[p] >> g[p] >> rows[p];
            allOk = allOk && okP;
            sign *= signP;
        }
        commTime_ += timer.timeIncrement();
        if (allOk)
        {
            assembleInterface(C, SP, SV, system.epoch());
            if (!interfaceSolver_.valid())
            {
                interfaceSolver_.reset(new blockLU(dictionary()));
            }
            bool solved = true;
            label interfaceSign = 1;
            if (interface_->nCells() > 0)
            {
                solved = interfaceSolver_->factorise(interface_());
                interfaceSign = interfaceSolver_->determinantSign();
            }
            if (solved)
            {
                solveInterface(g, rows, system.Rn(), system.Rm());
            }
            result = labelPair(solved, solved ? sign*interfaceSign : 0);
        }
        else
        {
            result = labelPair(2, 0);
        }
        interfaceTime_ += timer.timeIncrement();
        for (label p = 0; p < nProcs; ++p)
        {
            if (p != me)
            {
                OPstream os(Pstream::commsTypes::scheduled, p);
                os << result << g[p];
            }
        }
        if (result.first() == 1)
        {
            xG = g[me];
        }
    }
    epoch_ = system.epoch();
    commTime_ += timer.timeIncrement();

    if (result.first() == 2)
    {
        return fallBack(system);
    }
    sign_ = result.second();
    if (result.first() == 1)
    {
        // Kept for a solveAgain with the system's residuals
        pending_ = true;
        pendingRn_ = system.Rn().cdata();
        pendingRm_ = system.Rm().cdata();
    }
    return result.first() == 1;
}


// ************************************************************************* //
