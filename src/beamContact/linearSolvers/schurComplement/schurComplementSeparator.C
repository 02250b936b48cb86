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
    schurComplement's separator system, on the separator rank: its blocks
    from the ranks' parts of the Schur complement, and its solution for
    the separator's residuals and the ranks' reduced right-hand sides.

\*---------------------------------------------------------------------------*/

#include "schurComplement.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Add the values (4 tensors) to the block (row, col) of a system
void addBlock
(
    Foam::beamSystem& system,
    const Foam::label row,
    const Foam::label col,
    const Foam::tensor* values
)
{
    Foam::beamSystem::block& b = system(row, col);
    b.nw += values[0];
    b.npsi += values[1];
    b.mw += values[2];
    b.mpsi += values[3];
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::beamLinearSolvers::schurComplement::assembleInterface
(
    const List<labelList>& cells,
    const List<List<labelPair>>& schurPositions,
    const List<scalarList>& schurValues,
    const label epoch
)
{
    if (!interface_.valid() || cells != interfaceCells_)
    {
        interfaceCells_ = cells;
        interface_.reset(new beamSystem(separator_.size()));
    }
    beamSystem& S = interface_();
    S.reset();
    forAll(cells, p)
    {
        const List<labelPair>& P = schurPositions[p];
        forAll(P, b)
        {
            const scalar* v = &schurValues[p][36*b];
            tensor t[4];
            for (int a = 0; a < 3; ++a)
            {
                for (int c = 0; c < 3; ++c)
                {
                    t[0].component(3*a + c) = v[6*a + c];
                    t[1].component(3*a + c) = v[6*a + 3 + c];
                    t[2].component(3*a + c) = v[6*(3 + a) + c];
                    t[3].component(3*a + c) = v[6*(3 + a) + 3 + c];
                }
            }
            addBlock
            (
                S,
                separatorIndex_[cells[p][P[b].first()]],
                separatorIndex_[cells[p][P[b].second()]],
                t
            );
        }
    }
    // The separator system follows the pattern epochs of the ranks'
    if (epoch != epoch_)
    {
        S.compact();
    }
}


Foam::List<Foam::vector>
Foam::beamLinearSolvers::schurComplement::ownSeparatorRows
(
    const UList<vector>& Rn,
    const UList<vector>& Rm
) const
{
    const label me = Pstream::myProcNo();
    DynamicList<vector> rows(2*separator_.size());
    for (const label c : separator_)
    {
        if (rowRank_[c] == me)
        {
            rows.append(Rn[c]);
            rows.append(Rm[c]);
        }
    }
    return List<vector>(std::move(rows));
}


void Foam::beamLinearSolvers::schurComplement::solveInterface
(
    List<scalarList>& g,
    const UList<List<vector>>& rows,
    const UList<vector>& Rn,
    const UList<vector>& Rm
)
{
    const label nS = separator_.size();
    if (nS == 0)
    {
        return;
    }
    // S x = -R_S + the ranks' reductions: solveAgain solves for -rn, -rm.
    // R_S: each separator row from the rank that assembles it
    const label me = Pstream::myProcNo();
    List<vector> rn(nS), rm(nS), xw, xpsi;
    labelList next(rows.size(), 0);
    forAll(separator_, k)
    {
        const label c = separator_[k];
        const label p = rowRank_[c];
        if (p == me)
        {
            rn[k] = Rn[c];
            rm[k] = Rm[c];
        }
        else
        {
            rn[k] = rows[p][next[p]++];
            rm[k] = rows[p][next[p]++];
        }
    }
    forAll(g, p)
    {
        const scalarList& gp = g[p];
        forAll(interfaceCells_[p], j)
        {
            const label k = separatorIndex_[interfaceCells_[p][j]];
            rn[k] -= vector(gp[6*j], gp[6*j + 1], gp[6*j + 2]);
            rm[k] -= vector(gp[6*j + 3], gp[6*j + 4], gp[6*j + 5]);
        }
    }
    interfaceSolver_->solveAgain(rn, rm, xw, xpsi);
    xS_.setSize(6*nS);
    forAll(separator_, k)
    {
        for (int a = 0; a < 3; ++a)
        {
            xS_[6*k + a] = xw[k][a];
            xS_[6*k + 3 + a] = xpsi[k][a];
        }
    }
    forAll(g, p)
    {
        scalarList& gp = g[p];
        forAll(interfaceCells_[p], j)
        {
            const label k = separatorIndex_[interfaceCells_[p][j]];
            std::copy(&xS_[6*k], &xS_[6*k] + 6, &gp[6*j]);
        }
    }
}


// ************************************************************************* //
