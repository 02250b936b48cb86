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
    Unit test of the 6x6 block arithmetic of blockLU (denseBlocks). The
    row updates: the AVX2 kernel
    (where the processor has AVX2 and FMA) gives the portable kernel's
    blocks within 1e-14 of their largest entry (the same products, fused
    multiply-adds instead of rounded products), on random factor rows with
    scattered target slots; the portable kernel equals C - L U summed in
    long double within 1e-14; the AVX-512 kernel (where the processor has
    it) gives the AVX2 kernel's to the last bit, and leaves the slots
    around its targets as they were. The block product: each entry the dot
    product summed in the order k = 0 .. 5 (bitwise), within 1e-15 of the
    long double sum.

\*---------------------------------------------------------------------------*/

#include "denseBlocks.H"
#include "labelList.H"
#include "scalarList.H"
#include "Random.H"

#include <catch2/catch.hpp>

#include <cmath>

using namespace Foam;

TEST_CASE("blockLU row updates: AVX2 and portable kernels agree", "[blockLU]")
{
    Random rnd(11);
    const label nSlots = 40;
    scalarList values(36*nSlots);
    for (scalar& v : values)
    {
        v = 2*rnd.sample01<scalar>() - 1;
    }
    scalar L[36];
    for (scalar& v : L)
    {
        v = 2*rnd.sample01<scalar>() - 1;
    }

    // U blocks t = 0 .. 9, targets among the slots 10 .. 39 through cols
    // and slotOfColumn (distinct)
    const label begin = 0, end = 10;
    labelList cols(end), slotOfColumn(end);
    for (label t = begin; t < end; ++t)
    {
        cols[t] = end - 1 - t;
        slotOfColumn[t] = 10 + 3*t;
    }

    // Reference in long double
    scalarList reference(values);
    for (label t = begin; t < end; ++t)
    {
        const scalar* U = &values[36*t];
        scalar* C = &reference[36*slotOfColumn[cols[t]]];
        for (int i = 0; i < 6; ++i)
        {
            for (int j = 0; j < 6; ++j)
            {
                long double c = C[6*i + j];
                for (int k = 0; k < 6; ++k)
                {
                    c -= static_cast<long double>(L[6*i + k])*U[6*k + j];
                }
                C[6*i + j] = scalar(c);
            }
        }
    }

    const auto largestDifference =
        [](const scalarList& a, const scalarList& b)
        {
            scalar d = 0;
            forAll(a, i)
            {
                d = std::max(d, std::abs(a[i] - b[i]));
            }
            return d;
        };

    scalarList portable(values);
    denseBlocks::rowUpdatePortable
    (
        L, portable.data(), cols.cdata(), slotOfColumn.cdata(), begin, end
    );
    const scalar dPortable = largestDifference(portable, reference);
    INFO("portable against long double: " << dPortable);
    CHECK(dPortable < 1e-14);
    CHECK(largestDifference(portable, values) > 0.1);

    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"))
    {
        scalarList avx2(values);
        denseBlocks::rowUpdateAvx2
        (
            L, avx2.data(), cols.cdata(), slotOfColumn.cdata(), begin, end
        );
        const scalar d = largestDifference(avx2, portable);
        INFO("AVX2 against portable: " << d);
        CHECK(d < 1e-14);
        if (__builtin_cpu_supports("avx512f"))
        {
            // The same products in the same order: bitwise the same, and
            // the targets' neighbours (the slots between them) untouched
            scalarList avx512(values);
            denseBlocks::rowUpdateAvx512
            (
                L, avx512.data(), cols.cdata(), slotOfColumn.cdata(), begin,
                end
            );
            INFO("AVX-512 against AVX2: " << largestDifference(avx512, avx2));
            CHECK(largestDifference(avx512, avx2) == 0);
            CHECK
            (
                denseBlocks::rowUpdateKernel()
             == &denseBlocks::rowUpdateAvx512
            );
        }
        else
        {
            WARN("no AVX-512 here: its kernel is not tested");
            CHECK
            (
                denseBlocks::rowUpdateKernel() == &denseBlocks::rowUpdateAvx2
            );
        }
    }
    else
    {
        WARN("no AVX2 and FMA here: only the portable kernel is tested");
        CHECK
        (
            denseBlocks::rowUpdateKernel() == &denseBlocks::rowUpdatePortable
        );
    }
}


TEST_CASE("blockLU block product: the dot products' order", "[blockLU]")
{
    Random rnd(12);
    scalar A[36], B[36], C[36];
    for (scalar& v : A)
    {
        v = 2*rnd.sample01<scalar>() - 1;
    }
    for (scalar& v : B)
    {
        v = 2*rnd.sample01<scalar>() - 1;
    }
    denseBlocks::multiply(A, B, C);

    // Each entry the dot product of a row of A and a column of B summed
    // in the order k = 0 .. 5 (bitwise), and within 1e-15 of the sum in
    // long double
    scalar differenceDot = 0, differenceLong = 0;
    for (int i = 0; i < 6; ++i)
    {
        for (int j = 0; j < 6; ++j)
        {
            scalar s = 0;
            long double l = 0;
            for (int k = 0; k < 6; ++k)
            {
                s += A[6*i + k]*B[6*k + j];
                l += static_cast<long double>(A[6*i + k])*B[6*k + j];
            }
            differenceDot = std::max(differenceDot, std::abs(C[6*i + j] - s));
            differenceLong =
                std::max(differenceLong, std::abs(C[6*i + j] - scalar(l)));
        }
    }
    INFO("against the dot products " << differenceDot << ", long double "
        << differenceLong);
    CHECK(differenceDot == 0);
    CHECK(differenceLong < 1e-15);
}


// ************************************************************************* //
