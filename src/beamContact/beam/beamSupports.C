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
#include "beamEndFvPatchVectorField.H"
#include "rotationTools.H"
#include "SVD.H"
#include "OStringStream.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{

//- Singular values and right singular vectors (rows) of a 3x3 tensor
static void singular(const tensor& T, vector& values, tensor& vectors)
{
    scalarRectangularMatrix M(3, 3);
    for (label i = 0; i < 3; ++i)
    {
        for (label j = 0; j < 3; ++j)
        {
            M(i, j) = T(i, j);
        }
    }
    const SVD svd(M);
    for (label k = 0; k < 3; ++k)
    {
        values[k] = svd.S()[k];
        for (label i = 0; i < 3; ++i)
        {
            vectors(k, i) = svd.V()(i, k);
        }
    }
}


//- A vector for a message: components below tol set to zero (no -0 or
//- round-off digits); a direction with its largest component positive
static vector shown(const vector& v, const scalar tol, const bool isAxis)
{
    direction imax = 0;
    for (direction i = 1; i < 3; ++i)
    {
        imax = (mag(v[i]) > mag(v[imax])) ? i : imax;
    }
    vector u((isAxis && v[imax] < 0) ? -v : v);
    for (direction i = 0; i < 3; ++i)
    {
        u[i] = (mag(u[i]) < tol) ? 0 : u[i];
    }
    return u;
}

} // End namespace Foam


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::stringList Foam::beam::freeMotions() const
{
    // A rigid-body motion of the reference configuration moves a point x by
    // a + b x (x - x0) and turns every section by b (x0: the start). End e
    // holds the components H_w,e (a + b x (x_e - x0)) and H_theta,e b
    // (beamEndFvPatchVectorField::held). The free motions are the null
    // space of these 12 rows in (a, L b): O(1) entries, so a relative
    // threshold separates held from free
    const scalar L = length();
    const vector& x0 = r0End_[0];
    scalarRectangularMatrix C(12, 6, Zero);
    for (label e = 0; e < 2; ++e)
    {
        const vector axis = Lambda0End_[e] & vector(1, 0, 0);
        const tensor Hw = endW_[e]->held(axis);
        const tensor Ht = endTheta_[e]->held(axis);
        const tensor S = -(Hw & rotation::spin(r0End_[e] - x0))/L;
        for (label i = 0; i < 3; ++i)
        {
            for (label j = 0; j < 3; ++j)
            {
                C(6*e + i, j) = Hw(i, j);
                C(6*e + i, 3 + j) = S(i, j);
                C(6*e + 3 + i, 3 + j) = Ht(i, j);
            }
        }
    }

    const scalar small = 1e-8;
    const SVD svd(C);
    tensor B(Zero);
    List<vector> as, bs;
    for (label k = 0; k < 6; ++k)
    {
        if (svd.S()[k] < small)
        {
            const vector a(svd.V()(0, k), svd.V()(1, k), svd.V()(2, k));
            const vector b(svd.V()(3, k), svd.V()(4, k), svd.V()(5, k));
            as.append(a);
            bs.append(b);
            B += b*b;
        }
    }

    stringList motions;
    if (as.empty())
    {
        return motions;
    }

    // Free translations (b = 0): not held by either end
    vector hwValues;
    tensor hwVectors;
    singular
    (
        endW_[0]->held(vector::zero) + endW_[1]->held(vector::zero),
        hwValues,
        hwVectors
    );
    List<vector> translations;
    for (direction i = 0; i < 3; ++i)
    {
        if (hwValues[i] < small)
        {
            translations.append(hwVectors.row(i));
        }
    }
    if (translations.size())
    {
        OStringStream os;
        if (translations.size() == 3)
        {
            os  << "a translation in any direction is free: no end holds a"
                << " displacement";
        }
        else if (translations.size() == 2)
        {
            os  << "a translation in the plane normal to "
                << shown(translations[0] ^ translations[1], small, true)
                << " is free: no end"
                << " holds a displacement in it";
        }
        else
        {
            os  << "the translation along "
                << shown(translations[0], small, true)
                << " is free: no end holds a displacement along it";
        }
        motions.append(os.str());
    }

    // Free rotations: the directions b of the null space, each with the
    // translation a that goes with it (less its free translation part):
    // a rotation about b through x0 + b x L a (a screw if a . b != 0)
    vector bValues;
    tensor bVectors;
    singular(B, bValues, bVectors);
    const vector chord = r0End_[1] - x0;
    const bool straight =
        mag((Lambda0End_[0] & vector(1, 0, 0)) ^ chord) < small*L
     && mag((Lambda0End_[1] & vector(1, 0, 0)) ^ chord) < small*L;
    for (direction i = 0; i < 3; ++i)
    {
        if (bValues[i] < small)
        {
            continue;
        }
        const vector n = bVectors.row(i);
        vector a(Zero);
        forAll(as, k)
        {
            a += (bs[k] & n)*as[k]/bValues[i];
        }
        for (const vector& tr : translations)
        {
            a -= (a & tr)*tr;
        }
        a *= L;
        const vector p = x0 + (n ^ a);
        const bool alongAxis =
            straight
         && mag(n ^ chord) < small*L
         && mag((p - x0) ^ n) < small*L;

        OStringStream os;
        if (alongAxis)
        {
            os  << "the twist about its axis " << shown(n, small, true)
                << " is free: no end holds a rotation about it";
        }
        else if (mag(a & n) < small*L)
        {
            os  << "the rotation about " << shown(n, small, true)
                << " through " << shown(p, small*L, false)
                << " is free: no end holds a rotation about it or the"
                << " displacement it causes";
        }
        else
        {
            os  << "the screw motion about " << shown(n, small, true)
                << " through " << shown(p, small*L, false)
                << " (" << (a & n) << " m per rad) is free";
        }
        motions.append(os.str());
    }
    return motions;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::beam::checkSupports() const
{
    const stringList motions(freeMotions());
    if (motions.empty())
    {
        return;
    }

    // The file of the field that leaves a translation free, else Theta's
    const bool translation = motions[0].find("translation") != string::npos;
    const fileName file
    (
        (translation ? endW_[0] : endTheta_[0])->internalField().objectPath()
    );

    OStringStream os;
    for (label e = 0; e < 2; ++e)
    {
        os  << "    " << endW_[e]->patch().name() << ": "
            << endW_[e]->type() << " in " << endW_[e]->internalField().name()
            << ", " << endTheta_[e]->type() << " in "
            << endTheta_[e]->internalField().name() << nl;
    }

    FatalIOErrorInFunction(file)
        << "Beam '" << name_ << "' is not held against rigid-body motion"
        << " (a mechanism: no load step can be solved):" << nl;
    for (const string& m : motions)
    {
        FatalIOError<< "    beam '" << name_ << "': " << m.c_str() << nl;
    }
    FatalIOError
        << "Its end conditions:" << nl << os.str().c_str()
        << "A beam that pairs with no other beam for contact must be held"
        << " by its own ends (3 translations and 3 rotations together):"
        << " fixedDisplacement or roller in W, fixedRotation or fixedTwist"
        << " in Theta (a pinned end: fixedDisplacement and free; two pinned"
        << " ends leave the twist free)" << nl
        << exit(FatalIOError);
}


// ************************************************************************* //
