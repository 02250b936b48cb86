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
    The rows a rank assembles: those of its beams, or those of a partition
    of the cells.

\*---------------------------------------------------------------------------*/

#include "beamCollection.H"
#include "Pstream.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::beamCollection::setRowsOfBeams()
{
    rowsOfBeams_ = true;
    rowsVersion_ = 0;
    ownRows_.setSize(nCells_);
    forAll(*this, bi)
    {
        const beam& b = operator[](bi);
        SubList<bool>(ownRows_, b.nCells(), b.start()) = local_[bi];
    }
    assembles_ = local_;
    assemblesAll_ = local_;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::beamCollection::setRowRanks
(
    const labelUList& rank,
    const label version
)
{
    if (rank.empty())
    {
        if (!rowsOfBeams_)
        {
            setRowsOfBeams();
        }
        return;
    }
    if (!rowsOfBeams_ && version == rowsVersion_)
    {
        return;
    }
    rowsOfBeams_ = false;
    rowsVersion_ = version;
    const label me = Pstream::myProcNo();
    forAll(*this, bi)
    {
        const beam& b = operator[](bi);
        bool any = false;
        bool all = true;
        for (label c = b.start(); c < b.start() + b.nCells(); ++c)
        {
            ownRows_[c] = rank[c] == me;
            any = any || ownRows_[c];
            all = all && ownRows_[c];
        }
        assembles_[bi] = any;
        assemblesAll_[bi] = all;
    }
}


// ************************************************************************* //
