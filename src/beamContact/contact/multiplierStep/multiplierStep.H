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
    Foam::multiplierStep

Description
    The linear solve of the nested multiplier update
    (beamContactModel::updateMultipliersNested). S is dense (every
    contact feels every other through the beams), but its products are
    cheap: one substitution with the factorised tangent of the last Newton
    iteration and the gap gradients of the multiplier stencil. The step is
    solved by GMRES, never forming S, right preconditioned by P ~ S^-1:

    With M = -G K^-1 B the compliance of the structure without the
    penalties, S = M (1 + p_n M)^-1 and S^-1 = M^-1 + p_n. Eq. 35 (P = p_n)
    leaves the stiff short-wave modes (p_n M << 1) with eigenvalues
    p_n M of S P: tens of GMRES products per step. With S' the S of a
    second tangent whose penalty is p' >> p_n (the beams' stiffness at the
    shortest wave along the contact), S^-1 = S'^-1 - p' + p_n, and one
    Newton-Schulz step from p' gives S'^-1 ~ p' (2 - S' p'), so
        P v = (p_n + p') v - p' S' (p' v),
    one substitution with the second tangent (factorised once per set of
    kept contacts). In the eigenvalues a = p_n M, b = p' M,
    S P = 1 - 1/((1 + a)(1 + b)): near 1 in every mode where a or b is
    large. The second tangent is the Newton tangent plus (p' - p_n) B G at
    the kept contacts, minus p_n B G at those switched off.

    Rows: a kept contact closes its gap (g + S dlambda = 0); one switched
    off carries no force (no penalty in J'); one released with its
    penalty has dlambda = -lambda; an inactive one left open has
    dlambda = 0.

SourceFiles
    multiplierStep.C

\*---------------------------------------------------------------------------*/

#ifndef multiplierStep_H
#define multiplierStep_H

#include "multiplierStencil.H"
#include "beamLinearSolver.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class multiplierStep Declaration
\*---------------------------------------------------------------------------*/

class multiplierStep
{
public:

    //- Rows: a kept contact (its gap closed), a released active one
    //- switched off (no force; its penalty removed in J') or left on
    //- (dlambda = -lambda, its penalty kept), and an inactive one left open
    //- (dlambda = 0)
    enum rowKind { kept, releasedSpring, releasedFixed, releasedFree };


private:

    // Private Data

        //- Number of cells of the system
        label nCells_;

        //- The second tangent J' and its solver
        autoPtr<beamSystem> system_;
        autoPtr<beamLinearSolver> solver_;


public:

    // Constructors

        //- Construct for the number of cells
        explicit multiplierStep(const label nCells);


    // Member Functions

        //- The linearised gap changes dg = S dlambda of the contacts of
        //- the stencil, S = dg/dlambda of the factorised tangent of solver
        //- (one substitution)
        void gapChanges
        (
            const multiplierStencil& stencil,
            const scalarField& dLambda,
            beamLinearSolver& solver,
            scalarField& dg
        ) const;

        //- The factorised tangent J' = J - (Dp - D) B G of the rows'
        //- penalties Dp (D those of the Newton tangent J = system, solver):
        //- solver itself if they are the same; null if J' is singular
        beamLinearSolver* secondTangent
        (
            const beamSystem& system,
            const multiplierStencil& stencil,
            const scalarField& D,
            const scalarField& Dp,
            beamLinearSolver& solver
        );

        //- The multiplier changes dlambda of the rows (kinds, multipliers
        //- lambda0, gaps g) and the gap changes dg = S dlambda, solved as
        //- S' mu on the kept rows with the factorised J' of secondTangent,
        //- GMRES to the residual target (m): dlambda = mu + (D - Dp) dg.
        //- False if GMRES broke down
        bool solve
        (
            const multiplierStencil& stencil,
            const labelUList& kind,
            const scalarField& lambda0,
            const scalarField& g,
            const scalarField& D,
            const scalarField& Dp,
            const scalar target,
            beamLinearSolver& stiff,
            scalarField& dLambda,
            scalarField& dg
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
