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
    Unit tests of the face interpolation Foam::beamFace
    (src/beamContact/beamFace/beamFace.H):
      - known values of referenceStrains and evaluate (straight, circular
        arc, axial stretch, uniform bending/twist);
      - objectivity: a rigid motion r -> Q r + c, Lambda -> Q Lambda of
        both nodes leaves Gamma and K unchanged and maps n, m, Lambda, r'
        to Q n, Q m, Q Lambda, Q r' (and the Jacobian blocks to Q J Q^T);
        a naive interpolation of rotation vectors is shown not to be.
    The Jacobian is tested in testBeamFaceJacobian.C.

\*---------------------------------------------------------------------------*/

#include "beamFaceTestTools.H"

#include <catch2/catch.hpp>

using namespace Foam;
using namespace Foam::unitTest;

// * * * * * * * * * * * * * * * * * Tests * * * * * * * * * * * * * * * * * //

TEST_CASE("beamFace known values", "[beamFace]")
{
    const scalar Lf = 0.4;
    const vector CN(1000, 400, 300);
    const vector CM(5, 3, 2);

    SECTION("straight reference")
    {
        // rR - rL = Lf e_x, identity rotations: Gamma0 = e_x, K0 = 0.
        // Only Lf/Lf = 1 and log(I) = 0 are computed: exact
        vector Gamma0, K0;
        beamFace::referenceStrains
        (
            vector::zero, tensor::I, vector(Lf, 0, 0), tensor::I,
            Lf, 0.5, Gamma0, K0
        );
        CHECK(maxAbs(Gamma0 - vector(1, 0, 0)) == 0);
        CHECK(maxAbs(K0) == 0);
    }

    SECTION("circular arc reference")
    {
        // Arc of curvature kappa about e_z through angle phi = kappa Lf:
        // chord = (sin phi, 1 - cos phi, 0)/kappa, Lambda_R = exp(phi e_z).
        // At gamma = 1/2 the face frame is exp(phi/2 e_z), which is along
        // the chord: Gamma0 = (2 sin(phi/2)/phi, 0, 0), K0 = (0, 0, kappa).
        // Round-off of O(1) quantities: tolerance 1e-14
        const scalar kappa = 1.7;
        const scalar phi = kappa*Lf;
        vector Gamma0, K0;
        beamFace::referenceStrains
        (
            vector::zero, tensor::I,
            vector(::sin(phi), 1 - ::cos(phi), 0)/kappa,
            rotation::exp(vector(0, 0, phi)),
            Lf, 0.5, Gamma0, K0
        );
        INFO("Gamma0 = " << str(Gamma0) << ", K0 = " << str(K0));
        CHECK(mag(Gamma0 - vector(2*::sin(0.5*phi)/phi, 0, 0)) < 1e-14);
        CHECK(mag(K0 - vector(0, 0, kappa)) < 1e-14);
    }

    SECTION("reference state is unstrained")
    {
        // evaluate at the very state given to referenceStrains repeats
        // the same operations: Gamma, K, n, m vanish to round-off
        // (tolerance 1e-14 relative to |Gamma0|, |K0|, |CN||Gamma0| ...)
        Random rnd(21);
        for (const scalar gamma : gammas)
        {
            for (label i = 0; i < 20; ++i)
            {
                faceSetup s;
                s.Lf = Lf; s.gamma = gamma; s.CN = CN; s.CM = CM;
                const faceState x(randomState(rnd, s, 1.0));
                beamFace::referenceStrains
                (
                    x.rL, x.LambdaL, x.rR, x.LambdaR, Lf, gamma,
                    s.Gamma0, s.K0
                );
                const beamFace f(evaluate(s, x, false));
                CHECK(mag(f.Gamma) <= 1e-14*mag(s.Gamma0));
                CHECK(mag(f.K) <= 1e-14*mag(s.K0));
                CHECK(mag(f.n) <= 1e-14*mag(CN)*mag(s.Gamma0));
                CHECK(mag(f.m) <= 1e-14*mag(CM)*mag(s.K0));
            }
        }
    }

    SECTION("axial stretch and uniform bending with twist")
    {
        // Straight unstressed reference (Gamma0 = e_x, K0 = 0).
        // Stretch by 10%: Gamma = (0.1, 0, 0), n = (0.1 EA, 0, 0), m = 0.
        // Rotate R by kappa Lf (kappa = (0.5, -1, 2)) at fixed chord:
        // K = kappa, m = exp(gamma Lf kappa) (CM * kappa) and, with the
        // face frame turned, Gamma = exp(gamma Lf kappa)^T e_x - e_x.
        // Round-off: relative tolerance 1e-13 (1.1 Lf/Lf - 1 alone has a
        // relative error of ~1e-15)
        faceSetup s;
        s.Lf = Lf; s.gamma = 0.3; s.CN = CN; s.CM = CM;
        s.Gamma0 = vector(1, 0, 0);
        s.K0 = Zero;

        const beamFace f1
        (
            evaluate
            (
                s,
                faceState
                {
                    vector::zero,
                    tensor::I,
                    vector(1.1*Lf, 0, 0),
                    tensor::I
                },
                false
            )
        );
        CHECK(mag(f1.Gamma - vector(0.1, 0, 0)) < 1e-13*0.1);
        CHECK(mag(f1.n - vector(0.1*CN.x(), 0, 0)) < 1e-13*0.1*CN.x());
        CHECK(mag(f1.m) == 0);

        const vector kappa(0.5, -1, 2);
        const beamFace f2
        (
            evaluate
            (
                s,
                faceState
                {
                    vector::zero, tensor::I,
                    vector(Lf, 0, 0), rotation::exp(Lf*kappa)
                },
                false
            )
        );
        const tensor Lambdaf(rotation::exp(s.gamma*Lf*kappa));
        const vector Gamma((Lambdaf.T() & vector(1, 0, 0)) - vector(1, 0, 0));
        INFO("K = " << str(f2.K) << ", m = " << str(f2.m));
        CHECK(mag(f2.K - kappa) < 1e-13*mag(kappa));
        CHECK(maxAbs(f2.Lambda - Lambdaf) < 1e-13);
        CHECK(mag(f2.Gamma - Gamma) < 1e-13);
        CHECK
        (
            mag(f2.m - (Lambdaf & vector(cmptMultiply(CM, kappa))))
          < 1e-13*mag(vector(cmptMultiply(CM, kappa)))
        );
        CHECK
        (
            mag(f2.n - (Lambdaf & vector(cmptMultiply(CN, Gamma))))
          < 1e-13*mag(CN)
        );
    }
}


TEST_CASE("beamFace is objective", "[beamFace]")
{
    // Under r -> Q r + c, Lambda -> Q Lambda:
    //   theta = log(Lambda_L^T Q^T Q Lambda_R) changes only by the
    //   round-off of Q^T Q = I (a few eps), so Gamma, K are unchanged and
    //   n, m, Lambda, r' map to Q n, ... up to round-off of O(1)
    //   quantities times their scale (|r'| + |Gamma0| for Gamma and n,
    //   |theta|/Lf + |K0| for K and m). Relative tolerance 1e-12: round-off
    //   is ~1e-15, a non-objective interpolation gives O(1e-2) or more
    //   (see the naive interpolation below).
    const scalar tol = 1e-12;
    Random rnd(22);

    scalar naiveMax = 0;

    for (const scalar gamma : gammas)
    {
        for (label i = 0; i < 50; ++i)
        {
            const faceSetup s(randomSetup(rnd, gamma));
            const faceState x
            (
                randomState(rnd, s, rnd.position<scalar>(0.1, 3))
            );
            const tensor Q(randomRotation(rnd));
            const vector c(randomVector(rnd, 10));
            const faceState y(moved(x, Q, c));

            const beamFace f(evaluate(s, x, true));
            const beamFace g(evaluate(s, y, true));

            const scalar sG = mag(f.dr) + mag(s.Gamma0);
            const scalar sK = mag(f.K + s.K0) + mag(s.K0);
            INFO
            (
                "gamma = " << gamma << ", sample " << i
             << "\nGamma = " << str(f.Gamma) << " vs " << str(g.Gamma)
             << "\nK = " << str(f.K) << " vs " << str(g.K)
            );

            CHECK(mag(g.Gamma - f.Gamma) <= tol*sG);
            CHECK(mag(g.K - f.K) <= tol*sK);
            CHECK(mag(g.dr - (Q & f.dr)) <= tol*mag(f.dr));
            CHECK(maxAbs(g.Lambda - (Q & f.Lambda)) <= tol);
            CHECK(mag(g.n - (Q & f.n)) <= tol*cmptMax(s.CN)*sG);
            CHECK(mag(g.m - (Q & f.m)) <= tol*cmptMax(s.CM)*sK);

            // Jacobian blocks: dw, dpsi and (n, m, r' x n) are all spatial
            // vectors, so J -> Q J Q^T. Relative to the largest block entry
            FixedList<tensor, 4> Qdn, Qdm, Qdrxn;
            forAll(Qdn, k)
            {
                Qdn[k] = Q & f.dn[k] & Q.T();
                Qdm[k] = Q & f.dm[k] & Q.T();
                Qdrxn[k] = Q & f.drxn[k] & Q.T();
            }
            CHECK(maxDiff(g.dn, Qdn) <= tol*maxAbs(f.dn));
            CHECK(maxDiff(g.dm, Qdm) <= tol*maxAbs(f.dm));
            CHECK(maxDiff(g.drxn, Qdrxn) <= tol*maxAbs(f.drxn));

            // Contrast: interpolating the rotation vectors,
            // Lambda_f = exp((1 - gamma) log Lambda_L + gamma log Lambda_R),
            // is not objective (except at gamma = 0, 1); record the change
            // of its shear/stretch strain Lambda_f^T r' under the motion
            const auto naiveGamma = [&](const faceState& z)
            {
                const tensor LambdaN
                (
                    rotation::exp
                    (
                        (1 - gamma)*rotation::log(z.LambdaL)
                      + gamma*rotation::log(z.LambdaR)
                    )
                );
                return vector(LambdaN.T() & ((z.rR - z.rL)/s.Lf));
            };
            naiveMax = Foam::max
            (
                naiveMax,
                mag(naiveGamma(y) - naiveGamma(x))/sG
            );
        }
    }

    // The motions used are far from trivial: the naive interpolation
    // changes its strain by O(0.1-1) relative (threshold 1e-2, 10^10
    // times the tolerance of the objectivity checks)
    INFO("naive interpolation: max relative change of strain " << naiveMax);
    CHECK(naiveMax > 1e-2);
}


// ************************************************************************* //
