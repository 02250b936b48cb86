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

#include "pointContact.H"
#include "rotationTools.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::pointContact::trim(hermiteCentreline::point& pt)
{
    const auto unused = [&pt](const label i)
    {
        return pt.N[i] == 0 && pt.T[i] == 0;
    };
    label lo = 0, hi = pt.size;
    while (lo < hi - 1 && unused(lo))
    {
        ++lo;
    }
    while (hi - 1 > lo && unused(hi - 1))
    {
        --hi;
    }
    for (label i = lo; i < hi; ++i)
    {
        pt.N[i - lo] = pt.N[i];
        pt.dN[i - lo] = pt.dN[i];
        pt.T[i - lo] = pt.T[i];
        pt.dT[i - lo] = pt.dT[i];
        pt.t[i - lo] = pt.t[i];
    }
    pt.first += lo;
    pt.size = hi - lo;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::pointContact::evaluate
(
    const hermiteCentreline& A,
    const hermiteCentreline& B,
    const scalar s,
    const scalar u,
    const scalar RA,
    const scalar RB,
    const vector& nRef,
    const bool endOfA,
    const bool endOfB
)
{
    endA = endOfA;
    endB = endOfB;

    // No force yet (forces): nor its friction derivative, which the
    // nested update's stencil reads of every pair it updates, forced or
    // not (a pair read at a restart and not forced since had none)
    forced = false;
    dFtdN = Zero;
    A.evaluate(s, a);
    B.evaluate(u, b);
    if (endA)
    {
        trim(a);
    }
    if (endB)
    {
        trim(b);
    }

    D = a.r - b.r;
    dist = mag(D);
    sigma = ((D & nRef) < 0) ? -1 : 1;
    d = (dist > VSMALL) ? sigma*D/dist : nRef;
    gap = sigma*dist - RA - RB;

    nNodes = a.size + b.size;
    for (label i = 0; i < a.size; ++i)
    {
        W[i] = a.N[i];
        dW[i] = a.dN[i];
        T[i] = a.T[i];
        dT[i] = a.dT[i];
        t[i] = a.t[i];
    }
    for (label k = 0; k < b.size; ++k)
    {
        W[a.size + k] = -b.N[k];
        dW[a.size + k] = -b.dN[k];
        T[a.size + k] = -b.T[k];
        dT[a.size + k] = -b.dT[k];
        t[a.size + k] = b.t[k];
    }
}


void Foam::pointContact::sensitivities
(
    FixedList<vector, maxNodes>& dsdp,
    FixedList<vector, maxNodes>& dsdpsi,
    FixedList<vector, maxNodes>& dudp,
    FixedList<vector, maxNodes>& dudpsi
) const
{
    // The closest-point conditions: H (ds, du) = -(b1, b2) for
    // the free parameters (a parameter held at a curve end does not vary)
    scalar H[2][2];
    closestPointMatrix(a, b, H);
    scalar Hi[2][2] = {{0, 0}, {0, 0}};
    if (!endA && !endB)
    {
        const scalar det = H[0][0]*H[1][1] - H[0][1]*H[1][0];
        Hi[0][0] = H[1][1]/det;
        Hi[0][1] = -H[0][1]/det;
        Hi[1][0] = -H[1][0]/det;
        Hi[1][1] = H[0][0]/det;
    }
    else if (!endB)
    {
        Hi[1][1] = 1/H[1][1];
    }
    else if (!endA)
    {
        Hi[0][0] = 1/H[0][0];
    }
    for (label j = 0; j < nNodes; ++j)
    {
        // Variations of q1 = D . r_A' and q2 = D . r_B' with p_j, psi_j
        // (a . (dpsi x t) = dpsi . (t x a))
        const bool onA = (j < a.size);
        const vector b1p = W[j]*a.dr + (onA ? dW[j]*D : Zero);
        const vector b2p = W[j]*b.dr - (onA ? Zero : dW[j]*D);
        const vector b1psi =
            T[j]*(t[j] ^ a.dr) + (onA ? dT[j]*(t[j] ^ D) : Zero);
        const vector b2psi =
            T[j]*(t[j] ^ b.dr) - (onA ? Zero : dT[j]*(t[j] ^ D));
        dsdp[j] = -(Hi[0][0]*b1p + Hi[0][1]*b2p);
        dudp[j] = -(Hi[1][0]*b1p + Hi[1][1]*b2p);
        dsdpsi[j] = -(Hi[0][0]*b1psi + Hi[0][1]*b2psi);
        dudpsi[j] = -(Hi[1][0]*b1psi + Hi[1][1]*b2psi);
    }
}


Foam::scalar Foam::pointContact::sinAngle() const
{
    return mag(a.dr ^ b.dr)/max(mag(a.dr)*mag(b.dr), VSMALL);
}


void Foam::pointContact::forces
(
    const scalar f,
    const scalar df,
    const bool jac,
    const label nRows,
    const stick* st
)
{
    F = f*d;
    Ft = Zero;
    slip = false;
    dFtdN = Zero;
    forced = true;
    frictionLaw::result r;
    vector v(Zero);
    if (st)
    {
        v = stickForce(*st);
        st->law->returnMap(f, v - (d & v)*d, r);
        Ft = r.ft;
        slip = r.slip;
        dFtdN = r.dNormal;
        F += Ft;
    }
    for (label i = 0; i < nNodes; ++i)
    {
        Fnode[i] = W[i]*F;
        Cnode[i] = T[i]*(t[i] ^ F);
    }
    if (!jac)
    {
        return;
    }

    // dF/dD = K = k I + c d (x) d: normal stiffness and rotation of the
    // normal; K r' and K [t]x = k [t]x + c d (x) (d x t) in closed form
    const scalar k = f/(sigma*max(dist, VSMALL));
    const scalar c = df - k;
    const tensor K = k*tensor::I + c*(d*d);
    const vector Ka = k*a.dr + (c*(d & a.dr))*d;
    const vector Kb = k*b.dr + (c*(d & b.dr))*d;

    FixedList<vector, maxNodes> dsdp, dsdpsi, dudp, dudpsi;
    sensitivities(dsdp, dsdpsi, dudp, dudpsi);
    FixedList<tensor, maxNodes> dFp, dFpsi;
    for (label j = 0; j < nNodes; ++j)
    {
        // K dD, dD = W I - T [t]x + r_A' (x) ds - r_B' (x) du
        dFp[j] = W[j]*K;
        dFpsi[j] =
            -T[j]*(k*rotation::spin(t[j]) + c*(d*(d ^ t[j])));
        if (!endA)
        {
            dFp[j] += Ka*dsdp[j];
            dFpsi[j] += Ka*dsdpsi[j];
        }
        if (!endB)
        {
            dFp[j] -= Kb*dudp[j];
            dFpsi[j] -= Kb*dudpsi[j];
        }
    }
    if (st)
    {
        addFrictionDerivatives
        (
            *st, r, v, df, dsdp, dsdpsi, dudp, dudpsi, dFp, dFpsi
        );
    }
    for (label i = 0; i < min(nRows, nNodes); ++i)
    {
        const bool onA = (i < a.size);
        const FixedList<vector, maxNodes>& dparamp = onA ? dsdp : dudp;
        const FixedList<vector, maxNodes>& dparampsi = onA ? dsdpsi : dudpsi;
        const bool held = onA ? endA : endB;

        // A node without a couple: tangent weight zero and its parameter
        // held (a slave cell centre, a curve end)
        const bool couple = (T[i] != 0) || (dT[i] != 0 && !held);
        const tensor tx(T[i]*rotation::spin(t[i]));
        const vector dTtF(dT[i]*(t[i] ^ F));
        for (label j = 0; j < nNodes; ++j)
        {
            nodeBlock& B = dNode[i][j];
            B.Fp = W[i]*dFp[j];
            B.Fpsi = W[i]*dFpsi[j];
            if (!held)
            {
                B.Fp += dW[i]*(F*dparamp[j]);
                B.Fpsi += dW[i]*(F*dparampsi[j]);
            }
            if (couple)
            {
                B.Cp = (tx & dFp[j]) + dTtF*dparamp[j];
                B.Cpsi = (tx & dFpsi[j]) + dTtF*dparampsi[j];
            }
            else
            {
                B.Cp = Zero;
                B.Cpsi = Zero;
            }
        }
        // The couple turns with its tangent: d(t x F) = [F]x [t]x dpsi
        if (couple)
        {
            dNode[i][i].Cpsi += rotation::spin(F) & tx;
        }
    }
}


void Foam::pointContact::gapGradient
(
    FixedList<vector, maxNodes>& dgdp,
    FixedList<vector, maxNodes>& dgdpsi
) const
{
    // dg = d . dD (g = sigma |D| - R_A - R_B)
    FixedList<vector, maxNodes> dsdp, dsdpsi, dudp, dudpsi;
    sensitivities(dsdp, dsdpsi, dudp, dudpsi);
    const scalar da = d & a.dr;
    const scalar db = d & b.dr;
    for (label j = 0; j < nNodes; ++j)
    {
        dgdp[j] = W[j]*d + da*dsdp[j] - db*dudp[j];
        dgdpsi[j] = T[j]*(t[j] ^ d) + da*dsdpsi[j] - db*dudpsi[j];
    }
}


// ************************************************************************* //
