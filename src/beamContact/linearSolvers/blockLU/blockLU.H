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
    Foam::beamLinearSolvers::blockLU

Description
    Sparse direct LU factorisation in 6x6 blocks, one block row per cell.

    The cells are ordered by approximate minimum degree (SuiteSparse AMD)
    on the symmetrised block graph (no fill for chains of cells; for beams
    coupled by contacts far less fill than a Cuthill-McKee band); the
    fill-in pattern of the factors (from the elimination tree) is kept
    while the blocks of the system fit in it within a load step
    (prepare()). The numeric factorisation is row-oriented block Gaussian
    elimination with partial pivoting inside each 6x6 diagonal block (no
    pivoting between cells), so it suits the beam tangent, whose diagonal
    blocks carry the cell's own stiffness. Should a pivot block be
    singular, the system is solved by sparseLU (Eigen's SparseLU, pivoting
    across cells) instead, with a warning the first time; solve() returns
    false only if that fails too.

    Partial factorisation (setInterface(), for schurComplement): the cells
    marked interface are ordered last (ascending), the others (interior)
    by constrained AMD (SuiteSparse CAMD) on the whole graph with the
    interface as its last set, and only the interior rows are eliminated:
    the trailing rows then hold the Schur complement
    S = A_GG - A_GI A_II^-1 A_IG in the fill pattern (schurBlocks()), and
    forwardSubstitute() / backSubstitute() reduce a right-hand side to the
    interface and recover the interior from the interface solution. There
    is no fallback in this mode: factorise() returns false at a singular
    interior pivot block.

Usage
    In the newton dictionary of system/fvSolution:
    \verbatim
    linearSolver    blockLU;
    \endverbatim

SourceFiles
    blockLU.C
    blockLUAnalysis.C
    denseBlocks.C

\*---------------------------------------------------------------------------*/

#ifndef beamLinearSolvers_blockLU_H
#define beamLinearSolvers_blockLU_H

#include "beamLinearSolver.H"
#include "scalarList.H"
#include "boolList.H"
#include "DynamicList.H"
#include "denseBlocks.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace beamLinearSolvers
{

/*---------------------------------------------------------------------------*\
                          Class blockLU Declaration
\*---------------------------------------------------------------------------*/

class blockLU
:
    public beamLinearSolver
{
    // Private Data

        //- Pattern version of the system the factor pattern is for
        label analysedVersion_;

        //- Epoch of the system when the pattern was last analysed, and
        //- was it analysed for exactly the version it is used for?
        label analysedEpoch_;
        bool exact_;

        //- Cell of each position in the elimination order, and the
        //- position of each cell
        labelList order_;
        labelList rank_;

        //- Factor pattern by block row (in elimination order): columns of
        //- row i are cols_[rowStart_[i] .. rowStart_[i+1]-1], ascending
        labelList rowStart_;
        labelList cols_;

        //- Slot of the diagonal block of each row
        labelList diag_;

        //- Partial factorisation: is a cell an interface cell (empty: a
        //- full factorisation), and must the next factorise() analyse
        //- (the marks changed)?
        boolList interface_;
        bool reorder_;

        //- Number of rows eliminated (pivot rows): all in a full
        //- factorisation, the interior ones in a partial one
        label nPivots_;

        //- End of the lower blocks of each row whose columns are pivot
        //- rows (the diagonal slot for a pivot row)
        labelList pivotEnd_;

        //- Slot of each block of the beamSystem (each its own), and the
        //- blocks of each factor row: blocksOfRow_[rowBlockStart_[i] ..
        //- rowBlockStart_[i+1]-1]
        labelList slotOfBlock_;
        labelList rowBlockStart_;
        labelList blocksOfRow_;

        //- Factor values, 36 per slot (row-major 6x6); a DynamicList, so
        //- that a re-analysis (contact blocks that moved) keeps its memory
        DynamicList<scalar> values_;

        //- Inverses of the pivot blocks, 36 per row
        scalarList pivotInverse_;

        //- Sign of the determinant of the factorised matrix: the product
        //- of its pivot blocks' (from their inversion)
        label sign_;

        //- Slot of a column in the current row (work array)
        labelList slotOfColumn_;

        //- Solution work array, 6 per row
        scalarList x_;

        //- Solver for systems with a singular pivot block (made on demand)
        autoPtr<beamLinearSolver> fallback_;

        //- Was the last system solved by the fallback?
        bool fellBack_;

        //- Did the last factorisation by blocks succeed (the pivot blocks
        //- are those of the last factorised matrix)?
        bool factorised_;

        //- Number of analyses so far
        label analyses_;

        //- The 6x6 products of a row elimination, for this processor
        const denseBlocks::rowUpdate rowUpdate_;


    // Private Member Functions

        //- Ordering and fill-in pattern of the factors
        void analyse(const beamSystem& system);

        //- Map the blocks of the system into the factor pattern; false if
        //- a block has no slot there
        bool mapBlocks(const beamSystem& system);

        //- Analyse unless the factor pattern can be kept: while the
        //- version is the one it is for, or, within an epoch (a load
        //- step), while every new block has a slot in it (the filled
        //- pattern of the ordering holds the fill of any pattern inside
        //- it). At a new epoch a pattern kept for another version is
        //- analysed afresh, so the factorisation of a step depends only on
        //- the system of the step (a restart reproduces it)
        void prepare(const beamSystem& system);

        //- Factorise the system in the factor pattern, row by row: each
        //- row is filled with its blocks of the system (zero elsewhere)
        //- just before it is eliminated, while it is in the cache; false
        //- if a pivot block is singular.
        //- Its 6x6 products, most of the time of a contact run, are
        //- rowUpdate_; the rest is compiled twice, for x86-64 and for
        //- x86-64-v3 (AVX2, FMA; taken where the processor has them), as is
        //- substitute()
        //- The values of block b of the system are *values[b] (values
        //- null: the system's own blocks)
        __attribute__((target_clones("arch=x86-64-v3", "default")))
        bool factoriseBlocks
        (
            const beamSystem& system,
            const beamSystem::block* const* values
        );

        //- Forward substitution of x with the unit lower factor of the
        //- pivot columns, and back substitution of the pivot rows
        __attribute__((target_clones("arch=x86-64-v3", "default")))
        void forward(UList<scalar>& x) const;

        __attribute__((target_clones("arch=x86-64-v3", "default")))
        void back(UList<scalar>& x) const;

        //- Forward and back substitution of x_ with the factors
        void substitute();


public:

    //- Runtime type information
    TypeName("blockLU");


    // Constructors

        //- Construct from dictionary
        explicit blockLU(const dictionary& dict);


    //- Destructor
    virtual ~blockLU() = default;


    // Member Functions

        virtual bool factorise(beamSystem& system);

        virtual void solveAgain
        (
            const UList<vector>& Rn,
            const UList<vector>& Rm,
            List<vector>& dw,
            List<vector>& dpsi
        );

        //- Sign of the determinant of the last factorised matrix: the
        //- product of the signs of the determinants of its pivot blocks
        //- (the unit lower factor has determinant 1 and the elimination
        //- order permutes rows and columns alike), or the fallback's
        virtual label determinantSign() const;

        //- Number of symbolic analyses so far
        label analyses() const
        {
            return analyses_;
        }


    // Partial factorisation

        //- Factorise only the cells not marked (interior), the marked ones
        //- (interface) last; an empty list: the full factorisation. A
        //- change of the marks makes the next factorise() analyse
        void setInterface(const boolList& isInterface);

        //- Factorise the pattern of the system with the values of its
        //- block b at *values[b] (blocks held elsewhere: no copy into the
        //- system); no fallback: false at a singular pivot block
        bool factorise
        (
            const beamSystem& system,
            const UList<const beamSystem::block*>& values
        );

        //- Cell of each position in the elimination order
        const labelList& order() const
        {
            return order_;
        }

        //- Number of eliminated (interior) rows: the interface cells are
        //- order()[nPivots() ..]
        label nPivots() const
        {
            return nPivots_;
        }

        //- The Schur complement of the last partial factorisation: its
        //- blocks that are not zero (row, column) in positions of the
        //- interface
        //- (order()[nPivots() + row] is the cell) and their values, 36 per
        //- block (row-major 6x6, rows and columns dw then dpsi)
        void schurBlocks
        (
            DynamicList<labelPair>& positions,
            DynamicList<scalar>& values
        ) const;

        //- Forward substitution of x (6 per position of the elimination
        //- order) with the unit lower factor of the pivot columns: the
        //- interior part of x becomes L_II^-1 x_I, the interface part the
        //- reduced right-hand side x_G - A_GI A_II^-1 x_I
        void forwardSubstitute(UList<scalar>& x) const;

        //- Back substitution of the interior rows of x, whose interface
        //- part holds the interface solution
        void backSubstitute(UList<scalar>& x) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace beamLinearSolvers
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
