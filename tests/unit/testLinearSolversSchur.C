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
    blockLU's partial factorisation (schurComplement's interior
    elimination): on two random beam-like chains with contact blocks and a
    chosen set of interface cells, the Schur complement left in the
    trailing rows equals the dense S = A_GG - A_GI A_II^-1 A_IG (Gaussian
    elimination with partial pivoting of the dense matrix) to 1e-12 of
    each row's largest entry; a solve through it (forward substitution,
    the dense interface solve, back substitution) equals blockLU's full
    solve, also after solveAgain with another R, and the interior pivots'
    sign times det S's is blockLU's sign. A singular interior pivot block
    makes the partial factorisation fail (no fallback). The factorisation
    from values held elsewhere (schurComplement's: blocks read where they
    are) gives the Schur complement and the solve of the system's own
    blocks to the last bit. In a serial run
    schurComplement is blockLU: the same corrections to the last bit.

\*---------------------------------------------------------------------------*/

#include "linearSolverTestTools.H"
#include "blockLU.H"

#include <catch2/catch.hpp>

using namespace Foam;
using namespace Foam::unitTest;
using Foam::beamLinearSolvers::blockLU;

namespace
{

//- Dense matrix, row-major, n x n
typedef List<scalarList> denseMatrix;


//- The dense matrix of the system (6 rows and columns per cell)
denseMatrix dense(const beamSystem& sys)
{
    const label m = 6*sys.nCells();
    denseMatrix A(m, scalarList(m, scalar(0)));
    forAll(sys.blocks(), b)
    {
        beamSystem::block B = sys.blocks()[b];
        const labelPair& p = sys.positions()[b];
        for (int i = 0; i < 6; ++i)
        {
            for (int j = 0; j < 6; ++j)
            {
                A[6*p.first() + i][6*p.second() + j] += blockEntry(B, i, j);
            }
        }
    }
    return A;
}


//- Solve A X = B (B: columns) by Gaussian elimination with partial
//- pivoting; the sign of det A in sign
denseMatrix denseSolve(denseMatrix A, denseMatrix B, label& sign)
{
    const label n = A.size();
    sign = 1;
    for (label c = 0; c < n; ++c)
    {
        label p = c;
        for (label r = c + 1; r < n; ++r)
        {
            if (mag(A[r][c]) > mag(A[p][c]))
            {
                p = r;
            }
        }
        if (p != c)
        {
            std::swap(A[p], A[c]);
            std::swap(B[p], B[c]);
            sign = -sign;
        }
        if (A[c][c] < 0)
        {
            sign = -sign;
        }
        for (label r = c + 1; r < n; ++r)
        {
            const scalar f = A[r][c]/A[c][c];
            for (label j = c; j < n; ++j)
            {
                A[r][j] -= f*A[c][j];
            }
            forAll(B[r], j)
            {
                B[r][j] -= f*B[c][j];
            }
        }
    }
    for (label r = n - 1; r >= 0; --r)
    {
        forAll(B[r], j)
        {
            scalar s = B[r][j];
            for (label k = r + 1; k < n; ++k)
            {
                s -= A[r][k]*B[k][j];
            }
            B[r][j] = s/A[r][r];
        }
    }
    return B;
}


//- Rows (and columns) of the given cells' unknowns of a dense matrix
denseMatrix part
(
    const denseMatrix& A,
    const labelList& rows,
    const labelList& cols
)
{
    denseMatrix P(6*rows.size(), scalarList(6*cols.size()));
    forAll(rows, i)
    {
        forAll(cols, j)
        {
            for (int a = 0; a < 6; ++a)
            {
                for (int b = 0; b < 6; ++b)
                {
                    P[6*i + a][6*j + b] = A[6*rows[i] + a][6*cols[j] + b];
                }
            }
        }
    }
    return P;
}


//- Two chains of n cells with contact blocks between them, random R
void fillSystem(beamSystem& sys, Random& rnd, const label n)
{
    fillChains(sys, rnd, n);
    for (const label i : {2, 5, 7, 11})
    {
        randomBlock(sys, rnd, i, 2*n - 1 - i);
        randomBlock(sys, rnd, 2*n - 1 - i, i);
    }
    randomResidual(sys, rnd);
}


//- The solution of the system through the partial factorisation: forward
//- substitution, the dense interface system S, back substitution; the
//- dense S and det S's sign as well
void solveThrough
(
    const blockLU& lu,
    const denseMatrix& S,
    const UList<vector>& Rn,
    const UList<vector>& Rm,
    List<vector>& dw,
    List<vector>& dpsi,
    label& signS
)
{
    const labelList& order = lu.order();
    const label n = order.size();
    const label nP = lu.nPivots();
    scalarList x(6*n);
    forAll(order, i)
    {
        for (int a = 0; a < 3; ++a)
        {
            x[6*i + a] = -Rn[order[i]][a];
            x[6*i + 3 + a] = -Rm[order[i]][a];
        }
    }
    lu.forwardSubstitute(x);
    denseMatrix g(6*(n - nP), scalarList(1));
    forAll(g, k)
    {
        g[k][0] = x[6*nP + k];
    }
    const denseMatrix xG = denseSolve(S, g, signS);
    forAll(g, k)
    {
        x[6*nP + k] = xG[k][0];
    }
    lu.backSubstitute(x);
    dw.setSize(n);
    dpsi.setSize(n);
    forAll(order, i)
    {
        dw[order[i]] = vector(x[6*i], x[6*i + 1], x[6*i + 2]);
        dpsi[order[i]] = vector(x[6*i + 3], x[6*i + 4], x[6*i + 5]);
    }
}

} // End anonymous namespace


TEST_CASE
(
    "blockLU factorises values held elsewhere",
    "[linearSolver][schurComplement]"
)
{
    // The system's blocks copied in reverse order into another list, the
    // factorisation pointed at them: the same Schur complement and the
    // same interior substitutions, bit for bit; then the copies changed
    // (the system's blocks untouched) change the factors
    Random rnd(31);
    const label n = 10;
    beamSystem sys(2*n);
    fillSystem(sys, rnd, n);
    boolList mark(2*n, false);
    for (const label c : {2, 17, 5, 14})
    {
        mark[c] = true;
    }
    const label nB = sys.blocks().size();
    List<beamSystem::block> elsewhere(nB);
    List<const beamSystem::block*> at(nB);
    forAll(sys.blocks(), b)
    {
        elsewhere[nB - 1 - b] = sys.blocks()[b];
        at[b] = &elsewhere[nB - 1 - b];
    }
    blockLU own((dictionary())), view((dictionary()));
    own.setInterface(mark);
    view.setInterface(mark);
    REQUIRE(own.factorise(sys));
    REQUIRE(view.factorise(sys, at));
    DynamicList<labelPair> posOwn, posView;
    DynamicList<scalar> valOwn, valView;
    own.schurBlocks(posOwn, valOwn);
    view.schurBlocks(posView, valView);
    CHECK(posOwn == posView);
    CHECK(valOwn == valView);
    scalarList xOwn(6*2*n), xView;
    forAll(xOwn, i)
    {
        xOwn[i] = rnd.sample01<scalar>() - 0.5;
    }
    xView = xOwn;
    own.forwardSubstitute(xOwn);
    own.backSubstitute(xOwn);
    view.forwardSubstitute(xView);
    view.backSubstitute(xView);
    CHECK(xOwn == xView);

    elsewhere[0].nw *= 2;
    REQUIRE(view.factorise(sys, at));
    view.schurBlocks(posView, valView);
    CHECK(valOwn != valView);
}


TEST_CASE
(
    "blockLU's partial factorisation leaves the Schur complement",
    "[linearSolver][schurComplement]"
)
{
    Random rnd(23);
    const label n = 10;
    // Interface sets: contact cells of both chains, a chain end, all cells
    // but one, none; the second and fourth with a row negated
    const List<labelList> interfaces
    ({
        labelList({2, 17, 5, 14}),
        labelList({0, 9, 10, 19, 7}),
        labelList({1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16,
                   17, 18, 19}),
        labelList()
    });
    forAll(interfaces, trial)
    {
        const labelList& G = interfaces[trial];
        beamSystem sys(2*n);
        fillSystem(sys, rnd, n);
        if (trial % 2)
        {
            // A force row of an interface cell (of cell 4 if none)
            // negated: det J changes sign
            const label r = G.empty() ? 4 : G[0];
            forAll(sys.positions(), b)
            {
                if (sys.positions()[b].first() == r)
                {
                    const label c = sys.positions()[b].second();
                    for (int j = 0; j < 6; ++j)
                    {
                        blockEntry(sys(r, c), 0, j) *= -1;
                    }
                }
            }
        }
        boolList mark(2*n, false);
        for (const label c : G)
        {
            mark[c] = true;
        }
        blockLU lu((dictionary()));
        lu.setInterface(mark);
        REQUIRE(lu.factorise(sys));
        const label nP = lu.nPivots();
        REQUIRE(nP == 2*n - G.size());
        const labelList interior(SubList<label>(lu.order(), nP));
        const labelList iface(SubList<label>(lu.order(), G.size(), nP));

        // The dense Schur complement
        const denseMatrix A = dense(sys);
        denseMatrix S = part(A, iface, iface);
        if (nP > 0)
        {
            label sign;
            const denseMatrix AinvB = denseSolve
            (
                part(A, interior, interior), part(A, interior, iface), sign
            );
            const denseMatrix C = part(A, iface, interior);
            forAll(S, i)
            {
                forAll(S[i], j)
                {
                    forAll(AinvB, k)
                    {
                        S[i][j] -= C[i][k]*AinvB[k][j];
                    }
                }
            }
        }

        // blockLU's, from its blocks (absent ones zero)
        DynamicList<labelPair> pos;
        DynamicList<scalar> values;
        lu.schurBlocks(pos, values);
        denseMatrix Slu(S.size(), scalarList(S.size(), scalar(0)));
        forAll(pos, b)
        {
            for (int a = 0; a < 6; ++a)
            {
                for (int c = 0; c < 6; ++c)
                {
                    Slu[6*pos[b].first() + a][6*pos[b].second() + c] =
                        values[36*b + 6*a + c];
                }
            }
        }
        scalar worst = 0;
        forAll(S, i)
        {
            scalar big = 0, diff = 0;
            forAll(S[i], j)
            {
                big = max(big, mag(S[i][j]));
                diff = max(diff, mag(S[i][j] - Slu[i][j]));
            }
            worst = max(worst, diff/big);
        }
        INFO(G.size() << " interface cells, " << pos.size()
            << " Schur blocks: largest difference from the dense S "
            << worst << " of the row's largest entry");
        CHECK(worst < 1e-12);
        WARN(G.size() << " interface cells: S within " << worst);

        // A solve through it against blockLU's, for R and for another R
        List<vector> dw, dpsi, dwLU, dpsiLU;
        autoPtr<beamLinearSolver> full(newSolver("blockLU"));
        REQUIRE(full->solve(sys, dwLU, dpsiLU));
        label signS = 1;
        solveThrough(lu, S, sys.Rn(), sys.Rm(), dw, dpsi, signS);
        const scalar diff = relativeDifference(dw, dpsi, dwLU, dpsiLU);
        const scalar e = backwardError(sys, dw, dpsi);
        const scalar eLU = backwardError(sys, dwLU, dpsiLU);
        beamSystem other(sys);
        other.resetResiduals();
        randomResidual(other, rnd);
        full->solveAgain(other.Rn(), other.Rm(), dwLU, dpsiLU);
        solveThrough(lu, S, other.Rn(), other.Rm(), dw, dpsi, signS);
        const scalar diffAgain = relativeDifference(dw, dpsi, dwLU, dpsiLU);
        WARN("solution through S: backward error " << e << " (blockLU's "
            << eLU << "), difference from blockLU " << diff
            << ", for another R " << diffAgain << "; signs: interior "
            << lu.determinantSign() << " x S " << signS << ", blockLU "
            << full->determinantSign());
        CHECK(e < 1e-14);
        CHECK(diff < 1e-10);
        CHECK(diffAgain < 1e-10);
        CHECK(lu.determinantSign()*signS == full->determinantSign());
        CHECK(lu.analyses() == 1);
    }
}


TEST_CASE
(
    "a singular interior pivot block fails the partial factorisation",
    "[linearSolver][schurComplement]"
)
{
    Random rnd(5);
    const label n = 6;
    beamSystem sys(2*n);
    fillSystem(sys, rnd, n);
    // Cell 3 (interior) without stiffness: its row zero
    for (const label c : {2, 3, 4})
    {
        sys(3, c) = beamSystem::block{Zero, Zero, Zero, Zero};
    }
    boolList mark(2*n, false);
    mark[2] = mark[2*n - 3] = true;
    blockLU lu((dictionary()));
    lu.setInterface(mark);
    CHECK(!lu.factorise(sys));
    CHECK(lu.determinantSign() == 0);
}


TEST_CASE
(
    "schurComplement in a serial run is blockLU",
    "[linearSolver][schurComplement]"
)
{
    Random rnd(3);
    const label n = 15;
    beamSystem sys(2*n);
    fillSystem(sys, rnd, n);
    List<vector> dw, dpsi, dwLU, dpsiLU;
    autoPtr<beamLinearSolver> lu(newSolver("blockLU"));
    autoPtr<beamLinearSolver> schur(newSolver("schurComplement"));
    REQUIRE(schur->distributed());
    REQUIRE(lu->solve(sys, dwLU, dpsiLU));
    REQUIRE(schur->solve(sys, dw, dpsi));
    const scalar diff = relativeDifference(dw, dpsi, dwLU, dpsiLU);
    beamSystem other(sys);
    other.resetResiduals();
    randomResidual(other, rnd);
    lu->solveAgain(other.Rn(), other.Rm(), dwLU, dpsiLU);
    schur->solveAgain(other.Rn(), other.Rm(), dw, dpsi);
    const scalar diffAgain = relativeDifference(dw, dpsi, dwLU, dpsiLU);
    INFO("difference from blockLU " << diff << ", again " << diffAgain
        << ", signs " << schur->determinantSign() << ' '
        << lu->determinantSign());
    CHECK(diff == 0);
    CHECK(diffAgain == 0);
    CHECK(schur->determinantSign() == lu->determinantSign());
}


// ************************************************************************* //
