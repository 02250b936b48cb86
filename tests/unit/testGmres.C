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
    Unit tests of Foam::gmres (src/beamContact/linearSolvers/gmres), the
    solver of the nested multiplier update, on dense nonsymmetric systems
    A = I + 0.3 R (R random in [-1, 1]/sqrt(n), n = 40; condition number
    about 2): the residual reaches the target (1e-12 |b|) and the solution
    equals Gaussian elimination's to 1e-10 relative (about 100 times the
    target over the condition number); with A = I the first product finds
    the solution (breakdown: exact, one iteration); with at most 3
    products it stops after 3 with the residual reduced (GMRES minimises
    it over the Krylov space, so it cannot grow).

\*---------------------------------------------------------------------------*/

#include "gmres.H"
#include "Random.H"

#include <catch2/catch.hpp>

#include <cmath>

using namespace Foam;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

const label n = 40;

//- Row-major n x n matrix I + 0.3 R
scalarField randomMatrix(Random& rnd)
{
    scalarField A(n*n);
    for (label i = 0; i < n; ++i)
    {
        for (label j = 0; j < n; ++j)
        {
            A[n*i + j] =
                (i == j ? 1 : 0)
              + 0.3*rnd.position<scalar>(-1, 1)/std::sqrt(scalar(n));
        }
    }
    return A;
}


void multiply(const scalarField& A, const scalarField& v, scalarField& w)
{
    w.setSize(n);
    for (label i = 0; i < n; ++i)
    {
        w[i] = 0;
        for (label j = 0; j < n; ++j)
        {
            w[i] += A[n*i + j]*v[j];
        }
    }
}


//- Gaussian elimination with partial pivoting
scalarField directSolve(scalarField A, scalarField b)
{
    for (label c = 0; c < n; ++c)
    {
        label p = c;
        for (label r = c + 1; r < n; ++r)
        {
            if (mag(A[n*r + c]) > mag(A[n*p + c]))
            {
                p = r;
            }
        }
        for (label j = 0; j < n; ++j)
        {
            std::swap(A[n*c + j], A[n*p + j]);
        }
        std::swap(b[c], b[p]);
        for (label r = c + 1; r < n; ++r)
        {
            const scalar f = A[n*r + c]/A[n*c + c];
            for (label j = c; j < n; ++j)
            {
                A[n*r + j] -= f*A[n*c + j];
            }
            b[r] -= f*b[c];
        }
    }
    scalarField x(n);
    for (label i = n - 1; i >= 0; --i)
    {
        scalar t = b[i];
        for (label j = i + 1; j < n; ++j)
        {
            t -= A[n*i + j]*x[j];
        }
        x[i] = t/A[n*i + i];
    }
    return x;
}


scalar residual(const scalarField& A, const scalarField& x, const scalarField& b)
{
    scalarField r;
    multiply(A, x, r);
    return std::sqrt(sumSqr(r - b));
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * Tests * * * * * * * * * * * * * * * * * //

TEST_CASE("gmres solves a dense nonsymmetric system", "[gmres]")
{
    Random rnd(11);
    const scalarField A(randomMatrix(rnd));
    scalarField b(n);
    for (scalar& v : b)
    {
        v = rnd.position<scalar>(-1, 1);
    }
    const auto op = [&](const scalarField& v, scalarField& w)
    {
        multiply(A, v, w);
    };

    const scalar target = 1e-12*std::sqrt(sumSqr(b));
    scalarField x;
    label iterations = 0;
    REQUIRE(gmres(op, b, target, n, x, iterations));
    const scalar r = residual(A, x, b);
    const scalarField xd(directSolve(A, b));
    const scalar d = std::sqrt(sumSqr(x - xd)/sumSqr(xd));
    INFO
    (
        iterations << " iterations, residual " << r << " (target " << target
     << "), relative difference to elimination " << d
    );
    CHECK(iterations < n);
    CHECK(r <= 1.01*target);
    CHECK(d < 1e-10);

    SECTION("at most 3 products")
    {
        scalarField x3;
        REQUIRE(gmres(op, b, target, 3, x3, iterations));
        CHECK(iterations == 3);
        CHECK(residual(A, x3, b) < std::sqrt(sumSqr(b)));
    }
}


TEST_CASE("gmres on the identity: one product, exact", "[gmres]")
{
    scalarField b(n);
    forAll(b, i)
    {
        b[i] = scalar(i) - 7.5;
    }
    const auto identity = [](const scalarField& v, scalarField& w)
    {
        w = v;
    };
    scalarField x;
    label iterations = 0;
    REQUIRE(gmres(identity, b, 0, n, x, iterations));
    CHECK(iterations == 1);
    CHECK(std::sqrt(sumSqr(x - b)) <= 1e-15*std::sqrt(sumSqr(b)));
}


// ************************************************************************* //
