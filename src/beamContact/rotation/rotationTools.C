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

\*---------------------------------------------------------------------------*/

#include "rotationTools.H"
#include "mathematicalConstants.H"
#include <cmath>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    // Coefficients a = sin t/t, b = (1 - cos t)/t^2, c = (t - sin t)/t^3,
    // by series below a small angle to keep full precision; from sin t and
    // cos t where the caller has them
    void expCoeffs
    (
        const double t,
        double& a,
        double& b,
        double& c,
        const double* sinCos = nullptr
    )
    {
        const double t2 = t*t;
        if (t < 1e-3)
        {
            a = 1.0 - t2/6.0*(1.0 - t2/20.0);
            b = 0.5 - t2/24.0*(1.0 - t2/30.0);
            c = 1.0/6.0 - t2/120.0*(1.0 - t2/42.0);
        }
        else
        {
            const double s = sinCos ? sinCos[0] : ::sin(t);
            a = s/t;
            b = (1.0 - (sinCos ? sinCos[1] : ::cos(t)))/t2;
            c = (t - s)/(t2*t);
        }
    }

    // d of J^-1 = I - S/2 + d S^2: (1 - (t/2) cot(t/2))/t^2, by series
    // below a small angle; from sin(t/2) and cos(t/2) where the caller has
    // them
    double inverseCoeff(const double t, const double* sinCosHalf = nullptr)
    {
        if (t < 1e-3)
        {
            const double t2 = t*t;
            return 1.0/12.0 + t2/720.0 + t2*t2/30240.0;
        }
        const double s = sinCosHalf ? sinCosHalf[0] : ::sin(0.5*t);
        const double c = sinCosHalf ? sinCosHalf[1] : ::cos(0.5*t);
        return (1.0 - 0.5*t*c/s)/(t*t);
    }
}


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::tensor Foam::rotation::exp(const vector& v)
{
    double a, b, c;
    expCoeffs(mag(v), a, b, c);
    const tensor S(spin(v));
    return tensor::I + a*S + b*(S & S);
}


Foam::vector Foam::rotation::log(const tensor& R)
{
    const double cosT = Foam::max(-1.0, Foam::min(1.0, 0.5*(tr(R) - 1.0)));
    const vector ax(axial(R));        // = sin(t) * unit axis
    const double sinT = mag(ax);

    if (cosT > 0.0)
    {
        // Well away from pi: t = atan2(sin, cos) is accurate
        const double t = ::atan2(sinT, cosT);
        const double f = (t < 1e-6) ? 1.0 + t*t/6.0 : t/sinT;
        return f*ax;
    }

    // Near pi: take the axis from the symmetric part, R + R^T = 2 cos t I
    // + 2(1 - cos t) n n, using the column with the largest diagonal entry
    const double t = ::atan2(sinT, cosT);
    const tensor B((0.5*(R + R.T()) - cosT*tensor::I)/(1.0 - cosT));
    label k = 0;
    if (B.yy() > B.xx()) k = 1;
    if (B.zz() > B.component(4*k)) k = 2;

    vector n(B.component(3*k), B.component(3*k + 1), B.component(3*k + 2));
    n /= mag(n);

    // The skew part fixes the sign of the axis (sin t > 0 for t < pi)
    if ((n & ax) < 0)
    {
        n = -n;
    }
    return t*n;
}


Foam::vector Foam::rotation::unwrap
(
    const vector& theta,
    const vector& previous
)
{
    const scalar phi = mag(theta);
    const scalar twoPi = constant::mathematical::twoPi;

    vector axis;
    if (phi > 1e-12)
    {
        axis = theta/phi;
    }
    else if (mag(previous) > 1e-12)
    {
        axis = previous/mag(previous);
    }
    else
    {
        return theta;
    }

    // |axis (phi + 2 pi k) - previous| is least for the k nearest to
    // ((axis & previous) - phi)/(2 pi)
    const scalar k = std::round(((axis & previous) - phi)/twoPi);
    return (phi + twoPi*k)*axis;
}


Foam::tensor Foam::rotation::leftJacobian(const vector& v)
{
    double a, b, c;
    expCoeffs(mag(v), a, b, c);
    const tensor S(spin(v));
    return tensor::I + b*S + c*(S & S);
}


Foam::tensor Foam::rotation::leftJacobianInverse(const vector& v)
{
    // J^-1 = I - S/2 + (1/t^2)(1 - (t/2) cot(t/2)) S^2
    const tensor S(spin(v));
    return tensor::I - 0.5*S + inverseCoeff(mag(v))*(S & S);
}


void Foam::rotation::halfAngleMaps
(
    const vector& v,
    const scalar gamma,
    tensor& E,
    tensor& J,
    tensor& Jinv
)
{
    // gamma = 1/2: |gamma v| = |v|/2 exactly (scaling by a power of two
    // commutes with the roundings), so the sine and cosine of the one are
    // those of the half of the other
    const vector u(gamma*v);
    const double tu = mag(u);
    const double t = mag(v);
    double sinCos[2];
    const bool shared = gamma == 0.5 && tu >= 1e-3;
    if (shared)
    {
        sinCos[0] = ::sin(tu);
        sinCos[1] = ::cos(tu);
    }
    double a, b, c;
    expCoeffs(tu, a, b, c, shared ? sinCos : nullptr);
    const tensor Su(spin(u));
    const tensor Su2(Su & Su);
    E = tensor::I + a*Su + b*Su2;
    J = tensor::I + b*Su + c*Su2;

    const tensor S(spin(v));
    Jinv =
        tensor::I - 0.5*S
      + inverseCoeff(t, shared && 0.5*t == tu ? sinCos : nullptr)*(S & S);
}


Foam::tensor Foam::rotation::orthonormalise(const tensor& R)
{
    // One step of the polar-decomposition iteration X <- (X + X^-T)/2
    // is enough for the round-off drift of a product of rotations
    return 0.5*(R + inv(R).T());
}


// ************************************************************************* //
