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
    Foam::beamLinearSolvers::sparseLU

Description
    Sparse direct LU solver (Eigen's SparseLU with COLAMD ordering). The
    symbolic analysis is kept while the block pattern does not change.
    The only class of the project that sees Eigen.

SourceFiles
    sparseLU.C

\*---------------------------------------------------------------------------*/

#ifndef beamLinearSolvers_sparseLU_H
#define beamLinearSolvers_sparseLU_H

#include "beamLinearSolver.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace beamLinearSolvers
{

/*---------------------------------------------------------------------------*\
                          Class sparseLU Declaration
\*---------------------------------------------------------------------------*/

class sparseLU
:
    public beamLinearSolver
{
    // Private Data

        //- Eigen matrix and factorisation (hidden from the header)
        struct eigenData;
        std::unique_ptr<eigenData> data_;


public:

    //- Runtime type information
    TypeName("sparseLU");


    // Constructors

        //- Construct from dictionary
        explicit sparseLU(const dictionary& dict);


    //- Destructor
    virtual ~sparseLU();


    // Member Functions

        virtual bool factorise(beamSystem& system);

        virtual void solveAgain
        (
            const UList<vector>& Rn,
            const UList<vector>& Rm,
            List<vector>& dw,
            List<vector>& dpsi
        );

        //- Sign of the determinant from Eigen's factors (0 if none)
        virtual label determinantSign() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace beamLinearSolvers
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
