/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | beamContact: finite volume beams in contact
   \\    /   O peration     |
    \\  /    A nd           | Copyright (C) 2026 beamContact developers
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of beamContact, built on OpenFOAM.

    beamContact is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by the
    Free Software Foundation, either version 3 of the License, or (at your
    option) any later version.

Namespace
    Foam::rotation

Description
    Finite rotations on SO(3): the spin (hat) map, the exponential map
    (Rodrigues), its inverse (principal logarithm, robust up to and at pi),
    the left Jacobian of the exponential map and its inverse.

    Conventions: spatial increments, Lambda <- exp(spin(dpsi)) & Lambda.
    leftJacobian(v) satisfies exp(spin(v + dv)) = exp(spin(J(v) & dv)) & exp(v)
    to first order in dv.

SourceFiles
    rotationTools.C

\*---------------------------------------------------------------------------*/

#ifndef rotationTools_H
#define rotationTools_H

#include "tensor.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace rotation
{

//- Skew tensor of v: spin(v) & h == (v ^ h) for all h
inline tensor spin(const vector& v)
{
    return tensor
    (
        0,   -v.z(),  v.y(),
        v.z(),  0,   -v.x(),
       -v.y(),  v.x(),  0
    );
}

//- Axial vector of the skew part of T: axial(spin(v)) == v
inline vector axial(const tensor& T)
{
    return 0.5*vector(T.zy() - T.yz(), T.xz() - T.zx(), T.yx() - T.xy());
}

//- The product A & B.T() without the transposed copy (B^T R, R B^T of
//- rotations: relative rotations, maps to a frame)
inline tensor timesTransposed(const tensor& A, const tensor& B)
{
    return tensor
    (
        A.xx()*B.xx() + A.xy()*B.xy() + A.xz()*B.xz(),
        A.xx()*B.yx() + A.xy()*B.yy() + A.xz()*B.yz(),
        A.xx()*B.zx() + A.xy()*B.zy() + A.xz()*B.zz(),
        A.yx()*B.xx() + A.yy()*B.xy() + A.yz()*B.xz(),
        A.yx()*B.yx() + A.yy()*B.yy() + A.yz()*B.yz(),
        A.yx()*B.zx() + A.yy()*B.zy() + A.yz()*B.zz(),
        A.zx()*B.xx() + A.zy()*B.xy() + A.zz()*B.xz(),
        A.zx()*B.yx() + A.zy()*B.yy() + A.zz()*B.yz(),
        A.zx()*B.zx() + A.zy()*B.zy() + A.zz()*B.zz()
    );
}

//- Rotation tensor exp(spin(v)) (Rodrigues formula)
tensor exp(const vector& v);

//- Principal rotation vector of R: exp(log(R)) == R, |log(R)| <= pi
vector log(const tensor& R);

//- The rotation vector of the same rotation as theta that is nearest to
//- previous: theta/|theta| (|theta| + 2 pi k) with the best integer k (the
//- axis of previous if theta is the identity). Keeps a rotation vector
//- continuous in time beyond pi.
vector unwrap(const vector& theta, const vector& previous);

//- Left Jacobian of the exponential map
tensor leftJacobian(const vector& v);

//- Inverse of the left Jacobian of the exponential map
tensor leftJacobianInverse(const vector& v);

//- exp(gamma v), leftJacobian(gamma v) and leftJacobianInverse(v) at once,
//- bit for bit the values of the three: where gamma = 1/2 (an interior face
//- of a beam, whose rotation is that of the half angle) all three take one
//- sine and one cosine of the half angle, instead of three of each
void halfAngleMaps
(
    const vector& v,
    const scalar gamma,
    tensor& E,
    tensor& J,
    tensor& Jinv
);

//- Closest rotation tensor to R (removes round-off drift)
tensor orthonormalise(const tensor& R);

} // End namespace rotation
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
