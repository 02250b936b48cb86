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
    Foam::beam

Description
    One Simo-Reissner beam discretised by cell-centred finite volumes: a
    chain of nCells equal cells along the reference centreline, unknowns
    (dw, dpsi) per cell, displacement updated additively and the rotation
    tensor multiplicatively, Lambda <- exp(dpsi) Lambda.

    Cell balance (paper Eqs. 5-6), faces w and e:
        n_e - n_w + f L_C = 0,
        m_e - m_w + L_C/2 (r'_e x n_e + r'_w x n_w) + t L_C = 0.

    End faces are evaluated like inner faces between the end cell and an
    end node half a cell away. The end node takes its displacement and
    rotation from the end conditions: prescribed, or reconstructed from the
    prescribed force and moment (Gamma_b = C_N^-1 Lambda_b^T n_b,
    K_b = K0_b + C_M^-1 Lambda_b^T m_b), so that the face reproduces the
    load exactly and its linearisation follows by the chain rule.

Usage
    One sub-dictionary per beam in the \c beams dictionary of
    constant/beamProperties:
    \table
        Property     | Description                         | Required | Default
        nCells       | number of cells > 0                 | yes      |
        centreline   | reference centreline (beamCentreline) | yes    |
        crossSection | cross-section (beamSection)         | yes      |
        material     | material (beamSection)              | yes      |
        damping      | Rayleigh damping of a dynamic run   | no       | none
                     | (timeIntegrator)                    |          |
        lineLoad     | dead distributed load (N/m),        | no       | none
                     | Function1 of time                   |          |
        lineLoadCoeffs | its coefficients, if lineLoad is  | no       |
                     | given in the dictionary form        |          |
    \endtable

SourceFiles
    beamI.H
    beam.C
    beamFaces.C
    beamEnds.C
    beamSupports.C
    beamTemplates.C

\*---------------------------------------------------------------------------*/

#ifndef beam_H
#define beam_H

#include "beamNodes.H"

#include "beamCentreline.H"
#include "beamSection.H"
#include "beamFace.H"
#include "viscousFaces.H"
#include "beamSystem.H"
#include "Function1.H"
#include "vectorField.H"
#include "tensorField.H"
#include "stringList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class beamEndFvPatchVectorField;

/*---------------------------------------------------------------------------*\
                             Class beam Declaration
\*---------------------------------------------------------------------------*/

class beam
{
public:

    //- State of an end node and its derivative w.r.t. the end cell
    typedef beamEndNode endNode;

    //- Node j = 0 .. nCells + 1 of the beam's chain and how it moves with
    //- the unknowns of its cell (beamNodes.H)
    typedef beamNodeMap nodeMap;

    //- Largest nCells of a beam (a mesh within memory: about 3 kB a cell)
    static constexpr label maxCells = 1000000;


private:

    // Private Data

        //- Name (cellZone and patch prefix)
        word name_;

        //- Index of the first cell in the global numbering
        label start_;

        //- Number of cells
        label nCells_;

        //- Reference centreline
        autoPtr<beamCentreline> centreline_;

        //- Cross-section and material
        beamSection section_;

        //- Optional dead line load (N/m)
        autoPtr<Function1<vector>> lineLoad_;

        //- Cell length
        scalar dL_;


        // Reference configuration

            //- Cell centres and triads
            vectorField r0_;
            tensorField Lambda0_;

            //- End nodes (0 = start, 1 = end)
            FixedList<vector, 2> r0End_;
            FixedList<tensor, 2> Lambda0End_;

            //- Reference strains of the nCells + 1 faces
            //- (face 0 = start, face i between cells i-1 and i)
            vectorField Gamma0_;
            vectorField K0_;


        // Current configuration

            vectorField w_;
            tensorField Lambda_;

            //- End nodes and their derivatives
            FixedList<endNode, 2> end_;

            //- Evaluated faces (nCells + 1)
            List<beamFace> faces_;


        //- End conditions (0 = start, 1 = end) of W and Theta
        FixedList<const beamEndFvPatchVectorField*, 2> endW_;
        FixedList<const beamEndFvPatchVectorField*, 2> endTheta_;

        //- Has a non-converged end rotation been reported?
        bool endWarned_;

        //- Did the end rotations of the last evaluation converge?
        bool endsConverged_;

        //- Stiffness-proportional damping of the faces: their
        //- stiffnesses and reference strains (viscousFaces.H)
        viscousFaces viscous_;


    // Private Member Functions

        //- FatalIOError unless the length, cell length and stiffness
        //- products of the assembly are finite, normal numbers
        void checkScales(const dictionary& dict) const;

        //- Build the reference configuration
        void setReference();

        //- Record (and report once) an end rotation whose solve did not
        //- converge: residual, half-cell rotation phi (rad), time
        void checkEndConverged
        (
            const label e,
            const scalar residual,
            const scalar phi,
            const scalar t
        );

        //- Rotation of end node e from the end-face moment mb (spatial,
        //- sign of the face); returns d(dpsi_b)/d(dpsi_C)
        tensor momentEnd
        (
            const label e,
            const tensor& LambdaC,
            const scalar sigma,
            const scalar Lf,
            const vector& mb,
            const scalar t
        );

        //- Rotation of end node e with the twist held and no bending
        //- moment (fixedTwist); returns d(dpsi_b)/d(dpsi_C)
        tensor twistEnd
        (
            const label e,
            const tensor& LambdaC,
            const scalar sigma,
            const scalar Lf,
            const scalar t
        );

        //- End node at time t; prescribed values taken at tPrescribed,
        //- their change from there to t kept in dw/dpsiPrescribed
        void updateEnd
        (
            const label e,
            const scalar t,
            const scalar tPrescribed
        );

        //- Evaluate the faces of the current state and, given a system,
        //- add them to the rows of ownRows (empty: all; with jac only the
        //- faces of those rows)
        void evaluateFaces
        (
            beamSystem* system, const bool jac, const UList<bool>& ownRows
        );

        //- The rigid-body motions of the reference configuration that
        //- the end conditions leave free, described for a message
        //- (empty: the beam is held)
        stringList freeMotions() const;

        //- Add face fi to the residual/Jacobian rows of ownRows (empty:
        //- both)
        void addFace
        (
            const label fi, beamSystem& system, const bool jac,
            const UList<bool>& ownRows
        ) const;


public:

    // Constructors

        //- Construct from name, dictionary and global index of first cell
        beam(const word& name, const dictionary& dict, const label start);

        //- No copy construct
        beam(const beam&) = delete;


    // Member Functions

        // Access

            //- Did the end-node rotations of the last evaluation
            //- converge? (A state whose end moments are not met cannot
            //- be a converged Newton state)
            inline bool endsConverged() const;

            //- Is face fi next to a row of ownRows (empty: every row)?
            inline bool ownsFace(const label fi, const UList<bool>&) const;

            inline const word& name() const;

            inline label start() const;

            inline label nCells() const;

            inline scalar cellLength() const;

            inline scalar length() const;

            inline const beamSection& section() const;

            inline const vectorField& r0() const;

            inline const tensorField& Lambda0() const;

            inline const vectorField& w() const;

            inline const tensorField& Lambda() const;

            //- End node (0 = start, 1 = end)
            inline const endNode& end(const label e) const;

            inline const vector& r0End(const label e) const;

            inline const tensor& Lambda0End(const label e) const;

            //- Evaluated faces
            inline const List<beamFace>& faces() const;

            //- Number of nodes, nCells + 2
            inline label nNodes() const;

            //- Node j (0 .. nCells + 1) of the current state and its map
            //- into the system (inline: what a caller does not read of it is
            //- not computed)
            inline nodeMap node(const label j) const;


        // State

            //- Set the end conditions from the patch fields
            void setEnds
            (
                const beamEndFvPatchVectorField& wStart,
                const beamEndFvPatchVectorField& wEnd,
                const beamEndFvPatchVectorField& thetaStart,
                const beamEndFvPatchVectorField& thetaEnd
            );

            //- FatalIOError (naming the field files and the end patches)
            //- if the end conditions leave a rigid-body motion of the
            //- reference configuration free (beamSupports.C)
            void checkSupports() const;

            //- Set the state from cell displacements and rotation vectors
            void setState(const vectorField& w, const vectorField& theta);

            //- Access the state (for storing and restoring)
            inline vectorField& wRef();

            inline tensorField& LambdaRef();

            //- Apply the Newton corrections of the cells of this beam
            void correct(const UList<vector>& dw, const UList<vector>& dpsi);

            //- Make the cells' rotation tensors orthonormal again: the
            //- round-off drift of the products of a step's corrections
            //- (once a converged step)
            void orthonormaliseRotations();

            //- The stiffness-proportional damping of the faces: b/dt of
            //- the step, the strains of the step start (keepStrains with
            //- faces())
            inline viscousFaces& viscous();


        // Evaluation

            //- Evaluate the end nodes and faces at time t and add the
            //- residual (and Jacobian) contributions to the system. With
            //- tPrescribed != t (Newton predictor, jac only) the prescribed
            //- end values are those of tPrescribed and their change to t
            //- enters the residual linearised: the step starts from the
            //- tangent of the last converged state instead of a jump. A
            //- parallel run: the rows of ownRows (per global cell; empty:
            //- all), and with jac only their faces
            void assemble
            (
                const scalar t,
                beamSystem& system,
                const bool jac,
                const scalar tPrescribed,
                const UList<bool>& ownRows = UList<bool>()
            );

            //- Evaluate the end nodes (and, if faces, the faces) at time t
            //- as assemble does, without adding anything: a beam of another
            //- rank in a parallel run, whose curve the contact reads
            void evaluate
            (
                const scalar t,
                const scalar tPrescribed,
                const bool faces
            );

            //- Centres and triads of the nCells + 1 cross-sections
            //- (end nodes and inner faces) of the current state
            void sections(vectorField& centres, tensorField& triads) const;

            //- Cell force and moment resultants (mean of the two faces)
            void cellResultants(vectorField& n, vectorField& m) const;

            //- Strain energy of the evaluated faces (J): the sum over the
            //- faces of Lf/2 (Gamma . C_N Gamma + K . C_M K), Lf the cell
            //- length (half of it at the end faces)
            scalar strainEnergy() const;

            //- Add a force F and couple C on node r to the system: F and
            //- r.moment(F, C) to the residual of its cell and, with jac,
            //- the blocks of that row from the derivatives dFC[m] (Fp,
            //- Fpsi, Cp, Cpsi: of F and C w.r.t. the position and the
            //- rotation of node nodes[m], m < nNodes) through the nodes'
            //- maps, the change of the arm of an end node r and, in the
            //- predictor, the prescribed change of the nodes, linearised
            //- (beamTemplates.C)
            template<class NodeList, class BlockList>
            static void addNodeLoad
            (
                beamSystem& system,
                const nodeMap& r,
                const vector& F,
                const vector& C,
                const NodeList& nodes,
                const BlockList& dFC,
                const label nNodes,
                const bool jac
            );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#include "beamI.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "beamTemplates.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
