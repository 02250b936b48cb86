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
    Foam::gmres

Description
    GMRES without restarts for a small dense system A x = b of which only
    products are known: modified Gram-Schmidt, Givens rotations, x from
    x = 0. Stops when the residual norm is at most target, after maxIter
    products, or at a breakdown (what is left of a product after its
    orthogonalisation is below 1e-14 of it: the Krylov space holds the
    solution). Returns false if a product is not finite or the Hessenberg
    matrix is singular. The nested multiplier update solves its step with
    it (multiplierStep.C).

    The operator is called as A(v, w) with scalarField v and w, and sets w
    to A v.

SourceFiles
    gmresTemplates.C

\*---------------------------------------------------------------------------*/

#ifndef gmres_H
#define gmres_H

#include "scalarField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- Solve A x = b to |A x - b| <= target within maxIter products; x is
//- sized and set; the number of products made in iterations
template<class Operator>
bool gmres
(
    const Operator& A,
    const scalarField& b,
    const scalar target,
    const label maxIter,
    scalarField& x,
    label& iterations
);

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "gmresTemplates.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
