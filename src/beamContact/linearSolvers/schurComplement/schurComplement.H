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
    Distributed direct solver of a parallel run by substructuring: each
    rank factorises the cells it owns, the master solves the system of the
    interface cells only.

    - The blocks of a rank's rows are sent to it (one exchange per
      factorisation; blocks of the same position from two ranks are added).
    - Interface cells: those with a block coupling them to a cell of
      another rank (in their row or their column). The others, interior,
      couple only to cells of their own rank.
    - Each rank eliminates its interior cells (blockLU's partial
      factorisation: AMD order of the interior, interface cells last), which
      leaves its Schur complement S_p = A_GG - A_GI A_II^-1 A_IG. The master
      receives every S_p and the blocks between interface cells of
      different ranks, and factorises the interface system with blockLU.
    - A solve: forward substitution on each rank's interior, the reduced
      right-hand sides to the master, its interface solution back to the
      ranks, back substitution of the interior, and the corrections of all
      cells to every rank (one MPI_Allgatherv: the state is replicated).
      The factorisation sends the reduced right-hand side of the system's
      own residuals along with the Schur complement, and gets the interface
      solution back with the result: a solve() takes four message rounds
      (the exchange's two, the master's, the allgather).
    - The sign of the determinant: the product of the interior pivot
      blocks' signs of all ranks and of the interface system's.
    - A singular interior pivot block on any rank: the system (and any
      later one with a singular pivot block) is solved by the gathered
      blockLU instead, with a warning the first time.

    With few cross-rank contacts the interface is small and the
    factorisation is shared by the ranks; when every cell is an interface
    cell it is the gathered solve with extra messages. In a serial run
    every cell is interior: it is blockLU.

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
    its CPU seconds in the interior factorisation and substitutions and in
    the interface system (master), and its wall-clock seconds in
    communication.

SourceFiles
    schurComplement.C
    schurComplementExchange.C
    schurComplementSolve.C

\*---------------------------------------------------------------------------*/

#ifndef beamLinearSolvers_schurComplement_H
#define beamLinearSolvers_schurComplement_H

#include "beamLinearSolver.H"
#include "blockLU.H"
#include "clockTime.H"
#include "cpuTimeCxx.H"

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

        //- First global cell of each rank (and the number of cells last)
        labelList offsets_;

        //- The blocks of this rank's rows and columns, in local cells
        autoPtr<beamSystem> local_;

        //- Epoch of the rank's system at the last factorisation
        label epoch_;

        //- The partial factorisation of local_
        blockLU interior_;

        //- Is a local cell an interface cell?
        boolList isInterface_;

        //- The blocks of this rank's interface rows in columns of other
        //- ranks (global cells) and their values, 4 tensors each
        DynamicList<labelPair> crossPositions_;
        DynamicList<tensor> crossValues_;

        //- Master: the interface cells of each rank (global cells, in the
        //- rank's elimination order), the interface system and its solver
        List<labelList> interfaceCells_;
        autoPtr<beamSystem> interface_;
        autoPtr<blockLU> interfaceSolver_;

        //- Solution work array of the local cells, in elimination order
        scalarList x_;

        //- Does x_ hold the interface solution for the residuals of the
        //- last factorised system (Rn_, Rm_; the factorisation solves for
        //- them, sparing a solve() two messages)?
        bool pending_;
        List<vector> Rn_;
        List<vector> Rm_;

        //- The gathered blockLU for systems with a singular interior pivot
        //- block (made on demand), and was the last system solved by it?
        autoPtr<beamLinearSolver> fallback_;
        bool fellBack_;

        //- Sign of the determinant of the last factorisation
        label sign_;

        //- Wall-clock seconds in communication, CPU seconds in the
        //- interior factorisation and substitutions, in the interface
        //- system
        scalar commTime_;
        scalar interiorTime_;
        scalar interfaceTime_;


    // Private Classes

        //- Wall-clock and CPU seconds of consecutive phases: communication
        //- is timed by the wall clock, computation by the CPU time (on a
        //- machine shared by more processes than cores the wall clock of a
        //- computation counts the time others ran)
        class phaseTimer
        {
            clockTime wall_;
            cpuTimeCxx cpu_;

        public:

            //- Wall-clock seconds of the phase that ends
            scalar wall()
            {
                cpu_.cpuTimeIncrement();
                return wall_.timeIncrement();
            }

            //- CPU seconds of the phase that ends
            scalar cpu()
            {
                wall_.timeIncrement();
                return cpu_.cpuTimeIncrement();
            }
        };


    // Private Member Functions

        //- The rank owning a global cell
        label owner(const label cell) const;

        //- Set offsets_ (once): the owned cells of every rank
        void setOffsets(const label nCells);

        //- Send every block to the rank of its row, the column references
        //- to the rank of the column; fill local_, the interface marks and
        //- the cross-rank blocks
        void exchange(const beamSystem& system);

        //- Master: the interface system of the gathered Schur complements
        //- and cross-rank blocks (rank by rank: interface cells, Schur
        //- positions in them, Schur values, cross positions, cross values)
        void assembleInterface
        (
            const List<labelList>& cells,
            const List<List<labelPair>>& schurPositions,
            const List<scalarList>& schurValues,
            const List<List<labelPair>>& crossPositions,
            const List<List<tensor>>& crossValues,
            const label epoch
        );

        //- The gathered blockLU for a system with a singular pivot block
        bool fallBack(beamSystem& system);

        //- The right-hand side -R of the local cells into x_ (elimination
        //- order), forward-substituted: its interface part reduced
        void reduce(const UList<vector>& Rn, const UList<vector>& Rm);

        //- Master: the interface solution for the reduced right-hand
        //- sides of the ranks (in place, 6 per interface cell)
        void solveInterface(List<scalarList>& g);

        //- Back substitution of x_ (its interface part solved), and the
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

        //- Factorise the interiors and the interface system; the same
        //- result on every rank
        virtual bool factorise(beamSystem& system);

        //- Solve with the (replicated) Rn, Rm; dw, dpsi of all cells on
        //- every rank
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

        //- Wall-clock seconds in communication so far
        virtual scalar communicationTime() const
        {
            return commTime_;
        }

        //- Number of interface cells of this rank at the last factorisation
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
