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
    Foam::rowPartition

Description
    The partition of a parallel run's rows: the rank that assembles the row
    of each cell (its beam and contact terms, its inertia; the state is
    replicated, so any rank can), and the separator cells of the
    distributed solve (schurComplement) between the ranks' interiors.

    Recursive coordinate bisection of the cell centres, each cell weighed
    by 1 + the blocks of its row (the work of its row in the assembly and
    the factorisation; the pattern of the step before, gathered on the
    master; none at the first step): each cut takes the first k of the
    cells sorted along an axis, their weight within a tenth of the whole
    from the parts' share, where the weight it is off the share plus 12
    (four cells of a beam without contact) per block that crosses it is
    least, along the axis where that is least;
    the greedy vertex cover of the crossing blocks (the cell that more of
    them share first) is the separator, its cells assembled by the first
    rank of their side. A partition is kept while it holds: while no block
    of the pattern joins two parts with neither end in the separator (a
    contact new in the step makes its cells separator cells for the step,
    in the linear solver) and the parts' imbalance (the largest weight
    over the mean) has grown by no more than 0.05 since the bisection;
    that test is one sum over the ranks. On a woven net, whose every
    contact joins a beam of one direction to one of the other, a cut
    between two beams of one direction crosses only the beams of the
    other, one cell each. The same partition on every rank (made on the
    master, scattered).

SourceFiles
    rowPartition.C
    rowPartitionBisection.C

\*---------------------------------------------------------------------------*/

#ifndef rowPartition_H
#define rowPartition_H

#include "beamSystem.H"
#include "boolList.H"
#include "point.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class rowPartition Declaration
\*---------------------------------------------------------------------------*/

class rowPartition
{
    // Private Data

        //- Per cell: the rank that assembles its row
        labelList rank_;

        //- Per cell: is it a separator cell?
        boolList separator_;

        //- The parts' imbalance at the bisection (largest weight over the
        //- mean)
        scalar imbalance_ = 1;

        //- The bisections made
        label nBisections_ = 0;


    // Private Member Functions

        //- The largest of the weights over their mean
        static scalar imbalance(const UList<scalar>& weights);

        //- The parts' weights under rank_ (1 per cell and per block off
        //- the diagonal of its row, in the ranks' systems), and the blocks
        //- that join two parts with neither end a separator cell: one sum
        //- over the ranks
        List<scalar> weights(const beamSystem& system, scalar& crossing)
            const;

        //- Does the partition hold for the system's pattern (the same
        //- answer on every rank)?
        bool holds(const beamSystem& system) const;


public:

    // Constructors

        //- Construct empty (no partition)
        rowPartition() = default;


    // Member Functions

        //- The bisection itself (no communication): the cells (rank's
        //- size) with their edges (a < b, each once) and centres (empty:
        //- the cell number is the coordinate) into nParts parts: the part
        //- (rank) of each cell and the separator cells
        static void bisect
        (
            const UList<point>& centres,
            const List<labelPair>& edges,
            const label nParts,
            labelList& rank,
            boolList& separator
        );

        //- Partition the cells of the system for the ranks of the run by
        //- their centres (empty: the cell number is the coordinate) and
        //- the system's pattern, unless the partition holds; in a serial
        //- run every cell is rank 0's. Is it a new partition?
        bool update(const beamSystem& system, const UList<point>& centres);

        const labelList& rank() const
        {
            return rank_;
        }

        const boolList& separator() const
        {
            return separator_;
        }

        //- The bisections made (in a parallel run)
        label nBisections() const
        {
            return nBisections_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
