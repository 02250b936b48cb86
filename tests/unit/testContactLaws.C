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
    The constraint laws of the normal contact force
    (src/beamContact/contact/beamContactLaws), selected by
    beamContactLaw::New from a dictionary read from a string, as for the
    pointToPoint sub-dictionary (kind keyword minAngle):
    - linearPenalty f = -p g, quadraticPenalty (paper Eq. 32 with the
      erratum) and augmentedLagrangian f = lambda - p g against hand values
      (relative 1e-14) on every branch;
    - stiffness = central difference of force (step 1e-9 m, relative 1e-7)
      away from the branch points, and one-sided differences at them
      (step 1e-10 m, relative 1e-6);
    - quadraticPenalty continuous in f and df/dg at g = 0 and g = g-bar (one
      ulp either side, to 1e-12 of p g-bar and of p);
    - active() at and one ulp around the thresholds (exact);
    - updated = max(0, lambda - p g) (exact), the augmented Lagrangian's
      entries and their defaults;
    - the FatalIOErrors of bad entries, each naming the keyword (and the
      valid choices).

\*---------------------------------------------------------------------------*/

#include "beamContactLaw.H"
#include "IStringStream.H"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

using namespace Foam;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- The keywords of the contact kind (pointToPoint)
const wordList kindKeywords({"minAngle"});


//- The law of the entries text
autoPtr<beamContactLaw> law(const std::string& text)
{
    IStringStream is(text);
    is.name() = "beamProperties.contact.pointToPoint";
    return beamContactLaw::New(dictionary(is), kindKeywords);
}


//- Throw FatalIOErrors while in scope
struct throwing
{
    throwing()
    {
        FatalIOError.throwExceptions();
    }

    ~throwing()
    {
        FatalIOError.dontThrowExceptions();
    }
};


//- The message of the FatalIOError of the law of text ("" if none)
std::string errorOf(const std::string& text)
{
    const throwing guard;
    try
    {
        law(text);
    }
    catch (const IOerror& err)
    {
        return err.message();
    }
    return "";
}


//- |a - b| <= tol |b|
bool relClose(const scalar a, const scalar b, const scalar tol)
{
    return std::abs(a - b) <= tol*std::abs(b);
}


//- stiffness against the central difference of force at g (step h)
void checkStiffness
(
    const beamContactLaw& l,
    const scalar g,
    const scalar lambda,
    const scalar h = 1e-9
)
{
    const scalar fd = (l.force(g + h, lambda) - l.force(g - h, lambda))/(2*h);
    const scalar k = l.stiffness(g, lambda);
    INFO("g = " << g << ", lambda = " << lambda << ": stiffness " << k
        << ", central difference " << fd);
    CHECK(relClose(fd, k, 1e-7));
}


//- Gaps from -3 g-bar to 3 g-bar, 0.07 g-bar apart (none within 1e-5 g-bar
//- of 0, g-bar or -g-bar)
std::vector<scalar> gaps(const scalar gBar)
{
    std::vector<scalar> g;
    for (label i = -43; i <= 42; ++i)
    {
        g.push_back((0.07*i + 0.005)*gBar);
    }
    return g;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * Tests * * * * * * * * * * * * * * * * * //

TEST_CASE("linearPenalty: f = -p g, active while g <= 0", "[laws]")
{
    const scalar p = 1e8;
    const autoPtr<beamContactLaw> l
    (
        law("law linearPenalty; penalty 1e8; minAngle 20;")
    );
    CHECK(l->type() == "linearPenalty");
    CHECK(l->penalty() == p);

    // Contact branch on both sides of g = 0 (tensile for g > 0)
    const std::vector<std::pair<scalar, scalar>> values
    {
        {-2e-3, 2e5}, {-1e-6, 100}, {0, 0}, {5e-4, -5e4}
    };
    for (const auto& v : values)
    {
        INFO("g = " << v.first);
        CHECK(std::abs(l->force(v.first, 0) - v.second) <= 1e-14*p*1e-3);
        CHECK(l->stiffness(v.first, 0) == -p);
        CHECK(l->force(v.first, 123.0) == l->force(v.first, 0));
    }
    for (const scalar g : gaps(1e-3))
    {
        checkStiffness(*l, g, 0);
    }

    CHECK(l->active(-1e-3, 0));
    CHECK(l->active(-VSMALL, 0));
    CHECK(l->active(0, 0));
    CHECK(!l->active(std::nextafter(0.0, 1.0), 0));
    CHECK(!l->active(1e-3, 0));

    // No multipliers
    CHECK(!l->multipliers());
    CHECK(!l->insideNewton());
    CHECK(l->gapTolerance() == GREAT);
    CHECK(l->maxUpdates() == 0);
}


TEST_CASE("quadraticPenalty: the regularised penalty of Eq. 32", "[laws]")
{
    const scalar p = 1e8, gBar = 1e-3;
    const autoPtr<beamContactLaw> l
    (
        law("law quadraticPenalty; penalty 1e8; regularisation 1e-3;")
    );
    CHECK(l->type() == "quadraticPenalty");
    CHECK(l->penalty() == p);

    // f = p (g-bar/2 - g), g <= 0; p/(2 g-bar) (g-bar - g)^2, 0 < g <=
    // g-bar; 0 beyond. By hand: p g-bar/2 = 5e4, p/g-bar = 1e11
    const std::vector<std::vector<scalar>> values
    {
        // g,       f,      df/dg
        {-2e-3,     2.5e5,  -1e8},
        {-1e-4,     6e4,    -1e8},
        {0,         5e4,    -1e8},
        {2.5e-4,    28125,  -7.5e7},
        {5e-4,      12500,  -5e7},
        {9e-4,      500,    -1e7},
        {1e-3,      0,      0},
        {2e-3,      0,      0}
    };
    for (const auto& v : values)
    {
        INFO("g = " << v[0]);
        CHECK(std::abs(l->force(v[0], 0) - v[1]) <= 1e-14*p*gBar);
        CHECK(std::abs(l->stiffness(v[0], 0) - v[2]) <= 1e-14*p);
        CHECK(l->force(v[0], 7.0) == l->force(v[0], 0));
    }

    // Central differences on all three branches
    for (const scalar g : gaps(gBar))
    {
        checkStiffness(*l, g, 0);
    }

    // C1 at the branch points: one ulp either side
    for (const scalar gb : {0.0, gBar})
    {
        INFO("branch point g = " << gb);
        const scalar gm = std::nextafter(gb, -1.0);
        const scalar gp = std::nextafter(gb, 1.0);
        CHECK(std::abs(l->force(gp, 0) - l->force(gm, 0)) <= 1e-12*p*gBar);
        CHECK(std::abs(l->force(gb, 0) - l->force(gp, 0)) <= 1e-12*p*gBar);
        CHECK(std::abs(l->stiffness(gp, 0) - l->stiffness(gm, 0)) <= 1e-12*p);
        CHECK(std::abs(l->stiffness(gb, 0) - l->stiffness(gp, 0)) <= 1e-12*p);

        // One-sided differences from each side (error h/(2 g-bar) = 5e-8)
        const scalar h = 1e-10, k = l->stiffness(gb, 0);
        const scalar left = (l->force(gb, 0) - l->force(gb - h, 0))/h;
        const scalar right = (l->force(gb + h, 0) - l->force(gb, 0))/h;
        INFO("stiffness " << k << ", left " << left << ", right " << right);
        CHECK(std::abs(left - k) <= 1e-6*p);
        CHECK(std::abs(right - k) <= 1e-6*p);
    }

    // Active while g < g-bar
    CHECK(l->active(-1e-3, 0));
    CHECK(l->active(0, 0));
    CHECK(l->active(5e-4, 0));
    CHECK(l->active(std::nextafter(gBar, 0.0), 0));
    CHECK(!l->active(gBar, 0));
    CHECK(!l->active(std::nextafter(gBar, 1.0), 0));
    CHECK(!l->active(2e-3, 0));

    CHECK(!l->multipliers());
    CHECK(!l->insideNewton());
    CHECK(l->gapTolerance() == GREAT);
    CHECK(l->maxUpdates() == 0);
}


TEST_CASE("augmentedLagrangian: f = lambda - p g and its update", "[laws]")
{
    const scalar p = 1e8;
    const autoPtr<beamContactLaw> l
    (
        law("law augmentedLagrangian; penalty 1e8; gapTolerance 1e-6;")
    );
    CHECK(l->type() == "augmentedLagrangian");
    CHECK(l->penalty() == p);
    CHECK(l->multipliers());

    // Defaults: nested updates, 50 of them
    CHECK(l->gapTolerance() == 1e-6);
    CHECK(!l->insideNewton());
    CHECK(l->maxUpdates() == 50);

    // Hand values (g, lambda, f), tensile (f < 0) included
    const std::vector<std::vector<scalar>> values
    {
        {-1e-6, 0, 100},
        {-1e-6, 50, 150},
        {0, 50, 50},
        {2e-7, 50, 30},
        {1e-6, 50, -50},
        {-3e-3, 1e4, 3.1e5}
    };
    for (const auto& v : values)
    {
        INFO("g = " << v[0] << ", lambda = " << v[1]);
        CHECK(relClose(l->force(v[0], v[1]), v[2], 1e-14));
        CHECK(l->stiffness(v[0], v[1]) == -p);
        checkStiffness(*l, v[0], v[1]);
        CHECK(l->updated(v[0], v[1]) == max(0.0, l->force(v[0], v[1])));
    }
    CHECK(l->updated(-1e-6, 50) == Approx(150).epsilon(1e-14));
    CHECK(l->updated(1e-6, 50) == 0);
    CHECK(l->updated(0, 0) == 0);
    CHECK(l->updated(0, 75) == 75);

    // The threshold lambda = p g, exact in binary: g = 2^-20,
    // p g = 1e8/2^20 = 95.367431640625
    const scalar g0 = std::ldexp(1.0, -20), lambda0 = 95.367431640625;
    REQUIRE(p*g0 == lambda0);
    CHECK(!l->active(g0, lambda0));
    CHECK(l->active(std::nextafter(g0, 0.0), lambda0));
    CHECK(!l->active(std::nextafter(g0, 1.0), lambda0));
    CHECK(l->updated(g0, lambda0) == 0);
    CHECK(l->updated(std::nextafter(g0, 1.0), lambda0) == 0);
    CHECK(l->updated(std::nextafter(g0, 0.0), lambda0) > 0);
    CHECK(!l->active(0, 0));
    CHECK(l->active(-VSMALL, 0));
    CHECK(!l->active(VSMALL, 0));

    // The same update for the penalty laws (base class)
    const autoPtr<beamContactLaw> lin(law("law linearPenalty; penalty 1e8;"));
    CHECK(lin->updated(-1e-6, 50) == l->updated(-1e-6, 50));
    CHECK(lin->updated(1e-6, 50) == 0);

    // Entries
    const autoPtr<beamContactLaw> l2
    (
        law
        (
            "law augmentedLagrangian; penalty 2e7; gapTolerance 3e-5;"
            " update insideNewton; maxUpdates 7; minAngle 30;"
        )
    );
    CHECK(l2->penalty() == 2e7);
    CHECK(l2->gapTolerance() == 3e-5);
    CHECK(l2->insideNewton());
    CHECK(l2->maxUpdates() == 7);

    const autoPtr<beamContactLaw> l3
    (
        law
        (
            "law augmentedLagrangian; penalty 1e8; gapTolerance 1e-6;"
            " update nested;"
        )
    );
    CHECK(!l3->insideNewton());
    CHECK(l3->maxUpdates() == 50);
}


TEST_CASE("contact laws: errors of bad entries", "[laws]")
{
    const std::string valid
    (
        "(augmentedLagrangian linearPenalty quadraticPenalty)"
    );
    const std::string al("law augmentedLagrangian; penalty 1e8; ");
    const std::string qp("law quadraticPenalty; penalty 1e8; ");

    // Each with the keyword, choices or value its message must name
    const std::vector<std::vector<std::string>> cases
    {
        {"penalty 1e8;", "'law'", valid},
        {"law cubicPenalty; penalty 1e8;", "'cubicPenalty'", valid},
        {"law linearPenalty;", "penalty"},
        {"law linearPenalty; penalty 0;", "'penalty'", "positive"},
        {"law linearPenalty; penalty -1e8;", "'penalty'", "positive"},
        {qp + "regularisation 0;", "'regularisation'", "positive"},
        {qp, "regularisation"},
        {al, "gapTolerance"},
        {al + "gapTolerance -1e-6;", "'gapTolerance'", "positive"},
        {al + "gapTolerance 1e-6; update always;", "'update'",
            "(insideNewton nested)"},
        {al + "gapTolerance 1e-6; maxUpdates 0;", "'maxUpdates'"},
        // A keyword of another law, or misspelt
        {"law linearPenalty; penalty 1e8; gapTolerance 1e-6;",
            "'gapTolerance'", "minAngle"},
        {"law linearPenalty; penalty 1e8; regularisation 1e-3;",
            "'regularisation'", "penalty"},
        {al + "gapTolerance 1e-6; regularisation 1e-3;", "'regularisation'",
            "maxUpdates"},
        {qp + "regularisation 1e-3; update nested;", "'update'",
            "regularisation"},
        {"law linearPenalty; penalty 1e8; minangle 20;", "'minangle'",
            "minAngle"}
    };
    for (const auto& c : cases)
    {
        INFO(c[0]);
        const std::string message(errorOf(c[0]));
        INFO(message);
        CHECK(message.find("beamProperties.contact.pointToPoint")
            != std::string::npos);
        for (std::size_t i = 1; i < c.size(); ++i)
        {
            CHECK(message.find(c[i]) != std::string::npos);
        }
    }

    // The kind keyword and '_' variables are accepted
    CHECK(errorOf("law linearPenalty; penalty 1e8; minAngle 20;").empty());
    CHECK(errorOf("law linearPenalty; penalty 1e8; _p 1;").empty());
}


// ************************************************************************* //
