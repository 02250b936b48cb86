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

#include "blockLU.H"
#include "denseBlocks.H"
#include "addToRunTimeSelectionTable.H"
#include "labelList.H"
#include "ListOps.H"

#include <queue>
#include <vector>
#include <functional>
#include <algorithm>
#include <iterator>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace beamLinearSolvers
{
    defineTypeNameAndDebug(blockLU, 0);
    addToRunTimeSelectionTable(beamLinearSolver, blockLU, dictionary);
}
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Minimum-degree elimination order of a symmetric graph, on the explicit
//- elimination graph (eliminating a node joins its neighbours to a
//- clique). A chain of cells is eliminated from its ends without fill;
//- crossing beams (contact blocks) are taken apart much like nested
//- dissection instead of widening a band as Cuthill-McKee does
Foam::labelList minimumDegree(const Foam::labelListList& adjacent)
{
    using Foam::label;
    const label n = adjacent.size();
    std::vector<std::vector<label>> graph(n);
    typedef std::pair<label, label> entry;
    std::priority_queue<entry, std::vector<entry>, std::greater<entry>> heap;
    for (label i = 0; i < n; ++i)
    {
        graph[i].assign(adjacent[i].begin(), adjacent[i].end());
        heap.push(entry(graph[i].size(), i));
    }

    Foam::labelList order(n);
    std::vector<bool> eliminated(n, false);
    std::vector<label> merged;
    label next = 0;
    while (next < n)
    {
        const entry top = heap.top();
        heap.pop();
        const label v = top.second;
        if (eliminated[v] || top.first != label(graph[v].size()))
        {
            continue;
        }
        order[next++] = v;
        eliminated[v] = true;

        const std::vector<label> clique(std::move(graph[v]));
        for (const label u : clique)
        {
            // Neighbours of u: its own and the clique, without u and v
            merged.clear();
            std::set_union
            (
                graph[u].begin(), graph[u].end(),
                clique.begin(), clique.end(),
                std::back_inserter(merged)
            );
            graph[u].clear();
            for (const label w : merged)
            {
                if (w != u && w != v)
                {
                    graph[u].push_back(w);
                }
            }
            heap.push(entry(graph[u].size(), u));
        }
    }
    return order;
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::beamLinearSolvers::blockLU::analyse(const beamSystem& system)
{
    const label n = system.nCells();
    const UList<labelPair>& pos = system.positions();

    // Symmetrised block graph without the diagonal
    labelListList cellCells(n);
    {
        List<DynamicList<label>> adjacent(n);
        for (const labelPair& p : pos)
        {
            if (p.first() != p.second())
            {
                adjacent[p.first()].append(p.second());
                adjacent[p.second()].append(p.first());
            }
        }
        forAll(adjacent, c)
        {
            std::sort(adjacent[c].begin(), adjacent[c].end());
            cellCells[c] = labelList
            (
                adjacent[c].begin(),
                std::unique(adjacent[c].begin(), adjacent[c].end())
            );
        }
    }

    order_ = minimumDegree(cellCells);
    labelList& rank = rank_;
    rank.setSize(n);
    forAll(order_, i)
    {
        rank[order_[i]] = i;
    }

    // Fill-in: row i of the factors holds the columns of row i of A and,
    // for each column k < i of it (including fill), the columns > k of row
    // k of U
    List<labelList> rows(n);
    labelList mark(n, -1);
    for (label i = 0; i < n; ++i)
    {
        DynamicList<label> row;
        std::priority_queue<label, std::vector<label>, std::greater<label>>
            lower;

        row.append(i);
        mark[i] = i;
        for (const label c : cellCells[order_[i]])
        {
            const label j = rank[c];
            mark[j] = i;
            row.append(j);
            if (j < i)
            {
                lower.push(j);
            }
        }
        while (!lower.empty())
        {
            const label k = lower.top();
            lower.pop();
            for (const label j : rows[k])
            {
                if (j > k && mark[j] != i)
                {
                    mark[j] = i;
                    row.append(j);
                    if (j < i)
                    {
                        lower.push(j);
                    }
                }
            }
        }
        std::sort(row.begin(), row.end());
        rows[i].transfer(row);
    }

    rowStart_.setSize(n + 1);
    diag_.setSize(n);
    rowStart_[0] = 0;
    for (label i = 0; i < n; ++i)
    {
        rowStart_[i + 1] = rowStart_[i] + rows[i].size();
    }
    cols_.setSize(rowStart_[n]);
    for (label i = 0; i < n; ++i)
    {
        forAll(rows[i], k)
        {
            cols_[rowStart_[i] + k] = rows[i][k];
            if (rows[i][k] == i)
            {
                diag_[i] = rowStart_[i] + k;
            }
        }
    }

    mapBlocks(system);

    values_.setSize(36*cols_.size());
    pivotInverse_.setSize(36*n);
    slotOfColumn_.setSize(n);
    slotOfColumn_ = -1;
    x_.setSize(6*n);
    analysedVersion_ = system.patternVersion();
    analysedEpoch_ = system.epoch();
    exact_ = true;
    ++analyses_;

    if (debug)
    {
        Info<< type() << ": " << n << " block rows, " << pos.size()
            << " blocks of the system, " << cols_.size()
            << " blocks of the factors" << endl;
    }
}


bool Foam::beamLinearSolvers::blockLU::mapBlocks(const beamSystem& system)
{
    const UList<labelPair>& pos = system.positions();
    slotOfBlock_.setSize(pos.size());
    forAll(pos, b)
    {
        const label i = rank_[pos[b].first()];
        const label j = rank_[pos[b].second()];
        const label* first = cols_.cdata() + rowStart_[i];
        const label* last = cols_.cdata() + rowStart_[i + 1];
        const label* slot = std::lower_bound(first, last, j);
        if (slot == last || *slot != j)
        {
            return false;
        }
        slotOfBlock_[b] = label(slot - cols_.cdata());
    }
    return true;
}


void Foam::beamLinearSolvers::blockLU::prepare(const beamSystem& system)
{
    const bool sameEpoch = (system.epoch() == analysedEpoch_);
    if
    (
        diag_.size() != system.nCells()
     || (!sameEpoch && !(exact_ && analysedVersion_ == system.patternVersion()))
    )
    {
        analyse(system);
    }
    else if (analysedVersion_ != system.patternVersion())
    {
        // The same epoch: the pattern has grown since it was analysed
        if (mapBlocks(system))
        {
            analysedVersion_ = system.patternVersion();
            exact_ = false;
        }
        else
        {
            analyse(system);
        }
    }
    analysedEpoch_ = system.epoch();
}


void Foam::beamLinearSolvers::blockLU::scatter(const beamSystem& system)
{
    values_ = 0;
    const UList<beamSystem::block>& blocks = system.blocks();
    forAll(blocks, b)
    {
        const beamSystem::block& B = blocks[b];
        scalar* v = &values_[36*slotOfBlock_[b]];
        for (int i = 0; i < 3; ++i)
        {
            for (int j = 0; j < 3; ++j)
            {
                v[6*i + j] += B.nw.component(3*i + j);
                v[6*i + 3 + j] += B.npsi.component(3*i + j);
                v[6*(3 + i) + j] += B.mw.component(3*i + j);
                v[6*(3 + i) + 3 + j] += B.mpsi.component(3*i + j);
            }
        }
    }
}


bool Foam::beamLinearSolvers::blockLU::factorise()
{
    const label n = diag_.size();
    scalar L[36];

    for (label i = 0; i < n; ++i)
    {
        for (label s = rowStart_[i]; s < rowStart_[i + 1]; ++s)
        {
            slotOfColumn_[cols_[s]] = s;
        }

        for (label s = rowStart_[i]; s < diag_[i]; ++s)
        {
            const label k = cols_[s];
            denseBlocks::multiply(&values_[36*s], &pivotInverse_[36*k], L);
            std::copy(L, L + 36, &values_[36*s]);

            for (label t = diag_[k] + 1; t < rowStart_[k + 1]; ++t)
            {
                denseBlocks::subtractProduct
                (
                    L, &values_[36*t], &values_[36*slotOfColumn_[cols_[t]]]
                );
            }
        }

        for (label s = rowStart_[i]; s < rowStart_[i + 1]; ++s)
        {
            slotOfColumn_[cols_[s]] = -1;
        }

        if (!denseBlocks::invert(&values_[36*diag_[i]], &pivotInverse_[36*i]))
        {
            if (debug)
            {
                Info<< type() << ": singular pivot block of cell "
                    << order_[i] << endl;
            }
            return false;
        }
    }
    return true;
}


void Foam::beamLinearSolvers::blockLU::substitute()
{
    const label n = diag_.size();

    // Forward substitution with the unit lower factor (row i accumulated
    // in a local array, which the compiler knows overlaps nothing)
    scalar xi[6], y[6];
    for (label i = 0; i < n; ++i)
    {
        std::copy(&x_[6*i], &x_[6*i] + 6, xi);
        for (label s = rowStart_[i]; s < diag_[i]; ++s)
        {
            denseBlocks::subtractProductVector
            (
                &values_[36*s], &x_[6*cols_[s]], xi
            );
        }
        std::copy(xi, xi + 6, &x_[6*i]);
    }

    // Back substitution with the upper factor
    for (label i = n - 1; i >= 0; --i)
    {
        std::copy(&x_[6*i], &x_[6*i] + 6, xi);
        for (label s = diag_[i] + 1; s < rowStart_[i + 1]; ++s)
        {
            denseBlocks::subtractProductVector
            (
                &values_[36*s], &x_[6*cols_[s]], xi
            );
        }
        for (int a = 0; a < 6; ++a)
        {
            y[a] = 0;
            for (int b = 0; b < 6; ++b)
            {
                y[a] += pivotInverse_[36*i + 6*a + b]*xi[b];
            }
        }
        std::copy(y, y + 6, &x_[6*i]);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::beamLinearSolvers::blockLU::blockLU(const dictionary&)
:
    beamLinearSolver(),
    analysedVersion_(-1),
    analysedEpoch_(-1),
    exact_(false),
    fellBack_(false),
    analyses_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::beamLinearSolvers::blockLU::solve
(
    beamSystem& system,
    List<vector>& dw,
    List<vector>& dpsi
)
{
    prepare(system);
    scatter(system);
    fellBack_ = false;
    if (!factorise())
    {
        if (!fallback_.valid())
        {
            WarningInFunction
                << "Singular pivot block: the system needs pivoting across"
                << " cells. Solving it, and any later one with a singular"
                << " pivot block, by sparseLU" << endl;

            dictionary dict;
            dict.add("linearSolver", "sparseLU");
            fallback_ = beamLinearSolver::New(dict);
        }
        fellBack_ = true;
        return fallback_->solve(system, dw, dpsi);
    }

    solveAgain(system.Rn(), system.Rm(), dw, dpsi);
    return finite(dw, dpsi);
}


void Foam::beamLinearSolvers::blockLU::solveAgain
(
    const UList<vector>& Rn,
    const UList<vector>& Rm,
    List<vector>& dw,
    List<vector>& dpsi
)
{
    if (fellBack_)
    {
        fallback_->solveAgain(Rn, Rm, dw, dpsi);
        return;
    }
    const label n = Rn.size();

    // Right-hand side -R in elimination order
    for (label i = 0; i < n; ++i)
    {
        for (int a = 0; a < 3; ++a)
        {
            x_[6*i + a] = -Rn[order_[i]][a];
            x_[6*i + 3 + a] = -Rm[order_[i]][a];
        }
    }

    substitute();

    dw.setSize(n);
    dpsi.setSize(n);
    for (label i = 0; i < n; ++i)
    {
        const scalar* xi = &x_[6*i];
        dw[order_[i]] = vector(xi[0], xi[1], xi[2]);
        dpsi[order_[i]] = vector(xi[3], xi[4], xi[5]);
    }
}


// ************************************************************************* //
