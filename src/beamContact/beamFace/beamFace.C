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

#include "beamFace.H"
#include "rotationTools.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::beamFace::referenceStrains
(
    const vector& rL,
    const tensor& LambdaL,
    const vector& rR,
    const tensor& LambdaR,
    const scalar Lf,
    const scalar gamma,
    vector& Gamma0,
    vector& K0
)
{
    const vector theta = rotation::log(LambdaL.T() & LambdaR);
    const tensor Lambdaf = LambdaL & rotation::exp(gamma*theta);
    Gamma0 = Lambdaf.T() & ((rR - rL)/Lf);
    K0 = theta/Lf;
}


void Foam::beamFace::evaluate
(
    const vector& rL,
    const tensor& LambdaL,
    const vector& rR,
    const tensor& LambdaR,
    const scalar Lf,
    const scalar gamma,
    const vector& Gamma0,
    const vector& K0,
    const vector& CN,
    const vector& CM,
    const bool jacobian
)
{
    using rotation::spin;

    // exp(gamma theta), and for the Jacobian J(gamma theta), J^-1(theta)
    const vector theta = rotation::log(LambdaL.T() & LambdaR);
    tensor E, J, Jinv;
    if (jacobian)
    {
        rotation::halfAngleMaps(theta, gamma, E, J, Jinv);
    }
    else
    {
        E = rotation::exp(gamma*theta);
    }
    Lambda = LambdaL & E;
    dr = (rR - rL)/Lf;

    Gamma = (Lambda.T() & dr) - Gamma0;
    K = theta/Lf - K0;

    n = Lambda & vector(cmptMultiply(CN, Gamma));
    m = Lambda & vector(cmptMultiply(CM, K));

    if (!jacobian)
    {
        return;
    }

    // Spatial stiffness c = Lambda diag(C) Lambda^T
    const tensor CNd(CN.x(), 0, 0, 0, CN.y(), 0, 0, 0, CN.z());
    const tensor CMd(CM.x(), 0, 0, 0, CM.y(), 0, 0, 0, CM.z());
    const tensor cn = Lambda & CNd & Lambda.T();

    // dtheta = D (dpsi_R - dpsi_L);  dpsi_f = (I - B) dpsi_L + B dpsi_R
    const tensor D = Jinv & LambdaL.T();
    const tensor B = gamma*(LambdaL & J & D);
    const tensor IB = tensor::I - B;

    const tensor nHat = spin(n);
    const tensor mHat = spin(m);
    const tensor drHat = spin(dr);

    // dn = Apsi dpsi_f + cn dr'
    const tensor Apsi = -nHat + (cn & drHat);
    dn[wL] = -cn/Lf;
    dn[wR] = cn/Lf;
    dn[psiL] = Apsi & IB;
    dn[psiR] = Apsi & B;

    // dm = -mHat dpsi_f + Lambda C_M dtheta/Lf
    const tensor G = (Lambda & CMd & D)/Lf;
    dm[wL] = Zero;
    dm[wR] = Zero;
    dm[psiL] = -(mHat & IB) - G;
    dm[psiR] = -(mHat & B) + G;

    // d(r' x n) = -nHat dr' + drHat dn
    drxn[wL] = nHat/Lf + (drHat & dn[wL]);
    drxn[wR] = -nHat/Lf + (drHat & dn[wR]);
    drxn[psiL] = drHat & dn[psiL];
    drxn[psiR] = drHat & dn[psiR];
}


// ************************************************************************* //
