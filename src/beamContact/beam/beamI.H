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

inline bool Foam::beam::endsConverged() const
{
    return endsConverged_;
}


inline const Foam::word& Foam::beam::name() const
{
    return name_;
}


inline Foam::label Foam::beam::start() const
{
    return start_;
}


inline Foam::label Foam::beam::nCells() const
{
    return nCells_;
}


inline Foam::scalar Foam::beam::cellLength() const
{
    return dL_;
}


inline Foam::scalar Foam::beam::length() const
{
    return nCells_*dL_;
}


inline const Foam::beamSection& Foam::beam::section() const
{
    return section_;
}


inline const Foam::vectorField& Foam::beam::r0() const
{
    return r0_;
}


inline const Foam::tensorField& Foam::beam::Lambda0() const
{
    return Lambda0_;
}


inline const Foam::vectorField& Foam::beam::w() const
{
    return w_;
}


inline const Foam::tensorField& Foam::beam::Lambda() const
{
    return Lambda_;
}


inline const Foam::beam::endNode& Foam::beam::end(const label e) const
{
    return end_[e];
}


inline const Foam::vector& Foam::beam::r0End(const label e) const
{
    return r0End_[e];
}


inline const Foam::tensor& Foam::beam::Lambda0End(const label e) const
{
    return Lambda0End_[e];
}


inline const Foam::List<Foam::beamFace>& Foam::beam::faces() const
{
    return faces_;
}


// ************************************************************************* //
