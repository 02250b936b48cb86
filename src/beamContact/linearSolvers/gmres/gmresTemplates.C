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

#include "gmres.H"

#include <cmath>

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

template<class Operator>
bool Foam::gmres
(
    const Operator& A,
    const scalarField& b,
    const scalar target,
    const label maxIter,
    scalarField& x,
    label& iterations
)
{
    x.setSize(b.size());
    x = 0;
    iterations = 0;
    const scalar beta = ::sqrt(sumSqr(b));
    if (!(beta > target))
    {
        return std::isfinite(beta);
    }

    const label m = min(b.size(), maxIter);
    List<scalarField> V(m + 1);
    List<scalarList> H(m, scalarList(m + 1, scalar(0)));
    scalarList cs(m, scalar(0)), sn(m, scalar(0)), e(m + 1, scalar(0));
    V[0] = b/beta;
    e[0] = beta;

    scalarField w;
    label k = 0;
    for (; k < m; ++k)
    {
        // Arnoldi: w = A V_k orthogonalised against V_0 .. V_k
        // (plain loops: no temporary fields in the inner products)
        A(V[k], w);
        const scalar wNorm = ::sqrt(sumSqr(w));
        scalarList& h = H[k];
        const label n = w.size();
        for (label i = 0; i <= k; ++i)
        {
            const scalarField& Vi = V[i];
            // (four partial sums, which the compiler can vectorise)
            scalar d4[4] = {0, 0, 0, 0};
            label j = 0;
            for (; j + 3 < n; j += 4)
            {
                d4[0] += w[j]*Vi[j];
                d4[1] += w[j + 1]*Vi[j + 1];
                d4[2] += w[j + 2]*Vi[j + 2];
                d4[3] += w[j + 3]*Vi[j + 3];
            }
            for (; j < n; ++j)
            {
                d4[0] += w[j]*Vi[j];
            }
            const scalar d = (d4[0] + d4[1]) + (d4[2] + d4[3]);
            for (j = 0; j < n; ++j)
            {
                w[j] -= d*Vi[j];
            }
            h[i] = d;
        }
        h[k + 1] = ::sqrt(sumSqr(w));
        if (!std::isfinite(h[k + 1]))
        {
            return false;
        }
        // (what is left of A V_k at round-off: the space holds the
        // solution)
        const bool breakdown = !(h[k + 1] > 1e-14*wNorm);
        if (!breakdown)
        {
            V[k + 1] = w/h[k + 1];
        }

        // Rotate the new column, then zero its subdiagonal entry
        for (label i = 0; i < k; ++i)
        {
            const scalar t = cs[i]*h[i] + sn[i]*h[i + 1];
            h[i + 1] = -sn[i]*h[i] + cs[i]*h[i + 1];
            h[i] = t;
        }
        const scalar r = ::sqrt(sqr(h[k]) + sqr(h[k + 1]));
        if (!(r > 0))
        {
            return false;
        }
        cs[k] = h[k]/r;
        sn[k] = h[k + 1]/r;
        h[k] = r;
        h[k + 1] = 0;
        e[k + 1] = -sn[k]*e[k];
        e[k] = cs[k]*e[k];

        if (mag(e[k + 1]) <= target || breakdown)
        {
            ++k;
            break;
        }
    }
    iterations = k;

    // x = sum_i y_i V_i with H y = e (upper triangular)
    scalarList y(k, scalar(0));
    for (label i = k - 1; i >= 0; --i)
    {
        scalar t = e[i];
        for (label j = i + 1; j < k; ++j)
        {
            t -= H[j][i]*y[j];
        }
        y[i] = t/H[i][i];
    }
    for (label i = 0; i < k; ++i)
    {
        const scalarField& Vi = V[i];
        forAll(x, j)
        {
            x[j] += y[i]*Vi[j];
        }
    }
    return std::isfinite(sum(mag(x)));
}


// ************************************************************************* //
