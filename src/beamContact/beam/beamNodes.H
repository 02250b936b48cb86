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
    The nodes of a beam's chain (the start end node, the cell centres, the
    end node: the nodes of its Hermite centreline): beamEndNode, the state
    of an end node and its derivative with respect to the end cell, and
    beamNodeMap, a node and how it moves with the unknowns of its cell
    (beam::node(j), beam::addNodeLoad).

\*---------------------------------------------------------------------------*/

#ifndef beamNodes_H
#define beamNodes_H

#include "tensor.H"
#include "label.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- State of an end node and its derivative w.r.t. the end cell
struct beamEndNode
{
    vector r;
    tensor Lambda;

    //- d(dw_b)/d(dw_C), d(dw_b)/d(dpsi_C), d(dpsi_b)/d(dpsi_C)
    tensor Gww, Gwpsi, Gpsipsi;

    //- Predictor only: the change of the node from prescribed values
    //- still to be applied (zero otherwise)
    vector dwPrescribed, dpsiPrescribed;
};

//- Node j = 0 .. nCells + 1 of the beam's chain (the start end node,
//- the cell centres, the end node: the nodes of its Hermite
//- centreline) and how it moves with the unknowns of its cell
struct beamNodeMap
{
    //- Position and tangent director Lambda E1
    vector r, t;

    //- Cell of the node (global numbering) and its end (0 = start,
    //- 1 = end; -1 for a cell centre)
    label cell, end;

    //- d(dw_j)/d(dw_C), d(dw_j)/d(dpsi_C), d(dpsi_j)/d(dpsi_C): I, 0, I
    //- for a cell centre, Gww, Gwpsi, Gpsipsi for an end node
    tensor Pw, Ppsi, Qpsi;

    //- The moment arm r_j - r_C (zero for a cell centre)
    vector arm;

    //- Predictor only: the change of a prescribed end node still to
    //- be applied (zero otherwise)
    vector dwPrescribed, dpsiPrescribed;

    //- Is the node an end node?
    bool isEnd() const
    {
        return end >= 0;
    }

    //- The derivatives dw, dpsi with respect to the cell's unknowns
    //- of a quantity whose derivatives with respect to the node's
    //- position and rotation are Dw, Dpsi (the chain rule):
    //- dw = Dw Pw, dpsi = Dw Ppsi + Dpsi Qpsi
    template<class Type>
    void chain
    (
        const Type& Dw,
        const Type& Dpsi,
        Type& dw,
        Type& dpsi
    ) const
    {
        dw = (Dw & Pw);
        dpsi = (Dw & Ppsi) + (Dpsi & Qpsi);
    }

    //- The moment about the cell centre of a force F and couple C on
    //- the node: (r_j - r_C) x F + C
    vector moment(const vector& F, const vector& C) const
    {
        return (arm ^ F) + C;
    }
};

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
