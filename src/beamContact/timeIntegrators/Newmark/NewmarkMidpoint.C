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
    Average acceleration as the implicit midpoint rule (Newmark.H): the
    forces at the midpoint state, the chain rule of their blocks, the
    inertia as the momentum change over the step.

\*---------------------------------------------------------------------------*/

#include "Newmark.H"
#include "rotationTools.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::timeIntegrators::Newmark::midpointFraction
(
    const scalar alphaM,
    const scalar alphaF,
    const scalar beta,
    const scalar gamma
)
{
    return (beta == 0.25 && gamma == 0.5 && alphaM == alphaF) ? 0.5 : 1;
}


void Foam::timeIntegrators::Newmark::addMidpoint
(
    beamSystem& system,
    const beam& b,
    const label i,
    const scalar dt,
    const bool jac
) const
{
    // R = f_{n+1/2} - (p_{n+1} - p_n)/dt - c (p_{n+1} + p_n)/2 with p = m v
    // and the spatial section momentum pi = Lambda J W
    const label c = b.start() + i;
    const vector& Theta = ThetaIter_[c];
    const scalar dt2 = dt*dt;

    // The velocities of the iterate (as state(): its accelerations are
    // not needed here)
    const vector& vn = v_[c];
    const vector& Wn = W_[c];
    const vector a =
        (b.w()[i] - w0_[c] - dt*vn - dt2*(0.5 - beta_)*a_[c])/(beta_*dt2);
    const vector v = vn + dt*((1 - gamma_)*a_[c] + gamma_*a);
    const vector A = (Theta - dt*Wn - dt2*(0.5 - beta_)*A_[c])/(beta_*dt2);
    const vector W = Wn + dt*((1 - gamma_)*A_[c] + gamma_*A);

    const scalar m = mass_[c];
    const vector& J = inertia_[c];
    const scalar k = 1/dt + 0.5*damping_[c];
    const tensor& Lambda = b.Lambda()[i];
    const tensor& Lambda0 = Lambda0_[c];
    const vector pi = Lambda & vector(cmptMultiply(J, W));
    const vector pi0 = Lambda0 & vector(cmptMultiply(J, Wn));
    system.addResidual
    (
        c,
        -m*((v - vn)/dt + 0.5*damping_[c]*(v + vn)),
        -((pi - pi0)/dt + 0.5*damping_[c]*(pi + pi0))
    );

    if (jac)
    {
        // dv/dw = c2 I, dW = c2 Jl(Theta)^-1 Lambda_n^T dpsi and
        // dLambda = spin(dpsi) Lambda: dpi = c2 Lambda J Jl(Theta)^-1
        // Lambda_n^T dpsi - spin(pi) dpsi, the product taken as Lambda
        // (J (Jl^-1 Lambda_n^T)), J scaling the rows
        const scalar c2 = gamma_/(beta_*dt);
        const tensor M
        (
            rotation::timesTransposed
            (
                rotation::leftJacobianInverse(Theta),
                Lambda0
            )
        );
        const tensor JM
        (
            J.x()*M.xx(), J.x()*M.xy(), J.x()*M.xz(),
            J.y()*M.yx(), J.y()*M.yy(), J.y()*M.yz(),
            J.z()*M.zx(), J.z()*M.zy(), J.z()*M.zz()
        );
        beamSystem::block& B = system(c, c);
        B.nw -= m*c2*k*tensor::I;
        B.mpsi += k*(rotation::spin(pi) - c2*(Lambda & JM));
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::timeIntegrators::Newmark::evaluationTime
(
    const scalar t
) const
{
    return (t > t0_ && s_ < 1) ? t0_ + s_*(t - t0_) : t;
}


Foam::scalar Foam::timeIntegrators::Newmark::evaluationFraction
(
    const scalar t
) const
{
    return t > t0_ ? s_ : 1;
}


void Foam::timeIntegrators::Newmark::toEvaluationState
(
    beamCollection& beams,
    const scalar t
)
{
    evaluating_ = (t > t0_ && s_ < 1);
    if (!evaluating_)
    {
        return;
    }
    // The midpoint w_n + s (w - w_n), Lambda_n exp(s Theta), and the map
    // of the rotation increments, D = Lambda_n Jl(s Theta) s Jl(Theta)^-1
    // Lambda_n^T, which for s = 1/2 is (I + Lambda_{n+1/2} Lambda_n^T)^-1
    // (from exp(Theta) = exp(Theta/2)^2: Jl(Theta) = (I + exp(Theta/2))
    // Jl(Theta/2)/2), the only fraction s < 1 (midpointFraction)
    for (beam& b : beams)
    {
        vectorField& w = b.wRef();
        tensorField& Lambda = b.LambdaRef();
        forAll(w, i)
        {
            const label c = b.start() + i;
            wIter_[c] = w[i];
            LambdaIter_[c] = Lambda[i];
            const vector Theta = increment(b, i);
            ThetaIter_[c] = Theta;
            w[i] = w0_[c] + s_*(w[i] - w0_[c]);
            Lambda[i] = Lambda0_[c] & rotation::exp(s_*Theta);

            // In closed form: (I + exp(phi))^-1 = (I - tan(|phi|/2)/|phi|
            // spin(phi))/2 (its eigenvalues 1/2 and 1/(1 + e^(+-i|phi|)))
            // with phi = Theta/2, turned by Lambda_n
            const scalar t = mag(Theta);
            const scalar k =
                t < 1e-3 ? 0.125 + t*t/384 : 0.5*::tan(0.25*t)/t;
            DIter_[c] =
                0.5*tensor::I - k*rotation::spin(Lambda0_[c] & Theta);
        }
    }
}


void Foam::timeIntegrators::Newmark::fromEvaluationState
(
    beamCollection& beams,
    beamSystem& system,
    const bool jac,
    const scalar t
)
{
    if (!evaluating_)
    {
        return;
    }
    evaluating_ = false;
    for (beam& b : beams)
    {
        vectorField& w = b.wRef();
        tensorField& Lambda = b.LambdaRef();
        forAll(w, i)
        {
            const label c = b.start() + i;
            w[i] = wIter_[c];
            Lambda[i] = LambdaIter_[c];
        }
    }
    if (!jac)
    {
        return;
    }
    // D = I/2 + spin(q) (toEvaluationState): X D has the rows x of X
    // turned into x/2 + x ^ q
    const auto timesD = [](const tensor& X, const vector& q)
    {
        return tensor
        (
            0.5*X.xx() + X.xy()*q.z() - X.xz()*q.y(),
            0.5*X.xy() + X.xz()*q.x() - X.xx()*q.z(),
            0.5*X.xz() + X.xx()*q.y() - X.xy()*q.x(),
            0.5*X.yx() + X.yy()*q.z() - X.yz()*q.y(),
            0.5*X.yy() + X.yz()*q.x() - X.yx()*q.z(),
            0.5*X.yz() + X.yx()*q.y() - X.yy()*q.x(),
            0.5*X.zx() + X.zy()*q.z() - X.zz()*q.y(),
            0.5*X.zy() + X.zz()*q.x() - X.zx()*q.z(),
            0.5*X.zz() + X.zx()*q.y() - X.zy()*q.x()
        );
    };
    // Every block in place: one the assembly did not use stays unused
    UList<beamSystem::block>& blocks = system.blocks();
    forAll(blocks, k)
    {
        beamSystem::block& B = blocks[k];
        const tensor& D = DIter_[system.positions()[k].second()];
        const vector q(D.zy(), D.xz(), D.yx());
        B.nw *= s_;
        B.mw *= s_;
        B.npsi = timesD(B.npsi, q);
        B.mpsi = timesD(B.mpsi, q);
    }
}


// ************************************************************************* //
