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
Namespace
    Foam::beamEndConditions

Description
    The facts of the end conditions carried by beamEndCondition, one class
    per type name, and the typedefs \c <name>FvPatchVectorField.

    0/W: fixedDisplacement, deadForce, followerForce (and roller, its own
    class: rollerFvPatchVectorField). 0/Theta: fixedRotation, fixedTwist,
    deadMoment. Both: free.

    End supports (the end of a beam, <beam>_end, in both files):
    \verbatim
    support          0/W                  0/Theta
    clamped          fixedDisplacement    fixedRotation
    pinned           fixedDisplacement    free
    pinned, twist    fixedDisplacement    fixedTwist
    held (fork)
    roller           roller               free (or fixedTwist)
    free             free                 free
    \endverbatim
    A beam that is in no contact pair must be held against rigid-body
    motion by its own ends (beamModel checks it before the first step).

Usage
    fixedDisplacement: prescribed displacement of the end face (in 0/W).
    With fixedRotation in 0/Theta it clamps the end; with free it pins it.
    \table
        Property     | Description                          | Required | Default
        type         | fixedDisplacement                    | yes      |
        displacement | end displacement (m), Function1 of t | yes      |
    \endtable
    \verbatim
    tip
    {
        type            fixedDisplacement;
        displacement    table ((0 (0 0 0)) (1 (0 -0.12 0)));
    }
    \endverbatim

    deadForce: dead (fixed direction) force on the end face (in 0/W).
    \table
        Property     | Description                          | Required | Default
        type         | deadForce                            | yes      |
        force        | force (N), Function1 of time         | yes      |
    \endtable
    \verbatim
    tip
    {
        type            deadForce;
        force           table ((0 (0 0 0)) (1 (0 -8 0)));
    }
    \endverbatim

    followerForce: force given in the reference configuration that rotates
    with the end cross-section, n_end = Lambda_end Lambda0_end^T force
    (in 0/W).
    \table
        Property     | Description                          | Required | Default
        type         | followerForce                        | yes      |
        force        | force in the reference frame (N),    | yes      |
                     | Function1 of time                    |          |
    \endtable
    \verbatim
    tip
    {
        type            followerForce;
        force           table ((0 (0 0 0)) (1 (0 0 134e3)));
    }
    \endverbatim

    fixedRotation: prescribed rotation of the end face (in 0/Theta): the
    rotation vector (rad) of the total rotation,
    Lambda_end = exp(rotation) Lambda0_end.
    \table
        Property     | Description                          | Required | Default
        type         | fixedRotation                        | yes      |
        rotation     | rotation vector (rad), Function1 of t| yes      |
    \endtable
    \verbatim
    clamp
    {
        type            fixedRotation;
        rotation        constant (0 0 0);
    }
    \endverbatim

    fixedTwist: the twist of the end face held at zero, its bending
    rotations free (in 0/Theta). Held: the component along the reference
    end tangent t0 of the rotation vector of the end section's total
    rotation, Lambda_end Lambda0_end^T, is zero, i.e. the section turns
    from its reference by the smallest rotation that takes t0 to its
    current normal d1 (a swing without twist about t0; for small rotations
    the rotation about the end tangent is zero). Free: the end face
    carries no bending moment, its moment is a torque about d1 (the
    reaction that holds the twist). Singular when the end bends by pi.
    \table
        Property     | Description                          | Required | Default
        type         | fixedTwist                           | yes      |
    \endtable
    \verbatim
    beam_start
    {
        type            fixedTwist;
    }
    \endverbatim

    deadMoment: dead (fixed axis) moment on the end face (in 0/Theta).
    \table
        Property     | Description                          | Required | Default
        type         | deadMoment                           | yes      |
        moment       | moment (N m), Function1 of time      | yes      |
    \endtable
    \verbatim
    tip
    {
        type            deadMoment;
        moment          table ((0 (0 0 0)) (1 (0 0 62.83185307)));
    }
    \endverbatim

    free: unloaded end (in 0/W or 0/Theta); also the condition of the
    lateral surface patch.
    \table
        Property     | Description                          | Required | Default
        type         | free                                 | yes      |
    \endtable
    \verbatim
    surface
    {
        type            free;
    }
    \endverbatim

SourceFiles
    beamEndConditions.C

\*---------------------------------------------------------------------------*/

#ifndef beamEndConditions_H
#define beamEndConditions_H

#include "beamEndCondition.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace beamEndConditions
{

typedef beamEndFvPatchVectorField::role role;
typedef beamEndFvPatchVectorField::hold hold;

//- Facts: Function1 entry (empty: none), field, what is held, follower
#define beamEndFacts(Name, Entry, Field, Holds, Follower)                     \
    struct Name                                                               \
    {                                                                         \
        static const char* entry() { return Entry; }                          \
        static role field() { return role::Field; }                           \
        static hold holds() { return hold::Holds; }                           \
        static bool follower() { return Follower; }                           \
    }

beamEndFacts(fixedDisplacement, "displacement", translation, all, false);
beamEndFacts(deadForce, "force", translation, none, false);
beamEndFacts(followerForce, "force", translation, none, true);
beamEndFacts(fixedRotation, "rotation", rotation, all, false);
beamEndFacts(fixedTwist, "", rotation, twist, false);
beamEndFacts(deadMoment, "moment", rotation, none, false);
beamEndFacts(free, "", any, none, false);

#undef beamEndFacts

} // End namespace beamEndConditions


typedef beamEndCondition<beamEndConditions::fixedDisplacement>
    fixedDisplacementFvPatchVectorField;
typedef beamEndCondition<beamEndConditions::deadForce>
    deadForceFvPatchVectorField;
typedef beamEndCondition<beamEndConditions::followerForce>
    followerForceFvPatchVectorField;
typedef beamEndCondition<beamEndConditions::fixedRotation>
    fixedRotationFvPatchVectorField;
typedef beamEndCondition<beamEndConditions::fixedTwist>
    fixedTwistFvPatchVectorField;
typedef beamEndCondition<beamEndConditions::deadMoment>
    deadMomentFvPatchVectorField;
typedef beamEndCondition<beamEndConditions::free>
    freeFvPatchVectorField;

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
