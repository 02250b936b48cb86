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
    The point-contact kernel (src/beamContact/contact/pointContact) alone,
    on the Hermite centrelines of beams of a beamCollection built from a
    string, their states set directly. Checked: the closest points, gap
    and normal of two perpendicular straight beams against hand values
    (1e-14), with the side of nRef; a parameter held at an end of A (the
    end of A over B) and a line-contact projection (holdA) off the end of
    B refused; the resultant and the moment of the node forces and
    couples equal those of F at r_A(s) on A and of -F at r_B(u) on B
    (1e-12 relative); the derivatives dNode against central differences
    of the node forces and couples in the node positions and rotations
    (h = 1e-6, relative 1e-6 per kind of block, as tests/tangentCheck) at
    deformed states, for a point contact at 60 degrees, a line contact
    (s held at a slave cell centre) and a self-contact of a figure-eight
    beam (A and B the same curve at parameters far apart). A kernel
    evaluated (without forces) in memory filled with NaN has every value
    that the nested multiplier update's stencil reads of it defined (the
    unit multiplier's force d + dFtdN, the node weights, the gap gradient):
    a pair read at a restart is evaluated, not forced, and updated.

\*---------------------------------------------------------------------------*/

#include "contactKernelTestTools.H"
#include "mathematicalConstants.H"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <new>
#include <string>

using namespace Foam;
using namespace Foam::unitTest;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- A along x through the origin, B along y at x = 0.123, z = 0.025: the
//- closest points at s = 0.623, u = 0.37
autoPtr<beamCollection> perpendicularBeams()
{
    return makeBeams
    (
        beamEntries("A", 10, "(-0.5 0 0)", "(1 0 0)", 1, 0.01)
      + beamEntries("B", 10, "(0.123 -0.37 0.025)", "(0 1 0)", 1, 0.02)
    );
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * Tests * * * * * * * * * * * * * * * * * //

TEST_CASE("pointContact: perpendicular straight beams", "[contactKernel]")
{
    autoPtr<beamCollection> beams(perpendicularBeams());
    const hermiteCentreline A((*beams)[0]), B((*beams)[1]);

    scalar s = 0.4, u = 0.6;
    bool endA = true, endB = true;
    REQUIRE(pointContact::closestPoints(A, B, s, u, endA, endB));
    CHECK(!endA);
    CHECK(!endB);
    CHECK(std::abs(s - 0.623) < 1e-14);
    CHECK(std::abs(u - 0.37) < 1e-14);

    // Both sides of nRef: d = sigma D/|D|, g = sigma |D| - R_A - R_B
    for (const scalar side : {-1.0, 1.0})
    {
        pointContact k;
        k.evaluate(A, B, s, u, 0.01, 0.02, vector(0, 0, side), endA, endB);
        INFO("nRef (0 0 " << side << "), d = " << str(k.d));
        CHECK(maxAbs(k.a.r - vector(0.123, 0, 0)) < 1e-14);
        CHECK(maxAbs(k.b.r - vector(0.123, 0, 0.025)) < 1e-14);
        CHECK(std::abs(k.dist - 0.025) < 1e-14);
        CHECK(k.sigma == -side);
        CHECK(maxAbs(k.d - vector(0, 0, side)) < 1e-14);
        CHECK(k.gap == k.sigma*k.dist - 0.01 - 0.02);
        CHECK(std::abs(k.gap - (side < 0 ? -0.005 : -0.055)) < 1e-14);
        CHECK(std::abs(k.sinAngle() - 1) < 1e-14);

        // Two nodes on each: the segments 6 (A) and 4 (B)
        CHECK(k.nNodes == 4);
        CHECK(k.a.first == 6);
        CHECK(k.b.first == 4);

        k.forces(3, -2, true);
        CHECK(maxAbs(k.F - 3*k.d) == 0);
        checkBalance(beams(), {0, 1, 0.623, 0.37, false, k.d}, k);
    }
}


TEST_CASE("pointContact: a parameter held at an end", "[contactKernel]")
{
    // B crosses beyond the end of A (x = 0.6 and -0.6; A ends at +-0.5):
    // the closest point of A is held at that end, the node forces on its
    // end node only
    for (const scalar x : {0.6, -0.6})
    {
        INFO("B at x = " << x);
        autoPtr<beamCollection> beams
        (
            makeBeams
            (
                beamEntries("A", 10, "(-0.5 0 0)", "(1 0 0)", 1, 0.01)
              + beamEntries("B", 10, "(" + std::to_string(x)
                  + " -0.37 0.025)", "(0 1 0)", 1, 0.02)
            )
        );
        const hermiteCentreline A((*beams)[0]), B((*beams)[1]);
        scalar s = 0.5 + 0.3*sign(x), u = 0.5;
        bool endA = false, endB = true;
        REQUIRE(pointContact::closestPoints(A, B, s, u, endA, endB));
        CHECK(endA);
        CHECK(!endB);
        CHECK(s == (x > 0 ? 1 : 0));
        CHECK(std::abs(u - 0.37) < 1e-14);

        pointContact k;
        k.evaluate(A, B, s, u, 0.01, 0.02, vector(0, 0, -1), endA, endB);
        CHECK(maxAbs(k.D - vector(0.5*sign(x) - x, 0, -0.025)) < 1e-14);
        CHECK(std::abs(k.gap - (Foam::sqrt(0.01 + sqr(0.025)) - 0.03))
            < 1e-14);
        CHECK(k.a.size == 1);
        CHECK(k.a.first == (x > 0 ? 11 : 0));
        k.forces(2, -1, true);
        CHECK(maxAbs(k.Fnode[0] - k.F) < 1e-15);
        CHECK(maxAbs(k.Cnode[0]) < 1e-15);
        checkBalance(beams(), {0, 1, s, u, false, k.d}, k);

        // Line contact: the projection of the cell centre of B next to
        // A's line (u = 0.35, held) onto A lies beyond A's end: refused
        scalar uHeld = 0.35, sA = 0.5 + 0.3*sign(x);
        CHECK
        (
            !pointContact::closestPoints(B, A, uHeld, sA, endB, endA, true)
        );
    }
}


TEST_CASE("pointContact: derivatives against finite differences",
    "[contactKernel]")
{
    Random rnd(17);

    SECTION("point contact at 60 degrees, deformed")
    {
        autoPtr<beamCollection> beams
        (
            makeBeams
            (
                beamEntries("A", 10, "(-0.5 0 0)", "(1 0 0)", 1, 0.01)
              + beamEntries("B", 10, "(-0.085 -0.355 0.025)",
                    "(0.5 0.8660254037844386 0)", 1, 0.02)
            )
        );
        for (label sample = 0; sample < 4; ++sample)
        {
            INFO("sample " << sample);
            randomState(rnd, beams()[0], 0.002, 0.15);
            randomState(rnd, beams()[1], 0.002, 0.15);
            const contactCase c{0, 1, 0.62, 0.41, false, vector(0, 0, -1)};
            bool ok = false;
            const pointContact k(kernel(beams(), c, true, ok));
            REQUIRE(ok);
            CHECK(!k.endA);
            CHECK(!k.endB);
            CHECK(k.nNodes == 4);
            checkBalance(beams(), c, k);
            checkDerivatives(beams(), c);
        }
    }

    SECTION("line contact: s held at a slave cell centre")
    {
        autoPtr<beamCollection> beams
        (
            makeBeams
            (
                beamEntries("A", 10, "(-0.5 0 0)", "(1 0 0)", 1, 0.01)
              + beamEntries("B", 10, "(-0.45 0.003 0.025)",
                    "(1 0.05 0.01)", 1, 0.02)
            )
        );
        for (label sample = 0; sample < 4; ++sample)
        {
            // The centre of cell 3 + sample, s = (c + 1/2) h
            const scalar sC = (3 + sample + 0.5)*0.1;
            INFO("sample " << sample << ", s = " << sC);
            randomState(rnd, beams()[0], 0.002, 0.15);
            randomState(rnd, beams()[1], 0.002, 0.15);
            const contactCase c{0, 1, sC, sC, true, vector(0, 0, -1)};
            bool ok = false;
            const pointContact k(kernel(beams(), c, true, ok));
            REQUIRE(ok);
            CHECK(k.endA);
            CHECK(!k.endB);

            // One node on A, the cell centre, without a couple
            CHECK(k.a.size == 1);
            CHECK(k.a.first == 4 + sample);
            CHECK(maxAbs(k.a.r - nodePosition(beams()[0], k.a.first))
                < 1e-15);
            CHECK(k.Cnode[0] == vector::zero);
            checkBalance(beams(), c, k);
            checkDerivatives(beams(), c);
        }
    }

    SECTION("self-contact: a figure-eight beam over itself")
    {
        // Lemniscate of Gerono x = a cos(th), y = a sin(th) cos(th),
        // raised by z = 0.025 th/pi: it crosses itself at th = pi/2 and
        // 3 pi/2 (x = y = 0), 0.025 apart; cell centres equally spaced in
        // th, tangent directors along dr/dth. The end nodes stay where
        // the reference puts them: the contact is far from both
        const label nCells = 40;
        const scalar a = 0.3, th0 = 0.3, L = 1.6575;
        autoPtr<beamCollection> beams
        (
            makeBeams
            (
                beamEntries("A", nCells, "(0.2866 0.0847 0.0024)",
                    "(1 0 0)", L, 0.01)
            )
        );
        beam& b = beams()[0];
        vectorField w(nCells), theta(nCells);
        const vector ex(1, 0, 0);
        forAll(w, i)
        {
            const scalar th =
                th0 + (constant::mathematical::twoPi - 2*th0)
               *(i + 0.5)/nCells;
            const vector r
            (
                a*std::cos(th), a*std::sin(th)*std::cos(th),
                0.025*th/constant::mathematical::pi
            );
            vector t
            (
                -a*std::sin(th), a*std::cos(2*th),
                0.025/constant::mathematical::pi
            );
            t /= mag(t);
            w[i] = r - b.r0()[i];
            const vector axis(ex ^ t);
            theta[i] = std::atan2(mag(axis), ex & t)*axis/mag(axis);
        }
        b.setState(w, theta);

        const scalar s0 = L*(0.5*constant::mathematical::pi - th0)
            /(constant::mathematical::twoPi - 2*th0);
        const contactCase c{0, 0, s0, L - s0, false, vector(0, 0, -1)};
        bool ok = false;
        const pointContact k(kernel(beams(), c, true, ok));
        REQUIRE(ok);
        CHECK(!k.endA);
        CHECK(!k.endB);
        CHECK(k.b.first > k.a.first + 5);
        CHECK(k.dist > 0.02);
        CHECK(k.dist < 0.03);
        CHECK(k.sinAngle() > 0.9);
        checkBalance(beams(), c, k);
        checkDerivatives(beams(), c);

        // A deformed state near it
        vectorField w2(w), theta2(theta);
        forAll(w2, i)
        {
            w2[i] += randomVector(rnd, 0.001);
            theta2[i] += randomVector(rnd, 0.05);
        }
        b.setState(w2, theta2);
        checkDerivatives(beams(), c);
    }
}


TEST_CASE
(
    "pointContact: an evaluation without forces defines the stencil's values",
    "[contactKernel]"
)
{
    autoPtr<beamCollection> beams(perpendicularBeams());
    const hermiteCentreline A((*beams)[0]), B((*beams)[1]);
    scalar s = 0.4, u = 0.6;
    bool endA = true, endB = true;
    REQUIRE(pointContact::closestPoints(A, B, s, u, endA, endB));

    // The kernel in memory of NaNs, as a pair's new storage may hold
    // anything (beamToBeamContact::track)
    alignas(pointContact) unsigned char memory[sizeof(pointContact)];
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t i = 0; i + sizeof(double) <= sizeof(memory);
        i += sizeof(double))
    {
        std::memcpy(memory + i, &nan, sizeof(double));
    }
    pointContact& k = *new (memory) pointContact;
    k.evaluate(A, B, s, u, 0.01, 0.02, vector(0, 0, 1), endA, endB);

    FixedList<vector, pointContact::maxNodes> dgdp, dgdpsi;
    k.gapGradient(dgdp, dgdpsi);
    bool defined = !k.forced && std::isfinite(mag(k.d + k.dFtdN));
    for (label n = 0; n < k.nNodes; ++n)
    {
        defined =
            defined && std::isfinite(k.W[n]) && std::isfinite(k.T[n])
         && std::isfinite(mag(k.t[n])) && std::isfinite(mag(dgdp[n]))
         && std::isfinite(mag(dgdpsi[n]));
    }
    INFO("dFtdN = " << str(k.dFtdN) << ", " << k.nNodes << " nodes");
    CHECK(defined);
    CHECK(k.dFtdN == vector::zero);
    k.~pointContact();
}


// ************************************************************************* //
