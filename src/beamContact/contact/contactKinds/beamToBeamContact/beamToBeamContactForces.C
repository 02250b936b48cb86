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

#include "beamToBeamContact.H"
#include "rotationTools.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::beamToBeamContact::evaluatePair(const label i)
{
    trackedPair& p = pairs_[i];
    scalar s = p.s, u = p.u;
    bool endA, endB;
    p.valid = pointContact::closestPoints
    (
        curves_[p.beamA], curves_[p.beamB], s, u, endA, endB,
        kind(p).holdsA()
    );
    if (!p.valid)
    {
        return;
    }
    p.s = s;
    p.u = u;
    pointContact& k = pairs_[i].kernel;
    k.evaluate
    (
        curves_[p.beamA],
        curves_[p.beamB],
        s,
        u,
        beams_[p.beamA].section().radius(),
        beams_[p.beamB].section().radius(),
        p.normal,
        endA,
        endB
    );
    p.valid = kind(p).keeps(k);

    // Centrelines that meet: the contact has no normal (named here, where
    // it arises; the step's residual is not finite then)
    if (!(k.dist > 1e-9*smallerRadius(p)) && undefined_.empty())
    {
        undefined_ =
            "The closest points of " + pairName(p) + " (" + cells(p)
          + ") are not defined: their centrelines meet (distance "
          + Foam::name(k.dist) + " m), so the contact has no normal. Start"
            " the beams apart (at least the sum of the radii between the"
            " centrelines), or take smaller steps so that the search sees"
            " them before they meet";
    }

    // Self-contact: points slid within the exclusion length are
    // neighbours, no longer a contact (the pair is dropped)
    if (self_.excluded(p.beamA, p.beamB, s, u))
    {
        p.valid = false;
    }

    // The forces follow in addPair, for the active pairs only (every
    // evaluation is followed by addTo, which the output reads them from)
}


void Foam::beamToBeamContact::addPair
(
    const label i,
    beamSystem& system,
    const bool jac
)
{
    const label nRows = pairForces(i, jac);
    const pointContact& k = pairs_[i].kernel;
    FixedList<beam::nodeMap, pointContact::maxNodes> map;
    nodeMaps(i, map);
    for (label n = 0; n < nRows; ++n)
    {
        // (the rows this rank assembles: nodes of beam A, then of B)
        if (beams_.ownsRow(map[n].cell))
        {
            beam::addNodeLoad
            (
                system, map[n], k.Fnode[n], k.Cnode[n], map, k.dNode[n],
                k.nNodes, jac
            );
        }
    }
}


Foam::label Foam::beamToBeamContact::pairForces
(
    const label i,
    const bool jac
)
{
    const trackedPair& p = pairs_[i];
    pointContact& k = pairs_[i].kernel;

    // Line contact: the discrete line force f L_C of the slave cell
    const scalar LC = kind(p).forceLength(p);
    const label nRows = nForcedNodes(i);
    const scalar f = LC*law(p).force(k.gap, p.lambda);
    const scalar df = LC*law(p).stiffness(k.gap, p.lambda);
    const frictionLaw* friction = kind(p).friction();
    if (friction)
    {
        // The stick since the last converged step (its penalty per unit
        // length on a line contact)
        const pointContact::stick st
        {
            friction, p.ft0, p.D0, p.s - p.s0, p.u - p.u0,
            LC*friction->penalty()
        };
        k.forces(f, df, jac, nRows, &st);
    }
    else
    {
        k.forces(f, df, jac, nRows);
    }
    return nRows;
}


void Foam::beamToBeamContact::nodeMaps
(
    const label i,
    FixedList<beam::nodeMap, pointContact::maxNodes>& map
) const
{
    const trackedPair& p = pairs_[i];
    const pointContact& k = pairs_[i].kernel;
    for (label n = 0; n < k.nNodes; ++n)
    {
        const bool onA = (n < k.a.size);
        const label bi = onA ? p.beamA : p.beamB;
        const label j = onA ? k.a.first + n : k.b.first + n - k.a.size;
        map[n] = beams_[bi].node(j);
    }
}


Foam::label Foam::beamToBeamContact::nodeCell
(
    const contactPair& p,
    const pointContact& k,
    const label n
) const
{
    const bool onA = (n < k.a.size);
    return beams_[onA ? p.beamA : p.beamB].node
    (
        onA ? k.a.first + n : k.b.first + n - k.a.size
    ).cell;
}


Foam::label Foam::beamToBeamContact::cellOf
(
    const label bi,
    const scalar s,
    scalar& xi
) const
{
    return beams_[bi].start() + curves_[bi].cell(s, xi);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::beamToBeamContact::evaluate(const scalar)
{
    if (!settings_.beamPairs())
    {
        return;
    }
    forAll(beams_, bi)
    {
        curves_[bi].update(beams_[bi]);
    }
    undefined_.clear();
    forAll(pairs_, i)
    {
        evaluatePair(i);
    }
}


bool Foam::beamToBeamContact::owned(const label i) const
{
    // A rank of a row of its nodes: each adds the rows it assembles
    // (addPair)
    const trackedPair& p = pairs_[i];
    const pointContact& k = p.kernel;
    const label nRows = nForcedNodes(i);
    for (label n = 0; n < nRows; ++n)
    {
        if (beams_.ownsRow(nodeCell(p, k, n)))
        {
            return true;
        }
    }
    return false;
}


void Foam::beamToBeamContact::addTo(beamSystem& system, const bool jac)
{
    // A parallel run: the rows of a pair are added by the ranks that
    // assemble the rows of its nodes (a pair across two ranks by both,
    // each its own rows: a row is summed as in a serial run, in the order
    // of the pairs); the others evaluate its forces only in evaluations
    // of residuals (converged states: the output and the stored state
    // read them) and add nothing
    forAll(pairs_, i)
    {
        if (pairs_[i].active && pairs_[i].valid)
        {
            if (owned(i))
            {
                addPair(i, system, jac);
            }
            else if (!jac)
            {
                pairForces(i, false);
            }
        }
    }
}


void Foam::beamToBeamContact::sumCellValues
(
    vectorField& force,
    scalarField& gap,
    const bool linesOnly,
    const labelPair& only
) const
{
    forAll(pairs_, i)
    {
        const trackedPair& p = pairs_[i];
        if (!p.active || !p.valid || (linesOnly && !line(p)))
        {
            continue;
        }
        if
        (
            only.first() >= 0
         && (
                min(p.beamA, p.beamB) != only.first()
             || max(p.beamA, p.beamB) != only.second()
            )
        )
        {
            continue;
        }
        const pointContact& k = pairs_[i].kernel;
        for (label n = 0; n < nForcedNodes(i); ++n)
        {
            force[nodeCell(p, k, n)] += k.Fnode[n];
        }
        scalar xi;
        const label cA = cellOf(p.beamA, p.s, xi);
        gap[cA] = min(gap[cA], k.gap);
        if (!linesOnly)
        {
            const label cB = cellOf(p.beamB, p.u, xi);
            gap[cB] = min(gap[cB], k.gap);
        }
    }
}


// ************************************************************************* //
