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
    (multiplierUpdates::nested): the multiplier changes
    dlambda with g + S dlambda = 0 on the kept rows, S = dg/dlambda of the
    Newton tangent J. S is dense (every contact feels every other through
    the beams) and never formed: GMRES takes its products as the forces of
    unit multipliers, one substitution with a factorised tangent and the
    gap gradients of the multiplier stencil.

    With M = -G K^-1 B the compliance of the structure without the
    penalties (B the forces of unit multipliers, G the gap gradients),
    S = M (1 + D M)^-1, D the rows' penalties in J (p_n of the active
    contacts). Preconditioned by p_n (Eq. 35), the stiff short-wave modes
    of a contact line (p_n M << 1) leave eigenvalues near 0: tens of
    products per solve. The step is therefore solved on a second tangent
    J' = J - (D' - D) B G with the penalties D': p' on the kept rows (the
    beams' stiffness at the shortest wave along the contact), 0 on those
    switched off, D on the others. By Woodbury
        S = S' (1 + (D - D') S')^-1
    exactly, so with dlambda = mu + (D - D') S' mu the kept rows solve
        S'_kk mu_k = -g_k - S'_kf mu_f,
    mu known on the other rows, and dg = S' mu. S' p' has eigenvalues
    b/(1 + b), b = p' M: in [1/2, 1) wherever p' exceeds the beams'
    stiffness, a few products per solve, one substitution with J' each.

    Rows: a kept contact closes its gap (g + S dlambda = 0); one switched
    off carries no force, lambda + dlambda - D (g + S dlambda) = 0 (no
    penalty in J': mu = D g - lambda); one released with its penalty has
    dlambda = -lambda; an inactive one left open has dlambda = 0.
    tests/unit/testMultiplierStep.C checks each against S of J.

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

        //- Construct for the number of cells (a parallel run: each rank
        //- adds the rows its system owns, and the ranks' parts of the
        //- second tangent add up to it)
        explicit multiplierStep(const label nCells);


    // Member Functions

        //- The structure's linear response (dw, dpsi) to the multiplier
        //- changes dlambda of the contacts of the stencil, with the
        //- factorised tangent of solver (one substitution)
        void response
        (
            const multiplierStencil& stencil,
            const scalarField& dLambda,
            beamLinearSolver& solver,
            List<vector>& dw,
            List<vector>& dpsi
        ) const;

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
