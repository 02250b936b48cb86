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

#include "blockLU.H"
#include "denseBlocks.H"
#include "sparseLU.H"
#include "addToRunTimeSelectionTable.H"

#include <algorithm>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace beamLinearSolvers
{
    defineTypeNameAndDebug(blockLU, 0);
    addToRunTimeSelectionTable(beamLinearSolver, blockLU, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

bool Foam::beamLinearSolvers::blockLU::factoriseBlocks
(
    const beamSystem& system,
    const beamSystem::block* const* values
)
{
    const label n = diag_.size();
    const UList<beamSystem::block>& blocks = system.blocks();
    scalar L[36];
    sign_ = 1;

    for (label i = 0; i < n; ++i)
    {
        // Row i of the system (fill slots zero); the rows above are
        // factorised, the rows below not yet touched
        std::fill
        (
            &values_[36*rowStart_[i]],
            &values_[36*rowStart_[i + 1]],
            scalar(0)
        );
        for (label r = rowBlockStart_[i]; r < rowBlockStart_[i + 1]; ++r)
        {
            const label b = blocksOfRow_[r];
            const beamSystem::block& B = values ? *values[b] : blocks[b];
            scalar* v = &values_[36*slotOfBlock_[b]];
            for (int a = 0; a < 3; ++a)
            {
                for (int c = 0; c < 3; ++c)
                {
                    v[6*a + c] = B.nw.component(3*a + c);
                    v[6*a + 3 + c] = B.npsi.component(3*a + c);
                    v[6*(3 + a) + c] = B.mw.component(3*a + c);
                    v[6*(3 + a) + 3 + c] = B.mpsi.component(3*a + c);
                }
            }
        }

        for (label s = rowStart_[i]; s < rowStart_[i + 1]; ++s)
        {
            slotOfColumn_[cols_[s]] = s;
        }

        // Eliminated by the pivot rows above it (all rows above, but in a
        // partial factorisation's interface rows)
        for (label s = rowStart_[i]; s < pivotEnd_[i]; ++s)
        {
            const label k = cols_[s];
            denseBlocks::multiply(&values_[36*s], &pivotInverse_[36*k], L);
            std::copy(L, L + 36, &values_[36*s]);
            rowUpdate_
            (
                L,
                values_.data(),
                cols_.cdata(),
                slotOfColumn_.cdata(),
                diag_[k] + 1,
                rowStart_[k + 1]
            );
        }

        for (label s = rowStart_[i]; s < rowStart_[i + 1]; ++s)
        {
            slotOfColumn_[cols_[s]] = -1;
        }

        // An interface row keeps its Schur complement blocks
        if (i >= nPivots_)
        {
            continue;
        }
        int pivotSign;
        if
        (
            !denseBlocks::invert
            (
                &values_[36*diag_[i]], &pivotInverse_[36*i], pivotSign
            )
        )
        {
            if (debug)
            {
                Info<< type() << ": singular pivot block of cell "
                    << order_[i] << endl;
            }
            return false;
        }
        sign_ *= pivotSign;
    }
    return true;
}


void Foam::beamLinearSolvers::blockLU::substitute()
{
    forward(x_);
    back(x_);
}


void Foam::beamLinearSolvers::blockLU::forward
(
    UList<scalar>& x
) const
{
    const label n = diag_.size();

    // Forward substitution with the unit lower factor (row i accumulated
    // in a local array, which the compiler knows overlaps nothing)
    scalar xi[6];
    for (label i = 0; i < n; ++i)
    {
        std::copy(&x[6*i], &x[6*i] + 6, xi);
        for (label s = rowStart_[i]; s < pivotEnd_[i]; ++s)
        {
            denseBlocks::subtractProductVector
            (
                &values_[36*s], &x[6*cols_[s]], xi
            );
        }
        std::copy(xi, xi + 6, &x[6*i]);
    }
}


void Foam::beamLinearSolvers::blockLU::back
(
    UList<scalar>& x
) const
{
    // Back substitution with the upper factor
    scalar xi[6], y[6];
    for (label i = nPivots_ - 1; i >= 0; --i)
    {
        std::copy(&x[6*i], &x[6*i] + 6, xi);
        for (label s = diag_[i] + 1; s < rowStart_[i + 1]; ++s)
        {
            denseBlocks::subtractProductVector
            (
                &values_[36*s], &x[6*cols_[s]], xi
            );
        }
        for (int a = 0; a < 6; ++a)
        {
            y[a] = 0;
            for (int b = 0; b < 6; ++b)
            {
                y[a] += pivotInverse_[36*i + 6*a + b]*xi[b];
            }
        }
        std::copy(y, y + 6, &x[6*i]);
    }
}


void Foam::beamLinearSolvers::blockLU::forwardSubstitute
(
    UList<scalar>& x
) const
{
    forward(x);
}


void Foam::beamLinearSolvers::blockLU::backSubstitute
(
    UList<scalar>& x
) const
{
    back(x);
}


void Foam::beamLinearSolvers::blockLU::schurBlocks
(
    DynamicList<labelPair>& positions,
    DynamicList<scalar>& values
) const
{
    positions.clear();
    values.clear();
    for (label i = nPivots_; i < diag_.size(); ++i)
    {
        for (label s = pivotEnd_[i]; s < rowStart_[i + 1]; ++s)
        {
            // Fill of the interface rows' own elimination (which does not
            // happen) stays zero: left out
            const scalar* v = &values_[36*s];
            if (std::all_of(v, v + 36, [](scalar a){ return a == 0; }))
            {
                continue;
            }
            positions.append(labelPair(i - nPivots_, cols_[s] - nPivots_));
            for (label k = 36*s; k < 36*(s + 1); ++k)
            {
                values.append(values_[k]);
            }
        }
    }
}


void Foam::beamLinearSolvers::blockLU::setInterface
(
    const boolList& isInterface
)
{
    if (isInterface != interface_)
    {
        interface_ = isInterface;
        reorder_ = true;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::beamLinearSolvers::blockLU::blockLU(const dictionary& dict)
:
    beamLinearSolver(),
    analysedVersion_(-1),
    analysedEpoch_(-1),
    exact_(false),
    reorder_(false),
    nPivots_(0),
    sign_(0),
    fellBack_(false),
    factorised_(false),
    analyses_(0),
    rowUpdate_(denseBlocks::rowUpdateKernel())
{
    // No coefficients: an entry in blockLUCoeffs is an error
    coeffs(dict, typeName, wordList());
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::beamLinearSolvers::blockLU::factorise(beamSystem& system)
{
    prepare(system);
    fellBack_ = false;
    factorised_ = false;
    if (!factoriseBlocks(system, nullptr))
    {
        if (!interface_.empty())
        {
            // A partial factorisation: the caller falls back
            return false;
        }
        if (!fallback_.valid())
        {
            WarningInFunction
                << "Singular pivot block: the system needs pivoting across"
                << " cells. Solving it, and any later one with a singular"
                << " pivot block, by sparseLU" << endl;

            // Made directly: New would wrap it in gathered in a parallel
            // run, where blockLU itself may run on the master only
            fallback_.reset(new sparseLU(dictionary()));
        }
        fellBack_ = true;
        return fallback_->factorise(system);
    }
    factorised_ = true;
    return true;
}


bool Foam::beamLinearSolvers::blockLU::factorise
(
    const beamSystem& system,
    const UList<const beamSystem::block*>& values
)
{
    if (values.size() != system.blocks().size())
    {
        FatalErrorInFunction
            << values.size() << " block values for the "
            << system.blocks().size() << " blocks of the system"
            << abort(FatalError);
    }
    prepare(system);
    fellBack_ = false;
    factorised_ = factoriseBlocks(system, values.cdata());
    return factorised_;
}


void Foam::beamLinearSolvers::blockLU::solveAgain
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
    if (!interface_.empty())
    {
        FatalErrorInFunction
            << "A partial factorisation (interface cells marked) solves"
            << " by forwardSubstitute and backSubstitute" << abort(FatalError);
    }
    const label n = Rn.size();

    // Right-hand side -R in elimination order
    for (label i = 0; i < n; ++i)
    {
        for (int a = 0; a < 3; ++a)
        {
            x_[6*i + a] = -Rn[order_[i]][a];
            x_[6*i + 3 + a] = -Rm[order_[i]][a];
        }
    }

    substitute();

    dw.setSize(n);
    dpsi.setSize(n);
    for (label i = 0; i < n; ++i)
    {
        const scalar* xi = &x_[6*i];
        dw[order_[i]] = vector(xi[0], xi[1], xi[2]);
        dpsi[order_[i]] = vector(xi[3], xi[4], xi[5]);
    }
}


Foam::label Foam::beamLinearSolvers::blockLU::determinantSign() const
{
    if (fellBack_)
    {
        return fallback_->determinantSign();
    }
    if (!factorised_)
    {
        return 0;
    }
    return sign_;
}


// ************************************************************************* //
