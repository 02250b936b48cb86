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
    Foam::beamSystem

Description
    The fully coupled Newton system of all beams: per cell a residual
    (force balance Rn, moment balance Rm) and a block-sparse Jacobian of
    6x6 blocks coupling the unknowns (dw, dpsi) of two cells.

    Beams add face blocks between neighbouring cells; contact models add
    blocks between cells of different beams through the same interface
    (addResidual, block). Every change of the block pattern (a block
    inserted, or blocks removed by compact()) increments patternVersion(): a
    linear solver keeps its symbolic factorisation while the version is the
    one it analysed, whatever the number of blocks. Contact blocks move
    with sliding contacts; compact() drops the blocks that the last
    assembly did not touch, so that the pattern follows the contacts
    instead of growing with every cell a contact has ever visited.

    In a parallel run every rank holds the rows it assembles; the rows
    are either summed over the ranks (every rank then holds all) or stay
    with their ranks, where a linear solver reads only its own rows
    (rowsStay), and then only the norms are reduced. The norms are those
    of exactSquareSum: the same bits whether the rows are summed, stay
    with their ranks, or the run is serial.

SourceFiles
    beamSystem.C
    beamSystemResiduals.C

\*---------------------------------------------------------------------------*/

#ifndef beamSystem_H
#define beamSystem_H

#include "tensor.H"
#include "boolList.H"
#include "Pstream.H"
#include "FixedList.H"
#include "DynamicList.H"
#include "labelPair.H"
#include "exactSquareSum.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class beamSystem Declaration
\*---------------------------------------------------------------------------*/

class beamSystem
{
public:

    //- A 6x6 block: derivatives of (Rn, Rm) of the row cell with respect
    //- to (dw, dpsi) of the column cell
    struct block
    {
        tensor nw, npsi, mw, mpsi;
    };


private:

    // Private Data

        //- Number of cells
        label nCells_;

        //- Residuals per cell
        List<vector> Rn_;
        List<vector> Rm_;

        //- Block positions (row cell, column cell) and values
        DynamicList<labelPair> positions_;
        DynamicList<block> blocks_;

        //- Per row cell the (column cell, block index) of its blocks: a
        //- row has a few (its neighbours and contacts), searched linearly
        List<DynamicList<labelPair>> rowBlocks_;

        //- Was the block touched since the last reset?
        DynamicList<bool> used_;

        //- A parallel run: this rank's part of the residuals as sent (kept
        //- until the sends are complete) and another rank's as received
        List<scalar> sent_;
        List<scalar> received_;

        //- A parallel run: the rank that assembles the row of each cell,
        //- and the separator cells of the distributed solve (rowPartition;
        //- empty: not set)
        labelList rowRanks_;
        boolList separator_;

        //- In a parallel run with a partition: do the rows stay with the
        //- ranks that assemble them (sumResiduals reduces the norms only)?
        bool rowsStay_;

        //- Did they stay at the last sumResiduals (every other rank's rows
        //- zero here)?
        bool rowsStayed_;

        //- The norms of the residuals (residual, force, moment), and are
        //- they those of the residuals now?
        mutable FixedList<scalar, 3> norms_;
        mutable bool normsValid_;

        //- Version of the partition (unique across systems, like the
        //- pattern's; 0: none)
        label partitionVersion_;

        //- Pattern version: a new one from versions_ at every change
        label patternVersion_;

        //- Epoch: a new one from versions_ at every compact()
        label epoch_;

        //- Last version given to any system (versions are unique across
        //- systems, so a solver used with two systems cannot mix them up)
        static label versions_;


    // Private Member Functions

        //- Add a rank's part of the residuals, and take the largest of
        //- its maxima (sumResiduals)
        void addPart(const UList<scalar>& part, UList<scalar>& maxima);

        //- The residuals summed over the ranks: a rank's part (the rows
        //- [offset, offset + nOwned) and the other non-zero rows) to every
        //- other rank, the parts added in rank order
        void exchangeRows
        (
            const label offset,
            const label nOwned,
            UList<scalar>& maxima
        );

        //- The largest component magnitude (infinite if one is not finite)
        static scalar largestComponent(const UList<vector>& R);

        //- The fixed-point sum of |2^-e x|^2, 2^e the scale of largest
        static exactSquareSum squareSum
        (
            const UList<vector>& R,
            const scalar largest
        );

        //- The norms from the largest components and the sums of Rn, Rm
        void setNorms
        (
            const scalar largestN,
            const scalar largestM,
            const exactSquareSum& sumN,
            const exactSquareSum& sumM
        ) const;

        //- The norms and maxima over the ranks, the rows left as they are
        void reduceNorms(UList<scalar>& maxima);

        //- The norms of the rows held here
        void computeNorms() const;

        //- Norm i of norms_, computed from the rows if not set
        scalar norm(const label i) const;


public:

    // Constructors

        //- Construct for the number of cells
        explicit beamSystem(const label nCells);


    // Member Functions

        //- Zero residuals and block values (keeps the pattern)
        void reset();

        //- Zero the residuals only (the blocks keep the last tangent)
        void resetResiduals();

        //- Make it a new system of nCells cells (no blocks, no partition,
        //- a new pattern and epoch), keeping its storage
        void clear(const label nCells);

        //- Remove the blocks not touched since the last reset
        void compact();

        label nCells() const
        {
            return nCells_;
        }

        //- Set the partition of the rows (the same on every rank)
        void setPartition
        (
            const labelUList& rowRanks,
            const UList<bool>& separator
        )
        {
            rowRanks_ = rowRanks;
            separator_ = separator;
            partitionVersion_ = ++versions_;
        }

        label partitionVersion() const
        {
            return partitionVersion_;
        }

        //- The rank that assembles each cell's row (empty if not set)
        const labelList& rowRanks() const
        {
            return rowRanks_;
        }

        //- Does this rank add the row of cell c (every row: no partition)?
        bool ownsRow(const label c) const
        {
            return rowRanks_.empty() || rowRanks_[c] == Pstream::myProcNo();
        }

        //- Is a cell a separator cell of the distributed solve?
        const boolList& separator() const
        {
            return separator_;
        }

        //- Add to the residual of a cell
        void addResidual(const label cell, const vector& n, const vector& m)
        {
            Rn_[cell] += n;
            Rm_[cell] += m;
            normsValid_ = false;
        }

        //- The block (row, col), inserted as zero if new
        block& operator()(const label row, const label col);

        const List<vector>& Rn() const
        {
            return Rn_;
        }

        const List<vector>& Rm() const
        {
            return Rm_;
        }

        const UList<labelPair>& positions() const
        {
            return positions_;
        }

        const UList<block>& blocks() const
        {
            return blocks_;
        }

        //- The blocks, to change in place: an unused block stays unused
        //- (compact() drops it), unlike one reached by operator()
        UList<block>& blocks()
        {
            return blocks_;
        }

        //- Let the rows stay with the ranks that assemble them (a linear
        //- solver that reads only its own rows; with a partition only)
        void rowsStay(const bool stay)
        {
            rowsStay_ = stay;
        }

        //- In a parallel run, after the last addResidual: each of maxima
        //- becomes its largest over the ranks, and the residuals their
        //- sums over the ranks, the same on every rank (added in rank
        //- order; a rank's part: the rows of its cells [offset, offset +
        //- nOwned) and those of other ranks' cells that it added to, sent
        //- in one message to every other rank), or, where the rows stay
        //- (rowsStay and a partition), only the norms are reduced
        void sumResiduals
        (
            const label offset,
            const label nOwned,
            UList<scalar>& maxima
        );

        //- The residuals summed over the ranks where they stayed with their
        //- ranks at the last sumResiduals (a solver that needs them all)
        void shareRows();

        //- Euclidean norm of the residual (exactSquareSum)
        scalar residualNorm() const
        {
            return norm(0);
        }

        //- Euclidean norms of the force (N) and of the moment (N m)
        //- equations
        scalar forceResidualNorm() const
        {
            return norm(1);
        }

        scalar momentResidualNorm() const
        {
            return norm(2);
        }

        //- Version of the block pattern: a new value at every insertion or
        //- removal of blocks, never one of an earlier pattern or of
        //- another system
        label patternVersion() const
        {
            return patternVersion_;
        }

        //- Epoch of the pattern: a new value at construction and at every
        //- compact() (the start of every load step), unique across systems.
        //- Within an epoch the pattern only grows
        label epoch() const
        {
            return epoch_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
