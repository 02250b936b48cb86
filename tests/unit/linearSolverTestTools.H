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
    Helpers of the linear solver unit tests (testLinearSolvers.C,
    testLinearSolversContact.C): random 6x6 blocks of mixed scale (force
    rows ~1e8, moment rows ~1e2, as EA/h against EI/h of a thin beam),
    two chains of cells (two beams) with face blocks, random residuals,
    the normwise backward error of a solution, the relative difference of
    two solutions, and a solver selected by name.

\*---------------------------------------------------------------------------*/

#ifndef linearSolverTestTools_H
#define linearSolverTestTools_H

#include "beamLinearSolver.H"
#include "beamSystem.H"
#include "scalarList.H"
#include "testTools.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace unitTest
{

//- Entry (i, j) of a 6x6 block
inline scalar& blockEntry(beamSystem::block& b, const int i, const int j)
{
    tensor& t = (i < 3 ? (j < 3 ? b.nw : b.npsi) : (j < 3 ? b.mw : b.mpsi));
    return t.component(3*(i % 3) + (j % 3));
}


//- Row scale: force rows stiff, moment rows soft
inline scalar rowScale(const int i)
{
    return i < 3 ? 1e8 : 1e2;
}


//- Set the block (r, c) (inserted if new) to random values of the given
//- scale pattern; a diagonal block is made dominant like a cell's own
//- stiffness
inline void randomBlock(beamSystem& sys, Random& rnd, label r, label c)
{
    beamSystem::block& b = sys(r, c);
    for (int i = 0; i < 6; ++i)
    {
        for (int j = 0; j < 6; ++j)
        {
            blockEntry(b, i, j) =
                rowScale(i)*(rnd.position<scalar>(-1, 1)
              + (r == c && i == j ? 8 : 0));
        }
    }
}


//- Two chains of n cells (cells 0..n-1 and n..2n-1): random diagonal
//- blocks and blocks between neighbours (faces)
inline void fillChains(beamSystem& sys, Random& rnd, const label n)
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
}


//- Add random residuals (force ~1e3, moment ~1) to every cell
inline void randomResidual(beamSystem& sys, Random& rnd)
{
    for (label c = 0; c < sys.nCells(); ++c)
    {
        sys.addResidual
        (
            c, 1e3*randomVector(rnd, 1), randomVector(rnd, 1)
        );
    }
}


//- Normwise backward error |J x + R|_inf / (|J|_inf |x|_inf + |R|_inf)
inline scalar backwardError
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


//- Relative difference max_c(|dw0 - dw1| + |dpsi0 - dpsi1|)
//- / max_c(|dw0| + |dpsi0|) of two solutions
inline scalar relativeDifference
(
    const List<vector>& dw0,
    const List<vector>& dpsi0,
    const List<vector>& dw1,
    const List<vector>& dpsi1
)
{
    scalar diff = 0, size = 0;
    forAll(dw0, c)
    {
        diff = max
        (
            diff,
            mag(dw0[c] - dw1[c]) + mag(dpsi0[c] - dpsi1[c])
        );
        size = max(size, mag(dw0[c]) + mag(dpsi0[c]));
    }
    return diff/size;
}


//- A linear solver selected by its type name
inline autoPtr<beamLinearSolver> newSolver(const word& type)
{
    dictionary dict;
    dict.add("linearSolver", type);
    return beamLinearSolver::New(dict);
}

} // End namespace unitTest
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
