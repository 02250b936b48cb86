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
    Guard against the GCC 12 / OpenFOAM v1912 __restrict__ hazard
    (/work/shared/docs/method.md, section 8).

    The v1912 field operators loop with __restrict__ pointers
    (ListLoopM.H). An operator taking a tmp<Field> reuses that tmp's
    storage for its result (reuseTmp), so in

        tensorField D((A & B) & C);

    the outer '&' computes res[i] = f1[i] & C[i] with res and f1 the SAME
    array (the temporary A & B) while both are declared __restrict__.
    GCC 12 at -O3 (wmake Opt) then vectorises the loop over pairs of
    entries and stores part of res[i] before it has read all of f1[i],
    giving wrong numbers in some entries without any warning.
    Measured (GCC 12.2, -O3) without -D__restrict__=: entries 0 and 1 of
    3 wrong, e.g. D[0].xz = 84 instead of -504, D[1].zz = 16758 instead
    of 4482; entry 2 (the scalar remainder of the loop) is right.
    Compiling with -D__restrict__= (Make/options) removes the qualifier
    and the aliasing assumption.

    The test fails if that flag is removed from Make/options.

\*---------------------------------------------------------------------------*/

#include "tensorField.H"
#include "testTools.H"

#include <catch2/catch.hpp>

using namespace Foam;
using namespace Foam::unitTest;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Three tensor fields of 3 entries with distinct small integer entries.
//  All products and sums of (A & B) & C are integers below 2^53, so the
//  field and the entry-by-entry results are exact and must be EQUAL.
void makeFields(tensorField& A, tensorField& B, tensorField& C)
{
    A.setSize(3);
    B.setSize(3);
    C.setSize(3);
    forAll(A, i)
    {
        for (direction c = 0; c < tensor::nComponents; ++c)
        {
            A[i].component(c) = 1 + c + 10*i;
            B[i].component(c) = 2 + 2*c - scalar(i);
            C[i].component(c) = 3 - scalar(c) + i*c;
        }
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * Tests * * * * * * * * * * * * * * * * * //

TEST_CASE("field algebra reusing a tmp is exact", "[field][restrict]")
{
    tensorField A, B, C;
    makeFields(A, B, C);

    // Reference: plain tensor algebra, entry by entry (no Field loops)
    List<tensor> ABC(3), ABC2(3);
    forAll(A, i)
    {
        ABC[i] = (A[i] & B[i]) & C[i];
        ABC2[i] = A[i] & (B[i] & C[i]);
    }

    // Sanity of the reference itself (hand-computed entries):
    // (A0 & B0)_xx = 1*2 + 2*8 + 3*14 = 60, then
    // ((A0 & B0) & C0)_xx = 60*3 + 72*0 + 84*(-3) = -72
    REQUIRE(ABC[0].xx() == -72);
    REQUIRE(ABC[1].zz() == 4482);

    // Exact integer arithmetic: tolerance 0 (equality)
    SECTION("tensorField D((A & B) & C): result reuses the left tmp")
    {
        const tensorField D((A & B) & C);
        REQUIRE(D.size() == 3);
        forAll(D, i)
        {
            INFO("entry " << i << ": field " << str(D[i])
                << ", entry by entry " << str(ABC[i]));
            CHECK(maxAbs(D[i] - ABC[i]) == 0);
        }
    }

    // Same hazard with the result reusing the RIGHT operand's tmp.
    // GCC 12.2 happens not to miscompile this one (measured: passes
    // without -D__restrict__=); kept as a guard for the other direction.
    SECTION("tensorField D(A & (B & C)): result reuses the right tmp")
    {
        const tensorField D(A & (B & C));
        REQUIRE(D.size() == 3);
        forAll(D, i)
        {
            INFO("entry " << i << ": field " << str(D[i])
                << ", entry by entry " << str(ABC2[i]));
            CHECK(maxAbs(D[i] - ABC2[i]) == 0);
        }
    }
}


// ************************************************************************* //
