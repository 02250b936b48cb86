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
    Foam::multiplierStencil

Description
    What the nested multiplier update needs of a set of contacts for its
    products with dg/dlambda and its second tangent, built once per
    update: per contact j, the cells its force acts on with the force
    and moment of a unit multiplier, and the cells of its nodes with the
    gradient of its gap with respect to their corrections (dw, dpsi).
    Built by the kinds (constraintSet::stencils).

SourceFiles
    multiplierStencil.C

\*---------------------------------------------------------------------------*/

#ifndef multiplierStencil_H
#define multiplierStencil_H

#include "vectorList.H"
#include "scalarField.H"
#include "DynamicList.H"
#include "beamSystem.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class multiplierStencil Declaration
\*---------------------------------------------------------------------------*/

class multiplierStencil
{
    // Private Data

        //- Entries of contact j: force_[j] .. force_[j+1]-1 and gap_[j] ..
        //- gap_[j+1]-1 (both start with 0)
        DynamicList<label> force_, gap_;

        //- Forced cells, force and moment of a unit multiplier
        DynamicList<label> forceCell_;
        DynamicList<vector> Fn_, Mn_;

        //- Node cells and the gap gradient with respect to dw and dpsi
        DynamicList<label> gapCell_;
        DynamicList<vector> Gw_, Gpsi_;


public:

    // Constructors

        //- Construct empty
        multiplierStencil();


    // Member Functions

        //- Remove all contacts
        void clear();

        //- Contact being built: a force Fn with moment Mn on a cell
        void addForce(const label cell, const vector& Fn, const vector& Mn);

        //- Contact being built: dg = Gw . dw + Gpsi . dpsi of a cell
        void addGap(const label cell, const vector& Gw, const vector& Gpsi);

        //- End the entries of the contact being built
        void endContact();

        //- Number of contacts
        label size() const
        {
            return force_.size() - 1;
        }

        //- Add to the residual (Rn, Rm) the forces of multipliers v
        void forces
        (
            const scalarUList& v,
            List<vector>& Rn,
            List<vector>& Rm
        ) const;

        //- Subtract c_j B_j G_j (the forces of unit multipliers times the
        //- gap gradients) of each contact j from the blocks of a system
        //- in the rows it owns (beamSystem::ownsRow; a parallel run: this
        //- rank's): the tangent's penalty stiffness raised by c_j
        void addProducts
        (
            const scalarUList& c,
            beamSystem& system
        ) const;

        //- Linearised gap changes for the corrections (dw, dpsi)
        void gapChanges
        (
            const UList<vector>& dw,
            const UList<vector>& dpsi,
            scalarField& dg
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
