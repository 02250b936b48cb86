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
Class
    Foam::beamFace

Description
    Stress resultants on one beam face and their consistent linearisation.

    The face lies between a left node L and a right node R (cell centres, or
    a cell centre and an end-face node) a reference distance Lf apart, at the
    fraction gamma of the way from L. With theta = log(Lambda_L^T Lambda_R)
    (material relative rotation, objective):

        Lambda_f = Lambda_L exp(gamma theta),   r'_f = (r_R - r_L)/Lf,
        Gamma = Lambda_f^T r'_f - Gamma0,       K = theta/Lf - K0,
        n_f = Lambda_f C_N Gamma,               m_f = Lambda_f C_M K.

    The variations use the exact discrete forms with the left Jacobian J of
    the exponential map: dtheta = J(theta)^-1 Lambda_L^T (dpsi_R - dpsi_L),
    dpsi_f = dpsi_L + gamma Lambda_L J(gamma theta) dtheta. The derivatives
    of n_f, m_f and r'_f x n_f with respect to (dw, dpsi) of L and R are
    stored as 3x3 blocks.

SourceFiles
    beamFace.C

\*---------------------------------------------------------------------------*/

#ifndef beamFace_H
#define beamFace_H

#include "tensor.H"
#include "FixedList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class beamFace Declaration
\*---------------------------------------------------------------------------*/

class beamFace
{
public:

    //- Index of the unknown blocks: dw_L, dpsi_L, dw_R, dpsi_R
    enum unknown { wL = 0, psiL = 1, wR = 2, psiR = 3 };


    // Public Data

        //- Face rotation
        tensor Lambda;

        //- Centreline derivative r'_f
        vector dr;

        //- Material strains Gamma and K
        vector Gamma;
        vector K;

        //- Spatial force and moment resultants
        vector n;
        vector m;

        //- Derivatives of n, m and (r' x n) w.r.t. the unknown blocks
        FixedList<tensor, 4> dn;
        FixedList<tensor, 4> dm;
        FixedList<tensor, 4> drxn;


    // Member Functions

        //- Reference strains (Gamma0, K0) of a face, from reference nodes
        static void referenceStrains
        (
            const vector& rL,
            const tensor& LambdaL,
            const vector& rR,
            const tensor& LambdaR,
            const scalar Lf,
            const scalar gamma,
            vector& Gamma0,
            vector& K0
        );

        //- Evaluate resultants and, if jacobian, their derivatives
        void evaluate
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
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
