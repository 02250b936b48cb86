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
Class
    Foam::beamLinearSolvers::schurComplement

Description
    Distributed direct solver of a parallel run by substructuring: the
    cells are split into one interior per rank and a separator between
    them; each rank eliminates its interior, the last rank (the separator
    rank: the master writes the output) solves the system of the
    separator only.

    - The partition (rowPartition, at the first factorisation of every load
      step): the system's, which the Newton solver makes by bisection of
      the cell centres (again at the start of a step where the last no
      longer holds: rowPartition), and by which the ranks
      assemble the rows (a system without one: a bisection of the cell
      numbers). It is not the ranks' beams: on a net all of whose contacts
      join a rank's beams to the other's, a cut between two beams of one
      direction crosses only the beams of the other, one cell each.
    - A block whose row is an interior cell goes to that cell's rank (it
      was assembled there), else a block whose column is one to that rank;
      a block between separator cells stays where it was assembled (one
      exchange per factorisation, the values only while the pattern
      holds; the routing kept while the pattern and the parts hold).
      A block joining the interiors of two ranks (a contact that appeared
      in the step) makes both its cells separator cells, on every rank.
    - Each rank's system: its interior cells and the separator cells its
      blocks reach; the values of a block of one rank's part are read
      where they are (this rank's system, the message: blockLU's
      factorise with the blocks' values), those of several parts summed
      in the ranks' order. It eliminates the interior (blockLU's partial
      factorisation: AMD order of the interior, separator cells last),
      which leaves its part of the Schur complement
      S_p = A_GG,p - A_GI A_II^-1 A_IG. The separator rank sums the parts
      into the separator system and factorises it with blockLU.
    - A solve: forward substitution on each rank's interior, the reduced
      right-hand sides to the separator rank (which adds the separator's
      own),
      the separator solution back to the ranks, back substitution of the
      interiors, and the corrections of all cells to every rank (one
      MPI_Allgatherv: the state is replicated). The factorisation sends the
      reduced right-hand side of the system's own residuals along with the
      Schur complement, and gets the separator solution back with the
      result: a solve() takes four message rounds (the exchange's two,
      the separator rank's, the allgather).
    - The sign of the determinant: the product of the interior pivot
      blocks' signs of all ranks and of the separator system's.
    - A singular interior pivot block on any rank: the system (and any
      later one with a singular pivot block) is solved by the gathered
      blockLU instead, with a warning the first time.

    In a serial run every cell is interior: it is blockLU.

Usage
    In the newton dictionary of system/fvSolution (no coefficients):
    \verbatim
    linearSolver    schurComplement;
    \endverbatim
    \table
        Property     | Description                         | Required | Default
        linearSolver | schurComplement                     | yes      |
    \endtable
    With DebugSwitches { schurComplement 1; } every rank prints at the end
    its wall-clock seconds in the interior factorisation and substitutions,
    in the separator system (the last rank) and in communication.

SourceFiles
    schurComplement.C
    schurComplementPartition.C
    schurComplementExchange.C
    schurComplementSolve.C
    schurComplementSeparator.C

\*---------------------------------------------------------------------------*/

#ifndef beamLinearSolvers_schurComplement_H
#define beamLinearSolvers_schurComplement_H

#include "beamLinearSolver.H"
#include "blockLU.H"
#include "clockTime.H"
#include "Pstream.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace beamLinearSolvers
{

/*---------------------------------------------------------------------------*\
                       Class schurComplement Declaration
\*---------------------------------------------------------------------------*/

class schurComplement
:
    public beamLinearSolver
{
    // Private Data

        //- Part of the solve of each cell: the rank whose interior it is,
        //- or -1 for a separator cell; the epoch it was made for, and a
        //- counter of its changes
        labelList part_;
        label partitionEpoch_;
        label partVersion_;

        //- The rank that assembles the row of each cell (of the partition
        //- part_ was made from): a separator row's residual comes from it
        labelList rowRank_;

        //- Per rank the cells whose corrections it computes: its interior
        //- cells ascending (the separator rank's followed by the
        //- separator)
        List<labelList> solvedCells_;

        //- The separator cells ascending, and the position of each cell
        //- in it (-1: not a separator cell)
        labelList separator_;
        labelList separatorIndex_;

        //- The global cells of this rank's system, ascending, and the
        //- local cell of each global cell (-1: not in it)
        labelList localCells_;
        labelList localIndex_;

        //- The blocks of this rank's system, in local cells (made anew at
        //- every epoch of the system: renewLocal_ until it is)
        autoPtr<beamSystem> local_;
        bool renewLocal_;

        //- Epoch of the system at the last factorisation
        label epoch_;

        //- Per rank: the (pattern version, part version) of the last
        //- block positions sent to it: while they hold, only the values
        //- of the blocks are sent
        List<labelPair> sentFor_;

        //- Per rank: the blocks of the system routed to it, and the
        //- (epoch, pattern version, part version) of the system they were
        //- routed for (while it holds, the routing is kept)
        List<labelList> toRank_;
        FixedList<label, 3> routedFor_;

        //- Per rank (this one too): the positions of the blocks last
        //- received from it, and the block of local_ of each
        List<List<labelPair>> received_;
        List<labelList> slots_;

        //- Per rank: the positions its slots were found for, and were
        //- positions received since?
        List<List<labelPair>> slotsFor_;
        boolList slotsStale_;

        //- Per rank: the values of the blocks last received from it (36 per
        //- block); and where the values of each block of local_ are for
        //- its factorisation (in this rank's system, a message, local_)
        List<scalarList> values_;
        List<const beamSystem::block*> sources_;

        //- The blocks of local_ of several parts, summed in the ranks'
        //- order: (-1 - block, the first part) copied, (block, a part)
        //- added; those of none, zero; and the storage of the parts'
        //- values (this rank's system, the messages) they were found for
        typedef std::pair<label, const beamSystem::block*> sumPart;
        DynamicList<sumPart> sums_;
        DynamicList<label> zeros_;
        List<const void*> sourcesFor_;

        //- The partial factorisation of local_
        blockLU interior_;

        //- Is a local cell a separator cell?
        boolList isInterface_;

        //- Separator rank: the separator cells of each rank's system (global
        //- cells, in the rank's elimination order), the separator system,
        //- its solver and its last solution (6 per separator cell)
        List<labelList> interfaceCells_;
        autoPtr<beamSystem> interface_;
        autoPtr<blockLU> interfaceSolver_;
        scalarList xS_;

        //- Solution work array of the local cells, in elimination order
        scalarList x_;

        //- Does x_ hold the separator solution for the residuals of the
        //- last factorised system (the lists pendingRn_, pendingRm_; the
        //- factorisation solves for them, sparing a solve() two messages)?
        //- The lists are recognised, not their values (a value-by-value
        //- test could differ between the ranks, whose rows differ): the
        //- first solveAgain after factorise is solve()'s, for the same
        //- residuals, and clears it
        bool pending_;
        const vector* pendingRn_;
        const vector* pendingRm_;

        //- The gathered blockLU for systems with a singular interior pivot
        //- block (made on demand), and was the last system solved by it?
        autoPtr<beamLinearSolver> fallback_;
        bool fellBack_;

        //- Sign of the determinant of the last factorisation
        label sign_;

        //- Wall-clock seconds in communication, in the interior
        //- factorisation and substitutions, in the separator system (and
        //- the partition): phases timed by the wall clock only (the CPU
        //- clock is a system call, 1.2 us, seven a Newton iteration)
        scalar commTime_;
        scalar interiorTime_;
        scalar interfaceTime_;


    // Private Member Functions

        //- The rank that solves the separator system: the last (the
        //- master writes the output, which the other ranks would wait for)
        static label separatorRank()
        {
            return Pstream::nProcs() - 1;
        }

        //- Whether this rank is the separator rank
        static bool solvesSeparator()
        {
            return Pstream::myProcNo() == separatorRank();
        }

        //- part_ of the system's partition (or of one of its pattern)
        void partition(const beamSystem& system);

        //- solvedCells_, separator_ and separatorIndex_ of part_
        void setParts();

        //- localCells_, localIndex_ and the separator marks of the
        //- positions received (a new local_ if the cells changed)
        void setLocalCells(const label nCells);

        //- Send every block to the rank whose interior it touches; fill
        //- local_ and the separator marks (schurComplementExchange.C)
        void exchange(const beamSystem& system);

        //- The blocks of local_ of several parts (sums_) and of none
        void addParts(UList<beamSystem::block>& B) const;

        //- Separator rank: the separator system of the gathered parts of
        //- the Schur complement (rank by rank: its separator cells, the
        //- positions in them and the values)
        void assembleInterface
        (
            const List<labelList>& cells,
            const List<List<labelPair>>& schurPositions,
            const List<scalarList>& schurValues,
            const label epoch
        );

        //- The gathered blockLU for a system with a singular pivot block
        bool fallBack(beamSystem& system);

        //- The right-hand side -R of the interior cells into x_
        //- (elimination order; zero at separator cells), forward-
        //- substituted: its separator part reduced
        void reduce(const UList<vector>& Rn, const UList<vector>& Rm);

        //- The residuals (Rn, Rm of each) of the separator cells whose
        //- rows this rank assembles, in separator order: all a rank needs
        //- of the right-hand side are the rows it assembles
        List<vector> ownSeparatorRows
        (
            const UList<vector>& Rn,
            const UList<vector>& Rm
        ) const;

        //- Separator rank: the separator solution (into xS_) for the
        //- separator's residuals (each rank's ownSeparatorRows, this
        //- rank's from Rn, Rm) and the reduced right-hand sides g of the
        //- ranks, and into them (in place, 6 per separator cell of each
        //- rank)
        void solveInterface
        (
            List<scalarList>& g,
            const UList<List<vector>>& rows,
            const UList<vector>& Rn,
            const UList<vector>& Rm
        );

        //- Back substitution of x_ (its separator part solved), and the
        //- corrections of all cells on every rank
        void finish(List<vector>& dw, List<vector>& dpsi);


public:

    //- Runtime type information
    TypeName("schurComplement");


    // Constructors

        //- Construct from dictionary
        explicit schurComplement(const dictionary& dict);


    //- Destructor: the time split with the debug switch
    virtual ~schurComplement();


    // Member Functions

        //- Factorise the interiors and the separator system; the same
        //- result on every rank
        virtual bool factorise(beamSystem& system);

        //- Solve with Rn, Rm (each rank's rows: those it assembles); dw,
        //- dpsi of all cells on every rank
        virtual void solveAgain
        (
            const UList<vector>& Rn,
            const UList<vector>& Rm,
            List<vector>& dw,
            List<vector>& dpsi
        );

        //- The same on every rank
        virtual label determinantSign() const
        {
            return sign_;
        }

        virtual bool distributed() const
        {
            return true;
        }

        //- Each rank's rows only (not after a fall back to the gathered
        //- blockLU, until a factorisation without it)
        virtual bool ownRowsOnly() const
        {
            return !fellBack_;
        }

        //- Wall-clock seconds in communication so far
        virtual scalar communicationTime() const
        {
            return commTime_;
        }

        //- Number of separator cells of this rank's system at the last
        //- factorisation
        label nInterface() const
        {
            return local_.valid() ? local_->nCells() - interior_.nPivots() : 0;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace beamLinearSolvers
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
