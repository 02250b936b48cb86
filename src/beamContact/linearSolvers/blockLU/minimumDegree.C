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
    The minimum-degree order of blockLU (minimumDegree.H).

\*---------------------------------------------------------------------------*/

#include "minimumDegree.H"

#include <algorithm>
#include <utility>
#include <vector>

// * * * * * * * * * * * * * * * Local Classes * * * * * * * * * * * * * * * //

namespace
{

//- Binary min-heap of (degree, node) with one entry per node, which it
//- finds by its position (so a changed degree moves the entry instead of
//- adding one: no stale entries to pop)
class degreeHeap
{
    typedef std::pair<Foam::label, Foam::label> entry;

    std::vector<entry> heap_;
    std::vector<Foam::label> position_;

    void swapEntries(const Foam::label a, const Foam::label b)
    {
        std::swap(heap_[a], heap_[b]);
        position_[heap_[a].second] = a;
        position_[heap_[b].second] = b;
    }

    void up(Foam::label i)
    {
        while (i > 0 && heap_[i] < heap_[(i - 1)/2])
        {
            swapEntries(i, (i - 1)/2);
            i = (i - 1)/2;
        }
    }

    void down(Foam::label i)
    {
        const Foam::label n = heap_.size();
        while (true)
        {
            Foam::label m = i;
            for (Foam::label c = 2*i + 1; c <= 2*i + 2 && c < n; ++c)
            {
                if (heap_[c] < heap_[m])
                {
                    m = c;
                }
            }
            if (m == i)
            {
                return;
            }
            swapEntries(i, m);
            i = m;
        }
    }

public:

    explicit degreeHeap(const std::vector<std::vector<Foam::label>>& graph)
    :
        heap_(graph.size()),
        position_(graph.size())
    {
        for (Foam::label i = 0; i < Foam::label(graph.size()); ++i)
        {
            heap_[i] = entry(graph[i].size(), i);
            position_[i] = i;
        }
        for (Foam::label i = Foam::label(heap_.size())/2 - 1; i >= 0; --i)
        {
            down(i);
        }
    }

    //- Remove and return the node of the smallest (degree, node)
    Foam::label pop()
    {
        const Foam::label v = heap_[0].second;
        swapEntries(0, heap_.size() - 1);
        heap_.pop_back();
        if (!heap_.empty())
        {
            down(0);
        }
        return v;
    }

    //- Set the degree of node v
    void update(const Foam::label v, const Foam::label degree)
    {
        const Foam::label i = position_[v];
        const Foam::label old = heap_[i].first;
        heap_[i].first = degree;
        if (degree < old)
        {
            up(i);
        }
        else
        {
            down(i);
        }
    }
};

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::labelList Foam::minimumDegree(const labelListList& adjacent)
{
    const label n = adjacent.size();
    std::vector<std::vector<label>> graph(n);
    for (label i = 0; i < n; ++i)
    {
        graph[i].assign(adjacent[i].begin(), adjacent[i].end());
    }
    degreeHeap heap(graph);

    Foam::labelList order(n);
    std::vector<label> merged;
    for (label next = 0; next < n; ++next)
    {
        const label v = heap.pop();
        order[next] = v;

        std::vector<label> clique;
        clique.swap(graph[v]);
        for (const label u : clique)
        {
            // Neighbours of u: its own and the clique, without u and v
            // (both lists sorted, merged in one pass)
            const std::vector<label>& own = graph[u];
            merged.clear();
            auto i = own.begin();
            auto j = clique.begin();
            while (i != own.end() || j != clique.end())
            {
                label w;
                if (j == clique.end() || (i != own.end() && *i < *j))
                {
                    w = *i++;
                }
                else if (i == own.end() || *j < *i)
                {
                    w = *j++;
                }
                else
                {
                    w = *i++;
                    ++j;
                }
                if (w != u && w != v)
                {
                    merged.push_back(w);
                }
            }
            const label before = own.size();
            graph[u].swap(merged);
            if (label(graph[u].size()) != before)
            {
                heap.update(u, graph[u].size());
            }
        }
    }
    return order;
}


// ************************************************************************* //
