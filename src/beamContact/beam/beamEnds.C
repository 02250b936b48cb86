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

#include "beam.H"
#include "beamEndFvPatchVectorField.H"
#include "rotationTools.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::beam::setEnds
(
    const beamEndFvPatchVectorField& wStart,
    const beamEndFvPatchVectorField& wEnd,
    const beamEndFvPatchVectorField& thetaStart,
    const beamEndFvPatchVectorField& thetaEnd
)
{
    endW_[0] = &wStart;
    endW_[1] = &wEnd;
    endTheta_[0] = &thetaStart;
    endTheta_[1] = &thetaEnd;
}


void Foam::beam::updateEnd
(
    const label e,
    const scalar t,
    const scalar tPrescribed
)
{
    using rotation::spin;

    // The end node lies half a cell beyond the end cell: sigma = -1 at the
    // start (node left of the face), +1 at the end (node right of it)
    const scalar sigma = (e == 0) ? -1 : 1;
    const label cell = (e == 0) ? 0 : nCells_ - 1;
    const label fi = (e == 0) ? 0 : nCells_;
    const scalar Lf = 0.5*dL_;

    const vector& CN = section_.CN();
    const vector& CM = section_.CM();
    const tensor CNinv(1/CN.x(), 0, 0, 0, 1/CN.y(), 0, 0, 0, 1/CN.z());
    const tensor CMinv(1/CM.x(), 0, 0, 0, 1/CM.y(), 0, 0, 0, 1/CM.z());

    const tensor& LambdaC = Lambda_[cell];
    const vector rC = r0_[cell] + w_[cell];

    endNode& b = end_[e];
    const beamEndFvPatchVectorField& bcW = *endW_[e];
    const beamEndFvPatchVectorField& bcTheta = *endTheta_[e];

    // Rotation: prescribed, or from the moment m_b = sigma*M:
    // phi = Lf (K0 + C_M^-1 Lambda_b^T m_b), Lambda_b = Lambda_C exp(sigma phi)
    tensor P(Zero);
    b.dwPrescribed = Zero;
    b.dpsiPrescribed = Zero;
    if (bcTheta.fixesValue())
    {
        const tensor R(rotation::exp(bcTheta.function(tPrescribed)));
        b.Lambda = R & Lambda0End_[e];
        if (tPrescribed != t)
        {
            b.dpsiPrescribed =
                rotation::log(rotation::exp(bcTheta.function(t)) & R.T());
        }
    }
    else
    {
        // Solve g(phi) = phi - Lf (K0 + C_M^-1 Lambda_b(phi)^T m_b) = 0 by
        // Newton: dg/dphi = I - sigma Q Lambda_C J(sigma phi)
        const vector mb = sigma*bcTheta.function(t);
        vector phi = Lf*K0_[fi];
        scalar residual = GREAT;
        for (label iter = 0; iter < 50; ++iter)
        {
            b.Lambda = LambdaC & rotation::exp(sigma*phi);
            const vector g =
                phi - Lf*(K0_[fi] + (CMinv & (b.Lambda.T() & mb)));
            const tensor Q = Lf*(CMinv & b.Lambda.T() & spin(mb));
            const tensor dg =
                tensor::I
              - sigma*(Q & LambdaC & rotation::leftJacobian(sigma*phi));
            const vector dphi = -(inv(dg) & g);
            phi += dphi;
            residual = mag(g);
            if (mag(dphi) < 1e-15*(1 + mag(phi)))
            {
                break;
            }
        }
        b.Lambda = LambdaC & rotation::exp(sigma*phi);

        if (!(residual < 1e-10*(1 + mag(phi))))
        {
            endsConverged_ = false;
        }
        if (!endsConverged_ && !endWarned_)
        {
            endWarned_ = true;
            WarningInFunction
                << "The rotation of the " << (e == 0 ? "start" : "end")
                << " node of beam " << name_ << " under its end moment did"
                << " not converge (residual " << residual << ", half-cell"
                << " rotation " << mag(phi) << " rad) at time " << t
                << ": the Newton step cannot converge while it does not;"
                << " refine the mesh near that end or take smaller steps"
                << endl;
        }

        // dpsi_b = dpsi_C + sigma Lambda_C J(sigma phi) dphi,
        // dphi = Q dpsi_b
        const tensor Q = Lf*(CMinv & b.Lambda.T() & spin(mb));
        P = inv
        (
            tensor::I
          - sigma*(LambdaC & rotation::leftJacobian(sigma*phi) & Q)
        );
    }
    b.Gpsipsi = P;

    // Position: prescribed, or from the force n_b (dead or follower):
    // r' = Lambda_b (Gamma0 + C_N^-1 Lambda_b^T n_b), r_b = r_C + sigma Lf r'
    if (bcW.fixesValue())
    {
        b.r = r0End_[e] + bcW.function(tPrescribed);
        b.Gww = Zero;
        b.Gwpsi = Zero;
        if (tPrescribed != t)
        {
            b.dwPrescribed = bcW.function(t) - bcW.function(tPrescribed);
        }
    }
    else
    {
        const vector F = bcW.function(t);
        const bool follower = bcW.follower();
        const vector nb =
            sigma*(follower ? (b.Lambda & (Lambda0End_[e].T() & F)) : F);

        const vector dr =
            b.Lambda & (Gamma0_[fi] + (CNinv & (b.Lambda.T() & nb)));
        b.r = rC + sigma*Lf*dr;

        tensor Y = -spin(dr);
        if (!follower)
        {
            Y += b.Lambda & CNinv & b.Lambda.T() & spin(nb);
        }
        b.Gww = tensor::I;
        b.Gwpsi = sigma*Lf*(Y & P);

        // The end position follows a prescribed change of the end rotation
        b.dwPrescribed = sigma*Lf*(Y & b.dpsiPrescribed);
    }
}


// ************************************************************************* //
