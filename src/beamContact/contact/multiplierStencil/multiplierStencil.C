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

#include "multiplierStencil.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::multiplierStencil::multiplierStencil()
{
    clear();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::multiplierStencil::clear()
{
    force_.clear();
    gap_.clear();
    force_.append(0);
    gap_.append(0);
    forceCell_.clear();
    Fn_.clear();
    Mn_.clear();
    gapCell_.clear();
    Gw_.clear();
    Gpsi_.clear();
}


void Foam::multiplierStencil::endContact()
{
    force_.append(forceCell_.size());
    gap_.append(gapCell_.size());
}


void Foam::multiplierStencil::addForce
(
    const label cell,
    const vector& Fn,
    const vector& Mn
)
{
    forceCell_.append(cell);
    Fn_.append(Fn);
    Mn_.append(Mn);
}


void Foam::multiplierStencil::addGap
(
    const label cell,
    const vector& Gw,
    const vector& Gpsi
)
{
    gapCell_.append(cell);
    Gw_.append(Gw);
    Gpsi_.append(Gpsi);
}


void Foam::multiplierStencil::forces
(
    const scalarUList& v,
    List<vector>& Rn,
    List<vector>& Rm
) const
{
    forAll(v, j)
    {
        for (label e = force_[j]; e < force_[j + 1]; ++e)
        {
            Rn[forceCell_[e]] += v[j]*Fn_[e];
            Rm[forceCell_[e]] += v[j]*Mn_[e];
        }
    }
}


void Foam::multiplierStencil::gapChanges
(
    const UList<vector>& dw,
    const UList<vector>& dpsi,
    scalarField& dg
) const
{
    dg.setSize(size());
    forAll(dg, j)
    {
        dg[j] = 0;
        for (label e = gap_[j]; e < gap_[j + 1]; ++e)
        {
            const label c = gapCell_[e];
            dg[j] += (Gw_[e] & dw[c]) + (Gpsi_[e] & dpsi[c]);
        }
    }
}


void Foam::multiplierStencil::addProducts
(
    const scalarUList& c,
    beamSystem& system
) const
{
    forAll(c, j)
    {
        if (c[j] == 0)
        {
            continue;
        }
        for (label e = force_[j]; e < force_[j + 1]; ++e)
        {
            if (!system.ownsRow(forceCell_[e]))
            {
                continue;
            }
            const vector cFn(c[j]*Fn_[e]);
            const vector cMn(c[j]*Mn_[e]);
            for (label f = gap_[j]; f < gap_[j + 1]; ++f)
            {
                beamSystem::block& B = system(forceCell_[e], gapCell_[f]);
                B.nw -= cFn*Gw_[f];
                B.npsi -= cFn*Gpsi_[f];
                B.mw -= cMn*Gw_[f];
                B.mpsi -= cMn*Gpsi_[f];
            }
        }
    }
}


// ************************************************************************* //
