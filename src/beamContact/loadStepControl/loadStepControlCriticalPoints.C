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
\*---------------------------------------------------------------------------*/

#include "loadStepControl.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::loadStepControl::largestCompression
(
    word& beamName,
    scalar& N
) const
{
    beamName = word::null;
    N = -GREAT;
    vectorField n, m;
    for (const beam& b : model_.beams())
    {
        b.cellResultants(n, m);
        const tensorField& Lambda = b.Lambda();
        forAll(n, i)
        {
            const scalar Ni = -(n[i] & (Lambda[i] & vector(1, 0, 0)));
            if (Ni > N)
            {
                N = Ni;
                beamName = b.name();
            }
        }
    }
}


void Foam::loadStepControl::keepConvergedState()
{
    timeBefore_ = convergedTime_;
    beamBefore_ = compressedBeam_;
    compressionBefore_ = compression_;
    contactsBefore_ = contacts_;
    convergedTime_ = runTime_.value();
    largestCompression(compressedBeam_, compression_);
    contacts_ = model_.nActiveContacts();
}


Foam::string Foam::loadStepControl::criticalPoint()
{
    // Between states with different numbers of active contacts the
    // tangent jumps (a contact's penalty and the geometric stiffness of its
    // force come or go), and its sign may change with the jump rather than
    // at a singular tangent: such a pair is not compared
    const label sign = newton_.startSign();
    if (!(sign*determinantSign_ < 0) || contacts_ != contactsBefore_)
    {
        if (sign != 0)
        {
            determinantSign_ = sign;
        }
        return string();
    }

    OStringStream os;
    os  << "Critical point: the determinant of the tangent changed sign"
        << " between the converged states of time "
        << Time::timeName(timeBefore_) << " and "
        << Time::timeName(convergedTime_) << ": the load path passed a"
        << " point where the tangent is singular, a bifurcation (buckling)"
        << " point or a limit (snap) point, and goes on along an unstable"
        << " branch. ";
    if (compression_ > 0)
    {
        os  << "Beam " << compressedBeam_ << " carries the largest"
            << " compressive axial force, " << compression_ << " N at time "
            << Time::timeName(convergedTime_);
        if (compressionBefore_ > 0)
        {
            os  << " (beam " << beamBefore_ << ", " << compressionBefore_
                << " N at time " << Time::timeName(timeBefore_) << ")";
        }
        os  << ": a buckling (bifurcation) point if that is the buckling"
            << " load of the beam, else a snap (limit) point. ";
    }
    else
    {
        os  << "No beam is in axial compression: a snap (limit) point, or a"
            << " lateral or torsional bifurcation. ";
    }
    os  << "What helps: a small imperfection (a small lateral load, or an"
        << " initially curved centreline) that makes the path follow the"
        << " buckled branch instead of the bifurcation, or dynamics"
        << " (inertia) through a snap.";
    return os.str();
}


// ************************************************************************* //
