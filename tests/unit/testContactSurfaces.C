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
Description
    The rigid contact surfaces (src/beamContact/contact/contactSurfaces):
    plane, cylinder (outside and inside) and triSurface (a tetrahedron
    written as STL and as OBJ, and an open square of two triangles, in a
    case under /tmp). Checked: the distance, normal and H against hand
    values; n = grad distance and H = grad n against central differences
    (step 1e-6; 1e-7 for n, 1e-6 relative for H) over faces, edges and
    vertices; x - p = distance n, |n| = 1, H symmetric; the sign on both
    sides, with and without side; false beyond maxDistance; the square
    equal to the plane (1e-12); the FatalIOErrors of bad entries; writeVTK.

\*---------------------------------------------------------------------------*/

#include "contactSurface.H"
#include "Time.H"
#include "OFstream.H"
#include "IFstream.H"
#include "IStringStream.H"
#include "OSspecific.H"
#include "testTools.H"

#include <catch2/catch.hpp>

#include <cmath>

using namespace Foam;
using namespace Foam::unitTest;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

typedef contactSurface::nearestPoint nearestPoint;

//- The tetrahedron O A B C (A B C on the axes at 1)
const point O(0, 0, 0), A(1, 0, 0), B(0, 1, 0), C(0, 0, 1);


//- ASCII STL of triangles
void writeSTL(const fileName& file, const List<FixedList<point, 3>>& tris)
{
    OFstream os(file);
    os  << "solid test" << nl;
    for (const FixedList<point, 3>& t : tris)
    {
        os  << "facet normal 0 0 0" << nl << "outer loop" << nl;
        for (const point& q : t)
        {
            os  << "vertex " << q.x() << ' ' << q.y() << ' ' << q.z() << nl;
        }
        os  << "endloop" << nl << "endfacet" << nl;
    }
    os  << "endsolid test" << nl;
}


//- A case under /tmp with constant/triSurface/{tetra.stl, tetra.obj,
//- square.stl, empty.stl, tetra.xyz}, and its Time; removed at exit
const Time& caseTime()
{
    struct tmpCase
    {
        fileName root;

        tmpCase()
        :
            root("/tmp/testContactSurfaces_" + Foam::name(pid()))
        {
            const fileName dir(root/"case"/"constant"/"triSurface");
            mkDir(dir);
            // Oriented outwards; the unit square in z = 0, normal +z
            writeSTL(dir/"tetra.stl", {{O, B, A}, {O, A, C}, {O, C, B},
                {A, B, C}});
            OFstream(dir/"tetra.obj")()
                << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
                << "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
            writeSTL(dir/"square.stl", {{O, A, A + B}, {O, A + B, B}});
            writeSTL(dir/"empty.stl", {});
            writeSTL(dir/"tetra.xyz", {});
        }

        ~tmpCase()
        {
            rmDir(root);
        }
    };
    static const tmpCase tmp;
    static const Time runTime(tmp.root, "case", "system", "constant",
        false, false);
    return runTime;
}


//- The surface of the entries text
autoPtr<contactSurface> surface(const std::string& text)
{
    dictionary dict((IStringStream(text))());
    dict.name() = "contactDict.surfaces.test";
    return contactSurface::New("test", dict, caseTime());
}


//- The geometry at x, found within 10 m
nearestPoint at(const contactSurface& s, const point& x, const vector& side)
{
    nearestPoint r;
    REQUIRE(s.nearest(x, 10, side, r));
    return r;
}


//- n = grad distance, H = grad n by central differences at x, and the
//- identities of a nearest point
void checkDerivatives
(
    const contactSurface& s,
    const point& x,
    const vector& side = Zero
)
{
    INFO("x = " << str(x) << ", side = " << str(side));
    const nearestPoint r = at(s, x, side);
    CHECK(mag(mag(r.n) - 1) < 1e-12);
    CHECK(maxAbs(x - r.p - r.distance*r.n) < 1e-12);
    CHECK(maxAbs(r.H - r.H.T()) <= 1e-12*max(1, maxAbs(r.H)));

    const scalar h = 1e-6;
    for (direction k = 0; k < vector::nComponents; ++k)
    {
        vector e(Zero);
        e[k] = 1;
        const nearestPoint rp = at(s, x + h*e, side);
        const nearestPoint rm = at(s, x - h*e, side);
        INFO("direction " << label(k) << ", n = " << str(r.n) << ", H = "
            << str(r.H));
        CHECK(mag((rp.distance - rm.distance)/(2*h) - r.n[k]) < 1e-7);
        CHECK(maxAbs((rp.n - rm.n)/(2*h) - (r.H & e))
            <= 1e-6*max(1, maxAbs(r.H)));
    }
}


//- distance, n and H at x against hand values
void checkValues
(
    const contactSurface& s,
    const point& x,
    const scalar distance,
    const vector& n,
    const tensor& H,
    const vector& side = Zero
)
{
    INFO("x = " << str(x) << ", side = " << str(side));
    const nearestPoint r = at(s, x, side);
    CHECK(mag(r.distance - distance) < 1e-14);
    CHECK(maxAbs(r.n - n) < 1e-14);
    CHECK(maxAbs(r.H - H) < 1e-12*max(1, maxAbs(H)));
}


//- The number of lines of the VTK file of s; checks its first line
label checkVTK(const contactSurface& s, const boundBox& bb)
{
    const fileName file(caseTime().path()/s.name() + ".vtk");
    {
        OFstream os(file);
        s.writeVTK(os, vector(0.5, 0, 0), bb);
    }
    IFstream is(file);
    std::string line;
    is.getLine(line);
    CHECK(line == "# vtk DataFile Version 2.0");
    label nLines = 1;
    while (is.getLine(line).good())
    {
        ++nLines;
    }
    return nLines;
}


//- The message of the FatalIOError of the surface of text ("" if none)
std::string errorOf(const std::string& text)
{
    try
    {
        surface(text);
    }
    catch (const IOerror& err)
    {
        return err.message();
    }
    return "";
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * Tests * * * * * * * * * * * * * * * * * //

TEST_CASE("contact surface plane", "[contactSurfaces]")
{
    const std::string entries("type plane; point (1 2 3); normal (0 0 2);");
    const autoPtr<contactSurface> s(surface(entries));
    const vector ez(0, 0, 1);
    CHECK(s->keywords() == wordList({"point", "normal"}));
    checkValues(*s, point(4, 5, 3.5), 0.5, ez, Zero);
    checkValues(*s, point(0, 0, 2), -1, ez, Zero);
    checkValues(*s, point(0, 0, 2), -1, ez, Zero, -ez);

    nearestPoint r;
    CHECK(!s->nearest(point(0, 0, 8.5), 5, Zero, r));
    CHECK(!s->nearest(point(0, 0, -2.5), 5, Zero, r));
    CHECK(s->nearest(point(0, 0, 7.5), 5, Zero, r));

    Random rnd(2026);
    for (label i = 0; i < 20; ++i)
    {
        checkDerivatives(*s, point(1, 2, 3) + randomVector(rnd, 2));
    }
    CHECK(checkVTK(*s, boundBox(point(0, 0, 0), point(2, 3, 4))) == 11);
}


TEST_CASE("contact surface cylinder", "[contactSurfaces]")
{
    const std::string axis("type cylinder; point (1 0 0); axis (0 0 3);");
    const autoPtr<contactSurface> out(surface(axis + "radius 0.5;"));
    const autoPtr<contactSurface> in
    (
        surface(axis + "radius 2; side inside;")
    );
    const vector ex(1, 0, 0);
    const tensor yy(0, 0, 0, 0, 1, 0, 0, 0, 0);

    // Hand values, on the beams' side and on the other
    checkValues(*out, point(2, 0, 7), 0.5, ex, yy);
    checkValues(*out, point(1.2, 0, -1), -0.3, ex, yy/0.2);
    checkValues(*in, point(1.5, 0, 3), 1.5, -ex, -yy/0.5);
    checkValues(*in, point(4, 0, 3), -1, -ex, -yy/3);

    nearestPoint r;
    CHECK(!out->nearest(point(7, 0, 0), 5, Zero, r));
    CHECK(out->nearest(point(6, 0, 0), 5, Zero, r));
    CHECK(!in->nearest(point(1.5, 0, 0), 1, Zero, r));
    CHECK(in->nearest(point(2.5, 0, 0), 1, Zero, r));

    // On the axis: n along side, H = 0
    checkValues(*in, point(1, 0, 5), 2, vector(0, 1, 0), Zero,
        vector(0, 1, 1));

    Random rnd(7);
    for (label i = 0; i < 20; ++i)
    {
        const scalar theta = rnd.position<scalar>(0, 6.28);
        const scalar rho = rnd.position<scalar>(0.1, 3);
        const point x(1 + rho*std::cos(theta), rho*std::sin(theta),
            rnd.position<scalar>(-3, 3));
        checkDerivatives(*out, x);
        checkDerivatives(*in, x);
    }

    const boundBox bb(point(0, 0, 1), point(2, 2, 3));
    CHECK(checkVTK(*out, bb) == 6 + 64 + 32);
}


TEST_CASE("contact surface triSurface: tetrahedron", "[contactSurfaces]")
{
    for (const word file : {"tetra.stl", "tetra.obj"})
    {
        INFO("file " << file);
        const autoPtr<contactSurface> s
        (
            surface("type triSurface; file " + file + ";")
        );
        const scalar r3 = 1/Foam::sqrt(3.0);
        const vector n111(r3, r3, r3);

        // Over the face ABC, outside and inside
        checkValues(*s, point(0.3, 0.3, 0.4) + 0.1*n111, 0.1, n111, Zero);
        checkValues(*s, point(0.3, 0.3, 0.4) - 0.1*n111, -0.1, n111, Zero);

        // Over the face x = 0, outside and inside, with and without side
        const vector ex(1, 0, 0);
        checkValues(*s, point(-0.1, 0.2, 0.3), 0.1, -ex, Zero);
        checkValues(*s, point(0.1, 0.2, 0.3), -0.1, -ex, Zero);
        checkValues(*s, point(0.1, 0.2, 0.3), -0.1, -ex, Zero, -ex);
        checkValues(*s, point(0.1, 0.2, 0.3), 0.1, ex, Zero, ex);

        // Over the edge OA and the vertex O
        const vector dA(0, -0.2, -0.1), nA(dA/mag(dA));
        const vector dO(-0.1, -0.2, -0.15), nO(dO/mag(dO));
        checkValues(*s, point(0.3, 0, 0) + dA, mag(dA), nA,
            (tensor::I - sqr(ex) - sqr(nA))/mag(dA));
        checkValues(*s, dO, mag(dO), nO, (tensor::I - sqr(nO))/mag(dO));

        // Derivatives over faces, edges (OA, AB), vertices (O, C)
        const vector edgeAB(0.1*n111 - 0.05*vector(0, 0, 1));
        for (const vector& side : {vector::zero, vector(1, 1, 1)})
        {
            checkDerivatives(*s, point(0.3, 0.3, 0.4) + 0.1*n111, side);
            checkDerivatives(*s, point(-0.1, 0.2, 0.3), side);
            checkDerivatives(*s, point(0.3, 0, 0) + dA, -side);
            checkDerivatives(*s, point(0.6, 0.4, 0) + edgeAB, side);
            checkDerivatives(*s, dO, -side);
            checkDerivatives(*s, point(-0.1, -0.2, 1.2), side);
        }
        checkDerivatives(*s, point(0.1, 0.2, 0.3));

        nearestPoint r;
        CHECK(!s->nearest(point(3, 3, 3), 1, Zero, r));
        CHECK(s->nearest(point(3, 3, 3), 10, Zero, r));
        CHECK(r.index >= 0);
        CHECK(checkVTK(*s, boundBox()) == 6 + 4 + 4);
    }
}


TEST_CASE("contact surface triSurface: square and plane", "[contactSurfaces]")
{
    const autoPtr<contactSurface> tri
    (
        surface("type triSurface; file square.stl;")
    );
    const autoPtr<contactSurface> pl
    (
        surface("type plane; point (0 0 0); normal (0 0 1);")
    );
    Random rnd(11);
    for (label i = 0; i < 200; ++i)
    {
        const scalar a = rnd.position<scalar>(0.01, 0.99);
        const scalar b = i % 4 ? rnd.position<scalar>(0.01, 0.99) : a;
        const scalar z = (i % 2 ? 1 : -1)*rnd.position<scalar>(1e-3, 0.5);
        const point x(a, b, z);
        INFO("x = " << str(x));
        const nearestPoint rt = at(*tri, x, Zero);
        const nearestPoint rp = at(*pl, x, Zero);
        CHECK(mag(rt.distance - rp.distance) < 1e-12);
        CHECK(maxAbs(rt.n - rp.n) < 1e-12);
        CHECK(maxAbs(rt.H) == 0);
    }

    // side keeps a point pushed through on the negative side
    const vector ez(0, 0, 1);
    checkValues(*tri, point(0.3, 0.6, -0.1), -0.1, ez, Zero);
    checkValues(*tri, point(0.3, 0.6, -0.1), 0.1, -ez, Zero, -ez);
    checkValues(*tri, point(0.3, 0.6, 0.1), -0.1, -ez, Zero, -ez);

    // Beyond the open boundary: an edge and a corner
    checkDerivatives(*tri, point(1.2, 0.5, 0.3));
    checkDerivatives(*tri, point(1.2, 1.1, 0.3));
    checkDerivatives(*tri, point(1.2, 1.1, -0.3), -ez);
}


TEST_CASE("contact surfaces: errors of bad entries", "[contactSurfaces]")
{
    // Each with the keyword, choices or file its message must name
    const std::string cyl("type cylinder; point (0 0 0); ");
    const fileName dir(caseTime().path()/"constant"/"triSurface");
    const std::vector<std::pair<std::string, std::string>> cases
    {
        {"point (0 0 0);", "'type'"},
        {"type sphere;", "plane"},
        {"type plane; point (0 0 0); normal (0 0 0);", "'normal'"},
        {cyl + "axis (0 0 1); radius 0;", "'radius'"},
        {cyl + "axis (0 0 1); radius 1; side inwards;", "(outside inside)"},
        {cyl + "axis (0 0 0); radius 1;", "'axis'"},
        {"type triSurface; file missing.stl;", dir/"missing.stl"},
        {"type triSurface; file empty.stl;", dir/"empty.stl"},
        {"type triSurface; file tetra.xyz;", "stl"}
    };
    FatalIOError.throwExceptions();
    for (const auto& c : cases)
    {
        INFO(c.first);
        const std::string message(errorOf(c.first));
        CHECK(message.find("contactDict.surfaces.test") != std::string::npos);
        CHECK(message.find(c.second) != std::string::npos);
    }
    FatalIOError.dontThrowExceptions();
}


// ************************************************************************* //
