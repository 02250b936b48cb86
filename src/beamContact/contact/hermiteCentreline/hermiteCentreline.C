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

#include "hermiteCentreline.H"
#include "beam.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::hermiteCentreline::hermiteCentreline(const beam& b)
:
    h_(b.cellLength()),
    nCells_(b.nCells()),
    s_(nCells_ + 2),
    p_(nCells_ + 2),
    m_(nCells_ + 2)
{
    s_[0] = 0;
    for (label j = 1; j <= nCells_; ++j)
    {
        s_[j] = (j - 0.5)*h_;
    }
    s_[nCells_ + 1] = nCells_*h_;

    update(b);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::hermiteCentreline::update(const beam& b)
{
    // The beam's nodes: positions and tangent directors Lambda E1
    for (label j = 0; j < b.nNodes(); ++j)
    {
        const beam::nodeMap n = b.node(j);
        p_[j] = n.r;
        m_[j] = n.t;
    }
}


Foam::label Foam::hermiteCentreline::segment(const scalar s) const
{
    const label k = label(std::floor(s/h_ + 0.5));
    return min(max(k, 0), nCells_);
}


Foam::label Foam::hermiteCentreline::cell(const scalar s, scalar& xi) const
{
    const label c = min(max(label(std::floor(s/h_)), 0), nCells_ - 1);
    xi = (s - (c + 0.5)*h_)/(0.5*h_);
    return c;
}


void Foam::hermiteCentreline::basisAt(const scalar s, basis& b) const
{
    const label k = segment(s);
    const scalar D = s_[k + 1] - s_[k];
    const scalar t = (s - s_[k])/D;
    const scalar t2 = t*t;
    const scalar t3 = t2*t;
    b.k = k;
    b.D = D;

    // Hermite basis (h00, h10, h01, h11) and its s-derivatives
    b.h = {2*t3 - 3*t2 + 1, t3 - 2*t2 + t, -2*t3 + 3*t2, t3 - t2};
    b.d =
    {
        (6*t2 - 6*t)/D, (3*t2 - 4*t + 1)/D,
        (-6*t2 + 6*t)/D, (3*t2 - 2*t)/D
    };
    b.e =
    {
        (12*t - 6)/(D*D), (6*t - 4)/(D*D),
        (-12*t + 6)/(D*D), (6*t - 2)/(D*D)
    };
}


void Foam::hermiteCentreline::position(const basis& b, point& pt) const
{
    const label k = b.k;
    const scalar D = b.D;
    pt.r =
        b.h[0]*p_[k] + b.h[2]*p_[k + 1] + D*(b.h[1]*m_[k] + b.h[3]*m_[k + 1]);
    pt.dr =
        b.d[0]*p_[k] + b.d[2]*p_[k + 1] + D*(b.d[1]*m_[k] + b.d[3]*m_[k + 1]);
    pt.ddr =
        b.e[0]*p_[k] + b.e[2]*p_[k + 1] + D*(b.e[1]*m_[k] + b.e[3]*m_[k + 1]);
}


void Foam::hermiteCentreline::geometry(const scalar s, point& pt) const
{
    basis b;
    basisAt(s, b);
    position(b, pt);
}


void Foam::hermiteCentreline::evaluate(const scalar s, point& pt) const
{
    basis b;
    basisAt(s, b);
    position(b, pt);
    const label k = b.k;
    const scalar D = b.D;
    pt.first = k;
    pt.size = 2;
    pt.N = {b.h[0], b.h[2]};
    pt.dN = {b.d[0], b.d[2]};
    pt.T = {D*b.h[1], D*b.h[3]};
    pt.dT = {D*b.d[1], D*b.d[3]};
    pt.t = {m_[k], m_[k + 1]};
}


Foam::boundBox Foam::hermiteCentreline::segmentBox(const label k) const
{
    const scalar D = s_[k + 1] - s_[k];
    boundBox bb(boundBox::invertedBox);
    bb.add(p_[k]);
    bb.add(p_[k + 1]);
    bb.add(p_[k] + D/3*m_[k]);
    bb.add(p_[k + 1] - D/3*m_[k + 1]);
    return bb;
}


// ************************************************************************* //
