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
    Foam::lineContactIndex

Description
    The line contacts at each slave cell: per cell (global numbering) a
    chain of entries, each a master beam and a value (the index of the
    contact in its list). Inserting and finding cost a few array reads, no
    hashing or allocation once grown: beamToBeamContact::updateActiveSet
    uses it to tell a tracked line contact from a new one.

SourceFiles
    lineContactIndex.H

\*---------------------------------------------------------------------------*/

#ifndef lineContactIndex_H
#define lineContactIndex_H

#include "labelList.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class lineContactIndex Declaration
\*---------------------------------------------------------------------------*/

class lineContactIndex
{
    // Private Data

        //- Per cell its last entry (-1: none)
        labelList head_;

        //- Per entry: the entry before it at its cell, its master beam and
        //- its value
        DynamicList<label> next_;
        DynamicList<label> master_;
        DynamicList<label> value_;

        //- Cells with entries (cleared in their number)
        DynamicList<label> used_;


public:

    // Constructors

        //- Construct empty for nCells cells
        explicit lineContactIndex(const label nCells)
        :
            head_(nCells, -1)
        {}


    // Member Functions

        //- Remove all entries
        void clear()
        {
            for (const label c : used_)
            {
                head_[c] = -1;
            }
            used_.clear();
            next_.clear();
            master_.clear();
            value_.clear();
        }

        //- Add an entry at a cell
        void insert(const label cell, const label master, const label value)
        {
            if (head_[cell] < 0)
            {
                used_.append(cell);
            }
            next_.append(head_[cell]);
            master_.append(master);
            value_.append(value);
            head_[cell] = next_.size() - 1;
        }

        //- Does pred hold for the value of an entry of master at cell?
        template<class Predicate>
        bool any
        (
            const label cell,
            const label master,
            const Predicate& pred
        ) const
        {
            for (label e = head_[cell]; e >= 0; e = next_[e])
            {
                if (master_[e] == master && pred(value_[e]))
                {
                    return true;
                }
            }
            return false;
        }

        //- Is there an entry of master at cell?
        bool found(const label cell, const label master) const
        {
            return any(cell, master, [](const label) { return true; });
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
