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
    (addResidual, block). The block pattern only grows, so a linear solver
    may keep its symbolic factorisation while patternChanged() is false.

SourceFiles
    beamSystem.C

\*---------------------------------------------------------------------------*/

#ifndef beamSystem_H
#define beamSystem_H

#include "tensor.H"
#include "FixedList.H"
#include "DynamicList.H"
#include "HashTable.H"
#include "labelPair.H"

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

        //- Position to block index
        HashTable<label, labelPair, labelPair::Hash<>> index_;

        //- Has the pattern grown since the last clearPatternChanged?
        bool patternChanged_;


public:

    // Constructors

        //- Construct for the number of cells
        explicit beamSystem(const label nCells);


    // Member Functions

        //- Zero residuals and block values (keeps the pattern)
        void reset();

        label nCells() const
        {
            return nCells_;
        }

        //- Add to the residual of a cell
        void addResidual(const label cell, const vector& n, const vector& m)
        {
            Rn_[cell] += n;
            Rm_[cell] += m;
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

        //- Euclidean norm of the residual
        scalar residualNorm() const;

        bool patternChanged() const
        {
            return patternChanged_;
        }

        void clearPatternChanged()
        {
            patternChanged_ = false;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
