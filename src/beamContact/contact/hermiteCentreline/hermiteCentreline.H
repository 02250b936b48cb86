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
    Foam::hermiteCentreline

Description
    C1 cubic Hermite curve through the current centre positions of a beam,
    for contact detection and contact kinematics only (paper Sect. 4.2,
    method.md section 4); never used in the beam balance.

    Nodes j = 0 .. N+1: the start end node, the N cell centres and the end
    node, at the reference arc lengths s_j = 0, h/2, 3h/2, ..., L - h/2, L
    (h the cell length). The nodal tangents dr/ds are the current tangent
    directors, t_j = Lambda_j E1 = Lambda_j Lambda0_j^T r0' (method.md
    section 4; the rotation of the cell, or of the end face at the end
    nodes), not scaled by the stretch. Segment k (between nodes k and k+1)
    so depends on two nodes only, the positions and the rotations of two
    cells (central-difference tangents would make it four):

        r(s) = sum_i N_i(s) p_i + T_i(s) t_i,   r' = sum_i N_i' p_i + T_i' t_i

    with N the Hermite position weights (they sum to 1) and T = D h10, D h11
    the tangent weights (D the segment's length in s). A variation of node
    i moves the point by N_i dp_i + T_i (dpsi_i x t_i): a force F at the
    point is carried by the node forces N_i F and couples T_i t_i x F,
    which keep its resultant and its moment r(s) x F, and move smoothly
    with s. The cell parameter of the paper is xi = (s - s_C)/(h/2) in
    [-1, 1] of the cell containing s.

SourceFiles
    hermiteCentreline.C

\*---------------------------------------------------------------------------*/

#ifndef hermiteCentreline_H
#define hermiteCentreline_H

#include "vectorField.H"
#include "scalarField.H"
#include "FixedList.H"
#include "boundBox.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class beam;

/*---------------------------------------------------------------------------*\
                      Class hermiteCentreline Declaration
\*---------------------------------------------------------------------------*/

class hermiteCentreline
{
public:

    //- Most nodes a point depends on
    static const label maxNodes = 2;

    //- A point of the curve with the weights of the nodes it depends on
    struct point
    {
        //- Position and derivatives with respect to s
        vector r, dr, ddr;

        //- First node and number of nodes (<= 2) of the weights
        label first, size;

        //- Position and tangent weights of the nodes first ..
        //- first+size-1 and their derivatives with respect to s
        FixedList<scalar, maxNodes> N, dN, T, dT;

        //- Tangents t of those nodes
        FixedList<vector, maxNodes> t;
    };


private:

    // Private Data

        //- Cell length and number of cells
        scalar h_;
        label nCells_;

        //- Node parameters s_j (nCells + 2)
        scalarField s_;

        //- Current node positions and tangents
        vectorField p_;
        vectorField m_;


    // Private Member Functions

        //- Segment, its parameter length and the Hermite basis (h00, h10,
        //- h01, h11) at a point with its first and second s-derivatives
        struct basis
        {
            label k;
            scalar D;
            FixedList<scalar, 4> h, d, e;
        };

        void basisAt(const scalar s, basis& b) const;

        //- Position and derivatives from the basis
        void position(const basis& b, point& pt) const;


public:

    // Constructors

        //- Construct for a beam (reference parameters), positions from its
        //- current state
        explicit hermiteCentreline(const beam& b);


    // Member Functions

        //- Node positions and tangents from the current state of the beam
        void update(const beam& b);

        //- Reference length L
        scalar length() const
        {
            return h_*nCells_;
        }

        scalar cellLength() const
        {
            return h_;
        }

        label nSegments() const
        {
            return nCells_ + 1;
        }

        //- Segment (0 .. nCells) containing s, s_k <= s < s_(k+1)
        label segment(const scalar s) const;

        //- Middle of segment k
        scalar segmentMidpoint(const label k) const
        {
            return 0.5*(s_[k] + s_[k + 1]);
        }

        //- Cell containing s and its parameter xi in [-1, 1]
        label cell(const scalar s, scalar& xi) const;

        //- Position, derivatives and node weights at s (in [0, L])
        void evaluate(const scalar s, point& pt) const;

        //- Position and derivatives only (the weights are left as they
        //- are), for the iterations of a closest-point search
        void geometry(const scalar s, point& pt) const;

        //- Bounding box of segment k (the hull of its Bezier points)
        boundBox segmentBox(const label k) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
