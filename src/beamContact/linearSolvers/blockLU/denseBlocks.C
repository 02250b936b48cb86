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
    The row updates of denseBlocks.H: portable, and with AVX2 and FMA.

\*---------------------------------------------------------------------------*/

#include "denseBlocks.H"

#include <immintrin.h>

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void Foam::denseBlocks::rowUpdatePortable
(
    const scalar* L,
    scalar* values,
    const label* cols,
    const label* slotOfColumn,
    const label begin,
    const label end
)
{
    for (label t = begin; t < end; ++t)
    {
        subtractProduct
        (
            L, &values[36*t], &values[36*slotOfColumn[cols[t]]]
        );
    }
}


// C -= L U with the six rows of U in registers (a row: four scalars in a
// 256-bit and two in a 128-bit register), each row of C accumulated with
// broadcasts of L
__attribute__((target("avx2,fma")))
void Foam::denseBlocks::rowUpdateAvx2
(
    const scalar* L,
    scalar* values,
    const label* cols,
    const label* slotOfColumn,
    const label begin,
    const label end
)
{
    for (label t = begin; t < end; ++t)
    {
        const scalar* U = &values[36*t];
        scalar* C = &values[36*slotOfColumn[cols[t]]];
        __m256d u4[6];
        __m128d u2[6];
        for (int k = 0; k < 6; ++k)
        {
            u4[k] = _mm256_loadu_pd(U + 6*k);
            u2[k] = _mm_loadu_pd(U + 6*k + 4);
        }
        for (int i = 0; i < 6; ++i)
        {
            __m256d c4 = _mm256_loadu_pd(C + 6*i);
            __m128d c2 = _mm_loadu_pd(C + 6*i + 4);
            for (int k = 0; k < 6; ++k)
            {
                const __m256d a = _mm256_broadcast_sd(L + 6*i + k);
                c4 = _mm256_fnmadd_pd(a, u4[k], c4);
                c2 = _mm_fnmadd_pd(_mm256_castpd256_pd128(a), u2[k], c2);
            }
            _mm256_storeu_pd(C + 6*i, c4);
            _mm_storeu_pd(C + 6*i + 4, c2);
        }
    }
}

// The same with a row of six in one 512-bit register (two lanes masked
// off): one multiply-add per product row instead of two, the same
// operations in the same order as rowUpdateAvx2 (bitwise the same)
__attribute__((target("avx512f,fma")))
void Foam::denseBlocks::rowUpdateAvx512
(
    const scalar* L,
    scalar* values,
    const label* cols,
    const label* slotOfColumn,
    const label begin,
    const label end
)
{
    const __mmask8 six = 0x3F;
    // The last row stored from lanes 2 .. 7 to C + 28 ..: the store stays
    // inside the block (the next block's first entries are loaded next)
    const __mmask8 lastSix = 0xFC;
    const __m512i upTwo = _mm512_set_epi64(5, 4, 3, 2, 1, 0, 0, 0);
    for (label t = begin; t < end; ++t)
    {
        const scalar* U = &values[36*t];
        scalar* C = &values[36*slotOfColumn[cols[t]]];
        __m512d u[6], c[6];
        for (int k = 0; k < 6; ++k)
        {
            u[k] = _mm512_maskz_loadu_pd(six, U + 6*k);
            c[k] = _mm512_maskz_loadu_pd(six, C + 6*k);
        }
        for (int i = 0; i < 6; ++i)
        {
            for (int k = 0; k < 6; ++k)
            {
                c[i] =
                    _mm512_fnmadd_pd(_mm512_set1_pd(L[6*i + k]), u[k], c[i]);
            }
        }
        // (all rows loaded before any is stored: the memory of a masked
        // store of a row overlaps the next row's first two entries, and a
        // load from there waits until the store is written, about six
        // times slower in all)
        for (int i = 0; i < 5; ++i)
        {
            _mm512_mask_storeu_pd(C + 6*i, six, c[i]);
        }
        _mm512_mask_storeu_pd
        (
            C + 28,
            lastSix,
            _mm512_maskz_permutexvar_pd(lastSix, upTwo, c[5])
        );
    }
}


Foam::denseBlocks::rowUpdate Foam::denseBlocks::rowUpdateKernel()
{
    __builtin_cpu_init();
    if (!__builtin_cpu_supports("avx2") || !__builtin_cpu_supports("fma"))
    {
        return rowUpdatePortable;
    }
    return __builtin_cpu_supports("avx512f") ? rowUpdateAvx512 : rowUpdateAvx2;
}


// ************************************************************************* //
