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
#include "rotationTools.H"
#include "dictionaryChecks.H"

#include <cmath>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::beam::checkScales(const dictionary& dict) const
{
    // The products of lengths and stiffnesses that the residual and the
    // Jacobian are made of, and the length squared of the contact search,
    // must be finite, normal numbers (and so their inverses): an overflow
    // or underflow is bad input, not a step to try
    const scalar L = centreline_->length();
    const scalar h = L/nCells_;
    const vector& CN = section_.CN();
    const vector& CM = section_.CM();
    const scalar values[] =
    {
        L*L, h*h, cmptMax(CN)*h, cmptMin(CN)/h, cmptMax(CM)/h, cmptMin(CM)/h,
        cmptMax(CN)*h*h, cmptMax(CN)*L*L
    };
    bool ok = true;
    for (const scalar v : values)
    {
        ok = ok && std::isnormal(v) && std::isnormal(1/v);
    }
    if (ok)
    {
        // The rotational against the translational stiffness of a cell:
        // r^2/(4 h^2) for a round section. Beyond 1e14 either way the
        // Newton system is singular to machine precision
        const scalar ratio[] =
        {
            cmptMin(CM)/(cmptMax(CN)*h*h), cmptMax(CM)/(cmptMin(CN)*h*h)
        };
        if (!(ratio[0] > 1e-14 && ratio[1] < 1e14))
        {
            FatalIOErrorInFunction(dict)
                << "Beam " << name_ << " in dictionary " << dict.name()
                << ": its bending and torsional stiffnesses (GJ, EI2, EI3)"
                << " = " << CM << " N m^2 against its axial and shear"
                << " stiffnesses (EA, kGA, kGA) = " << CN << " N over a"
                << " cell length " << h << " m differ by a factor "
                << ratio[0] << " .. " << ratio[1] << " (C_M/(C_N h^2),"
                << " beyond 1e-14 .. 1e14): the Newton system would be"
                << " singular to machine precision. Check 'I2', 'I3', 'J',"
                << " 'A' and 'radius' of the crossSection, and 'nCells'"
                << nl << exit(FatalIOError);
        }
    }
    else
    {
        FatalIOErrorInFunction(dict)
            << "Beam " << name_ << " in dictionary " << dict.name()
            << ": its length " << L << " m, cell length " << h
            << " m (nCells " << nCells_ << ") and section stiffnesses"
            << " (EA, kGA, kGA) = " << CN << " N, (GJ, EI2, EI3) = " << CM
            << " N m^2 give products beyond the range of floating-point"
            << " numbers. Check 'length', 'radius' and 'E' (units?)" << nl
            << exit(FatalIOError);
    }
}


void Foam::beam::setReference()
{
    const scalar L = centreline_->length();
    dL_ = L/nCells_;

    forAll(r0_, i)
    {
        const scalar s = (i + 0.5)*dL_;
        r0_[i] = centreline_->position(s);
        Lambda0_[i] = centreline_->triad(s);
    }
    r0End_[0] = centreline_->position(0);
    r0End_[1] = centreline_->position(L);
    Lambda0End_[0] = centreline_->triad(0);
    Lambda0End_[1] = centreline_->triad(L);

    // Reference strains: the discrete reference state is stress free
    beamFace::referenceStrains
    (
        r0End_[0], Lambda0End_[0], r0_[0], Lambda0_[0], 0.5*dL_, 0,
        Gamma0_[0], K0_[0]
    );
    for (label fi = 1; fi < nCells_; ++fi)
    {
        beamFace::referenceStrains
        (
            r0_[fi - 1], Lambda0_[fi - 1], r0_[fi], Lambda0_[fi], dL_, 0.5,
            Gamma0_[fi], K0_[fi]
        );
    }
    beamFace::referenceStrains
    (
        r0_[nCells_ - 1], Lambda0_[nCells_ - 1], r0End_[1], Lambda0End_[1],
        0.5*dL_, 1, Gamma0_[nCells_], K0_[nCells_]
    );

    // Current state = reference
    w_ = Zero;
    Lambda_ = Lambda0_;
    for (label e = 0; e < 2; ++e)
    {
        end_[e] =
            endNode{r0End_[e], Lambda0End_[e], Zero, Zero, Zero, Zero, Zero};
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::beam::beam
(
    const word& name,
    const dictionary& dict,
    const label start
)
:
    name_(name),
    start_(start),
    nCells_
    (
        dictionaryChecks::getPositiveLabel
        (
            dictionaryChecks::checkKeywords
            (
                dict,
                {"nCells", "centreline", "crossSection", "material",
                 "damping", "lineLoad", "lineLoadCoeffs"}
            ),
            "nCells",
            maxCells
        )
    ),
    centreline_
    (
        beamCentreline::New(dictionaryChecks::subDict(dict, "centreline"))
    ),
    section_
    (
        dictionaryChecks::subDict(dict, "crossSection"),
        dictionaryChecks::subDict(dict, "material")
    ),
    lineLoad_(),
    dL_(0),
    r0_(nCells_),
    Lambda0_(nCells_),
    Gamma0_(nCells_ + 1),
    K0_(nCells_ + 1),
    w_(nCells_),
    Lambda_(nCells_),
    faces_(nCells_ + 1),
    endW_(),
    endTheta_(),
    endWarned_(false),
    endsConverged_(true),
    viscous_(section_, Gamma0_, K0_)
{
    for (label e = 0; e < 2; ++e)
    {
        endW_[e] = nullptr;
        endTheta_[e] = nullptr;
    }

    if (dict.found("lineLoad"))
    {
        lineLoad_ = dictionaryChecks::newFunction1(dict, "lineLoad");
    }

    checkScales(dict);
    setReference();

    // Faces of the reference state (for the sections before any solve)
    evaluateFaces(nullptr, false, UList<bool>());
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::beam::setState(const vectorField& w, const vectorField& theta)
{
    w_ = w;
    forAll(Lambda_, i)
    {
        Lambda_[i] = rotation::exp(theta[i]) & Lambda0_[i];
    }
}


void Foam::beam::correct(const UList<vector>& dw, const UList<vector>& dpsi)
{
    forAll(w_, i)
    {
        w_[i] += dw[start_ + i];
        Lambda_[i] = rotation::exp(dpsi[start_ + i]) & Lambda_[i];
    }
}


void Foam::beam::orthonormaliseRotations()
{
    for (tensor& Lambda : Lambda_)
    {
        Lambda = rotation::orthonormalise(Lambda);
    }
}


void Foam::beam::assemble
(
    const scalar t,
    beamSystem& system,
    const bool jac,
    const scalar tPrescribed,
    const UList<bool>& ownRows
)
{
    endsConverged_ = true;
    updateEnd(0, t, tPrescribed);
    updateEnd(1, t, tPrescribed);

    evaluateFaces(&system, jac, ownRows);

    if (lineLoad_.valid())
    {
        const vector f = lineLoad_->value(t)*dL_;
        for (label i = 0; i < nCells_; ++i)
        {
            if (ownRows.empty() || ownRows[start_ + i])
            {
                system.addResidual(start_ + i, f, Zero);
            }
        }
    }
}


void Foam::beam::evaluate
(
    const scalar t,
    const scalar tPrescribed,
    const bool faces
)
{
    endsConverged_ = true;
    updateEnd(0, t, tPrescribed);
    updateEnd(1, t, tPrescribed);
    if (faces)
    {
        evaluateFaces(nullptr, false, UList<bool>());
    }
}


void Foam::beam::sections(vectorField& centres, tensorField& triads) const
{
    centres.setSize(nCells_ + 1);
    triads.setSize(nCells_ + 1);

    centres[0] = end_[0].r;
    triads[0] = end_[0].Lambda;
    for (label fi = 1; fi < nCells_; ++fi)
    {
        centres[fi] =
            0.5*(r0_[fi - 1] + w_[fi - 1] + r0_[fi] + w_[fi]);
        triads[fi] = faces_[fi].Lambda;
    }
    centres[nCells_] = end_[1].r;
    triads[nCells_] = end_[1].Lambda;
}


void Foam::beam::cellResultants(vectorField& n, vectorField& m) const
{
    n.setSize(nCells_);
    m.setSize(nCells_);
    forAll(n, i)
    {
        n[i] = 0.5*(faces_[i].n + faces_[i + 1].n);
        m[i] = 0.5*(faces_[i].m + faces_[i + 1].m);
    }
}


Foam::scalar Foam::beam::strainEnergy() const
{
    // The elastic strains (the faces hold them against the damped
    // reference strains)
    scalar energy = 0;
    forAll(faces_, fi)
    {
        const beamFace& f = faces_[fi];
        const scalar Lf = (fi == 0 || fi == nCells_) ? 0.5*dL_ : dL_;
        const vector Gamma = viscous_.elasticGamma(fi, f);
        const vector K = viscous_.elasticK(fi, f);
        energy +=
            0.5*Lf
           *(
                (Gamma & vector(cmptMultiply(section_.CN(), Gamma)))
              + (K & vector(cmptMultiply(section_.CM(), K)))
            );
    }
    return energy;
}


// ************************************************************************* //
