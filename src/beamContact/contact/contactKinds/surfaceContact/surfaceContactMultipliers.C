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
    The pairs as the constraints of their enforcement (multiplierUpdates.H:
    the active set, the multipliers inside Newton or nested).

\*---------------------------------------------------------------------------*/

#include "surfaceContact.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::label Foam::surfaceContact::nConstraints() const
{
    return pairs_.size();
}


const Foam::beamContactLaw& Foam::surfaceContact::law(const label i) const
{
    return surfaces_[pairs_[i].surface].law();
}


bool Foam::surfaceContact::valid(const label i) const
{
    return pairs_[i].valid;
}


bool Foam::surfaceContact::active(const label i) const
{
    return pairs_[i].active;
}


Foam::scalar Foam::surfaceContact::gap(const label i) const
{
    return pairs_[i].gap;
}


Foam::scalar Foam::surfaceContact::lambda(const label i) const
{
    return pairs_[i].lambda;
}


void Foam::surfaceContact::set
(
    const label i,
    const bool active,
    const scalar lambda
)
{
    pair& p = pairs_[i];
    p.active = active;
    p.lambda = lambda;
    if (p.active && p.valid)
    {
        setForce(p);
    }
}


Foam::scalar Foam::surfaceContact::stiffness(const label i) const
{
    return shortWaveStiffness(beams_[pairs_[i].beam]);
}


Foam::scalar Foam::surfaceContact::radius(const label i) const
{
    return beams_[pairs_[i].beam].section().radius();
}


void Foam::surfaceContact::stencils
(
    const labelUList& due,
    multiplierStencil& S
) const
{
    // The line force f n on the cell centre (a node of the beam: no
    // moment), f L_C per unit multiplier (and its friction on the cone);
    // the gap, the distance of the centre from the surface minus the
    // radius, changes by n . dw
    S.clear();
    for (const label i : due)
    {
        const pair& p = pairs_[i];
        const label c = beams_[p.beam].start() + p.cell;
        const vector& n = p.nearest.n;

        // On the cone the tangential force grows with the normal force
        // (friction): df_T/df_N
        vector dF(n);
        const frictionLaw* fr = surfaces_[p.surface].friction();
        if (fr && p.active)
        {
            vector v;
            frictionLaw::result r;
            stick(p, *fr, v, r);
            dF += r.dNormal;
        }
        S.addForce(c, beams_[p.beam].cellLength()*dF, vector::zero);
        S.addGap(c, n, vector::zero);
        S.endContact();
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::surfaceContact::updateMultipliersInside(const label iteration)
{
    enforcement_.inside(*this, iteration);
}


Foam::contactKind::nestedUpdate
Foam::surfaceContact::updateMultipliersNested
(
    beamLinearSolver& solver,
    const beamSystem& system,
    List<vector>& dw,
    List<vector>& dpsi
)
{
    return enforcement_.nested(*this, solver, system, dw, dpsi);
}


// ************************************************************************* //
