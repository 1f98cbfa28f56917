/*---------------------------------------------------------------------------*\
  fdemFoam: unit tests of the FDEM contact

Description
    A pair that enters the contact already overlapping (the two triangles
    of a square whose joint breaks while they overlap by delta = 1e-3 of
    the side) starts from its overlap as its reference W_r = W_0
    (contact.H), no friction:
      - at entry: energy 0 and no force (tol 0), while a pair that met
        from apart has W_0 > 0 at the same positions;
      - closed further to 2 delta: the energy is g(W) = (W - W_0)^2 /
        (W + W_0), W that of the pair met from apart (1e-12 rel), and
        equals the work of the contact forces along the way (trapezoid,
        400 steps: 1e-4 of it): the force is the potential's gradient;
      - the force grows from nothing: at delta (1 + 1e-3) below 1e-2 of
        the full force;
      - opened until apart and closed again to delta: the reference went
        with the overlap, the pair is an ordinary one (energy W_0, 1e-12).

\*---------------------------------------------------------------------------*/

#include "contact.H"
#include "discretisation.H"
#include "modelCoeffs.H"
#include "structuredMesh.H"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

namespace
{

using field = std::array<std::vector<double>, 3>;

struct entryFixture
{
    fdem::discretisation d;
    field x0, v, f;
    std::vector<double> mass;
    std::array<double, 3> n{{0, 0, 0}};

    entryFixture()
    :
        d(fdem::rectangleMesh(1e-3, 1e-3, 1, 1))
    {
        for (int c = 0; c < 3; ++c)
        {
            x0[c] = d.X0_[c];
            v[c].assign(d.nNodes_, 0.0);
            f[c].assign(d.nNodes_, 0.0);
        }
        mass.assign(d.nNodes_, 1e-6);

        // Unit normal of the joint from element 0 towards element 1: from
        // the joint's midpoint to element 1's centroid
        const int* jn = d.jointNodes_.data();
        double mid[2] = {0, 0}, cen[2] = {0, 0};
        for (int p = 0; p < 2; ++p)
        {
            for (int c = 0; c < 2; ++c) mid[c] += 0.5*x0[c][jn[2*p]];
        }
        const int e1 = jn[1]/3;
        for (int k = 0; k < 3; ++k)
        {
            for (int c = 0; c < 2; ++c) cen[c] += x0[c][e1*3 + k]/3;
        }
        const double t[2] = {x0[0][jn[2]] - x0[0][jn[0]], x0[1][jn[2]] - x0[1][jn[0]]};
        const double L = std::hypot(t[0], t[1]);
        n = {{-t[1]/L, t[0]/L, 0}};
        if (n[0]*(cen[0] - mid[0]) + n[1]*(cen[1] - mid[1]) < 0)
        {
            n[0] = -n[0];
            n[1] = -n[1];
        }
    }

    //- Positions with element 0 moved by s along n (s > 0: into element 1)
    field at(double s) const
    {
        field x = x0;
        const int e0 = d.jointNodes_[0]/3;
        for (int k = 0; k < 3; ++k)
        {
            for (int c = 0; c < 2; ++c) x[c][e0*3 + k] += s*n[c];
        }
        return x;
    }

    //- {energy, force on element 0 along n}
    std::array<double, 2> eval(fdem::contact& ct, const field& x)
    {
        for (auto& c : f) c.assign(d.nNodes_, 0.0);
        const double W = ct.addForces(x, v, mass, 1e-9, f)[0];
        const int e0 = d.jointNodes_[0]/3;
        double F = 0;
        for (int k = 0; k < 3; ++k)
        {
            for (int c = 0; c < 2; ++c) F += f[c][e0*3 + k]*n[c];
        }
        return {{W, F}};
    }
};

fdem::modelCoeffs penalty()
{
    fdem::modelCoeffs c("penaltyCoeffs");
    c.set("kc", 3.9e10);
    return c;
}

} // End anonymous namespace


TEST(entryOverlap, startsFromItsOverlapAndIsConservative)
{
    entryFixture fx;
    ASSERT_EQ(fx.d.nJoints_, 1);
    const double delta = 1e-6;
    const std::vector<char> broken(1, 1);

    // Met from apart: an ordinary pair, whose energy at delta is W_0
    fdem::contact met(fx.d, "penalty", penalty());
    met.updateTopology(broken);
    fx.eval(met, fx.at(-1e-6));
    const double W0 = fx.eval(met, fx.at(delta))[0];

    // Entered overlapping by delta
    fdem::contact entered(fx.d, "penalty", penalty());
    entered.updateTopology(broken);
    const auto e0 = fx.eval(entered, fx.at(delta));
    std::printf("  at entry: energy %.3g J, force %.3g N (tol 0); W_0 of the "
        "pair met from apart %.6g J\n", e0[0], e0[1], W0);
    EXPECT_GT(W0, 0);
    EXPECT_EQ(e0[0], 0.0);
    EXPECT_EQ(e0[1], 0.0);

    // Onset: a tiny closure gives a tiny force
    {
        fdem::contact probe(fx.d, "penalty", penalty());
        probe.updateTopology(broken);
        fx.eval(probe, fx.at(delta));
        const double Fs = fx.eval(probe, fx.at(delta*(1 + 1e-3)))[1];
        const double Ff = fx.eval(met, fx.at(delta*(1 + 1e-3)))[1];
        std::printf("  at delta (1 + 1e-3): force %.3g N, full %.3g N, ratio "
            "%.3g (bound 1e-2)\n", Fs, Ff, Fs/Ff);
        EXPECT_LT(std::abs(Fs), 1e-2*std::abs(Ff));
        EXPECT_GT(std::abs(Ff), 0);
    }

    // Closed to 2 delta: energy g(W) and the work of the forces
    const int N = 400;
    double work = 0, Fold = e0[1], Wend = 0;
    for (int i = 1; i <= N; ++i)
    {
        const auto e = fx.eval(entered, fx.at(delta*(1 + double(i)/N)));
        // The force on element 0 along n opposes its motion along n
        work += 0.5*(Fold + e[1])*delta/N;
        Fold = e[1];
        Wend = e[0];
    }
    const double W = fx.eval(met, fx.at(2*delta))[0];
    const double g = (W - W0)*(W - W0)/(W + W0);
    std::printf("  at 2 delta: energy %.9g J, g(W) %.9g J (W %.6g, tol 1e-12 "
        "rel), minus the forces' work %.9g J (tol 1e-4 rel)\n", Wend, g, W, -work);
    EXPECT_NEAR(Wend, g, 1e-12*g);
    EXPECT_NEAR(-work, Wend, 1e-4*Wend);

    // Opened until apart, closed again: an ordinary pair
    for (int i = N; i >= -N/4; --i) fx.eval(entered, fx.at(delta*(double(i)/N)));
    for (int i = -N/4; i <= N; ++i) fx.eval(entered, fx.at(delta*(double(i)/N)));
    const double Wback = fx.eval(entered, fx.at(delta))[0];
    std::printf("  apart and back to delta: energy %.9g J (W_0 %.9g, tol 1e-12 "
        "rel)\n", Wback, W0);
    EXPECT_NEAR(Wback, W0, 1e-12*W0);
}


// ************************************************************************* //
