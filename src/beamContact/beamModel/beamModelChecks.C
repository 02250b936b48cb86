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

#include "beamModel.H"
#include "beamEndFvPatchVectorField.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::beamModel::checkMesh() const
{
    // (a parallel run: the beams of this rank, its cells numbered from
    // the rank's offset in the serial numbering)
    bool ok = (mesh_.nCells() == beams_.nLocalCells());
    label nPoints = 0;
    forAll(beams_, bi)
    {
        const beam& b = beams_[bi];
        if (!beams_.local(bi))
        {
            continue;
        }
        const label zonei = mesh_.cellZones().findZoneID(b.name());
        ok = ok && zonei >= 0
          && mesh_.cellZones()[zonei].size() == b.nCells()
          && mesh_.cellZones()[zonei][0] == b.start() - beams_.offset();
        nPoints += (b.nCells() + 1)*beams_.nSides();
    }
    if (!ok || mesh_.nPoints() != nPoints)
    {
        FatalIOErrorInFunction(properties_)
            << "The mesh does not match the beams of " << properties_.name()
            << " (cell numbers, cellZones or crossSectionPoints differ)."
            << nl << "Run beamMesh after changing " << properties_.name()
            << nl << exit(FatalIOError);
    }
}


void Foam::beamModel::checkPoints() const
{
    // The tube points of the state (the reference one from constant/, the
    // written one of a restart) as beamMesh and the solver make them;
    // within the round-off of ASCII output with 6 digits, well below a
    // change of geometry
    const tmp<pointField> tube(beams_.points());
    scalar scale = 0;
    scalar rmin = GREAT;
    for (const beam& b : beams_)
    {
        rmin = min(rmin, b.section().radius());
    }
    for (const point& p : tube())
    {
        scale = max(scale, cmptMax(cmptMag(p)));
    }
    const scalar tol = max(1e-6*scale, 1e-3*rmin);

    // Per beam in a serial run; all points of the processor mesh at once
    // in a parallel run (its points are in the order of decomposePar)
    const tmp<pointField> tpts(meshPoints(tube));
    const pointField& expected = tpts();
    const pointField& pts = mesh_.points();
    const label nChecks = Pstream::parRun() ? 1 : beams_.size();
    for (label bi = 0; bi < nChecks; ++bi)
    {
        const label start = Pstream::parRun() ? 0 : beams_.pointStart(bi);
        const label n =
            Pstream::parRun()
          ? pts.size()
          : (beams_[bi].nCells() + 1)*beams_.nSides();
        scalar worst = 0;
        for (label i = 0; i < n; ++i)
        {
            const label pi = start + i;
            worst = max(worst, mag(pts[pi] - expected[pi]));
        }
        if (!(worst <= tol))
        {
            const string which
            (
                Pstream::parRun()
              ? "of processor " + Foam::name(Pstream::myProcNo())
              : "of beam " + beams_[bi].name()
            );
            FatalIOErrorInFunction(properties_)
                << "The mesh points " << which.c_str() << " in "
                << mesh_.time().relativePath(mesh_.pointsInstance())
                    /polyMesh::meshSubDir/"points"
                << " lie up to " << worst << " m from the beam of "
                << properties_.name() << " (tolerance " << tol << " m): its"
                << " geometry (centreline, length, direction, radius) was"
                << " changed after beamMesh, or the points were edited."
                << nl << "Run beamMesh after changing " << properties_.name()
                << nl << exit(FatalIOError);
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::beamModel::prescribedRotationChange
(
    const scalar t0,
    const scalar t1,
    word& patchName
) const
{
    scalar change = 0;
    forAll(beams_, bi)
    {
        for (label e = 0; e < 2; ++e)
        {
            const label patchi = endPatch(bi, e);
            const beamEndFvPatchVectorField& bc =
                refCast<const beamEndFvPatchVectorField>
                (
                    Theta_.boundaryField()[patchi]
                );
            const bool held =
                bc.holds() == beamEndFvPatchVectorField::hold::all;
            const scalar d = mag(bc.function(t1) - bc.function(t0));
            if (held && d > change)
            {
                change = d;
                patchName = bc.patch().name();
            }
        }
    }
    return change;
}


// ************************************************************************* //
