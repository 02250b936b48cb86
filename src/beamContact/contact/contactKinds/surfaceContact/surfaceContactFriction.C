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

#include "surfaceContact.H"
#include "StringStream.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::surfaceContact::stick
(
    const pair& p,
    const frictionLaw& fr,
    vector& v,
    frictionLaw::result& r
) const
{
    // The spring from the stick point, projected on the tangent plane
    const scalar LC = beams_[p.beam].cellLength();
    const vector& n = p.nearest.n;
    v = p.ft0 - (LC*fr.penalty())*(p.x - p.x0);
    fr.returnMap
    (
        LC*surfaces_[p.surface].law().force(p.gap, p.lambda),
        v - (n & v)*n,
        r
    );
}


void Foam::surfaceContact::addFrictionBlock
(
    const pair& p,
    tensor& dFdw
) const
{
    const frictionLaw* fr = surfaces_[p.surface].friction();
    if (!fr)
    {
        return;
    }
    vector v;
    frictionLaw::result r;
    stick(p, *fr, v, r);

    const scalar LC = beams_[p.beam].cellLength();
    const vector& n = p.nearest.n;
    const tensor& H = p.nearest.H;

    // df_tr/dx = -L_C eps_T P - (n . v) H - n (x) (H v), df_N/dx = L_C f' n
    const tensor dTrial
    (
        -(LC*fr->penalty())*(tensor::I - n*n) - (n & v)*H - n*(v & H)
    );
    const vector dNormal
    (
        LC*surfaces_[p.surface].law().stiffness(p.gap, p.lambda)*n
    );
    dFdw += (r.dTrial & dTrial) + r.dNormal*dNormal;
}


bool Foam::surfaceContact::friction() const
{
    for (const rigidSurface& S : surfaces_)
    {
        if (S.friction())
        {
            return true;
        }
    }
    return false;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::string Foam::surfaceContact::diagnosis() const
{
    // Only a compressed contact on the cone is evidence: one without
    // normal force (a beam laid onto the surface, not yet pressed) has a
    // cone of radius zero and no tangential force
    label nFriction = 0, nSlip = 0;
    const pair* first = nullptr;
    for (const pair& p : pairs_)
    {
        if (p.active && p.valid && surfaces_[p.surface].friction())
        {
            ++nFriction;
            const beamContactLaw& L = surfaces_[p.surface].law();
            if (p.slip && L.force(p.gap, p.lambda) > 0)
            {
                first = first ? first : &p;
                ++nSlip;
            }
        }
    }
    if (!first)
    {
        return string();
    }
    OStringStream os;
    os  << nSlip << " of the " << nFriction << " contacts with friction"
        << " slide on the Coulomb cone at the last iterate (the first: cell "
        << first->cell << " of beam " << beams_[first->beam].name()
        << " on surface " << surfaces_[first->surface].name() << "): there"
        << " may be no equilibrium with friction on this path, where the"
        << " tangential load exceeds mu times the normal force (a beam on a"
        << " plane tilted by more than atan(mu) slides away, which a static"
        << " run cannot follow)";
    return os.str();
}


// ************************************************************************* //
