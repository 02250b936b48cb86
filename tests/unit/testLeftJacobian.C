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
    Unit tests of the left Jacobian of the exponential map and its inverse
    (namespace Foam::rotation, src/beamContact/rotation/rotationTools.H):
    the Jacobian against central finite differences of exp, and the
    inverse against the Jacobian. Tolerances are stated at each check.
    halfAngleMaps (a beam face's three maps at once) must give the values of
    exp(gamma v), leftJacobian(gamma v) and leftJacobianInverse(v) bit for
    bit.

\*---------------------------------------------------------------------------*/

#include "rotationTools.H"
#include "testTools.H"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <random>

using namespace Foam;
using namespace Foam::unitTest;

// * * * * * * * * * * * * * * * * * Tests * * * * * * * * * * * * * * * * * //

TEST_CASE("leftJacobian matches a finite difference of exp", "[rotation]")
{
    // Definition: exp(v + dv) = exp(J(v) dv) exp(v) to first order, so
    // column j of J(v) is the central difference
    //   [log(exp(v + h e_j) exp(v)^T) - log(exp(v - h e_j) exp(v)^T)]/(2h).
    // With h = 1e-5: truncation ~h^2 = 1e-10, round-off ~eps/h = 2e-11
    // (entries of J are O(1)). Tolerance 1e-8 (max entry difference).
    // The right Jacobian J^T, or swapped coefficients, differ by
    // O(|v|) >= 5e-5 (smallest |v| tested: 1e-4) and fail.
    const scalar h = 1e-5;
    const scalar tol = 1e-8;
    Random rnd(15);

    const scalar angles[] = {1e-4, 0.3, 1.0, 2.0, 3.0};
    for (const scalar t : angles)
    {
        for (label i = 0; i < 20; ++i)
        {
            const vector v(t*randomUnitVector(rnd));
            const tensor RvT(rotation::exp(v).T());

            tensor Jfd(Zero);
            for (direction j = 0; j < 3; ++j)
            {
                vector e(Zero);
                e.component(j) = h;
                const vector col
                (
                    (
                        rotation::log(rotation::exp(v + e) & RvT)
                      - rotation::log(rotation::exp(v - e) & RvT)
                    )/(2*h)
                );
                for (direction k = 0; k < 3; ++k)
                {
                    Jfd.component(3*k + j) = col.component(k);
                }
            }

            const tensor J(rotation::leftJacobian(v));
            INFO
            (
                "v = " << str(v)
             << "\nJ    = " << str(J)
             << "\nJ_fd = " << str(Jfd)
            );
            CHECK(maxAbs(J - Jfd) < tol);
        }
    }

    // J(0) = I exactly
    CHECK(maxAbs(rotation::leftJacobian(vector::zero) - tensor::I) == 0);
}


TEST_CASE("leftJacobianInverse is the inverse of leftJacobian", "[rotation]")
{
    // J = I + b S + c S^2 and J^-1 = I - S/2 + d S^2 with |S^2| ~ t^2
    // up to ~10 for |v| < 3.1: the products sum terms of size up to ~10,
    // round-off ~10 x few eps (measured up to 5e-14 for t < pi).
    // Tolerance 1e-12; any wrong closed-form coefficient gives O(0.1).
    // Angles straddle the 1e-3 switch to the series of both functions;
    // a wrong series coefficient (e.g. 1/720 -> 1/360 in J^-1) gives only
    // t^4/720 = 1e-15 at t = 1e-3, which is why the series themselves are
    // also checked against the closed forms below.
    Random rnd(16);
    const scalar angles[] =
        {0, 1e-10, 1e-6, 0.999e-3, 1.001e-3, 0.1, 0.5, 1, 2, 3, 3.1};
    for (const scalar t : angles)
    {
        for (label i = 0; i < 20; ++i)
        {
            const vector v(t*randomUnitVector(rnd));
            const tensor J(rotation::leftJacobian(v));
            const tensor Jinv(rotation::leftJacobianInverse(v));
            INFO("v = " << str(v));
            CHECK(maxAbs((Jinv & J) - tensor::I) < 1e-12);
            CHECK(maxAbs((J & Jinv) - tensor::I) < 1e-12);
        }
    }

    // Series branches (t < 1e-3) against the closed forms evaluated in
    // long double at t = 0.9e-3. With T = I + p t S + q t^2 S^2 (S the
    // spin of the unit axis n), p = (axial(T) & n)/t and, from an
    // off-diagonal entry, q = sym(T)_xy/(t^2 n_x n_y); both avoid the
    // cancellation against I on the diagonal, so round-off is
    // eps*|T_xy|/t^2 ~ 1e-13. The long double closed forms are accurate
    // to ~1e-12 relative. Tolerance 1e-11 on these O(0.1) coefficients;
    // a wrong t^2 term in a series would differ by >= t^2/720 = 1e-9.
    {
        const long double t = 0.9e-3L;
        const long double s = std::sin(t);
        const long double co = std::cos(t);
        const long double aRef = s/t;
        const long double bRef = (1.0L - co)/(t*t);
        const long double cRef = (t - s)/(t*t*t);
        const long double dRef =
            (1.0L - 0.5L*t*std::cos(0.5L*t)/std::sin(0.5L*t))/(t*t);

        const scalar tt = scalar(t);
        const vector n(vector(1, 2, -2)/3.0);
        const vector v(tt*n);

        const auto p = [&](const tensor& T)
        {
            return (rotation::axial(T) & n)/tt;
        };
        const auto q = [&](const tensor& T)
        {
            return 0.5*(T.xy() + T.yx())/(tt*tt*n.x()*n.y());
        };

        const tensor R(rotation::exp(v));
        const tensor J(rotation::leftJacobian(v));
        const tensor Jinv(rotation::leftJacobianInverse(v));

        INFO
        (
            "exp: a = " << p(R) << " vs " << double(aRef)
         << ", b = " << q(R) << " vs " << double(bRef)
         << "; J: b = " << p(J) << ", c = " << q(J) << " vs " << double(cRef)
         << "; J^-1: -1/2 = " << p(Jinv) << ", d = " << q(Jinv)
         << " vs " << double(dRef)
        );
        CHECK(std::fabs(p(R) - double(aRef)) < 1e-11);
        CHECK(std::fabs(q(R) - double(bRef)) < 1e-11);
        CHECK(std::fabs(p(J) - double(bRef)) < 1e-11);
        CHECK(std::fabs(q(J) - double(cRef)) < 1e-11);
        CHECK(std::fabs(p(Jinv) + 0.5) < 1e-11);
        CHECK(std::fabs(q(Jinv) - double(dRef)) < 1e-11);
    }
}


TEST_CASE
(
    "halfAngleMaps gives exp, leftJacobian and its inverse bit for bit",
    "[rotation]"
)
{
    // Angles on both sides of the series' threshold 1e-3 (of |gamma v| and
    // of |v|: 1e-3 <= |v| < 2e-3 has the half angle below it) up to near
    // pi, gamma of the end faces (0, 1), of the interior faces (1/2) and
    // another; random axes. No tolerance: memcmp of the 9 components.
    std::mt19937_64 rnd(20261224);
    std::uniform_real_distribution<double> component(-1, 1);
    const auto same = [](const tensor& A, const tensor& B)
    {
        return std::memcmp(A.cdata(), B.cdata(), 9*sizeof(scalar)) == 0;
    };
    label checked = 0, different = 0;
    for
    (
        const scalar t
      : {0.0, 1e-12, 1e-4, 9.99e-4, 1e-3, 1.5e-3, 1.999e-3, 2e-3, 2.001e-3,
         1e-2, 0.1, 0.5, 1.0, 2.0, 3.0, 3.14}
    )
    {
        for (const scalar gamma : {0.0, 0.5, 1.0, 0.3})
        {
            for (label k = 0; k < 50; ++k)
            {
                vector n(component(rnd), component(rnd), component(rnd));
                n /= mag(n);
                const vector v(t*n);
                tensor E, J, Jinv;
                rotation::halfAngleMaps(v, gamma, E, J, Jinv);
                ++checked;
                if
                (
                    !same(E, rotation::exp(gamma*v))
                 || !same(J, rotation::leftJacobian(gamma*v))
                 || !same(Jinv, rotation::leftJacobianInverse(v))
                )
                {
                    ++different;
                }
            }
        }
    }
    INFO(checked << " angles and axes, " << different << " different");
    CHECK(checked == 3200);
    CHECK(different == 0);
}


// ************************************************************************* //
