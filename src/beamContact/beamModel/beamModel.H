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
    Foam::beamModel

Description
    The beams of a case on their mesh: reads constant/beamProperties, the
    fields 0/W (displacement, m) and 0/Theta (rotation vector of the total
    rotation, rad) with their end conditions, assembles the coupled Newton
    system, applies corrections, and writes W, Theta, the resultants
    beamForce and beamMoment (spatial, N and N m), the deformed tube points
    and the end values (postProcessing/<startTime>/beamEnds.dat).

SourceFiles
    beamModel.C
    beamModelContact.C
    beamModelIO.C
    beamModelTables.C
    beamModelChecks.C
    beamModelAssemble.C
    beamModelParallel.C

\*---------------------------------------------------------------------------*/

#ifndef beamModel_H
#define beamModel_H

#include "beamCollection.H"
#include "beamSystem.H"
#include "contactKind.H"
#include "timeIntegrator.H"
#include "contactOutput.H"
#include "penetrationMonitor.H"
#include "volFields.H"
#include "IOdictionary.H"
#include "OFstream.H"
#include "clockTime.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class beamModel Declaration
\*---------------------------------------------------------------------------*/

class beamModel
{
    //- An overlap of the start beyond this fraction of the smaller radius
    //- is an error (penalty laws; laws with multipliers: gapTolerance)
    static constexpr scalar initialOverlapFraction = 0.01;


    // Private Data

        const fvMesh& mesh_;

        //- constant/beamProperties
        IOdictionary properties_;

        //- The beams
        beamCollection beams_;

        //- Fields
        volVectorField W_;
        volVectorField Theta_;
        volVectorField force_;
        volVectorField moment_;

        //- The time integrator (steadyState: none, quasi-static): owns
        //- the velocities and accelerations, adds the inertia
        autoPtr<timeIntegrator> integrator_;

        //- Last converged state and its time
        scalar storedTime_;
        List<vectorField> wStored_;
        List<tensorField> LambdaStored_;

        //- Rotation vectors of the last converged state (cells and end
        //- nodes), kept continuous in time rather than wrapped to pi
        List<vectorField> thetaStored_;
        List<FixedList<vector, 2>> thetaEndStored_;

        //- Contact (if constant/beamProperties has a contact dictionary)
        //- Contact: the kinds the contact dictionary asks for (none if
        //- constant/beamProperties has no contact dictionary)
        PtrList<contactKind> contact_;
        autoPtr<contactOutput> contactOutput_;
        autoPtr<penetrationMonitor> penetrations_;
        autoPtr<volVectorField> contactForce_;
        autoPtr<volScalarField> contactGap_;

        //- End values per time step
        autoPtr<OFstream> endsFile_;

        //- Reactions of the supports per time step
        autoPtr<OFstream> reactionsFile_;

        //- Per beam the end-face resultants n, m of the start and of the
        //- end face at the state where the last step evaluated its forces,
        //- when the time integrator evaluates them inside the step
        //- (reactions.dat); empty otherwise
        List<FixedList<vector, 4>> evaluatedEnds_;

        //- Parallel run: the serial point of each point of the processor
        //- mesh (pointProcAddressing; empty in a serial run)
        labelList pointAddressing_;

        //- Per beam the patch indices of its start and end (findEndPatches)
        labelList endPatches_;

        //- Of the last assembly, over all ranks: the largest face force
        //- and face moment over the longest beam length, whether every
        //- end-node rotation converged
        scalar largestResultant_;
        bool endsConverged_;

        //- Wall-clock seconds of the assemblies' exchanges between ranks
        clockTime timer_;
        scalar communicationTime_;


    // Private Member Functions

        //- FatalError if the (processor) mesh has a processor patch: a
        //- beam split across ranks (before its fields are read)
        static void splitBeams(const fvMesh& mesh);

        //- Read a field after checking its boundary conditions
        static volVectorField readField(const fvMesh& mesh, const word& name);

        //- Construct a calculated output field
        template<class Type>
        static GeometricField<Type, fvPatchField, volMesh> outputField
        (
            const fvMesh& mesh,
            const word& name,
            const dimensionSet& dims
        );

        //- Parallel run: the beams of this rank and the point addressing
        //- of its mesh
        void startParallel();

        //- The values of a field on the two end patches of every beam (2 bi
        //- + e), from the ranks of the beams
        List<vector> allEnds(const volVectorField& field) const;

        //- The points of the processor mesh from tube points of all beams
        tmp<pointField> meshPoints(const tmp<pointField>& tubePoints)
            const;

        //- Check that the mesh was made from beamProperties
        void checkMesh() const;

        //- Check that the mesh points are the tube points of the beams'
        //- state (reference, or written at the restart time)
        void checkPoints() const;

        //- A restart: the state of uniform/beamState (w and Lambda of
        //- every cell to the last bit) where it is that of the fields W and
        //- Theta as read
        void readExactState();

        //- The end patches of every beam (endPatches_); an error naming a
        //- missing one
        void findEndPatches();

        //- Patch index of end e of beam bi
        label endPatch(const label bi, const label e) const
        {
            return endPatches_[2*bi + e];
        }

        //- Does the W (translation) or Theta (rotation) condition of end e
        //- of beam bi hold a component (of its displacement, rotation)?
        bool endHolds(const label bi, const label e, const bool rotation)
            const;

        //- Append the end values to beamEnds.dat
        void writeEnds();

        //- Append the reactions of the supports to reactions.dat
        void writeReactions();

        //- The part of contactChanged of kind k
        bool contactChanged
        (
            contactKind& k,
            beamLinearSolver& solver,
            const beamSystem& system
        );

        //- The contacts of the start: the tracked pairs of a restart, or a
        //- search; an overlap beyond its tolerance is an error unless the
        //- contact dictionary has allowInitialOverlap yes
        void startContact(const dictionary& contactDict);

        //- End nodes, faces and contact kernels of the state at time t
        //- (an assembly of the residuals into a scratch system)
        void evaluate(const scalar t);

        //- After a step whose forces the time integrator evaluated inside
        //- it: keep the end-face resultants of that evaluation, then
        //- evaluate the beams (not the contacts) at the converged state at
        //- t itself (beamModelAssemble.C)
        void evaluateStepEnd(const scalar t);


public:

    // Constructors

        //- Construct from mesh
        explicit beamModel(const fvMesh& mesh);


    // Member Functions

        const beamCollection& beams() const
        {
            return beams_;
        }

        const fvMesh& mesh() const
        {
            return mesh_;
        }

        const IOdictionary& properties() const
        {
            return properties_;
        }

        //- The kinds of contact (empty if the case has none)
        const PtrList<contactKind>& contact() const
        {
            return contact_;
        }

        //- Number of active contacts of all kinds
        label nActiveContacts() const;

        //- Print the largest contact penetration of the run
        void reportContact() const;

        //- Empty, or why a contact's kernels are not defined (the cause of
        //- a step whose residual is not finite)
        string contactDiagnosis() const;

        //- Residual and (if jac) Jacobian of all beams and contacts at
        //- time t into system
        void assemble(beamSystem& system, const scalar t, const bool jac)
        {
            assemble(system, t, jac, t, 0);
        }

        //- Residual and Jacobian of Newton iteration `iteration` (0: an
        //- evaluation outside Newton) into system. With tPrescribed != t
        //- (predictor) the prescribed end values are those of tPrescribed
        //- and their change to t enters linearised (beam::assemble). Each
        //- contact kind's active set is updated at iteration 2 (after the
        //- predictor), or at every iteration > 1 with search
        //- everyIteration; augmented Lagrangian multipliers inside Newton
        //- from iteration 3. Residuals only (jac false): the blocks keep
        //- the tangent of the last Newton iteration, which the nested
        //- multiplier update reads
        void assemble
        (
            beamSystem& system,
            const scalar t,
            const bool jac,
            const scalar tPrescribed,
            const label iteration
        );

        //- After a converged Newton solve, with solver holding the
        //- factorised tangent of system: re-check the contact active sets
        //- and make the nested multiplier updates; true if either changed
        //- (the step needs another Newton solve). A multiplier update also
        //- moves the beams by their linear response to it
        bool contactChanged
        (
            beamLinearSolver& solver,
            const beamSystem& system
        );

        //- Empty, or the message of a contact pass-through
        string contactFailure(const scalar t) const;

        //- Wall-clock seconds of the contact search so far
        scalar contactSearchTime() const;

        //- Did every end-node rotation of the last assembly converge?
        bool endsConverged() const
        {
            return endsConverged_;
        }

        //- The largest face force of the last assembly, and the largest
        //- face moment over the longest beam length (the scale of
        //- newtonSolver's relative residual test), over all ranks
        scalar largestResultant() const
        {
            return largestResultant_;
        }

        //- Wall-clock seconds of the exchanges between ranks in the
        //- assemblies so far (the residuals' sums)
        scalar communicationTime() const
        {
            return communicationTime_;
        }

        //- Apply the corrections of a Newton iteration
        void correct(const UList<vector>& dw, const UList<vector>& dpsi);

        //- The largest change (rad) from time t0 to t1 of a prescribed
        //- end rotation, and the patch it is on
        scalar prescribedRotationChange
        (
            const scalar t0,
            const scalar t1,
            word& patchName
        ) const;

        //- Make the cells' rotations orthonormal again (a converged step:
        //- the round-off drift of its corrections' products)
        void orthonormaliseRotations();

        //- Store the state as the last converged one
        void storeState();

        //- Go back to the last converged state
        void restoreState();

        //- Update the output fields from the state
        void updateFields();

        //- Append the values of a converged step: end values to
        //- beamEnds.dat, the reactions of the supports to reactions.dat,
        //- the contacts to contacts.dat, contactSummary.dat
        void writeStep();

        //- Write what the registered fields do not hold: the deformed
        //- points (<time>/polyMesh/points), the exact state
        //- (uniform/beamState) and the contact state
        void write() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
