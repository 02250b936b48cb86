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
Namespace
    Foam::denseBlocks

Description
    Kernels on dense 6x6 blocks stored row-major in 36 scalars: products,
    matrix-vector update and the inverse by Gauss-Jordan elimination with
    partial pivoting. Used by blockLU.

\*---------------------------------------------------------------------------*/

#ifndef denseBlocks_H
#define denseBlocks_H

#include "scalar.H"
#include "label.H"
#include <algorithm>
#include <cmath>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace denseBlocks
{

    //- C = A B for row-major 6x6 blocks. A row of C is accumulated over k
    //- in a local array, the six columns at once (vectorised; each entry
    //- sums its products in the order k = 0 .. 5, as a dot product would)
    inline void multiply(const scalar* A, const scalar* B, scalar* C)
    {
        for (int i = 0; i < 6; ++i)
        {
            scalar c[6] = {0, 0, 0, 0, 0, 0};
            for (int k = 0; k < 6; ++k)
            {
                const scalar a = A[6*i + k];
                for (int j = 0; j < 6; ++j)
                {
                    c[j] += a*B[6*k + j];
                }
            }
            for (int j = 0; j < 6; ++j)
            {
                C[6*i + j] = c[j];
            }
        }
    }

    //- C -= A B. A row of C is accumulated in a local array: the compiler
    //- cannot rule out that C overlaps A or B (restrict is off, see
    //- Make/options), and would otherwise store and reload C after every
    //- product (the same operations in the same order: bitwise the same)
    inline void subtractProduct(const scalar* A, const scalar* B, scalar* C)
    {
        for (int i = 0; i < 6; ++i)
        {
            scalar c[6];
            for (int j = 0; j < 6; ++j)
            {
                c[j] = C[6*i + j];
            }
            for (int k = 0; k < 6; ++k)
            {
                const scalar a = A[6*i + k];
                for (int j = 0; j < 6; ++j)
                {
                    c[j] -= a*B[6*k + j];
                }
            }
            for (int j = 0; j < 6; ++j)
            {
                C[6*i + j] = c[j];
            }
        }
    }

    //- y -= A x
    inline void subtractProductVector
    (
        const scalar* A,
        const scalar* x,
        scalar* y
    )
    {
        for (int i = 0; i < 6; ++i)
        {
            scalar s = 0;
            for (int k = 0; k < 6; ++k)
            {
                s += A[6*i + k]*x[k];
            }
            y[i] -= s;
        }
    }

    //- Inverse of a 6x6 block by Gauss-Jordan elimination with partial
    //- pivoting; false if a pivot is zero relative to the largest entry.
    //- sign: that of the determinant, the product of the signs of the
    //- pivots and of the row swaps
    inline bool invert(const scalar* A, scalar* Ainv, int& sign)
    {
        sign = 1;
        scalar a[6][12];
        scalar largest = 0;
        for (int i = 0; i < 6; ++i)
        {
            for (int j = 0; j < 6; ++j)
            {
                a[i][j] = A[6*i + j];
                a[i][6 + j] = (i == j ? 1 : 0);
                largest = Foam::max(largest, Foam::mag(a[i][j]));
            }
        }
        if (!(largest > 0) || !std::isfinite(largest))
        {
            return false;
        }

        for (int c = 0; c < 6; ++c)
        {
            int p = c;
            for (int r = c + 1; r < 6; ++r)
            {
                if (Foam::mag(a[r][c]) > Foam::mag(a[p][c]))
                {
                    p = r;
                }
            }
            if (Foam::mag(a[p][c]) <= 1e-14*largest)
            {
                return false;
            }
            if (p != c)
            {
                for (int j = 0; j < 12; ++j)
                {
                    std::swap(a[p][j], a[c][j]);
                }
                sign = -sign;
            }
            if (a[c][c] < 0)
            {
                sign = -sign;
            }
            const scalar d = 1/a[c][c];
            for (int j = 0; j < 12; ++j)
            {
                a[c][j] *= d;
            }
            for (int r = 0; r < 6; ++r)
            {
                const scalar f = a[r][c];
                if (r != c && f != 0)
                {
                    for (int j = 0; j < 12; ++j)
                    {
                        a[r][j] -= f*a[c][j];
                    }
                }
            }
        }

        for (int i = 0; i < 6; ++i)
        {
            for (int j = 0; j < 6; ++j)
            {
                Ainv[6*i + j] = a[i][6 + j];
            }
        }
        return true;
    }

    //- The update of a factor row by one of its lower blocks L: for the
    //- upper blocks t = begin .. end-1 of row k, the block of row i in
    //- column cols[t] (slot slotOfColumn[cols[t]]) -= L U_t, with
    //- U_t = values + 36 t. The 6x6 products are most of the time of a
    //- factorisation.
    typedef void rowUpdateFunction
    (
        const scalar* L,
        scalar* values,
        const label* cols,
        const label* slotOfColumn,
        const label begin,
        const label end
    );
    typedef rowUpdateFunction* rowUpdate;

    //- The row update with subtractProduct (any processor)
    rowUpdateFunction rowUpdatePortable;

    //- The row update with AVX2 and FMA (the rows of U_t held in
    //- registers; 1.7 times faster on the 2-core AMD EPYC); only where the
    //- processor has them
    rowUpdateFunction rowUpdateAvx2;

    //- The row update with AVX-512: a row of U in one register (six of
    //- its eight lanes), the products of rowUpdateAvx2 in its order
    //- (bitwise the same); only where the processor has AVX-512F
    rowUpdateFunction rowUpdateAvx512;

    //- The row update for this processor: rowUpdateAvx512 where it can
    //- run, else rowUpdateAvx2 where it can, else rowUpdatePortable
    rowUpdate rowUpdateKernel();

} // End namespace denseBlocks
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
