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
Class
    Foam::contactPair

Description
    A contact tracked by beamToBeamContact: its kind, beams, closest points,
    side, multiplier and state, and its friction history. An aggregate,
    initialised as {line, beamA, beamB, s, u, normal, lambda, active,
    valid, switched, s0, u0, D0, ft0}.

\*---------------------------------------------------------------------------*/

#ifndef contactPair_H
#define contactPair_H

#include "pointContact.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- A tracked pair of closest points of a kind (beamPairKind): a point
//- contact of beams A and B, or a line contact of the slave cell centre s
//- of A with master B: its state, what a step stores and a restart reads
struct contactPair
{
    //- Its kind: the index in the store's list of kinds (beamPairKind)
    label kind;

    label beamA, beamB;

    //- Closest points (reference arc lengths on A and B)
    scalar s, u;

    //- Normal of the last converged step (the side of A)
    vector normal;

    //- Multiplier (augmented Lagrangian)
    scalar lambda;

    bool active;

    //- Were the closest points found in the last evaluation?
    bool valid;

    //- Has a convergence check of this step switched the (penalty)
    //- pair on or off? (It is then not released again: the active set
    //- cannot cycle)
    bool switched;

    //- Friction history (pointContact::stick): the closest points,
    //- D = r_A - r_B there and the tangential force on A of the last
    //- converged step (zero while the pair is open: an open contact
    //- forgets its stick)
    scalar s0, u0;
    vector D0;
    vector ft0;


    //- A pair found (valid, not switched, not yet evaluated)
    static contactPair make
    (
        const label kind,
        const label beamA,
        const label beamB,
        const scalar s,
        const scalar u,
        const vector& normal,
        const scalar lambda,
        const bool active,
        const vector& D
    )
    {
        return
        {
            kind, beamA, beamB, s, u, normal, lambda, active, true, false,
            s, u, D, vector::zero
        };
    }

    //- The number of scalars of a pair as a message (pack, unpack)
    static constexpr label nScalars = 20;

    //- Write into p[0, nScalars) (labels and flags exactly)
    void pack(scalar* p) const
    {
        const auto put = [&p](const vector& v)
        {
            *p++ = v.x();
            *p++ = v.y();
            *p++ = v.z();
        };
        *p++ = kind;
        *p++ = beamA;
        *p++ = beamB;
        *p++ = s;
        *p++ = u;
        put(normal);
        *p++ = lambda;
        *p++ = active;
        *p++ = valid;
        *p++ = switched;
        *p++ = s0;
        *p++ = u0;
        put(D0);
        put(ft0);
    }

    //- The pair packed at p
    static contactPair unpack(const scalar* p)
    {
        const auto get = [&p]()
        {
            const vector v(p[0], p[1], p[2]);
            p += 3;
            return v;
        };
        contactPair c;
        c.kind = label(*p++);
        c.beamA = label(*p++);
        c.beamB = label(*p++);
        c.s = *p++;
        c.u = *p++;
        c.normal = get();
        c.lambda = *p++;
        c.active = *p++ != 0;
        c.valid = *p++ != 0;
        c.switched = *p++ != 0;
        c.s0 = *p++;
        c.u0 = *p++;
        c.D0 = get();
        c.ft0 = get();
        return c;
    }
};


//- A tracked pair: its state and its kernel, the closest points, gap,
//- normal and node forces of the last evaluation
struct trackedPair
:
    public contactPair
{
    pointContact kernel;

    //- Gap at the end of the last converged step (GREAT: not tracked
    //- then)
    scalar gap0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
