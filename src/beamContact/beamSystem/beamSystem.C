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

#include "beamSystem.H"
#include "Pstream.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

Foam::label Foam::beamSystem::versions_ = 0;


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::beamSystem::beamSystem(const label nCells)
:
    nCells_(0),
    Rn_(),
    Rm_(),
    positions_(),
    blocks_(),
    rowBlocks_(),
    used_(),
    sent_(),
    received_(),
    rowRanks_(),
    separator_(),
    rowsStay_(false),
    rowsStayed_(false),
    norms_(scalar(0)),
    normsValid_(false),
    partitionVersion_(0),
    patternVersion_(0),
    epoch_(0)
{
    clear(nCells);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::beamSystem::resetResiduals()
{
    Rn_ = Zero;
    Rm_ = Zero;
    rowsStayed_ = false;
    normsValid_ = false;
}


void Foam::beamSystem::clear(const label nCells)
{
    nCells_ = nCells;
    Rn_.setSize(nCells);
    Rm_.setSize(nCells);
    resetResiduals();
    positions_.clear();
    blocks_.clear();
    used_.clear();
    rowBlocks_.setSize(nCells);
    for (DynamicList<labelPair>& row : rowBlocks_)
    {
        row.clear();
    }
    rowRanks_.clear();
    separator_.clear();
    partitionVersion_ = 0;
    patternVersion_ = ++versions_;
    epoch_ = ++versions_;
}


void Foam::beamSystem::reset()
{
    resetResiduals();
    for (block& b : blocks_)
    {
        b.nw = Zero;
        b.npsi = Zero;
        b.mw = Zero;
        b.mpsi = Zero;
    }
    used_ = false;
}


void Foam::beamSystem::compact()
{
    epoch_ = ++versions_;
    label n = 0;
    forAll(blocks_, i)
    {
        if (used_[i])
        {
            positions_[n] = positions_[i];
            blocks_[n] = blocks_[i];
            used_[n] = true;
            ++n;
        }
    }
    if (n == blocks_.size())
    {
        return;
    }
    positions_.setSize(n);
    blocks_.setSize(n);
    used_.setSize(n);
    for (DynamicList<labelPair>& row : rowBlocks_)
    {
        row.clear();
    }
    forAll(positions_, i)
    {
        rowBlocks_[positions_[i].first()].append
        (
            labelPair(positions_[i].second(), i)
        );
    }
    patternVersion_ = ++versions_;
}


Foam::beamSystem::block& Foam::beamSystem::operator()
(
    const label row,
    const label col
)
{
    DynamicList<labelPair>& blocksOfRow = rowBlocks_[row];
    for (const labelPair& cb : blocksOfRow)
    {
        if (cb.first() == col)
        {
            used_[cb.second()] = true;
            return blocks_[cb.second()];
        }
    }

    blocksOfRow.append(labelPair(col, blocks_.size()));
    positions_.append(labelPair(row, col));
    blocks_.append(block{Zero, Zero, Zero, Zero});
    used_.append(true);
    patternVersion_ = ++versions_;
    return blocks_.last();
}


// ************************************************************************* //
