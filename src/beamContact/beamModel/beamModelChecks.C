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
    bool ok = (mesh_.nCells() == beams_.nCells());
    for (const beam& b : beams_)
    {
        const label zonei = mesh_.cellZones().findZoneID(b.name());
        ok = ok && zonei >= 0
          && mesh_.cellZones()[zonei].size() == b.nCells()
          && mesh_.cellZones()[zonei][0] == b.start();
    }
    if (!ok || mesh_.nPoints() != beams_.points()().size())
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
    const tmp<pointField> tpts(beams_.points());
    const pointField& expected = tpts();
    const pointField& pts = mesh_.points();
    scalar scale = 0;
    scalar rmin = GREAT;
    for (const beam& b : beams_)
    {
        rmin = min(rmin, b.section().radius());
    }
    for (const point& p : expected)
    {
        scale = max(scale, cmptMax(cmptMag(p)));
    }
    const scalar tol = max(1e-6*scale, 1e-3*rmin);

    forAll(beams_, bi)
    {
        const beam& b = beams_[bi];
        const label n = (b.nCells() + 1)*beams_.nSides();
        scalar worst = 0;
        for (label i = 0; i < n; ++i)
        {
            const label pi = beams_.pointStart(bi) + i;
            worst = max(worst, mag(pts[pi] - expected[pi]));
        }
        if (!(worst <= tol))
        {
            FatalIOErrorInFunction(properties_)
                << "The mesh points of beam " << b.name() << " in "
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
    for (const beam& b : beams_)
    {
        for (label e = 0; e < 2; ++e)
        {
            const label patchi = endPatch(b, e);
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
