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
    Foam::constraintSet

Description
    The tracked contacts of a contact kind as the enforcement
    (multiplierUpdates) sees them: constraint i has a law, a gap of the last
    evaluation, a multiplier and an active state, the beams' stiffness
    against its gap and, for the nested update, its multiplier stencil.
    A kind offers this view of its pairs (beamToBeamContact, surfaceContact)
    and need not know which law a pair has.

\*---------------------------------------------------------------------------*/

#ifndef constraintSet_H
#define constraintSet_H

#include "beamContactLaw.H"
#include "multiplierStencil.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class constraintSet Declaration
\*---------------------------------------------------------------------------*/

class constraintSet
{
public:

    //- Destructor
    virtual ~constraintSet() = default;


    // Member Functions

        //- Number of constraints
        virtual label nConstraints() const = 0;

        //- The law of constraint i
        virtual const beamContactLaw& law(const label i) const = 0;

        //- Was constraint i found in the last evaluation?
        virtual bool valid(const label i) const = 0;

        //- Is constraint i active?
        virtual bool active(const label i) const = 0;

        //- Gap of constraint i in the last evaluation, m
        virtual scalar gap(const label i) const = 0;

        //- Multiplier of constraint i
        virtual scalar lambda(const label i) const = 0;

        //- The gap of constraint i at the end of the last converged step
        //- (GREAT: not known; multiplierUpdates::gapTarget)
        virtual scalar gap0(const label) const
        {
            return GREAT;
        }

        //- The fraction of a step at which the gaps are evaluated (1: at
        //- the step end; 1/2: the implicit midpoint rule)
        virtual scalar evaluationFraction() const
        {
            return 1;
        }

        //- Set the active state and the multiplier of constraint i
        virtual void set
        (
            const label i,
            const bool active,
            const scalar lambda
        ) = 0;

        //- The beams' stiffness against the gap of constraint i at the
        //- shortest wave of its cells (N/m for a point, N/m^2 for a line)
        virtual scalar stiffness(const label i) const = 0;

        //- A length that a trusted linearised gap change stays below (a
        //- tenth of it): the smaller radius of the contact
        virtual scalar radius(const label i) const = 0;

        //- The multiplier stencils of the constraints due, in their order
        virtual void stencils
        (
            const labelUList& due,
            multiplierStencil& S
        ) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
