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
    The residuals of beamSystem over the ranks of a parallel run (summed,
    or left with the ranks of their rows) and their norms.

\*---------------------------------------------------------------------------*/

#include "beamSystem.H"
#include "UOPstream.H"
#include "UIPstream.H"

#include <mpi.h>
#include <cmath>
#include <limits>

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


void Foam::beamSystem::exchangeRows
(
    const label offset,
    const label nOwned,
    UList<scalar>& maxima
)
{
    // This rank's part; of the other rows those it added to (non-zero:
    // each component compared, as vector's != ignores magnitudes below
    // VSMALL)
    const auto nonZero = [](const vector& v)
    {
        return v.x() != 0 || v.y() != 0 || v.z() != 0;
    };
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
        if (other && (nonZero(Rn_[c]) || nonZero(Rm_[c])))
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
    rowsStayed_ = false;
    normsValid_ = false;
}


Foam::scalar Foam::beamSystem::largestComponent(const UList<vector>& R)
{
    // (infinite if a component is not finite: each tested, as a max of
    // the magnitudes can drop a nan)
    scalar largest = 0;
    for (const vector& x : R)
    {
        if
        (
            !std::isfinite(x.x())
         || !std::isfinite(x.y())
         || !std::isfinite(x.z())
        )
        {
            return std::numeric_limits<scalar>::infinity();
        }
        largest = max(largest, cmptMax(cmptMag(x)));
    }
    return largest;
}


Foam::exactSquareSum Foam::beamSystem::squareSum
(
    const UList<vector>& R,
    const scalar largest
)
{
    exactSquareSum sum;
    if (largest > 0 && std::isfinite(largest))
    {
        const scalar f = std::ldexp(1.0, -exactSquareSum::exponent(largest));
        for (const vector& x : R)
        {
            sum.add(x, f);
        }
    }
    return sum;
}


void Foam::beamSystem::setNorms
(
    const scalar largestN,
    const scalar largestM,
    const exactSquareSum& sumN,
    const exactSquareSum& sumM
) const
{
    // Each list's norm 2^e sqrt(sum) (infinite where a component is not
    // finite); both together on the scale of the larger
    const auto one = [](const scalar largest, const exactSquareSum& sum)
    {
        if (!std::isfinite(largest) || largest == 0)
        {
            return largest;
        }
        return
            std::ldexp
            (
                std::sqrt(sum.value()),
                exactSquareSum::exponent(largest)
            );
    };
    norms_[1] = one(largestN, sumN);
    norms_[2] = one(largestM, sumM);
    const scalar largest = max(largestN, largestM);
    if (!std::isfinite(largest) || largest == 0)
    {
        norms_[0] = largest;
    }
    else
    {
        // (each sum times 4^(its exponent - e): exact, or below the
        // other's round-off where it underflows)
        const int e = exactSquareSum::exponent(largest);
        const auto scaled = [e](const scalar l, const exactSquareSum& sum)
        {
            return l > 0
              ? std::ldexp(sum.value(), 2*(exactSquareSum::exponent(l) - e))
              : 0;
        };
        norms_[0] =
            std::ldexp
            (
                std::sqrt(scaled(largestN, sumN) + scaled(largestM, sumM)),
                e
            );
    }
    normsValid_ = true;
}


void Foam::beamSystem::reduceNorms(UList<scalar>& maxima)
{
    // The largest components of the ranks' rows and the maxima, then the
    // fixed-point sums of the rows on that scale: two small reductions,
    // and the norms have the bits of those of the summed residuals
    List<scalar> largest(2 + maxima.size());
    largest[0] = largestComponent(Rn_);
    largest[1] = largestComponent(Rm_);
    forAll(maxima, i)
    {
        largest[2 + i] = maxima[i];
    }
    MPI_Allreduce
    (
        MPI_IN_PLACE, largest.data(), largest.size(), MPI_DOUBLE, MPI_MAX,
        MPI_COMM_WORLD
    );
    forAll(maxima, i)
    {
        maxima[i] = largest[2 + i];
    }

    exactSquareSum sumN, sumM;
    if (std::isfinite(max(largest[0], largest[1])))
    {
        const exactSquareSum n = squareSum(Rn_, largest[0]);
        const exactSquareSum m = squareSum(Rm_, largest[1]);
        const uint64_t mine[4] = {n.low(), n.high(), m.low(), m.high()};
        List<uint64_t> all(4*Pstream::nProcs());
        MPI_Allgather
        (
            mine, 4, MPI_UINT64_T, all.data(), 4, MPI_UINT64_T,
            MPI_COMM_WORLD
        );
        for (label p = 0; p < Pstream::nProcs(); ++p)
        {
            sumN += exactSquareSum(all[4*p], all[4*p + 1]);
            sumM += exactSquareSum(all[4*p + 2], all[4*p + 3]);
        }
    }
    setNorms(largest[0], largest[1], sumN, sumM);
    rowsStayed_ = true;
}


void Foam::beamSystem::computeNorms() const
{
    const scalar largestN = largestComponent(Rn_);
    const scalar largestM = largestComponent(Rm_);
    setNorms
    (
        largestN,
        largestM,
        squareSum(Rn_, largestN),
        squareSum(Rm_, largestM)
    );
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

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
    if (rowsStay_ && !rowRanks_.empty())
    {
        reduceNorms(maxima);
    }
    else
    {
        exchangeRows(offset, nOwned, maxima);
    }
}


void Foam::beamSystem::shareRows()
{
    if (rowsStayed_)
    {
        List<scalar> none;
        exchangeRows(0, 0, none);
    }
}


Foam::scalar Foam::beamSystem::norm(const label i) const
{
    if (!normsValid_)
    {
        computeNorms();
    }
    return norms_[i];
}


// ************************************************************************* //
