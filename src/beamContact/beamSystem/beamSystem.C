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

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::beamSystem::beamSystem(const label nCells)
:
    nCells_(nCells),
    Rn_(nCells, Zero),
    Rm_(nCells, Zero),
    positions_(),
    blocks_(),
    index_(4*nCells),
    patternChanged_(true)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::beamSystem::reset()
{
    Rn_ = Zero;
    Rm_ = Zero;
    for (block& b : blocks_)
    {
        b.nw = Zero;
        b.npsi = Zero;
        b.mw = Zero;
        b.mpsi = Zero;
    }
}


Foam::beamSystem::block& Foam::beamSystem::operator()
(
    const label row,
    const label col
)
{
    const labelPair key(row, col);
    auto iter = index_.cfind(key);
    if (iter.found())
    {
        return blocks_[*iter];
    }

    index_.insert(key, blocks_.size());
    positions_.append(key);
    blocks_.append(block{Zero, Zero, Zero, Zero});
    patternChanged_ = true;
    return blocks_.last();
}


Foam::scalar Foam::beamSystem::residualNorm() const
{
    scalar sum = 0;
    forAll(Rn_, i)
    {
        sum += magSqr(Rn_[i]) + magSqr(Rm_[i]);
    }
    return ::sqrt(sum);
}


// ************************************************************************* //
