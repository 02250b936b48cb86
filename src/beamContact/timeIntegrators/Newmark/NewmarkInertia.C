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

\*---------------------------------------------------------------------------*/

#include "Newmark.H"
#include "rotationTools.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::timeIntegrators::Newmark::addTo
(
    beamSystem& system,
    const scalar t,
    const bool jac
) const
{
    // At the state n itself (an evaluation outside a step) there is no
    // step and nothing to add
    if (!(t > t0_))
    {
        return;
    }
    const scalar dt = t - t0_;
    // (a parallel run: the cells whose rows this rank assembles; the
    // residuals are summed over the ranks after it)
    if (s_ < 1)
    {
        forAll(beams_, bi)
        {
            const beam& b = beams_[bi];
            for (label i = 0; i < b.nCells() && beams_.assembles(bi); ++i)
            {
                if (beams_.ownsRow(b.start() + i))
                {
                    addMidpoint(system, b, i, dt, jac);
                }
            }
        }
        return;
    }
    const scalar c1 = (1 - alphaM_)/((1 - alphaF_)*beta_*dt*dt);
    const scalar c2 = gamma_/(beta_*dt);

    forAll(beams_, bi)
    {
        const beam& b = beams_[bi];
        for (label i = 0; i < b.nCells() && beams_.assembles(bi); ++i)
        {
            const label c = b.start() + i;
            if (!beams_.ownsRow(c))
            {
                continue;
            }
            const vector Theta(increment(b, i));
            vector v, vDot, a, W, WDot, A;
            state(b, i, dt, Theta, v, vDot, a, W, WDot, A);

            const scalar m = mass_[c];
            const vector& J = inertia_[c];
            const scalar cm = damping_[c];
            const tensor& Lambda = b.Lambda()[i];

            const vector JW = cmptMultiply(J, W);
            const vector mI =
                Lambda & (vector(cmptMultiply(J, WDot)) + (W ^ JW) + cm*JW);
            system.addResidual(c, -m*(vDot + cm*v), -mI);

            if (jac)
            {
                // dg = c1 J + c2 (spin(W) J - spin(J W) + c J), spin(W) J
                // as the columns of spin(W) scaled by J; the block's chain
                // Lambda dg Jl^-1(Theta) Lambda_n^T as Lambda (dg (Jl^-1
                // Lambda_n^T))
                const tensor SW(rotation::spin(W));
                const tensor dg =
                    (c1 + c2*cm)*diagonal(J)
                  + c2
                   *(
                        tensor
                        (
                            SW.xx()*J.x(), SW.xy()*J.y(), SW.xz()*J.z(),
                            SW.yx()*J.x(), SW.yy()*J.y(), SW.yz()*J.z(),
                            SW.zx()*J.x(), SW.zy()*J.y(), SW.zz()*J.z()
                        )
                      - rotation::spin(JW)
                    );
                beamSystem::block& B = system(c, c);
                B.nw -= m*(c1 + cm*c2)*tensor::I;
                B.mpsi +=
                    rotation::spin(mI)
                  - (
                        Lambda
                      & (
                            dg
                          & rotation::timesTransposed
                            (
                                rotation::leftJacobianInverse(Theta),
                                Lambda0_[c]
                            )
                        )
                    );
            }
        }
    }
}


// ************************************************************************* //
