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
    sparseLU), and a singular system is reported as such.

\*---------------------------------------------------------------------------*/

#include "beamLinearSolver.H"
#include "scalarList.H"
#include "testTools.H"

#include <catch2/catch.hpp>

using namespace Foam;
using namespace Foam::unitTest;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Entry (i, j) of a 6x6 block
scalar& entry(beamSystem::block& b, const int i, const int j)
{
    tensor& t = (i < 3 ? (j < 3 ? b.nw : b.npsi) : (j < 3 ? b.mw : b.mpsi));
    return t.component(3*(i % 3) + (j % 3));
}


//- Row scale: force rows stiff, moment rows soft
scalar rowScale(const int i)
{
    return i < 3 ? 1e8 : 1e2;
}


//- Random block of the given scale pattern; a diagonal block is made
//- dominant like a cell's own stiffness
void randomBlock(beamSystem& sys, Random& rnd, label r, label c)
{
    beamSystem::block& b = sys(r, c);
    for (int i = 0; i < 6; ++i)
    {
        for (int j = 0; j < 6; ++j)
        {
            entry(b, i, j) =
                rowScale(i)*(rnd.position<scalar>(-1, 1)
              + (r == c && i == j ? 8 : 0));
        }
    }
}


//- Two chains of n cells (cells 0..n-1 and n..2n-1) and blocks between
//- cells of different chains
void fillSystem(beamSystem& sys, Random& rnd, const label n)
{
    for (label chain = 0; chain < 2; ++chain)
    {
        for (label i = 0; i < n; ++i)
        {
            const label c = chain*n + i;
            randomBlock(sys, rnd, c, c);
            if (i > 0)
            {
                randomBlock(sys, rnd, c, c - 1);
                randomBlock(sys, rnd, c - 1, c);
            }
        }
    }
    for (const label i : {2, 7, 11})
    {
        randomBlock(sys, rnd, i, 2*n - 1 - i);
        randomBlock(sys, rnd, 2*n - 1 - i, i);
    }
    for (label c = 0; c < 2*n; ++c)
    {
        sys.addResidual
        (
            c, 1e3*randomVector(rnd, 1), randomVector(rnd, 1)
        );
    }
}


//- Normwise backward error |J x + R|_inf / (|J|_inf |x|_inf + |R|_inf)
scalar backwardError
(
    const beamSystem& sys,
    const List<vector>& dw,
    const List<vector>& dpsi
)
{
    List<vector> rn(sys.Rn());
    List<vector> rm(sys.Rm());
    scalarList rowSum(sys.nCells(), scalar(0));
    forAll(sys.blocks(), bi)
    {
        const label r = sys.positions()[bi].first();
        const label c = sys.positions()[bi].second();
        const beamSystem::block& b = sys.blocks()[bi];
        rn[r] += (b.nw & dw[c]) + (b.npsi & dpsi[c]);
        rm[r] += (b.mw & dw[c]) + (b.mpsi & dpsi[c]);
        for (const tensor* t : {&b.nw, &b.npsi, &b.mw, &b.mpsi})
        {
            rowSum[r] += cmptMax(cmptMag(*t))*6;
        }
    }
    scalar res = 0, J = 0, x = 0, R = 0;
    forAll(rn, c)
    {
        res = max(res, max(cmptMax(cmptMag(rn[c])), cmptMax(cmptMag(rm[c]))));
        R = max
        (
            R,
            max(cmptMax(cmptMag(sys.Rn()[c])), cmptMax(cmptMag(sys.Rm()[c])))
        );
        x = max(x, max(cmptMax(cmptMag(dw[c])), cmptMax(cmptMag(dpsi[c]))));
        J = max(J, rowSum[c]);
    }
    return res/(J*x + R);
}


autoPtr<beamLinearSolver> newSolver(const word& type)
{
    dictionary dict;
    dict.add("linearSolver", type);
    return beamLinearSolver::New(dict);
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

        scalar diff = 0, size = 0;
        forAll(dw[0], c)
        {
            diff = max
            (
                diff,
                mag(dw[0][c] - dw[1][c]) + mag(dpsi[0][c] - dpsi[1][c])
            );
            size = max(size, mag(dw[0][c]) + mag(dpsi[0][c]));
        }
        INFO("difference of the solutions " << diff/size);
        CHECK(diff/size < 1e-10);
    }
}


TEST_CASE
(
    "the factorisation is redone when the pattern grows",
    "[linearSolver]"
)
{
    for (const word type : {"sparseLU", "blockLU"})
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
        randomBlock(sys, rnd, 0, 2*n - 3);
        randomBlock(sys, rnd, 2*n - 3, 0);
        REQUIRE(sys.patternChanged());
        REQUIRE(solver->solve(sys, dw, dpsi));
        CHECK_FALSE(sys.patternChanged());
        CHECK(backwardError(sys, dw, dpsi) < 1e-14);

        // Growth that another user of the system has already acknowledged
        // (clearPatternChanged) must be detected all the same
        randomBlock(sys, rnd, 3, 2*n - 5);
        sys.clearPatternChanged();
        REQUIRE(solver->solve(sys, dw, dpsi));
        CHECK(backwardError(sys, dw, dpsi) < 1e-14);
    }
}


TEST_CASE("a singular system is reported", "[linearSolver]")
{
    Random rnd(3);
    const label n = 6;
    List<vector> dw, dpsi;

    SECTION("a cell without stiffness")
    {
        for (const word type : {"sparseLU", "blockLU"})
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

        for (const word type : {"sparseLU", "blockLU"})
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
