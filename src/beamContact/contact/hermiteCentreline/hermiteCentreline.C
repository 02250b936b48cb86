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
    stencilStart_(nCells_ + 2),
    stencil_(nCells_ + 2),
    p_(nCells_ + 2),
    m_(nCells_ + 2)
{
    s_[0] = 0;
    for (label j = 1; j <= nCells_; ++j)
    {
        s_[j] = (j - 0.5)*h_;
    }
    s_[nCells_ + 1] = nCells_*h_;

    // Derivative at s_j of the quadratic through three consecutive nodes
    // (Lagrange basis), centred where possible
    forAll(s_, j)
    {
        const label start = min(max(j - 1, 0), nCells_ - 1);
        stencilStart_[j] = start;
        for (label k = 0; k < 3; ++k)
        {
            const scalar xk = s_[start + k];
            const scalar xa = s_[start + (k + 1) % 3];
            const scalar xb = s_[start + (k + 2) % 3];
            stencil_[j][k] =
                ((s_[j] - xa) + (s_[j] - xb))/((xk - xa)*(xk - xb));
        }
    }

    update(b);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::hermiteCentreline::update(const beam& b)
{
    p_[0] = b.end(0).r;
    for (label i = 0; i < nCells_; ++i)
    {
        p_[i + 1] = b.r0()[i] + b.w()[i];
    }
    p_[nCells_ + 1] = b.end(1).r;

    forAll(m_, j)
    {
        const label start = stencilStart_[j];
        m_[j] =
            stencil_[j][0]*p_[start]
          + stencil_[j][1]*p_[start + 1]
          + stencil_[j][2]*p_[start + 2];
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
    const scalar h00 = b.h[0], h10 = b.h[1], h01 = b.h[2], h11 = b.h[3];
    const scalar d00 = b.d[0], d10 = b.d[1], d01 = b.d[2], d11 = b.d[3];

    // Node weights: the nodes k, k+1 and the stencils of m_k, m_(k+1)
    const label first =
        min(k, min(stencilStart_[k], stencilStart_[k + 1]));
    const label last =
        max(k + 1, max(stencilStart_[k], stencilStart_[k + 1]) + 2);
    pt.first = first;
    pt.size = last - first + 1;
    pt.N = Zero;
    pt.dN = Zero;
    pt.N[k - first] += h00;
    pt.N[k + 1 - first] += h01;
    pt.dN[k - first] += d00;
    pt.dN[k + 1 - first] += d01;
    for (label e = 0; e < 2; ++e)
    {
        const label j = k + e;
        const scalar hj = D*(e == 0 ? h10 : h11);
        const scalar dj = D*(e == 0 ? d10 : d11);
        for (label c = 0; c < 3; ++c)
        {
            const label i = stencilStart_[j] + c - first;
            pt.N[i] += hj*stencil_[j][c];
            pt.dN[i] += dj*stencil_[j][c];
        }
    }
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
