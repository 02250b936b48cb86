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
Class
    Foam::exactSquareSum

Description
    The sum of the squared magnitudes |2^-e v|^2 of vectors scaled by a
    power of two, held in fixed point: 128 bits in steps of 2^-100. The
    scale 2^e is the power of two above the largest component (exponent),
    so every scaled component is below 1, each term below 3, and no square
    overflows. Each term is truncated to the fixed-point step, and the sum
    of the integers is exact: the same bits for any order of the terms and
    any split of them into partial sums (the ranks of a parallel run, each
    summing the rows it holds, then the partial sums added). The norm is
    then 2^e sqrt(sum) with the sum rounded to a double, about 1e-16
    relative: the truncated parts (each below 2^-100) of up to 8e7 terms,
    the most the 128 bits hold, are below 1e-21 of the sum (whose largest
    term is at least 1/4).

    Used by beamSystem for the residual norms, which a parallel run forms
    from the ranks' partial sums without moving the rows.

SourceFiles
    exactSquareSum.C

\*---------------------------------------------------------------------------*/

#ifndef exactSquareSum_H
#define exactSquareSum_H

#include "vector.H"
#include <cstdint>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class exactSquareSum Declaration
\*---------------------------------------------------------------------------*/

class exactSquareSum
{
    // Private Data

        //- The sum in steps of 2^-100
        unsigned __int128 sum_;


public:

    // Constructors

        //- Construct zero
        exactSquareSum()
        :
            sum_(0)
        {}

        //- Construct from the two words of words()
        exactSquareSum(const uint64_t low, const uint64_t high)
        :
            sum_((static_cast<unsigned __int128>(high) << 64) | low)
        {}


    // Member Functions

        //- The exponent e of the scale 2^e above a largest component
        //- magnitude (finite, positive): largest < 2^e
        static int exponent(const scalar largest);

        //- Add |f v|^2, f = 2^-e of the scale (each component of f v below
        //- 1 in magnitude)
        inline void add(const vector& v, const scalar f)
        {
            const scalar x = f*v.x();
            const scalar y = f*v.y();
            const scalar z = f*v.z();
            const scalar t = x*x + y*y + z*z;

            // t < 3: its bits from 2^1 down to 2^-60 as one integer (t 2^60
            // truncated), those from 2^-61 down to 2^-100 as another (t 2^60
            // minus its integer part is exact, times 2^40 truncated)
            const scalar high = t*1152921504606846976.0;
            const uint64_t h = static_cast<uint64_t>(high);
            const uint64_t l = static_cast<uint64_t>
            (
                (high - static_cast<scalar>(h))*1099511627776.0
            );
            sum_ += (static_cast<unsigned __int128>(h) << 40) + l;
        }

        //- Add a partial sum (of the same scale)
        void operator+=(const exactSquareSum& s)
        {
            sum_ += s.sum_;
        }

        //- The sum, rounded to a double
        scalar value() const;

        //- The low and the high 64 bits (for a message)
        uint64_t low() const
        {
            return static_cast<uint64_t>(sum_);
        }

        uint64_t high() const
        {
            return static_cast<uint64_t>(sum_ >> 64);
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
