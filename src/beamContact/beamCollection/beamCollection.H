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
    Foam::beamCollection

Description
    All beams of a case, read from constant/beamProperties, numbered in the
    order of the \c beams dictionary, with a global cell numbering (the
    cells of a beam are contiguous) and the points of the tube surfaces
    (a polygon of crossSectionPoints points per cross-section).

Usage
    constant/beamProperties:
    \table
        Property           | Description                    | Required | Default
        beams              | dictionary of beams (see beam) | yes      |
        crossSectionPoints | polygon points of a            | no       | 16
                           | cross-section (>= 3)           |          |
    \endtable

    Example:
    \verbatim
    beams
    {
        cantilever
        {
            nCells      20;
            centreline  { type straightLine; start (0 0 0);
                          direction (1 0 0); length 10; }
            crossSection { radius 0.1; }
            material    { E 1e7; nu 0.3; }
        }
    }
    \endverbatim

SourceFiles
    beamCollection.C
    beamCollectionRows.C
    beamCollectionDistribute.C

\*---------------------------------------------------------------------------*/

#ifndef beamCollection_H
#define beamCollection_H

#include "beam.H"
#include "PtrList.H"
#include "pointField.H"
#include "boolList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class polyMesh;

/*---------------------------------------------------------------------------*\
                        Class beamCollection Declaration
\*---------------------------------------------------------------------------*/

class beamCollection
:
    public PtrList<beam>
{
    // Private Data

        //- Points per cross-section polygon
        label nSides_;

        //- Total number of cells
        label nCells_;

        //- Per beam: is it on this rank? (all, in a serial run)
        boolList local_;

        //- Global (serial) number of the first cell of this rank
        label offset_;

        //- Number of cells of this rank
        label nLocalCells_;

        //- The rows this rank assembles: per cell, and per beam does it
        //- assemble any of the beam's rows, all of them?
        boolList ownRows_;
        boolList assembles_;
        boolList assemblesAll_;

        //- Are they the rows of this rank's beams (no partition)? The
        //- version of the partition they are of
        bool rowsOfBeams_;
        label rowsVersion_;


    // Private Member Functions

        //- The rows of this rank's beams
        void setRowsOfBeams();


public:

    // Constructors

        //- Construct from the beamProperties dictionary
        explicit beamCollection(const dictionary& dict);


    // Member Functions

        //- In a parallel run: the beams of this rank, from the cellZones of
        //- its processor mesh. FatalError if a beam is split across ranks,
        //- a rank has no beam, or the beams of the ranks are not
        //- contiguous runs in rank order (beamDecompose writes such a
        //- decomposition): the global cell numbering is the serial one
        void distribute(const polyMesh& mesh);

        //- The values of a cell field of this rank (its cells in the
        //- order of its mesh) for all cells in serial order, the others'
        //- from their ranks; the field itself in a serial run
        List<vector> allCells(const UList<vector>& field) const;

        //- Is beam bi on this rank? (always, in a serial run)
        bool local(const label bi) const
        {
            return local_[bi];
        }

        //- A parallel run: the rows this rank assembles, those of the cells
        //- whose rank is its own (rowPartition; empty: the rows of its
        //- beams). Each row is assembled on one rank, whole, in the serial
        //- order (beamCollectionRows.C). Kept while the version holds
        void setRowRanks(const labelUList& rank, const label version);

        //- Does this rank assemble the row of cell c?
        bool ownsRow(const label c) const
        {
            return ownRows_[c];
        }

        //- Per cell: does this rank assemble its row?
        const boolList& ownRows() const
        {
            return ownRows_;
        }

        //- Does this rank assemble any row of beam bi? All of them?
        bool assembles(const label bi) const
        {
            return assembles_[bi];
        }

        bool assemblesAll(const label bi) const
        {
            return assemblesAll_[bi];
        }

        //- Are the rows this rank assembles those of its beams?
        bool rowsOfBeams() const
        {
            return rowsOfBeams_;
        }

        //- Global (serial) number of the first cell of this rank
        label offset() const
        {
            return offset_;
        }

        //- Number of cells of this rank (its mesh's)
        label nLocalCells() const
        {
            return nLocalCells_;
        }

        label nCells() const
        {
            return nCells_;
        }

        label nSides() const
        {
            return nSides_;
        }

        //- The names of the beams, in order
        wordList names() const;

        //- Index of the first point of beam bi
        label pointStart(const label bi) const;

        //- Point k of cross-section j of beam bi
        label pointIndex(const label bi, const label j, const label k) const
        {
            return pointStart(bi) + j*nSides_ + (k % nSides_);
        }

        //- Tube surface points of the current state (in a parallel run of
        //- this rank's beams; zero at the others')
        tmp<pointField> points() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
