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
    The linear solvers (sparseLU, blockLU) on sequences of systems as a
    Newton solve with contact produces them: two chains of cells (two
    beams, linearSolverTestTools.H) and contact couplings between a cell
    of each chain (random blocks (a, b) and (b, a), and a penalty-like
    stiffness k n n^T added to both diagonal blocks). Each system of a
    sequence is assembled into the same beamSystem after reset(), which
    zeroes the values but keeps the pattern, and solved by the same two
    solver objects, which must re-analyse whenever patternVersion()
    changes (helpers: contactSystemTestTools.H):

    - moving contact: the couplings (always three) slide along the chains
      from system to system. Without compact() the blocks of the old
      positions stay in the pattern as zeros and new positions are
      inserted (pattern grown) or were used before (pattern kept, values
      moved); with compact() after each assembly (as newtonSolver does)
      the old blocks are dropped, so the number of blocks stays the same
      while the pattern changes at every system;
    - vanishing contact: the couplings disappear, come back at the same
      cells, and disappear again; without compact() their blocks stay as
      zeros, with compact() they go and come back. Without contact the
      solutions must equal those of the same chains assembled into a
      fresh system that never had contact blocks;
    - two systems with the same number of blocks in different patterns,
      solved in turn by the same solver objects;
    - blockLU within a load step (no compact() between two systems): two
      couplings (3, b+8), (4, b+9) close a cycle between the chains
      whose elimination fills in one of its chords; each chord is added
      in turn, and blockLU keeps its analysis where the chord is fill
      (for at least one of them: analyses() unchanged) and analyses
      again where it is not; after a compact() (a new step) a kept
      pattern is analysed afresh.

    Checked at every system: the pattern (version changed exactly when
    the pattern did; the blocks of the old positions zero, or gone after
    compact()); the normwise backward error (as in testLinearSolvers.C)
    below 1e-14; a kept analysis gives the solution of a fresh solver
    object to 1e-12 relative (measured: identical); the two solvers agree
    to 1e-10 relative; without contact each solver gives the solution of
    the fresh contact-free system to 1e-12 (blockLU) or 1e-10 (sparseLU).

    The tolerances: the row-scaled systems are well conditioned
    (condition number ~2.5), and blockLU, which pivots inside the 6x6
    diagonal blocks, is accurate to ~1e-15 (measured 4e-16 against its
    own contact-free solution). sparseLU (Eigen's SparseLU, threshold
    pivoting on the unscaled entries) is backward stable only normwise:
    its row-wise backward error in the moment rows (entries 1e6 times
    smaller than the force rows) reaches 5e-11, and its solutions differ
    from an accurate one by 1e-13..1e-11 (measured here: up to 2e-11
    against blockLU, median 4e-13, and up to 7e-12 against its own
    contact-free solution). Hence 1e-10 for comparisons involving
    sparseLU, as in testLinearSolvers.C.

\*---------------------------------------------------------------------------*/

#include "contactSystemTestTools.H"
#include "blockLU.H"

#include <catch2/catch.hpp>

using namespace Foam;
using namespace Foam::unitTest;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- A sequence of systems with three sliding couplings
void movingContact(const bool compacted)
{
    Random rnd(23);
    beamSystem sys(2*nChain);
    autoPtr<beamLinearSolver> solvers[2] =
        {newSolver(solverTypes[0]), newSolver(solverTypes[1])};
    List<vector> dw[2], dpsi[2];

    // System 0: no contact
    List<labelPair> contacts;
    assemble(sys, rnd, contacts, compacted);
    const label nChainBlocks = sys.blocks().size();
    solveAndCheck(sys, solvers, dw, dpsi);

    // System 1: three couplings appear
    const List<labelPair> initial
    ({
        labelPair(3, nChain + 10),
        labelPair(7, nChain + 7),
        labelPair(11, nChain + 2)
    });

    label nNew = 0, nKept = 0;
    const label nSystems = 24;
    for (label step = 1; step < nSystems; ++step)
    {
        // Slide, except that system 12 returns to the positions of
        // system 1
        const List<labelPair> previous(contacts);
        contacts = (step == 1 || step == 12 ? initial : moved(contacts, rnd));

        const label nBefore = sys.blocks().size();
        const label versionBefore = sys.patternVersion();
        assemble(sys, rnd, contacts, compacted);
        const bool newVersion = sys.patternVersion() != versionBefore;
        (newVersion ? nNew : nKept)++;

        INFO
        (
            "system " << step << ", couplings " << text(contacts)
         << (newVersion ? ", new pattern version, " : ", same version, ")
         << sys.blocks().size() << " blocks"
        );
        REQUIRE(contacts.size() == 3);
        if (compacted)
        {
            // The old contact blocks are gone, the number of blocks stays
            CHECK(nContactBlocks(sys) == 2*contacts.size());
            CHECK(sys.blocks().size() == nChainBlocks + 2*contacts.size());
            CHECK(newVersion == !sameSet(contacts, previous));
        }
        else
        {
            // The old contact blocks stay, as zeros
            CHECK(maxOtherContactBlock(sys, contacts) == 0);
            CHECK(newVersion == (sys.blocks().size() != nBefore));
        }

        solveAndCheck(sys, solvers, dw, dpsi);
    }

    INFO(nNew << " systems with a new pattern version, " << nKept << " kept");
    CHECK(nNew >= 5);
    if (!compacted)
    {
        CHECK(nKept >= 5);
    }
}


//- A sequence of systems whose couplings disappear and come back
void vanishingContact(const bool compacted)
{
    Random rnd(29);
    beamSystem sys(2*nChain);
    autoPtr<beamLinearSolver> solvers[2] =
        {newSolver(solverTypes[0]), newSolver(solverTypes[1])};
    List<vector> dw[2], dpsi[2];

    const List<labelPair> couplings
    ({
        labelPair(2, nChain + 12),
        labelPair(8, nChain + 8),
        labelPair(13, nChain + 1)
    });
    const List<labelPair> none;

    // In contact, out of contact (three systems), in contact again at the
    // same cells, out again
    const List<labelPair>* sequence[] =
        {&couplings, &none, &none, &none, &couplings, &none};

    const List<labelPair>* previous = nullptr;
    label version = -1, nBlocks = -1, step = 0;
    for (const List<labelPair>* contacts : sequence)
    {
        assemble(sys, rnd, *contacts, compacted);
        INFO("system " << step << ", couplings " << text(*contacts));
        if (previous)
        {
            // Without compact() the pattern of system 0 stays; with it,
            // it changes whenever the couplings do
            const bool changed =
                compacted && !sameSet(*contacts, *previous);
            CHECK((sys.patternVersion() != version) == changed);
            CHECK((sys.blocks().size() != nBlocks) == changed);
        }
        CHECK(maxOtherContactBlock(sys, *contacts) == 0);
        CHECK
        (
            nContactBlocks(sys)
         == (compacted ? 2*contacts->size() : 2*couplings.size())
        );
        version = sys.patternVersion();
        nBlocks = sys.blocks().size();
        previous = contacts;

        solveAndCheck(sys, solvers, dw, dpsi);

        if (contacts->empty())
        {
            beamSystem chains(2*nChain);
            copyChains(sys, chains);
            for (label s = 0; s < 2; ++s)
            {
                List<vector> dwC, dpsiC;
                REQUIRE(newSolver(solverTypes[s])->solve(chains, dwC, dpsiC));
                const scalar d =
                    relativeDifference(dwC, dpsiC, dw[s], dpsi[s]);
                INFO
                (
                    solverTypes[s] << " on the chains alone against the"
                    " kept solver: relative difference " << d
                );
                CHECK(d < agreement[s]);
            }
        }
        ++step;
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * Tests * * * * * * * * * * * * * * * * * //

TEST_CASE
(
    "linear solvers follow contact blocks that move: pattern grows",
    "[linearSolver][contact]"
)
{
    movingContact(false);
}


TEST_CASE
(
    "linear solvers follow contact blocks that move: compact()",
    "[linearSolver][contact]"
)
{
    movingContact(true);
}


TEST_CASE
(
    "linear solvers on contact blocks that become zero",
    "[linearSolver][contact]"
)
{
    vanishingContact(false);
}


TEST_CASE
(
    "linear solvers on contact blocks removed by compact()",
    "[linearSolver][contact]"
)
{
    vanishingContact(true);
}


TEST_CASE
(
    "linear solvers alternating between two systems",
    "[linearSolver][contact]"
)
{
    // The same number of blocks in two patterns: a solver must tell the
    // systems apart by their pattern versions
    Random rnd(31);
    beamSystem sysA(2*nChain), sysB(2*nChain);
    assemble
    (
        sysA, rnd, List<labelPair>({labelPair(4, nChain + 9)}), false
    );
    assemble
    (
        sysB, rnd, List<labelPair>({labelPair(10, nChain + 3)}), false
    );
    REQUIRE(sysA.blocks().size() == sysB.blocks().size());
    CHECK(sysA.patternVersion() != sysB.patternVersion());

    autoPtr<beamLinearSolver> solvers[2] =
        {newSolver(solverTypes[0]), newSolver(solverTypes[1])};
    List<vector> dw[2], dpsi[2];
    for (label round = 0; round < 3; ++round)
    {
        {
            INFO("round " << round << ", system A");
            solveAndCheck(sysA, solvers, dw, dpsi);
        }
        {
            INFO("round " << round << ", system B");
            solveAndCheck(sysB, solvers, dw, dpsi);
        }
    }
}


TEST_CASE
(
    "blockLU keeps its analysis for blocks inside its fill within a step",
    "[linearSolver][contact]"
)
{
    const List<labelPair> cycle
    ({
        labelPair(3, nChain + 8),
        labelPair(4, nChain + 9)
    });
    const labelPair chords[2] =
        {labelPair(3, nChain + 9), labelPair(4, nChain + 8)};

    label kept = 0;
    for (const labelPair& chord : chords)
    {
        INFO("chord " << text(List<labelPair>({chord})));
        Random rnd(7);
        beamSystem sys(2*nChain);
        autoPtr<beamLinearSolver> solver(newSolver("blockLU"));
        const beamLinearSolvers::blockLU& lu =
            dynamic_cast<const beamLinearSolvers::blockLU&>(solver());

        List<vector> dw, dpsi, dwF, dpsiF;
        assemble(sys, rnd, cycle, true);
        REQUIRE(solver->solve(sys, dw, dpsi));
        REQUIRE(lu.analyses() == 1);

        // The same step: the chord is inserted, nothing compacted
        List<labelPair> grown(cycle);
        grown.append(chord);
        const label version = sys.patternVersion();
        assemble(sys, rnd, grown, false);
        REQUIRE(sys.patternVersion() != version);
        REQUIRE(solver->solve(sys, dw, dpsi));
        const bool keptHere = (lu.analyses() == 1);
        kept += keptHere;
        INFO((keptHere ? "analysis kept" : "analysed again"));

        const scalar e = backwardError(sys, dw, dpsi);
        INFO("backward error " << e);
        CHECK(e < 1e-14);
        REQUIRE(newSolver("blockLU")->solve(sys, dwF, dpsiF));
        const scalar d = relativeDifference(dwF, dpsiF, dw, dpsi);
        INFO("against a fresh solver: relative difference " << d);
        CHECK(d < 1e-12);

        // A new step with the same pattern: analysed afresh if it was
        // kept, not again if it was analysed for it
        const label before = lu.analyses();
        assemble(sys, rnd, grown, true);
        REQUIRE(solver->solve(sys, dw, dpsi));
        CHECK(lu.analyses() == before + (keptHere ? 1 : 0));
        CHECK(backwardError(sys, dw, dpsi) < 1e-14);
    }
    CHECK(kept >= 1);
}


// ************************************************************************* //
