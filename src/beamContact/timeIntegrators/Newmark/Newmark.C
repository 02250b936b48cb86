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

#include "Newmark.H"
#include "rotationTools.H"
#include "dictionaryChecks.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace timeIntegrators
{
    defineTypeNameAndDebug(Newmark, 0);
    addToRunTimeSelectionTable(timeIntegrator, Newmark, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::timeIntegrators::Newmark::readProperties
(
    const dictionary& properties
)
{
    const dictionary& beamsDict = properties.subDict("beams");
    forAll(beams_, bi)
    {
        const beam& b = beams_[bi];
        const dictionary& dict = beamsDict.subDict(b.name());
        const scalar rho = b.section().rho();
        if (!(rho > 0))
        {
            FatalIOErrorInFunction(dict)
                << "Beam " << b.name() << " in dictionary " << dict.name()
                << " has no density: a dynamic run (d2dt2Schemes other"
                << " than steadyState) needs 'rho' (kg/m^3) in its"
                << " 'material' dictionary" << nl << exit(FatalIOError);
        }
        scalar c = 0;
        if (dict.found("damping"))
        {
            const dictionary& damping = dictionaryChecks::checkKeywords
            (
                dictionaryChecks::subDict(dict, "damping"),
                {"massProportional", "stiffnessProportional"}
            );
            c = damping.getOrDefault<scalar>("massProportional", 0);
            const scalar s =
                damping.getOrDefault<scalar>("stiffnessProportional", 0);
            if (!(c >= 0 && c < GREAT && s >= 0 && s < GREAT))
            {
                FatalIOErrorInFunction(damping)
                    << "Entries 'massProportional' " << c << " (1/s) and"
                    << " 'stiffnessProportional' " << s << " (s) of beam "
                    << b.name() << " in dictionary " << damping.name()
                    << " must be zero or positive" << nl
                    << exit(FatalIOError);
            }
            stiffnessDamping_[bi] = s;
        }
        const scalar h = b.cellLength();
        for (label i = 0; i < b.nCells(); ++i)
        {
            mass_[b.start() + i] = b.section().massPerLength()*h;
            inertia_[b.start() + i] = b.section().inertiaPerLength()*h;
            damping_[b.start() + i] = c;
        }
    }
}


void Foam::timeIntegrators::Newmark::state
(
    const beam& b,
    const label i,
    const scalar dt,
    const vector& Theta,
    vector& v,
    vector& vDot,
    vector& a,
    vector& W,
    vector& WDot,
    vector& A
) const
{
    const label c = b.start() + i;
    const scalar dt2 = dt*dt;

    const vector d = b.w()[i] - w0_[c];
    a = (d - dt*v_[c] - dt2*(0.5 - beta_)*a_[c])/(beta_*dt2);
    v = v_[c] + dt*((1 - gamma_)*a_[c] + gamma_*a);
    vDot = ((1 - alphaM_)*a + alphaM_*a_[c] - alphaF_*vDot_[c])/(1 - alphaF_);

    A = (Theta - dt*W_[c] - dt2*(0.5 - beta_)*A_[c])/(beta_*dt2);
    W = W_[c] + dt*((1 - gamma_)*A_[c] + gamma_*A);
    WDot = ((1 - alphaM_)*A + alphaM_*A_[c] - alphaF_*WDot_[c])/(1 - alphaF_);
}


Foam::vector Foam::timeIntegrators::Newmark::increment
(
    const beam& b,
    const label i
) const
{
    return rotation::log(Lambda0_[b.start() + i].T() & b.Lambda()[i]);
}


void Foam::timeIntegrators::Newmark::keepState()
{
    for (const beam& b : beams_)
    {
        for (label i = 0; i < b.nCells(); ++i)
        {
            w0_[b.start() + i] = b.w()[i];
            Lambda0_[b.start() + i] = b.Lambda()[i];
        }
    }
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

void Foam::timeIntegrators::Newmark::checkCoefficients
(
    const dictionary& schemes,
    const scalar beta,
    const scalar gamma
)
{
    if (!(gamma >= 0.5 && gamma <= 1 && beta > 0 && beta <= 0.5))
    {
        FatalIOErrorInFunction(schemes)
            << "Entry 'default' in dictionary " << schemes.name()
            << ": Newmark beta " << beta << ", gamma " << gamma
            << " are not a stable scheme: gamma must lie in [1/2, 1] (below"
            << " 1/2 the scheme is unstable) and beta in (0, 1/2] (stable"
            << " for every step with beta >= (gamma + 1/2)^2/4; average"
            << " acceleration: Newmark 0.25 0.5)" << nl
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::timeIntegrators::Newmark::Newmark
(
    const fvMesh& mesh,
    const beamCollection& beams,
    const dictionary& properties,
    const scalar alphaM,
    const scalar alphaF,
    const scalar beta,
    const scalar gamma
)
:
    timeIntegrator(beams),
    alphaM_(alphaM),
    alphaF_(alphaF),
    beta_(beta),
    gamma_(gamma),
    s_(midpointFraction(alphaM, alphaF, beta, gamma)),
    wIter_(beams.nCells(), Zero),
    LambdaIter_(beams.nCells(), tensor::I),
    ThetaIter_(beams.nCells(), Zero),
    DIter_(beams.nCells(), tensor::I),
    evaluating_(false),
    mass_(beams.nCells(), 0),
    inertia_(beams.nCells(), Zero),
    damping_(beams.nCells(), 0),
    stiffnessDamping_(beams.size(), scalar(0)),
    t0_(mesh.time().value()),
    w0_(beams.nCells(), Zero),
    Lambda0_(beams.nCells(), tensor::I),
    v_(beams.nCells(), Zero),
    vDot_(beams.nCells(), Zero),
    a_(beams.nCells(), Zero),
    W_(beams.nCells(), Zero),
    WDot_(beams.nCells(), Zero),
    A_(beams.nCells(), Zero),
    restarted_(false),
    U_(readField(mesh, "U", dimVelocity)),
    Omega_(readField(mesh, "Omega", dimless/dimTime)),
    energyFile_()
{
    readProperties(properties);
    readState(mesh);
}


Foam::timeIntegrators::Newmark::Newmark
(
    const dictionary& schemes,
    ITstream& is,
    const fvMesh& mesh,
    const beamCollection& beams,
    const dictionary& properties
)
:
    Newmark(mesh, beams, properties, 0, 0, 0.25, 0.5)
{
    const scalarList c(coefficients(schemes, is, 2));
    if (c.size() == 1)
    {
        FatalIOErrorInFunction(schemes)
            << "Entry 'default' in dictionary " << schemes.name()
            << ": give both Newmark coefficients beta and gamma (Newmark"
            << " 0.25 0.5) or none" << nl << exit(FatalIOError);
    }
    if (c.size() == 2)
    {
        checkCoefficients(schemes, c[0], c[1]);
        beta_ = c[0];
        gamma_ = c[1];
        s_ = midpointFraction(alphaM_, alphaF_, beta_, gamma_);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::timeIntegrators::Newmark::start(const beamSystem& forces)
{
    keepState();
    if (restarted_)
    {
        return;
    }

    // Velocities of the fields (of all cells: a parallel run holds the
    // state of every beam on every rank), the body angular velocity W =
    // Lambda^T Omega; accelerations that balance the forces of the start
    // state (forces: summed over the ranks)
    const List<vector> U(beams_.allCells(U_.primitiveField()));
    const List<vector> Omega(beams_.allCells(Omega_.primitiveField()));
    for (const beam& b : beams_)
    {
        for (label i = 0; i < b.nCells(); ++i)
        {
            const label c = b.start() + i;
            const tensor& Lambda = b.Lambda()[i];
            v_[c] = U[c];
            W_[c] = Lambda.T() & Omega[c];

            const vector JW = cmptMultiply(inertia_[c], W_[c]);
            vDot_[c] = forces.Rn()[c]/mass_[c] - damping_[c]*v_[c];
            const vector moment =
                (Lambda.T() & forces.Rm()[c]) - (W_[c] ^ JW)
              - damping_[c]*JW;
            WDot_[c] = vector(cmptDivide(moment, inertia_[c]));
            a_[c] = vDot_[c];
            A_[c] = WDot_[c];
        }
    }
}


Foam::scalar Foam::timeIntegrators::Newmark::strainRateFactor
(
    const label bi,
    const scalar t
) const
{
    return t > t0_ ? stiffnessDamping_[bi]/(s_*(t - t0_)) : 0;
}


void Foam::timeIntegrators::Newmark::storeState(const scalar t)
{
    if (!(t > t0_))
    {
        return;
    }
    const scalar dt = t - t0_;
    for (const beam& b : beams_)
    {
        for (label i = 0; i < b.nCells(); ++i)
        {
            const label c = b.start() + i;
            vector v, vDot, a, W, WDot, A;
            state(b, i, dt, increment(b, i), v, vDot, a, W, WDot, A);
            v_[c] = v;
            vDot_[c] = vDot;
            a_[c] = a;
            W_[c] = W;
            WDot_[c] = WDot;
            A_[c] = A;
        }
    }
    keepState();
    t0_ = t;
}


void Foam::timeIntegrators::Newmark::restoreState()
{
    // The state n changes only in storeState: nothing to undo
}


// ************************************************************************* //
