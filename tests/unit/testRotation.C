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
    Unit tests of the rotation utilities (namespace Foam::rotation,
    src/beamContact/rotation/rotationTools.H): spin/axial, the exponential
    map, its principal logarithm (including angles near 0 and near pi),
    composition, unwrapping, and orthonormalise. The left Jacobian is
    tested in testLeftJacobian.C.

    Tolerances are stated at each check. Unless stated otherwise they are
    about 10-100 times the round-off actually expected (a few units of
    machine epsilon, 2.2e-16, times the size of the quantity), and far
    below the error of any wrong formula (a wrong series coefficient, a
    right instead of left Jacobian, the axis of a near-pi logarithm taken
    from the skew part, ...), which would be O(1e-8) or larger.

\*---------------------------------------------------------------------------*/

#include "rotationTools.H"
#include "testTools.H"
#include "mathematicalConstants.H"

#include <catch2/catch.hpp>

#include <cmath>

using namespace Foam;
using namespace Foam::unitTest;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- max |R^T R - I|
scalar orthogonalityError(const tensor& R)
{
    return maxAbs((R.T() & R) - tensor::I);
}

//- Relative error of the round trip log(exp(v)) against v
scalar roundTripError(const vector& v)
{
    return mag(rotation::log(rotation::exp(v)) - v)/mag(v);
}

const vector ex(1, 0, 0);
const vector ey(0, 1, 0);
const vector ez(0, 0, 1);

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * Tests * * * * * * * * * * * * * * * * * //

TEST_CASE("spin and axial", "[rotation]")
{
    Random rnd(11);
    for (label i = 0; i < 100; ++i)
    {
        const vector v(randomVector(rnd, 2));
        const vector h(randomVector(rnd, 2));
        INFO("v = " << str(v) << ", h = " << str(h));

        // spin(v) & h and v ^ h add the same two products per component
        // (plus an exact 0*h), in a different order: at most one rounding
        // apart, i.e. <= 2 eps |v||h|; tolerance 1e-15 |v||h|
        CHECK(mag((rotation::spin(v) & h) - (v ^ h)) <= 1e-15*mag(v)*mag(h));

        // Skew: spin(v)^T == -spin(v), exact (only sign changes)
        CHECK(maxAbs(rotation::spin(v).T() + rotation::spin(v)) == 0);

        // axial(spin(v)) = 0.5*(v_i + v_i): exact in binary floating point
        CHECK(maxAbs(rotation::axial(rotation::spin(v)) - v) == 0);
    }
}


TEST_CASE("exp gives proper orthogonal tensors", "[rotation]")
{
    Random rnd(12);
    for (label i = 0; i < 200; ++i)
    {
        // Angles up to 10 rad: exp is defined (and 2pi periodic) for all
        const scalar t =
            (i < 5) ? ::pow(10.0, -2.0*i - 2) : 10*rnd.sample01<scalar>();
        const vector n(randomUnitVector(rnd));
        const tensor R(rotation::exp(t*n));
        INFO("angle = " << t << ", axis = " << str(n));

        // Entries of R are <= 1 and each entry of R^T R, det R sums three
        // (six) products each carrying a few eps: round-off ~1e-15.
        // Tolerance 1e-14; a coefficient error of 1e-8 in Rodrigues'
        // formula would show as ~1e-8.
        CHECK(orthogonalityError(R) < 1e-14);
        CHECK(mag(det(R) - 1) < 1e-14);

        // The axis is fixed: R n = n, and exp(-v) = exp(v)^T (same
        // round-off level, tolerance 1e-14)
        CHECK(mag((R & n) - n) < 1e-14);
        CHECK(maxAbs(rotation::exp(-t*n) - R.T()) < 1e-14);
    }
}


TEST_CASE("exp known values and composition", "[rotation]")
{
    const scalar piby2 = 0.5*constant::mathematical::pi;

    // Quarter turn about z maps x to y. Only round-off of cos(pi/2)
    // (6e-17) and sin(pi/2): tolerance 1e-15
    CHECK(mag((rotation::exp(piby2*ez) & ex) - ey) < 1e-15);
    CHECK(mag((rotation::exp(piby2*ex) & ey) - ez) < 1e-15);
    CHECK(mag((rotation::exp(piby2*ey) & ez) - ex) < 1e-15);

    // A quarter turn about x then (in the body) about y:
    // exp(pi/2 e_x) exp(pi/2 e_y) is the cyclic permutation
    // e_x -> e_y -> e_z -> e_x, a rotation by 2pi/3 about (1 1 1)/sqrt(3).
    // Round-off of two exact-to-1e-16 factors: tolerance 1e-15 (1e-14
    // for the log, which loses a little near pi/2 < 2pi/3 < pi).
    const tensor P(0, 0, 1, 1, 0, 0, 0, 1, 0);
    const tensor RxRy(rotation::exp(piby2*ex) & rotation::exp(piby2*ey));
    CHECK(maxAbs(RxRy - P) < 1e-15);
    const vector pLog
    (
        (2.0*constant::mathematical::pi/3.0)/::sqrt(3.0)*vector(1, 1, 1)
    );
    INFO("log(P) = " << str(rotation::log(P)));
    CHECK(mag(rotation::log(P) - pLog) < 1e-14);
    CHECK(maxAbs(rotation::exp(pLog) - P) < 1e-14);

    // Rotations about one axis commute and add: exp(a n) exp(b n) =
    // exp((a + b) n), for any a, b (also a + b > pi).
    // Round-off ~ few eps in entries <= 1: tolerance 1e-14
    Random rnd(13);
    for (label i = 0; i < 100; ++i)
    {
        const vector n(randomUnitVector(rnd));
        const scalar a = rnd.position<scalar>(-4, 4);
        const scalar b = rnd.position<scalar>(-4, 4);
        INFO("a = " << a << ", b = " << b << ", n = " << str(n));

        const tensor Rab(rotation::exp(a*n) & rotation::exp(b*n));
        CHECK(maxAbs(Rab - rotation::exp((a + b)*n)) < 1e-14);
        CHECK(maxAbs(Rab - (rotation::exp(b*n) & rotation::exp(a*n))) < 1e-14);
    }

    // Conjugation: Q exp(v) Q^T = exp(Q v) (used by objectivity).
    // Tolerance 1e-14 as above
    for (label i = 0; i < 100; ++i)
    {
        const tensor Q(randomRotation(rnd));
        const vector v(randomVector(rnd, 2));
        CHECK
        (
            maxAbs
            (
                (Q & rotation::exp(v) & Q.T()) - rotation::exp(Q & v)
            ) < 1e-14
        );
    }
}


TEST_CASE("unwrap recovers a continuous rotation vector", "[rotation]")
{
    Random rnd(17);

    // A rotation vector of any length along a fixed axis, followed in
    // steps of less than pi: log wraps it to |.| <= pi, unwrap with the
    // previous value as reference must give back the vector itself
    for (int trial = 0; trial < 20; ++trial)
    {
        const vector axis(randomUnitVector(rnd));
        vector previous(-20*axis);
        for (scalar phi = -20; phi <= 20; phi += 0.37)
        {
            const vector v(phi*axis);
            const vector u
            (
                rotation::unwrap(rotation::log(rotation::exp(v)), previous)
            );
            INFO("phi = " << phi);
            CHECK(mag(u - v) < 1e-12*(1 + mag(v)));
            previous = u;
        }
    }

    // Whatever the reference, the result is the same rotation
    for (int i = 0; i < 200; ++i)
    {
        const vector v(randomVector(rnd, 3.1));
        const vector u(rotation::unwrap(v, randomVector(rnd, 30)));
        CHECK(maxAbs(rotation::exp(u) - rotation::exp(v)) < 1e-12);
    }

    // The identity keeps the reference's axis: 2 pi k along it
    const vector p(0, 0, 6.2);
    CHECK
    (
        mag(rotation::unwrap(vector::zero, p)
      - vector(0, 0, constant::mathematical::twoPi)) < 1e-15
    );
}


TEST_CASE("log inverts exp", "[rotation]")
{
    Random rnd(14);

    // Relative tolerance of the round trip, for all angles in (0, pi):
    // exp has entries with round-off ~eps; log recovers the angle with
    // atan2 (well conditioned everywhere) and the axis either from the
    // skew part (cos t > 0) or from the symmetric part (cos t <= 0), both
    // well conditioned there; so the round trip error is a few eps
    // (measured <= 6e-16). Tolerance 1e-12. A near-pi axis taken from
    // axial(R)/sin(t) would give ~2e-9 at pi - t = 1e-8 (measured) and
    // fail; a series error at small angles would also show.
    const scalar tol = 1e-12;
    const scalar pi = constant::mathematical::pi;

    SECTION("random angles in (0, pi)")
    {
        for (label i = 0; i < 2000; ++i)
        {
            const vector v
            (
                rnd.position<scalar>(1e-3, pi - 1e-3)*randomUnitVector(rnd)
            );
            INFO("v = " << str(v));
            CHECK(roundTripError(v) < tol);
        }
    }

    SECTION("angles within 1e-8 .. 1e-3 of pi")
    {
        for (label k = 3; k <= 8; ++k)
        {
            const scalar t = pi - ::pow(10.0, -scalar(k));
            // random axes, plus coordinate axes and axes with negative
            // components (the axis choice uses the largest diagonal entry)
            for (label i = 0; i < 200; ++i)
            {
                vector n;
                switch (i)
                {
                    case 0: n = ex; break;
                    case 1: n = -ey; break;
                    case 2: n = ez; break;
                    case 3: n = vector(-1, 1, -1)/::sqrt(3.0); break;
                    default: n = randomUnitVector(rnd);
                }
                const vector v(t*n);
                INFO("pi - t = " << pi - t << ", v = " << str(v));
                CHECK(roundTripError(v) < tol);
            }
        }
    }

    SECTION("tiny angles")
    {
        const scalar angles[] = {1e-10, 1e-8, 1e-6, 1e-5, 0.99e-3, 1.01e-3};
        for (const scalar t : angles)
        {
            for (label i = 0; i < 100; ++i)
            {
                const vector v(t*randomUnitVector(rnd));
                INFO("v = " << str(v));
                CHECK(roundTripError(v) < tol);
            }
        }

        // log(I) == 0 exactly
        CHECK(mag(rotation::log(tensor::I)) == 0);
    }

    SECTION("angle exactly pi")
    {
        // The principal log is +-pi n (both valid): check the angle, the
        // axis up to sign and exp(log R) == R. Round-off: tolerance 1e-14
        const tensor Rs[] =
        {
            tensor(1, 0, 0, 0, -1, 0, 0, 0, -1),    // pi about x
            tensor(-1, 0, 0, 0, 1, 0, 0, 0, -1),    // pi about y
            tensor(-1, 0, 0, 0, -1, 0, 0, 0, 1),    // pi about z
            rotation::exp(pi*vector(1, -2, 3)/::sqrt(14.0))
        };
        for (const tensor& R : Rs)
        {
            const vector p(rotation::log(R));
            INFO("R = " << str(R) << ", log(R) = " << str(p));
            CHECK(mag(mag(p) - pi) < 1e-14);
            CHECK(maxAbs(rotation::exp(p) - R) < 1e-14);
        }
    }

    SECTION("angles beyond pi give the principal vector")
    {
        // exp(t n) = exp((t - 2pi) n): log must return (t - 2pi) n,
        // |log| <= pi. exp(t n) itself carries round-off ~eps*t, i.e. an
        // ABSOLUTE error of ~1e-15 in the recovered vector (relative to a
        // |t - 2pi| as small as 1e-3 that would be 1e-12): absolute
        // tolerance 1e-13
        for (label i = 0; i < 200; ++i)
        {
            const scalar t = rnd.position<scalar>(pi + 1e-3, 2*pi - 1e-3);
            const vector n(randomUnitVector(rnd));
            const vector p(rotation::log(rotation::exp(t*n)));
            INFO("t = " << t << ", n = " << str(n) << ", log = " << str(p));
            CHECK(mag(p - (t - 2*pi)*n) < 1e-13);
        }
    }
}


TEST_CASE("orthonormalise", "[rotation]")
{
    Random rnd(17);
    for (label i = 0; i < 100; ++i)
    {
        const tensor R(randomRotation(rnd));

        // An exact rotation is a fixed point: inv(R)^T = R up to round-off
        // of the inverse (entries <= 1, cofactors / det): tolerance 1e-14
        CHECK(maxAbs(rotation::orthonormalise(R) - R) < 1e-14);

        // Drifted rotation R + E, |E_ij| <= 1e-6: one polar step leaves
        // an orthogonality error ~|E|^2 ~ 1e-12 (quadratic convergence);
        // tolerance 1e-10, while R + E itself has ~1e-6. It stays within
        // the size of the drift of R (tolerance 1e-5 = 10 |E|max).
        tensor E;
        for (direction c = 0; c < 9; ++c)
        {
            E.component(c) = rnd.position<scalar>(-1e-6, 1e-6);
        }
        const tensor Rp(R + E);
        const tensor Ro(rotation::orthonormalise(Rp));
        INFO("R = " << str(R) << ", E = " << str(E));
        REQUIRE(orthogonalityError(Rp) > 1e-8);
        CHECK(orthogonalityError(Ro) < 1e-10);
        CHECK(mag(det(Ro) - 1) < 1e-10);
        CHECK(maxAbs(Ro - R) < 1e-5);
    }
}


// ************************************************************************* //
