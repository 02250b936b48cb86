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

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

inline Foam::label Foam::beamToBeamContact::nConstraints() const
{
    return pairs_.size();
}


inline const Foam::beamContactLaw&
Foam::beamToBeamContact::law(const label i) const
{
    return law(pairs_[i]);
}


inline bool Foam::beamToBeamContact::valid(const label i) const
{
    return pairs_[i].valid;
}


inline bool Foam::beamToBeamContact::active(const label i) const
{
    return pairs_[i].active;
}


inline Foam::scalar Foam::beamToBeamContact::gap(const label i) const
{
    return pairs_[i].kernel.gap;
}


inline Foam::scalar Foam::beamToBeamContact::lambda(const label i) const
{
    return pairs_[i].lambda;
}


inline void Foam::beamToBeamContact::set
(
    const label i,
    const bool active,
    const scalar lambda
)
{
    pairs_[i].active = active;
    pairs_[i].lambda = lambda;
}


inline Foam::scalar Foam::beamToBeamContact::radius(const label i) const
{
    return smallerRadius(pairs_[i]);
}


inline Foam::scalar Foam::beamToBeamContact::gap0(const label i) const
{
    return pairs_[i].gap0;
}


inline Foam::scalar Foam::beamToBeamContact::evaluationFraction() const
{
    return fraction_;
}


inline Foam::scalar Foam::beamToBeamContact::smallerRadius
(
    const contactPair& p
) const
{
    return min
    (
        beams_[p.beamA].section().radius(),
        beams_[p.beamB].section().radius()
    );
}


inline const Foam::beamPairKind& Foam::beamToBeamContact::kind
(
    const contactPair& p
) const
{
    return kinds_[p.kind];
}


inline const Foam::beamContactLaw& Foam::beamToBeamContact::law
(
    const contactPair& p
) const
{
    return kind(p).law();
}


inline bool Foam::beamToBeamContact::line(const contactPair& p) const
{
    return kind(p).line();
}


inline Foam::label Foam::beamToBeamContact::nForcedNodes
(
    const label i
) const
{
    return kind(pairs_[i]).nForcedNodes(pairs_[i].kernel);
}


inline void Foam::beamToBeamContact::addReactions
(
    List<vector>& Fn,
    List<vector>& Fm
) const
{
    multiplierUpdates::addReactions(*this, Fn, Fm);
}


inline void Foam::beamToBeamContact::setDynamic()
{
    enforcement_.setDynamic();
}


inline void Foam::beamToBeamContact::setEvaluationFraction(const scalar s)
{
    fraction_ = s;
}


// ************************************************************************* //
