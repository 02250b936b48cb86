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
    Foam::beamToBeamContact

Description
    The beam-to-beam kind of contact (contactKind, key pairs): one store
    of tracked pairs of the beam-pair kinds (beamPairKind: pointToPoint,
    crossing beams; lineToLine, nearly parallel ones; either of a beam with
    itself under the rules of selfContact), a pair keeping its kind over
    the angle band of contactSettings: Hermite centrelines, the broad phase
    of the search (each kind's narrow phase), active set, contributions to
    the beamSystem, the pairs as the constraints of their enforcement
    (multiplierUpdates), pass-through detection and output.

    Tracked pairs (contactPair): the closest-point pairs (s on A, u on B)
    with a gap below searchDistance, their closest points followed from
    iterate to iterate, the side of the last converged step, multiplier.

    Active set. With search everyStep, the search runs once after the
    first (predictor) Newton iteration of a step and adds the pairs that
    the law makes active; the set is then fixed for the Newton solve. When
    it has converged the set is checked again (updateActiveSet(true)): new
    pairs are added and active pairs that the law no longer holds (a
    penalty contact that would pull) are released; if the set changed,
    the step makes another Newton solve (never released on an iterate not
    converged: no chatter). With search everyIteration the search adds new
    pairs before every assembly from the second iteration on. A pair found
    by the search (broad phase: contactSearch over the bounding boxes of the
    Hermite segments grown by the radius and searchDistance/2; narrow
    phase: the kinds' beamPairKind::search) is new
    unless a tracked pair of the same beams has the same points (1e-6 L_C).

    Force on the cells: the node forces and couples of pointContact go to
    the cells whose centres they are; those on an end node to the end cell
    with the moment (r_b - r_C) x F_i (beam::endNode).

    Pass-through (failure): a tracked pair on the other side of its last
    normal, a new contact deeper than the smaller radius, or crossing
    segments whose sides changed within the step (the sweep).

Usage
    The entries of contact { ... } (contactSettings.H). Output: rows of
    types point and line in contacts.dat, contactForce, contactGap, the
    lineForce files, <time>/uniform/contactState (restarts).

SourceFiles
    beamToBeamContactI.H
    beamToBeamContact.C
    beamToBeamContactForces.C
    beamToBeamContactSearch.C
    beamToBeamContactActiveSet.C
    beamToBeamContactMultipliers.C
    beamToBeamContactChecks.C
    beamToBeamContactSweep.C
    beamToBeamContactStencils.C
    beamToBeamContactIO.C

\*---------------------------------------------------------------------------*/

#ifndef beamToBeamContact_H
#define beamToBeamContact_H

#include "contactKind.H"
#include "beamContactLaw.H"
#include "contactSettings.H"
#include "hermiteCentreline.H"
#include "beamPairKind.H"
#include "multiplierUpdates.H"
#include "clockTime.H"
#include "lineContactIndex.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class contactTable;

/*---------------------------------------------------------------------------*\
                      Class beamToBeamContact Declaration
\*---------------------------------------------------------------------------*/

class beamToBeamContact
:
    public contactKind,
    private constraintSet
{
    // Private Data

        //- The beams
        const beamCollection& beams_;

        //- The contact dictionary: pairs, search, kinds and laws
        const contactSettings settings_;

        //- Current centrelines
        PtrList<hermiteCentreline> curves_;

        //- Centrelines of the last converged step (the sweep of a step)
        PtrList<hermiteCentreline> storedCurves_;

        //- Tracked pairs (with their kernels of the last evaluation)
        DynamicList<trackedPair> pairs_;

        //- Tracked pairs of the last converged step (their states and
        //- gaps)
        DynamicList<contactPair> stored_;
        DynamicList<scalar> storedGap_;

        //- The fraction of the step at which the kernels were evaluated
        //- (setEvaluationFraction)
        scalar fraction_;

        //- Pairs read at a restart (readState) and no state stored since:
        //- storeState keeps them as read
        bool stateRead_;

        //- Wall-clock seconds spent in search()
        mutable clockTime timer_;
        mutable scalar searchTime_;

        //- A new contact found too deep in the step (checkNew; or empty)
        string newTooDeep_;

        //- Closest points undefined in the last evaluation (or empty)
        string undefined_;

        //- The enforcement of the pairs by their laws
        multiplierUpdates enforcement_;

        //- The tracked line contacts at their slave cells (updateActiveSet)
        lineContactIndex trackedLine_;

        //- The rules of self-contact
        const selfContact self_;

        //- What the kinds read of the store, and the kinds (pointToPoint
        //- before lineToLine: the order of the search)
        const beamPairKind::context context_;
        const PtrList<beamPairKind> kinds_;


    // Private Member Functions

        //- The kind of a pair
        inline const beamPairKind& kind(const contactPair& p) const;

        //- The law of a pair
        inline const beamContactLaw& law(const contactPair& p) const;

        //- Is a pair a line-type contact?
        inline bool line(const contactPair& p) const;

        //- Nodes of pair i whose forces are applied (two-half-pass: slave)
        inline label nForcedNodes(const label i) const;

        //- Evaluate pair i (closest points from its last ones)
        void evaluatePair(const label i);

        //- Does this rank add rows of pair i to the system (a parallel
        //- run: the ranks that assemble the rows of its nodes' cells, each
        //- its own rows)?
        bool owned(const label i) const;

        //- Add the node forces of pair i to the system
        void addPair(const label i, beamSystem& system, const bool jac);

        //- The kernel's forces of pair i (and, if jac, their
        //- derivatives); the number of its nodes that carry a force
        label pairForces(const label i, const bool jac);

        //- The nodes of the kernel of pair i and their maps into the
        //- system (beam::node)
        void nodeMaps
        (
            const label i,
            FixedList<beam::nodeMap, pointContact::maxNodes>& maps
        ) const;

        //- Are p and q the same contact (same beams, points within 1e-6
        //- of a cell length; a point contact of a beam with itself also
        //- with s and u swapped)?
        bool sameContact(const contactPair& p, const contactPair& q) const;

        //- New pairs of the broad and narrow phase (none at the slave
        //- cells of trackedLine_)
        void search(DynamicList<contactPair>& found) const;

        //- The pairs every rank found, in the ranks' order, on every rank
        void gatherFound(DynamicList<contactPair>& found) const;

        //- Track a pair of state p (not yet evaluated)
        void track(const contactPair& p);

        //- The states of the pairs to stored_
        void storePairs();

        //- The gaps of the pairs at the state itself (the kernels are
        //- those of the evaluation state; GREAT: not kept there)
        scalarField endGaps();

        //- Record a new contact found deeper than the smaller radius, or
        //- in a dynamic run than its penetrationWarning fraction
        void checkNew(const trackedPair& p);

        //- Empty, or a gap above gapTolerance with no updates left
        string updatesUsedUp(const scalar t) const;


    // Private Member Functions (of a constraintSet: the pairs)

        label nConstraints() const;

        const beamContactLaw& law(const label i) const;

        bool valid(const label i) const;

        bool active(const label i) const;

        scalar gap(const label i) const;

        scalar lambda(const label i) const;

        void set(const label i, const bool active, const scalar lambda);

        //- (Per beam 1/(1/(EI k^4) + 1/(GA k^2)), k = pi/h, h the slave
        //- cell length, the two beams in series; per point times h)
        scalar stiffness(const label i) const;

        scalar radius(const label i) const;

        scalar gap0(const label i) const;

        scalar evaluationFraction() const;

        void stencils(const labelUList& due, multiplierStencil& S) const;


        //- Add the contact forces and take the smallest gaps per cell (of
        //- the line contacts only: gaps of their slave cells)
        void sumCellValues
        (
            vectorField& force,
            scalarField& gap,
            const bool linesOnly,
            const labelPair& only = labelPair(-1, -1)
        ) const;

        //- Cell (global numbering) of node n of the kernel k of pair p
        label nodeCell
        (
            const contactPair& p,
            const pointContact& k,
            const label n
        ) const;

        //- Cell of beam bi at s (global numbering) and xi
        label cellOf(const label bi, const scalar s, scalar& xi) const;

        //- The smaller radius of the beams of pair p
        scalar smallerRadius(const contactPair& p) const;

        //- Empty, or the message of beams (crossing, parallel, self) that
        //- passed through unseen in the step (beamToBeamContactSweep.C)
        string sweptPassThrough(const scalar t) const;

        //- "beams A and B" ("beam A (self-contact)"), the cells of pair p
        string pairName(const contactPair& p) const;
        string cells(const contactPair& p) const;


public:

    //- Runtime type information
    TypeName("pairs");


    // Constructors

        //- Construct from the contact dictionary
        beamToBeamContact
        (
            const dictionary& dict,
            const beamCollection& beams,
            const Time& runTime
        );


    // Member Functions (of a contactKind: contactKind.H)

        //- A beam paired with another (self-contact does not hold it)
        bool holds(const label bi) const;

        bool everyIteration() const;

        //- Centrelines and closest points of the current state (t unused)
        void evaluate(const scalar t);

        //- (The kernels keep the node forces, for the output)
        void addTo(beamSystem& system, const bool jac);

        bool updateActiveSet(const bool release);

        //- Update the multipliers of the active pairs from the last
        //- evaluation (iteration >= 3)
        void updateMultipliersInside(const label iteration);

        //- Nested update if a gap is above gapTolerance (inside Newton:
        //- updated while a gap is not closed yet); dw, dpsi: the predictor
        //- of the next iteration; refused: a switching step not trusted
        nestedUpdate updateMultipliersNested
        (
            beamLinearSolver& solver,
            const beamSystem& system,
            List<vector>& dw,
            List<vector>& dpsi
        );

        string failure(const scalar t) const;

        //- (Normals and pairs)
        void storeState();

        void restoreState();

        label nActive() const;

        scalar searchTime() const;

        scalar energy() const;

        inline void addReactions(List<vector>& Fn, List<vector>& Fm) const;

        //- (The pairs close to their gaps of the last converged step
        //- where those penetrated)
        inline void setDynamic();

        inline void setEvaluationFraction(const scalar s);

        void addCellValues(vectorField& force, scalarField& gap) const;

        bool lineContact() const;

        //- (The node forces of the line contacts, the smallest gaps of
        //- their slave cells)
        void addLineValues(vectorField& force, scalarField& gap) const;

        void writeRows(const Time& runTime, contactTable& rows) const;

        //- The tracked pairs to <time>/uniform/contactState
        void write(const Time& runTime) const;

        bool readState(const Time& runTime);

        void recordPenetrations
        (
            penetrationMonitor& monitor,
            const scalar t
        ) const;

        string initialOverlap(const scalar fraction) const;

        string diagnosis() const;

        void checkPenalties() const;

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

#include "beamToBeamContactI.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
