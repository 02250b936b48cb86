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
    Small helpers shared by the beamContact unit tests: random unit
    vectors and rotations, max-norms of vectors and tensors, and text
    forms of OpenFOAM vectors/tensors for Catch2 INFO messages.

\*---------------------------------------------------------------------------*/

#ifndef testTools_H
#define testTools_H

#include "tensor.H"
#include "Random.H"
#include "rotationTools.H"

#include <sstream>
#include <string>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace unitTest
{

//- Uniformly distributed unit vector
inline vector randomUnitVector(Random& rnd)
{
    vector v(Zero);
    while (mag(v) < 1e-3)
    {
        v = vector
        (
            rnd.GaussNormal<scalar>(),
            rnd.GaussNormal<scalar>(),
            rnd.GaussNormal<scalar>()
        );
    }
    return v/mag(v);
}

//- Vector with components uniform in (-a, a)
inline vector randomVector(Random& rnd, const scalar a)
{
    return vector
    (
        rnd.position<scalar>(-a, a),
        rnd.position<scalar>(-a, a),
        rnd.position<scalar>(-a, a)
    );
}

//- Rotation by a random angle in (0, pi) about a random axis
inline tensor randomRotation(Random& rnd)
{
    return rotation::exp
    (
        rnd.position<scalar>(0.01, 3.13)*randomUnitVector(rnd)
    );
}

//- Largest absolute component
inline scalar maxAbs(const vector& v)
{
    return cmptMax(cmptMag(v));
}

inline scalar maxAbs(const tensor& T)
{
    return cmptMax(cmptMag(T));
}

//- Text form (17 significant digits) for Catch2 INFO/CAPTURE
template<class VSType>
inline std::string str(const VSType& v)
{
    std::ostringstream os;
    os.precision(17);
    os << '(';
    for (direction c = 0; c < pTraits<VSType>::nComponents; ++c)
    {
        os << (c ? " " : "") << component(v, c);
    }
    os << ')';
    return os.str();
}

} // End namespace unitTest
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
