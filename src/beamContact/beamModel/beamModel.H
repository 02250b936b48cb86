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

\*---------------------------------------------------------------------------*/

#ifndef beamModel_H
#define beamModel_H

#include "beamCollection.H"
#include "beamSystem.H"
#include "volFields.H"
#include "IOdictionary.H"
#include "OFstream.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class beamModel Declaration
\*---------------------------------------------------------------------------*/

class beamModel
{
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

        //- The coupled system
        beamSystem system_;

        //- Last converged state
        List<vectorField> wStored_;
        List<tensorField> LambdaStored_;

        //- Rotation vectors of the last converged state (cells and end
        //- nodes), kept continuous in time rather than wrapped to pi
        List<vectorField> thetaStored_;
        List<FixedList<vector, 2>> thetaEndStored_;

        //- End values per time step
        autoPtr<OFstream> endsFile_;


    // Private Member Functions

        //- Read a field after checking its boundary conditions
        static volVectorField readField(const fvMesh& mesh, const word& name);

        //- Construct a calculated output field
        static volVectorField outputField
        (
            const fvMesh& mesh,
            const word& name,
            const dimensionSet& dims
        );

        //- Check that the mesh was made from beamProperties
        void checkMesh() const;

        //- Patch index of an end patch of a beam
        label endPatch(const beam& b, const label e) const;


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

        //- Assemble residual and (if jac) Jacobian at time t
        //- Residual and (if jac) Jacobian of all beams at time t
        beamSystem& assemble(const scalar t, const bool jac = true)
        {
            return assemble(t, jac, t);
        }

        //- Newton predictor of the step from the state converged at
        //- tPrescribed to t: residual and Jacobian with the prescribed end
        //- values of tPrescribed and their change to t linearised
        //- (beam::assemble); the same as assemble(t) if tPrescribed == t
        beamSystem& assemble
        (
            const scalar t,
            const bool jac,
            const scalar tPrescribed
        );

        //- Did every end-node rotation of the last assembly converge?
        bool endsConverged() const;

        //- Apply the corrections of a Newton iteration
        void correct(const UList<vector>& dw, const UList<vector>& dpsi);

        //- Store the state as the last converged one
        void storeState();

        //- Go back to the last converged state
        void restoreState();

        //- Update the output fields from the state
        void updateFields();

        //- Append the end values at the current time to beamEnds.dat
        void writeEnds();

        //- Write the deformed points to <time>/polyMesh/points
        void writePoints() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
