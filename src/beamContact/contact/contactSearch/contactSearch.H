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
    Foam::contactSearch

Description
    Broad phase of the contact search: the pairs of overlapping boxes
    (bounding boxes of Hermite segments grown by the radius and half the
    search distance) of different groups (beams), by a uniform grid.

    The grid spacing is the mean largest extent of the boxes, so that a
    box of typical size covers at most two grid cells per direction. Each
    box is listed in every grid cell it covers; the (grid cell, box)
    entries are sorted, and within a grid cell every two boxes are tested.
    A pair is reported only by the grid cell holding the lower corner of
    the two boxes' intersection, hence exactly once. For boxes of similar
    size the cost is O(n log n) for the sort and O(n) otherwise, against
    O(n^2) for a test of all pairs.

    Split into parts (the ranks of a parallel run): part k of n takes the
    grid cells of a slab of the first grid coordinate, from the k-th n-th
    of the entries ordered by that coordinate to the (k+1)-th (whole
    slabs: entries of one coordinate value all go to one part, so the
    shares are uneven where many share one, and boxes all within one slab,
    e.g. a net in a plane x = const, leave the other parts without work),
    so that the parts' pairs, in the order of the parts, are those of the
    whole search in its order.

SourceFiles
    contactSearch.C

\*---------------------------------------------------------------------------*/

#ifndef contactSearch_H
#define contactSearch_H

#include "boundBox.H"
#include "labelPair.H"
#include "DynamicList.H"
#include "labelList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class contactSearch Declaration
\*---------------------------------------------------------------------------*/

class contactSearch
{
public:

    // Static Member Functions

        //- Pairs (i, j) with i < j of overlapping boxes (closed intervals in
        //- all three directions) whose group labels differ; each pair
        //- once, in the order of their grid cells; of the grid cells of
        //- part part of nParts only
        static void overlappingPairs
        (
            const UList<boundBox>& boxes,
            const labelUList& group,
            DynamicList<labelPair>& pairs,
            const label part = 0,
            const label nParts = 1
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
