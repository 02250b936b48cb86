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
    Foam::beamLinearSolver

Description
    Abstract solver of the linearised beam system J dx = -R, selected at run
    time by the entry \c linearSolver of the newton dictionary; a solver's
    options are the sub-dictionary \c <linearSolver>Coeffs beside it.

    A solver made by New() remembers its type and options (settings()):
    sibling() makes another of the same kind for a second system of the
    same cells (the second tangent of the nested multiplier update).

    In a distributed run (linearSolver petsc or schurComplement with
    -parallel) every process holds a system of all (global) cells with its
    part of the blocks, the matrix being the sum of the parts;
    setOwnedCells() names the cells whose rows a process owns. Serial
    solvers ignore it.

Usage
    \table
        Property     | Description                       | Required | Default
        linearSolver | blockLU, sparseLU, petsc or schurComplement | no | blockLU
        <linearSolver>Coeffs | options of the solver (petsc: petsc.H) | no | none
    \endtable

SourceFiles
    beamLinearSolver.C
    beamLinearSolverNew.C

\*---------------------------------------------------------------------------*/

#ifndef beamLinearSolver_H
#define beamLinearSolver_H

#include "beamSystem.H"
#include "dictionary.H"
#include "wordList.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class beamLinearSolver Declaration
\*---------------------------------------------------------------------------*/

class beamLinearSolver
{
    // Private Data

        //- The linearSolver entry and the solver's coefficients (set by New)
        dictionary settings_;

        //- First cell and number of the cells whose rows this process owns
        //- (size -1: not set)
        label ownedStart_;
        label ownedSize_;


protected:

    // Protected Member Functions

        //- The coefficients <type>Coeffs of dict, an empty dictionary if
        //- absent; FatalIOError for a keyword that is not in valid, or if
        //- the entry is not a dictionary
        static const dictionary& coeffs
        (
            const dictionary& dict,
            const word& type,
            const wordList& valid
        );

        //- First cell and number of the owned cells, if set
        label ownedStart() const
        {
            return ownedStart_;
        }

        label ownedSize() const
        {
            return ownedSize_;
        }


public:

    //- Runtime type information
    TypeName("beamLinearSolver");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            beamLinearSolver,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Constructors

        beamLinearSolver();


    // Selectors

        //- Select by the entry linearSolver of dict (default blockLU); in
        //- a parallel run a serial solver is wrapped in gathered
        static autoPtr<beamLinearSolver> New(const dictionary& dict);


    //- Destructor
    virtual ~beamLinearSolver() = default;


    // Member Functions

        //- Are all components of dw and dpsi finite?
        static bool finite(const UList<vector>& dw, const UList<vector>& dpsi);

        //- The linearSolver entry and coefficients this solver was made of
        const dictionary& settings() const
        {
            return settings_;
        }

        //- A new solver of this one's type, coefficients and owned cells,
        //- without factors
        autoPtr<beamLinearSolver> sibling() const;

        //- Distributed run: this process owns the rows of the global cells
        //- [start, start + size) (contiguous, in the order of the ranks);
        //- solvers that are not distributed ignore it
        void setOwnedCells(const label start, const label size);

        //- Factorise J of the system; false if it is singular
        virtual bool factorise(beamSystem& system) = 0;

        //- Factorise J and solve J dx = -R for the corrections of all
        //- cells; false if the matrix is singular or dx not finite
        bool solve
        (
            beamSystem& system,
            List<vector>& dw,
            List<vector>& dpsi
        );

        //- Solve J dx = -R for another R (Rn, Rm per cell) with the matrix
        //- of the last successful factorise(), without factorising again.
        //- A solver that cannot give the solution (an iterative one that
        //- did not converge, or no factors) returns non-finite dw, dpsi
        virtual void solveAgain
        (
            const UList<vector>& Rn,
            const UList<vector>& Rm,
            List<vector>& dw,
            List<vector>& dpsi
        ) = 0;

        //- Sign of the determinant of the matrix of the last successful
        //- factorise() (1 or -1), read from its factors without
        //- factorising again; 0 if unknown (no factors, a zero pivot, or
        //- a solver that cannot tell, the default). A change of sign
        //- between two converged states says that an odd number of
        //- eigenvalues of the tangent crossed zero between them: the load
        //- path passed a critical point (a bifurcation or a limit point)
        virtual label determinantSign() const
        {
            return 0;
        }

        //- Does the solver work on the distributed system of a parallel
        //- run itself (the default: no; New then wraps it in gathered,
        //- which solves on the master)? The distributed system: Jacobian
        //- the sum of the ranks' blocks, residuals summed (replicated; or
        //- each rank's rows only, ownRowsOnly),
        //- corrections of all cells returned on every rank (README,
        //- "Parallel runs"; DEVELOPERS.md)
        virtual bool distributed() const
        {
            return false;
        }

        //- Does a distributed solver read of the residuals only the rows
        //- each rank assembles (each complete there)? Then they are not
        //- summed over the ranks (beamSystem::rowsStay), only their norms
        virtual bool ownRowsOnly() const
        {
            return false;
        }

        //- Wall-clock seconds of communication between ranks so far
        virtual scalar communicationTime() const
        {
            return 0;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
