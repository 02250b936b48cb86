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

#include "beam.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::beam::addFace
(
    const label fi,
    beamSystem& system,
    const bool jac,
    const UList<bool>& ownRows
) const
{
    const beamFace& f = faces_[fi];
    const scalar h = 0.5*dL_;
    const vector rxn = f.dr ^ f.n;

    // Rows: cell left of the face (face is its east, sign +1) and right
    const label cellL = (fi > 0) ? start_ + fi - 1 : -1;
    const label cellR = (fi < nCells_) ? start_ + fi : -1;

    // Derivative blocks w.r.t. the unknowns of the left and right cells;
    // an end node is folded into its cell by the chain rule (on a copy:
    // the face's own blocks are those of an interior face)
    const bool fold = jac && (cellL < 0 || cellR < 0);
    FixedList<FixedList<tensor, 4>, 3> folded;
    vector dn0(Zero), dm0(Zero), drxn0(Zero);
    if (fold)
    {
        folded = {f.dn, f.dm, f.drxn};

        // The end node's columns (w, p) and its cell's (wC, pC)
        const bool startEnd = (cellL < 0);
        const nodeMap b = node(startEnd ? 0 : nCells_ + 1);
        const label w = startEnd ? beamFace::wL : beamFace::wR;
        const label p = startEnd ? beamFace::psiL : beamFace::psiR;
        const label wC = startEnd ? beamFace::wR : beamFace::wL;
        const label pC = startEnd ? beamFace::psiR : beamFace::psiL;
        for (FixedList<tensor, 4>& D : folded)
        {
            tensor dw, dpsi;
            b.chain(D[w], D[p], dw, dpsi);
            D[pC] += dpsi;
            D[wC] += dw;
        }

        // Predictor: the change of prescribed end values, linearised with
        // the face blocks of the end node (before they are folded into the
        // cell)
        const vector& dwb = b.dwPrescribed;
        const vector& dpsib = b.dpsiPrescribed;
        dn0 = (f.dn[w] & dwb) + (f.dn[p] & dpsib);
        dm0 = (f.dm[w] & dwb) + (f.dm[p] & dpsib);
        drxn0 = (f.drxn[w] & dwb) + (f.drxn[p] & dpsib);
    }
    const FixedList<tensor, 4>& dn = fold ? folded[0] : f.dn;
    const FixedList<tensor, 4>& dm = fold ? folded[1] : f.dm;
    const FixedList<tensor, 4>& drxn = fold ? folded[2] : f.drxn;

    const label rows[2] = {cellL, cellR};
    const scalar signs[2] = {1, -1};

    for (label ri = 0; ri < 2; ++ri)
    {
        const label row = rows[ri];
        if (row < 0 || (!ownRows.empty() && !ownRows[row]))
        {
            continue;
        }
        const scalar s = signs[ri];
        system.addResidual
        (
            row,
            s*(f.n + dn0),
            s*(f.m + dm0) + h*(rxn + drxn0)
        );

        if (!jac)
        {
            continue;
        }
        for (label side = 0; side < 2; ++side)
        {
            const label col = rows[side];
            if (col < 0)
            {
                continue;
            }
            const label w = (side == 0) ? beamFace::wL : beamFace::wR;
            const label p = (side == 0) ? beamFace::psiL : beamFace::psiR;

            beamSystem::block& B = system(row, col);
            B.nw += s*dn[w];
            B.npsi += s*dn[p];
            B.mw += s*dm[w] + h*drxn[w];
            B.mpsi += s*dm[p] + h*drxn[p];
        }
    }
}


void Foam::beam::evaluateFaces
(
    beamSystem* system,
    const bool jac,
    const UList<bool>& ownRows
)
{
    const vector CN = viscous_.CN();
    const vector CM = viscous_.CM();

    forAll(faces_, fi)
    {
        if (jac && !ownsFace(fi, ownRows))
        {
            continue;
        }
        const bool first = (fi == 0);
        const bool last = (fi == nCells_);

        const vector rL = first ? end_[0].r : r0_[fi - 1] + w_[fi - 1];
        const vector rR = last ? end_[1].r : r0_[fi] + w_[fi];

        faces_[fi].evaluate
        (
            rL,
            first ? end_[0].Lambda : Lambda_[fi - 1],
            rR,
            last ? end_[1].Lambda : Lambda_[fi],
            (first || last) ? 0.5*dL_ : dL_,
            first ? 0 : (last ? 1 : 0.5),
            viscous_.Gamma0(fi), viscous_.K0(fi), CN, CM, jac
        );
        if (system)
        {
            addFace(fi, *system, jac, ownRows);
        }
    }
}


// ************************************************************************* //
