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


inline bool Foam::beam::ownsFace
(
    const label fi,
    const UList<bool>& ownRows
) const
{
    return
        ownRows.empty()
     || (fi > 0 && ownRows[start_ + fi - 1])
     || (fi < nCells_ && ownRows[start_ + fi]);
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


inline Foam::label Foam::beam::nNodes() const
{
    return nCells_ + 2;
}


inline Foam::vectorField& Foam::beam::wRef()
{
    return w_;
}


inline Foam::tensorField& Foam::beam::LambdaRef()
{
    return Lambda_;
}


inline Foam::viscousFaces& Foam::beam::viscous()
{
    return viscous_;
}


inline Foam::beam::nodeMap Foam::beam::node(const label j) const
{
    // Nodes 0 and nCells + 1 are the end nodes, node j in between the
    // centre of cell j - 1; an end node belongs to the end cell
    const label c = min(max(j - 1, 0), nCells_ - 1);
    const vector E1(1, 0, 0);

    nodeMap n;
    n.cell = start_ + c;
    n.end = (j == 0) ? 0 : (j == nCells_ + 1 ? 1 : -1);
    if (n.end < 0)
    {
        n.r = r0_[c] + w_[c];
        n.t = Lambda_[c] & E1;
        n.Pw = tensor::I;
        n.Ppsi = Zero;
        n.Qpsi = tensor::I;
        n.arm = Zero;
        n.dwPrescribed = Zero;
        n.dpsiPrescribed = Zero;
    }
    else
    {
        const endNode& b = end_[n.end];
        n.r = b.r;
        n.t = b.Lambda & E1;
        n.Pw = b.Gww;
        n.Ppsi = b.Gwpsi;
        n.Qpsi = b.Gpsipsi;
        n.arm = b.r - (r0_[c] + w_[c]);
        n.dwPrescribed = b.dwPrescribed;
        n.dpsiPrescribed = b.dpsiPrescribed;
    }
    return n;
}


// ************************************************************************* //
