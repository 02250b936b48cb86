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

Function
    Foam::minimumDegree

Description
    Minimum-degree elimination order of a symmetric graph (blockLU's
    ordering), on the explicit elimination graph: eliminating a node joins
    its neighbours to a clique; the next node is the one of smallest
    degree, ties to the lower node. A chain of cells is eliminated from its
    ends without fill; crossing beams (contact blocks) are taken apart much
    like nested dissection instead of widening a band as Cuthill-McKee
    does.

SourceFiles
    minimumDegree.C

\*---------------------------------------------------------------------------*/

#ifndef minimumDegree_H
#define minimumDegree_H

#include "labelList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- The elimination order of the graph given by the sorted neighbour lists
//- of its nodes (symmetric, no self loops): order[i] is the node
//- eliminated i-th
labelList minimumDegree(const labelListList& adjacent);

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
