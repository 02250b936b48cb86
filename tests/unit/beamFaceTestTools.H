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
    Helpers of the beamFace unit tests (testBeamFace.C,
    testBeamFaceJacobian.C): a face set-up with random stiffnesses and
    reference strains, random node states, rigid motions, perturbations,
    and norms of the four Jacobian blocks.

\*---------------------------------------------------------------------------*/

#ifndef beamFaceTestTools_H
#define beamFaceTestTools_H

#include "beamFace.H"
#include "rotationTools.H"
#include "testTools.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace unitTest
{

//- A face: section stiffnesses, geometry and reference strains
struct faceSetup
{
    scalar Lf;
    scalar gamma;
    vector CN;
    vector CM;
    vector Gamma0;
    vector K0;
};

//- Nodal state of a face: positions and rotations of L and R
struct faceState
{
    vector rL;
    tensor LambdaL;
    vector rR;
    tensor LambdaR;
};

//- Evaluate a face at a state
inline beamFace evaluate(const faceSetup& s, const faceState& x, const bool jac)
{
    beamFace f;
    f.evaluate
    (
        x.rL, x.LambdaL, x.rR, x.LambdaR,
        s.Lf, s.gamma, s.Gamma0, s.K0, s.CN, s.CM, jac
    );
    return f;
}

//- Stiffnesses and a curved, twisted, sheared reference configuration
inline faceSetup randomSetup(Random& rnd, const scalar gamma)
{
    faceSetup s;
    s.Lf = 0.4;
    s.gamma = gamma;
    s.CN = vector(1000, 400, 300);    // EA, GA_2, GA_3
    s.CM = vector(5, 3, 2);           // GJ, EI_2, EI_3

    const tensor LambdaL0(randomRotation(rnd));
    const tensor LambdaR0
    (
        LambdaL0 & rotation::exp(s.Lf*randomVector(rnd, 0.5))
    );
    const vector rL0(randomVector(rnd, 1));
    const vector rR0
    (
        rL0 + s.Lf*(LambdaL0 & (vector(1, 0, 0) + randomVector(rnd, 0.05)))
    );
    beamFace::referenceStrains
    (
        rL0, LambdaL0, rR0, LambdaR0, s.Lf, s.gamma, s.Gamma0, s.K0
    );
    return s;
}

//- Random strongly deformed state: random rotations, relative rotation
//  of angle relAngle about a random axis, stretched/sheared chord
inline faceState randomState
(
    Random& rnd,
    const faceSetup& s,
    const scalar relAngle
)
{
    faceState x;
    x.LambdaL = randomRotation(rnd);
    const vector theta(relAngle*randomUnitVector(rnd));
    x.LambdaR = x.LambdaL & rotation::exp(theta);
    x.rL = randomVector(rnd, 2);
    x.rR =
        x.rL
      + s.Lf
       *(
            (x.LambdaL & rotation::exp(0.5*theta))
          & (vector(1.05, 0, 0) + randomVector(rnd, 0.1))
        );
    return x;
}

//- Rigid motion of a state
inline faceState moved(const faceState& x, const tensor& Q, const vector& c)
{
    faceState y;
    y.rL = (Q & x.rL) + c;
    y.rR = (Q & x.rR) + c;
    y.LambdaL = Q & x.LambdaL;
    y.LambdaR = Q & x.LambdaR;
    return y;
}

//- Largest entry of a set of blocks
inline scalar maxAbs(const FixedList<tensor, 4>& J)
{
    scalar m = 0;
    for (const tensor& T : J)
    {
        m = Foam::max(m, unitTest::maxAbs(T));
    }
    return m;
}

//- Largest entry difference of two sets of blocks
inline scalar maxDiff
(
    const FixedList<tensor, 4>& A,
    const FixedList<tensor, 4>& B
)
{
    scalar m = 0;
    forAll(A, k)
    {
        m = Foam::max(m, unitTest::maxAbs(A[k] - B[k]));
    }
    return m;
}

//- Perturb unknown k (beamFace::unknown) of a state by the vector d
inline faceState perturbed(const faceState& x, const label k, const vector& d)
{
    faceState y(x);
    switch (k)
    {
        case beamFace::wL:   y.rL += d; break;
        case beamFace::psiL: y.LambdaL = rotation::exp(d) & x.LambdaL; break;
        case beamFace::wR:   y.rR += d; break;
        case beamFace::psiR: y.LambdaR = rotation::exp(d) & x.LambdaR; break;
    }
    return y;
}

//- Set column j of T to c
inline void setColumn(tensor& T, const direction j, const vector& c)
{
    for (direction i = 0; i < 3; ++i)
    {
        T.component(3*i + j) = c.component(i);
    }
}

const scalar gammas[] = {0.0, 0.3, 0.5, 1.0};

} // End namespace unitTest
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
