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
    Helpers of testLinearSolversContact.C: systems of two chains of cells
    (linearSolverTestTools.H) with contact couplings between a cell of
    each chain, assembled after reset() and optionally compacted, their
    contact blocks, sliding couplings, and the solution of a system by
    kept and fresh solver objects of both types with the checks of
    backward error and agreement.

\*---------------------------------------------------------------------------*/

#ifndef contactSystemTestTools_H
#define contactSystemTestTools_H

#include "linearSolverTestTools.H"

#include <catch2/catch.hpp>

#include <sstream>
#include <string>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace unitTest
{

const word solverTypes[2] = {"sparseLU", "blockLU"};

//- Agreement of a solver with a solution computed otherwise
//- (testLinearSolversContact.C: sparseLU is accurate to ~1e-11 only)
const scalar agreement[2] = {1e-10, 1e-12};

//- Cells per chain
const label nChain = 15;


//- Fill the blocks of a contact coupling p = (cell of chain 0, cell of
//- chain 1)
inline void addContact(beamSystem& sys, Random& rnd, const labelPair& p)
{
    const label a = p.first(), b = p.second();
    randomBlock(sys, rnd, a, b);
    randomBlock(sys, rnd, b, a);
    const vector nrm(randomUnitVector(rnd));
    const tensor K(1e8*rnd.position<scalar>(0, 1)*(nrm*nrm));
    sys(a, a).nw += K;
    sys(b, b).nw += K;
}


//- Assemble one system of a sequence: reset, new chain blocks, the blocks
//- of the given couplings only, new residuals; then, if compacted, drop
//- the blocks the assembly did not touch
inline void assemble
(
    beamSystem& sys,
    Random& rnd,
    const List<labelPair>& contacts,
    const bool compacted
)
{
    sys.reset();
    fillChains(sys, rnd, nChain);
    for (const labelPair& p : contacts)
    {
        addContact(sys, rnd, p);
    }
    randomResidual(sys, rnd);
    if (compacted)
    {
        sys.compact();
    }
}


//- Is the block position p between cells of different chains?
inline bool isContactBlock(const labelPair& p)
{
    return (p.first() < nChain) != (p.second() < nChain);
}


//- Number of blocks between cells of different chains
inline label nContactBlocks(const beamSystem& sys)
{
    label n = 0;
    for (const labelPair& p : sys.positions())
    {
        n += isContactBlock(p);
    }
    return n;
}


//- Largest entry of the blocks between cells of different chains that
//- are not blocks of the given couplings
inline scalar maxOtherContactBlock
(
    const beamSystem& sys,
    const List<labelPair>& contacts
)
{
    scalar m = 0;
    forAll(sys.positions(), bi)
    {
        const labelPair& p = sys.positions()[bi];
        const labelPair q
        (
            min(p.first(), p.second()),
            max(p.first(), p.second())
        );
        if (isContactBlock(p) && !contacts.found(q))
        {
            const beamSystem::block& b = sys.blocks()[bi];
            for (const tensor* t : {&b.nw, &b.npsi, &b.mw, &b.mpsi})
            {
                m = max(m, maxAbs(*t));
            }
        }
    }
    return m;
}


//- Solve sys with both kept solvers and with fresh solver objects; check
//- the backward errors and the agreement. Returns the solutions (dw[s],
//- dpsi[s]) of solvers[s].
inline void solveAndCheck
(
    beamSystem& sys,
    autoPtr<beamLinearSolver> solvers[2],
    List<vector> dwS[2],
    List<vector> dpsiS[2]
)
{
    for (label s = 0; s < 2; ++s)
    {
        INFO(solverTypes[s]);
        REQUIRE(solvers[s]->solve(sys, dwS[s], dpsiS[s]));
        const scalar e = backwardError(sys, dwS[s], dpsiS[s]);
        INFO("backward error " << e);
        CHECK(e < 1e-14);

        List<vector> dwF, dpsiF;
        REQUIRE(newSolver(solverTypes[s])->solve(sys, dwF, dpsiF));
        const scalar dF = relativeDifference(dwF, dpsiF, dwS[s], dpsiS[s]);
        INFO("kept against fresh solver: relative difference " << dF);
        CHECK(dF < 1e-12);
    }
    const scalar diff = relativeDifference(dwS[0], dpsiS[0], dwS[1], dpsiS[1]);
    INFO("sparseLU against blockLU: relative difference " << diff);
    CHECK(diff < agreement[0]);
}


//- Text form of a list of couplings for Catch2 INFO
inline std::string text(const List<labelPair>& contacts)
{
    std::ostringstream os;
    for (const labelPair& p : contacts)
    {
        os << '(' << p.first() << ' ' << p.second() << ')';
    }
    return contacts.empty() ? std::string("none") : os.str();
}


//- The couplings slid by one cell: (a, b) to (a + d, b - d), d = -1 or 1
//- at random, staying on the chains and distinct (a random walk, which
//- often comes back to positions used before)
inline List<labelPair> moved(const List<labelPair>& contacts, Random& rnd)
{
    List<labelPair> next(contacts.size());
    forAll(contacts, k)
    {
        while (true)
        {
            const label d = 2*rnd.position<label>(0, 1) - 1;
            const label a = contacts[k].first() + d;
            const label b = contacts[k].second() - d;
            const labelPair p(a, b);
            if
            (
                a >= 0 && a < nChain && b >= nChain && b < 2*nChain
             && !SubList<labelPair>(next, k).found(p)
            )
            {
                next[k] = p;
                break;
            }
        }
    }
    return next;
}


//- Is the set of couplings the same?
inline bool sameSet(const List<labelPair>& a, const List<labelPair>& b)
{
    if (a.size() != b.size())
    {
        return false;
    }
    for (const labelPair& p : a)
    {
        if (!b.found(p))
        {
            return false;
        }
    }
    return true;
}


//- The chain blocks (not the contact blocks) and the residuals of sys,
//- assembled into chains, a fresh system
inline void copyChains(const beamSystem& sys, beamSystem& chains)
{
    forAll(sys.positions(), bi)
    {
        const labelPair& p = sys.positions()[bi];
        if (!isContactBlock(p))
        {
            chains(p.first(), p.second()) = sys.blocks()[bi];
        }
    }
    for (label c = 0; c < sys.nCells(); ++c)
    {
        chains.addResidual(c, sys.Rn()[c], sys.Rm()[c]);
    }
}

} // End namespace unitTest
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
