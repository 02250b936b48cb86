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
#include "ops.H"
#include "UOPstream.H"
#include "UIPstream.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

Foam::label Foam::beamSystem::versions_ = 0;


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::beamSystem::addPart
(
    const UList<scalar>& part,
    UList<scalar>& maxima
)
{
    // (offset, rows, other rows, maxima, the rows' Rn and Rm, then per
    // other row its cell, Rn and Rm)
    const label offset = label(part[0]);
    const label nOwned = label(part[1]);
    const label nOther = label(part[2]);
    label k = 3;
    forAll(maxima, i)
    {
        maxima[i] = max(maxima[i], part[k++]);
    }
    for (label c = offset; c < offset + nOwned; ++c, k += 6)
    {
        Rn_[c] += vector(part[k], part[k + 1], part[k + 2]);
        Rm_[c] += vector(part[k + 3], part[k + 4], part[k + 5]);
    }
    for (label j = 0; j < nOther; ++j, k += 7)
    {
        const label c = label(part[k]);
        Rn_[c] += vector(part[k + 1], part[k + 2], part[k + 3]);
        Rm_[c] += vector(part[k + 4], part[k + 5], part[k + 6]);
    }
}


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


Foam::scalar Foam::beamSystem::norm
(
    const UList<vector>& a,
    const UList<vector>& b
)
{
    // Scaled by the largest component: no overflow for huge values of a
    // diverging iterate (inf or nan if a component is)
    scalar scale = 0;
    for (const UList<vector>* v : {&a, &b})
    {
        for (const vector& x : *v)
        {
            scale = max(scale, cmptMax(cmptMag(x)));
            if (!(scale < GREAT))
            {
                return scale;
            }
        }
    }
    if (scale == 0)
    {
        return 0;
    }
    scalar sum = 0;
    for (const UList<vector>* v : {&a, &b})
    {
        for (const vector& x : *v)
        {
            sum += magSqr(x/scale);
        }
    }
    return scale*::sqrt(sum);
}


void Foam::beamSystem::sumResiduals
(
    const label offset,
    const label nOwned,
    UList<scalar>& maxima
)
{
    if (!Pstream::parRun())
    {
        return;
    }

    // This rank's part; of the other rows those it added to (non-zero)
    sent_.setSize(3 + maxima.size() + 6*nOwned + 7*(nCells_ - nOwned));
    label k = 0;
    const auto put = [&](const vector& v)
    {
        sent_[k++] = v.x();
        sent_[k++] = v.y();
        sent_[k++] = v.z();
    };
    sent_[k++] = offset;
    sent_[k++] = nOwned;
    sent_[k++] = 0;
    for (const scalar m : maxima)
    {
        sent_[k++] = m;
    }
    for (label c = offset; c < offset + nOwned; ++c)
    {
        put(Rn_[c]);
        put(Rm_[c]);
    }
    label nOther = 0;
    forAll(Rn_, c)
    {
        const bool other = c < offset || c >= offset + nOwned;
        if (other && (Rn_[c] != vector::zero || Rm_[c] != vector::zero))
        {
            sent_[k++] = c;
            put(Rn_[c]);
            put(Rm_[c]);
            ++nOther;
        }
    }
    sent_[2] = nOther;

    // To every other rank at once, then the sum of all parts in rank order
    // (this rank's own from what it sent), the same on every rank
    const label request = UPstream::nRequests();
    for (label proc = 0; proc < Pstream::nProcs(); ++proc)
    {
        if (proc != Pstream::myProcNo())
        {
            UOPstream::write
            (
                UPstream::commsTypes::nonBlocking,
                proc,
                reinterpret_cast<const char*>(sent_.cdata()),
                k*sizeof(scalar),
                UPstream::msgType()
            );
        }
    }
    Rn_ = Zero;
    Rm_ = Zero;
    received_.setSize(3 + maxima.size() + 7*nCells_);
    for (label proc = 0; proc < Pstream::nProcs(); ++proc)
    {
        if (proc == Pstream::myProcNo())
        {
            addPart(sent_, maxima);
            continue;
        }
        UIPstream::read
        (
            UPstream::commsTypes::blocking,
            proc,
            reinterpret_cast<char*>(received_.data()),
            received_.byteSize(),
            UPstream::msgType()
        );
        addPart(received_, maxima);
    }
    UPstream::waitRequests(request);
}


Foam::scalar Foam::beamSystem::residualNorm() const
{
    return norm(Rn_, Rm_);
}


// ************************************************************************* //
