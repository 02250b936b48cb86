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
    Foam::surfaceContact

Description
    Contact of beams with rigid surfaces (the entries of contact { surfaces
    { ... } }, each a rigidSurface): line contact along the beam, as the
    slave cells of lineToLine contact with a rigid master.

    Kernel, per cell C of a beam of radius R and cell length L_C, with its
    centreline point x_C (the cell centre, a node of the Hermite
    centreline) and the nearest point of the surface (contactSurface):
        g = d(x_C) - R,   F = L_C f(g, lambda) n,
        dF/dw_C = L_C [f'(g) n (x) n + f H],
    d the signed distance, n = grad d, H = dn/dx; the force passes through
    the centreline (no couple). Exact: the tangent is the derivative of
    the residual, including the turning of n round a cylinder or a
    triangulated edge.

    Friction (surfaceContactFriction.C): an elastic stick of the cell
    centre from where it was at the last converged step, x_n, in the
    surface's frame of rest, with the tangential force f_T,n of that step
    (the history of the pair): the trial force on the cell
        f_tr = P v,  v = f_T,n - L_C eps_T (x - x_n),  P = I - n (x) n,
    the return map of the surface's frictionLaw with f_N = L_C f(g) gives
    f_T, and F = L_C f n + f_T. Linearisation (dn = H dx):
        df_tr/dx = -L_C eps_T P - (n . v) H - n (x) (H v),
        dF_T/dx = (df_T/df_tr) df_tr/dx + (df_T/df_N) L_C f' n,
    not symmetric (the linear solvers are LU factorisations). A pair that
    opens forgets its stick.

    Tracked pairs (surface, cell): the cells whose gap is within
    searchDistance, found by a search over the cells of the beams listed
    for each surface. Active set as for beam-beam contact: the search and
    switching on after the predictor iteration, the check at convergence
    that also releases the contacts that the law no longer holds (each
    pair switched at most once in a step, so the set cannot cycle).
    Augmented Lagrangian: Uzawa updates lambda <- max(0, lambda - p_n g)
    of the active pairs, nested around converged Newton solves (or inside
    Newton with update insideNewton) until |g| <= gapTolerance or
    maxUpdates.

    Pass-through: a converged step with a tracked cell centre on the far
    side of its surface (d < 0) fails. The side of a pair is the normal of
    its last converged step, so a triangulated surface keeps the side of a
    beam pushed into it.

Usage
    Entries of contact { surfaces { <name> { ... } } }: rigidSurface.H
    and the geometries (plane, cylinder, triSurface). Output: rows of type
    surface in contacts.dat (beamB the surface, cellB its triangle or -1,
    xiA = xiB = 0, force = line force x cell length, (fx fy fz) the force
    on the beam), the forces in contactForce and contactGap and in
    postProcessing/lineForce/<time>/<beam>.dat, the resultant force and
    moment (about the origin) on each surface per converged step in
    postProcessing/<startTime>/surfaceForces.dat, the surfaces as legacy
    VTK at every written time in postProcessing/surfaces/<time>/<name>.vtk
    and the tracked pairs in <time>/uniform/surfaceContactState.

SourceFiles
    surfaceContactI.H
    surfaceContact.C
    surfaceContactFriction.C
    surfaceContactMultipliers.C
    surfaceContactChecks.C
    surfaceContactIO.C

\*---------------------------------------------------------------------------*/

#ifndef surfaceContact_H
#define surfaceContact_H

#include "contactKind.H"
#include "rigidSurface.H"
#include "OFstream.H"
#include "PtrList.H"
#include "clockTime.H"

#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class surfaceContact Declaration
\*---------------------------------------------------------------------------*/

class surfaceContact
:
    public contactKind,
    private constraintSet
{
public:

    //- A tracked contact of a cell with a surface
    struct pair
    {
        label surface, beam, cell;

        //- Normal of the last converged step (the side of the cell)
        vector side;

        //- Multiplier (augmented Lagrangian)
        scalar lambda;

        bool active;

        //- Was the nearest point found in the last evaluation?
        bool valid;

        //- Switched on or off by a check of this step?
        bool switched;

        //- The last evaluation: nearest point (in the surface's frame
        //- of rest), gap, force on the cell
        contactSurface::nearestPoint nearest;
        scalar gap;
        vector F;

        //- Friction: the cell centre of the last evaluation and of the
        //- last converged step (the stick point), both in the surface's
        //- frame of rest, the tangential force then and now, slipping?
        point x, x0;
        vector ft0, Ft;
        bool slip;

        //- A pair not yet evaluated
        static pair make
        (
            const label surface,
            const label beam,
            const label cell,
            const vector& side,
            const scalar lambda,
            const bool active
        )
        {
            return
            {
                surface, beam, cell, side, lambda, active, false, false,
                {point::zero, 0, vector::zero, tensor::zero, -1}, 0,
                vector::zero, point::zero, point::zero, vector::zero,
                vector::zero, false
            };
        }
    };


private:

    // Private Data

        const beamCollection& beams_;

        //- The surfaces
        PtrList<rigidSurface> surfaces_;

        //- Margin of the search beyond the radius, m
        scalar searchDistance_;

        //- Is the active set updated at every iteration?
        bool everyIteration_;

        //- Tracked pairs and those of the last converged step
        DynamicList<pair> pairs_;
        DynamicList<pair> stored_;

        //- Time of the last evaluation and the translations of the
        //- surfaces then
        scalar time_;
        List<vector> shift_;

        //- Multiplier updates in the current step and the last converged
        multiplierUpdates enforcement_;

        //- Output file of the surface resultants
        autoPtr<OFstream> forcesFile_;

        //- Wall-clock seconds spent in search()
        clockTime timer_;
        scalar searchTime_;

        //- Cell centres (global numbering) and time of the last converged
        //- step
        vectorField storedX_;
        scalar storedTime_;

        //- Message of a new contact found beyond its surface in the
        //- current step (empty if none)
        string newTooDeep_;

        //- Pairs read at a restart (readState) and no state stored since:
        //- storeState keeps their sides and friction history as read
        bool stateRead_;


    // Private Member Functions

        //- Evaluate pair p at time t (nearest point from its side)
        void evaluate(pair& p, const scalar maxDistance) const;

        //- Add the untracked cells within searchDistance of a surface
        //- (inactive); true if any
        bool search();

        //- Set the force of an active pair from its law (and its
        //- friction)
        void setForce(pair& p) const;

        //- The spring force v and the return map of pair p with friction
        //- law fr (surfaceContactFriction.C)
        void stick
        (
            const pair& p,
            const frictionLaw& fr,
            vector& v,
            frictionLaw::result& r
        ) const;

        //- Add the derivative of the tangential force of pair p to the
        //- block dF/dw of its cell
        void addFrictionBlock(const pair& p, tensor& dFdw) const;

        //- Is there friction on any surface?
        bool friction() const;

        //- The time of the evaluation and the surfaces' translations then
        void setTime(const scalar t);

        //- Flags of the tracked (surface, cell) pairs, surface*nCells + cell
        std::vector<char> trackedCells() const;

        //- Add the forces and take the smallest gaps of the active pairs
        //- (of beam and of surface only, where >= 0)
        void addValues
        (
            vectorField& force,
            scalarField& gap,
            const label beam,
            const label surface
        ) const;

        //- Empty, or the message of a cell centre whose path within the
        //- step (straight from the last converged step to now, in the
        //- surface's frame) met a surface unseen (contactSurface::
        //- firstHit): an untracked one within its radius, a tracked one
        //- through it (through a cylinder or a closed triSurface and out
        //- again)
        string sweptPassThrough(const scalar t) const;


    // Private Member Functions (of a constraintSet: the pairs)

        //- (surfaceContactMultipliers.C)
        label nConstraints() const;
        const beamContactLaw& law(const label i) const;
        bool valid(const label i) const;
        bool active(const label i) const;
        scalar gap(const label i) const;
        scalar lambda(const label i) const;

        //- (And the force of an active pair)
        void set(const label i, const bool active, const scalar lambda);

        //- (The beam's: contactKind::shortWaveStiffness)
        scalar stiffness(const label i) const;

        scalar radius(const label i) const;

        //- (The force of a unit multiplier L_C n on the cell, the gap
        //- gradient n with respect to the cell's translation)
        void stencils(const labelUList& due, multiplierStencil& S) const;



public:

    //- Runtime type information
    TypeName("surfaces");


    // Constructors

        //- Construct from the contact dictionary (its surfaces entry)
        surfaceContact
        (
            const dictionary& contactDict,
            const beamCollection& beams,
            const Time& runTime
        );


    // Member Functions (of a contactKind: contactKind.H)

        //- A beam that touches a surface
        bool holds(const label bi) const;

        inline bool everyIteration() const;

        void evaluate(const scalar t);

        void addTo(beamSystem& system, const bool jac);

        bool updateActiveSet(const bool release);

        void updateMultipliersInside(const label iteration);

        //- The nested (Uzawa) update of the multipliers if a gap is above
        //- gapTolerance: updated (no predictor: dw, dpsi empty) or none
        nestedUpdate updateMultipliersNested
        (
            beamLinearSolver& solver,
            const beamSystem& system,
            List<vector>& dw,
            List<vector>& dpsi
        );

        string failure(const scalar t) const;

        void storeState();

        void restoreState();

        label nActive() const;

        inline scalar searchTime() const;

        scalar energy() const;

        inline void addReactions(List<vector>& Fn, List<vector>& Fm) const;

        void addCellValues(vectorField& force, scalarField& gap) const;

        inline bool lineContact() const;

        inline void addLineValues(vectorField& force, scalarField& gap) const;

        void writeRows(const Time& runTime, contactTable& table) const;

        //- Append the resultants on the surfaces to surfaceForces.dat
        void writeStep(const Time& runTime);

        //- The tracked pairs (uniform/surfaceContactState) and the
        //- surfaces (postProcessing/surfaces/<time>/<name>.vtk)
        void write(const Time& runTime) const;

        bool readState(const Time& runTime);

        void recordPenetrations
        (
            penetrationMonitor& monitor,
            const scalar t
        ) const;

        string initialOverlap(const scalar fraction) const;

        void checkPenalties() const;

        //- Contacts with friction sliding at the last evaluation: there
        //- may be no equilibrium on this path (surfaceContactFriction.C)
        string diagnosis() const;

        wordList linePartners(const label bi) const;

        void addPairLineValues
        (
            const label bi,
            const word& partner,
            vectorField& force,
            scalarField& gap
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#include "surfaceContactI.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
