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
    The linear solvers (sparseLU, blockLU) on block-sparse systems shaped
    like the beam tangent: two chains of cells (two beams) with extra
    blocks between cells of different chains (contact), entries of mixed
    scale (force rows ~1e8, moment rows ~1e2, as EA/h against EI/h of a
    thin beam), unsymmetric.

    Checked: the normwise backward error |J x + R|/(|J| |x| + |R|) of each
    solution is below 1e-14 (a backward-stable direct solve in double
    precision reaches a small multiple of 1.1e-16 times a growth factor;
    1e-14 leaves two decades for growth), the two solvers agree, the
    factorisation is redone when the block pattern grows, a system whose
    diagonal blocks are singular is still solved (blockLU hands it to
    sparseLU), a singular system is reported as such, and a system
    cleared for reuse (beamSystem::clear) is solved as a new one.

\*---------------------------------------------------------------------------*/

#include "linearSolverTestTools.H"

#include <catch2/catch.hpp>

using namespace Foam;
using namespace Foam::unitTest;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Two chains of n cells (cells 0..n-1 and n..2n-1), blocks between
//- cells of different chains (contact) and random residuals
void fillSystem(beamSystem& sys, Random& rnd, const label n)
{
    fillChains(sys, rnd, n);
    for (const label i : {2, 7, 11})
    {
        randomBlock(sys, rnd, i, 2*n - 1 - i);
        randomBlock(sys, rnd, 2*n - 1 - i, i);
    }
    randomResidual(sys, rnd);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * Tests * * * * * * * * * * * * * * * * * //

TEST_CASE("linear solvers solve beam-like block systems", "[linearSolver]")
{
    Random rnd(7);
    const label n = 20;

    for (int trial = 0; trial < 5; ++trial)
    {
        beamSystem sys(2*n);
        fillSystem(sys, rnd, n);

        List<vector> dw[2], dpsi[2];
        const word types[2] = {"sparseLU", "blockLU"};
        for (int s = 0; s < 2; ++s)
        {
            autoPtr<beamLinearSolver> solver(newSolver(types[s]));
            REQUIRE(solver->solve(sys, dw[s], dpsi[s]));
            const scalar e = backwardError(sys, dw[s], dpsi[s]);
            INFO(types[s] << " backward error " << e);
            CHECK(e < 1e-14);
        }

        const scalar diff = relativeDifference(dw[0], dpsi[0], dw[1], dpsi[1]);
        INFO("difference of the solutions " << diff);
        CHECK(diff < 1e-10);
    }
}


TEST_CASE
(
    "the factorisation is redone when the pattern grows",
    "[linearSolver]"
)
{
    for (const word type : {"sparseLU", "blockLU", "schurComplement"})
    {
        INFO(type);
        Random rnd(11);
        const label n = 12;
        beamSystem sys(2*n);
        fillSystem(sys, rnd, n);

        autoPtr<beamLinearSolver> solver(newSolver(type));
        List<vector> dw, dpsi;
        REQUIRE(solver->solve(sys, dw, dpsi));
        CHECK(backwardError(sys, dw, dpsi) < 1e-14);

        // A new contact pair: the first iteration with it must be solved
        // exactly, which needs the new block (and its fill) in the factors
        const label version = sys.patternVersion();
        randomBlock(sys, rnd, 0, 2*n - 3);
        randomBlock(sys, rnd, 2*n - 3, 0);
        REQUIRE(sys.patternVersion() != version);
        REQUIRE(solver->solve(sys, dw, dpsi));
        CHECK(backwardError(sys, dw, dpsi) < 1e-14);

        // One block more (moving contacts, compact(), several systems:
        // testLinearSolversContact.C)
        randomBlock(sys, rnd, 3, 2*n - 5);
        REQUIRE(solver->solve(sys, dw, dpsi));
        CHECK(backwardError(sys, dw, dpsi) < 1e-14);
    }
}


TEST_CASE
(
    "a cleared system is a new one, in the storage of the old",
    "[linearSolver]"
)
{
    // schurComplement makes its local system anew at every load step by
    // beamSystem::clear: the same blocks in the same order, residuals and
    // solution as a new system filled alike, a new pattern and epoch (a
    // solver used on the old one factorises it anew), for any number of
    // cells
    for (const label n : {12, 9, 15})
    {
        INFO("cells " << 2*n);
        Random rnd(5);
        beamSystem used(24);
        fillSystem(used, rnd, 12);
        autoPtr<beamLinearSolver> solver(newSolver("blockLU"));
        List<vector> dw, dpsi;
        REQUIRE(solver->solve(used, dw, dpsi));
        const label version = used.patternVersion();
        const label epoch = used.epoch();

        used.clear(2*n);
        CHECK(used.nCells() == 2*n);
        CHECK(used.blocks().empty());
        CHECK(used.patternVersion() != version);
        CHECK(used.epoch() != epoch);

        Random rndA(7), rndB(7);
        fillSystem(used, rndA, n);
        beamSystem fresh(2*n);
        fillSystem(fresh, rndB, n);
        REQUIRE(used.positions() == fresh.positions());
        bool same = used.Rn() == fresh.Rn() && used.Rm() == fresh.Rm();
        forAll(fresh.blocks(), b)
        {
            const beamSystem::block& x = used.blocks()[b];
            const beamSystem::block& y = fresh.blocks()[b];
            same = same && x.nw == y.nw && x.npsi == y.npsi && x.mw == y.mw
                && x.mpsi == y.mpsi;
        }
        CHECK(same);

        List<vector> dwFresh, dpsiFresh;
        REQUIRE(solver->solve(used, dw, dpsi));
        autoPtr<beamLinearSolver> other(newSolver("blockLU"));
        REQUIRE(other->solve(fresh, dwFresh, dpsiFresh));
        CHECK(dw == dwFresh);
        CHECK(dpsi == dpsiFresh);
        CHECK(backwardError(used, dw, dpsi) < 1e-14);
    }
}


TEST_CASE
(
    "blockLU's sign of the determinant is sparseLU's",
    "[linearSolver]"
)
{
    // The sign from the pivot blocks' inversion (blockLU) against that of
    // the sparse LU's factors; a scalar row of a cell negated, or two of
    // its rows swapped (undone by the pivoting), flip both
    const label n = 20;
    for (int trial = 0; trial < 5; ++trial)
    {
        label unchanged = 0;
        for (const int change : {0, 1, 2})
        {
            Random rnd(11 + trial);
            beamSystem sys(2*n);
            fillSystem(sys, rnd, n);
            const List<labelPair> positions(sys.positions());
            for (const labelPair& rc : positions)
            {
                if (change && rc.first() == trial)
                {
                    beamSystem::block& b = sys(rc.first(), rc.second());
                    for (int j = 0; j < 6; ++j)
                    {
                        if (change == 1)
                        {
                            blockEntry(b, 0, j) *= -1;
                        }
                        else
                        {
                            std::swap(blockEntry(b, 0, j), blockEntry(b, 1, j));
                        }
                    }
                }
            }
            label sign[2];
            const word types[2] = {"sparseLU", "blockLU"};
            for (int s = 0; s < 2; ++s)
            {
                autoPtr<beamLinearSolver> solver(newSolver(types[s]));
                REQUIRE(solver->factorise(sys));
                sign[s] = solver->determinantSign();
            }
            INFO("trial " << trial << ", change " << change);
            CHECK(sign[0] != 0);
            CHECK(sign[1] == sign[0]);
            if (change == 0)
            {
                unchanged = sign[0];
            }
            else
            {
                CHECK(sign[0] == -unchanged);
            }
        }
    }
}


TEST_CASE("a singular system is reported", "[linearSolver]")
{
    Random rnd(3);
    const label n = 6;
    List<vector> dw, dpsi;

    SECTION("a cell without stiffness")
    {
        for (const word type : {"sparseLU", "blockLU", "schurComplement"})
        {
            beamSystem sys(2*n);
            fillSystem(sys, rnd, n);
            for (label bi = 0; bi < sys.blocks().size(); ++bi)
            {
                const labelPair& p = sys.positions()[bi];
                if (p.first() == 4 || p.second() == 4)
                {
                    sys(p.first(), p.second()).nw = Zero;
                    sys(p.first(), p.second()).npsi = Zero;
                    sys(p.first(), p.second()).mw = Zero;
                    sys(p.first(), p.second()).mpsi = Zero;
                }
            }
            autoPtr<beamLinearSolver> solver(newSolver(type));
            INFO(type);
            CHECK_FALSE(solver->solve(sys, dw, dpsi));
        }
    }

    SECTION("singular pivot blocks: blockLU hands over to sparseLU")
    {
        // Two cells coupled only through off-diagonal identity blocks: the
        // diagonal blocks are zero, so elimination needs pivoting across
        // cells. The solution of J dx = -R is dx_0 = -R_1, dx_1 = -R_0.
        // schurComplement hands over to blockLU (gathered in parallel),
        // which hands over to sparseLU
        beamSystem sys(2);
        for (const labelPair& p : {labelPair(0, 1), labelPair(1, 0)})
        {
            beamSystem::block& b = sys(p.first(), p.second());
            b.nw = I;
            b.npsi = Zero;
            b.mw = Zero;
            b.mpsi = I;
        }
        sys(0, 0).nw = Zero;
        sys(0, 0).npsi = Zero;
        sys(0, 0).mw = Zero;
        sys(0, 0).mpsi = Zero;
        sys(1, 1) = sys(0, 0);
        sys.addResidual(0, vector(1, 2, 3), vector(4, 5, 6));
        sys.addResidual(1, vector(7, 8, 9), vector(10, 11, 12));

        for (const word type : {"sparseLU", "blockLU", "schurComplement"})
        {
            INFO(type);
            REQUIRE(newSolver(type)->solve(sys, dw, dpsi));
            CHECK(mag(dw[0] + vector(7, 8, 9)) < 1e-14);
            CHECK(mag(dpsi[0] + vector(10, 11, 12)) < 1e-14);
            CHECK(mag(dw[1] + vector(1, 2, 3)) < 1e-14);
            CHECK(mag(dpsi[1] + vector(4, 5, 6)) < 1e-14);
        }
    }
}


// ************************************************************************* //
