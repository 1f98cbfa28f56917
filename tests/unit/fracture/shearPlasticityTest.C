/*---------------------------------------------------------------------------*\
  fdemFoam: unit tests of the FDEM fracture model

Description
    The cohesive joint's shear is elastoplastic: what it stores plus what
    it dissipates is the work done on it, along any path. Driven pair by
    pair (Gildehaus, Table 1; kn = kt = 20 E, h = 1 mm), the work
    integrated by the trapezoid over 2e5 steps:
      - slip under a compression that rises and falls (a strength that
        grows, then shrinks, with the compression): stored + dissipated =
        work within 1e-9 (a cap on the total slip, the law's old shear,
        made energy here);
      - cyclic slip under a varying compression, damaging the pair
        (D ~ 0.2): within 1 %;
      - the plastic slip turns with the joint: a slipped pair rotated
        rigidly through 30 degrees keeps its traction's magnitude and
        stores the same energy (1e-9).

\*---------------------------------------------------------------------------*/

#include "fractureTestTools.H"

#include <gtest/gtest.h>

using namespace fdemTest;

namespace
{

const double h = 1e-3;

fdem::cohesiveJoint law()
{
    fdem::modelCoeffs c = cohesiveGildehaus(20*gildehaus::E).coeffs;
    c.set("kn", 20*gildehaus::E);
    c.set("kt", 20*gildehaus::E);
    return fdem::cohesiveJoint(c);
}

//- Work, stored and dissipated energy along delta(s), s in [0, 1]
template<class Path>
std::array<double, 3> drive(const fdem::cohesiveJoint& j, Path&& path, double& D)
{
    const double n[3] = {0, 1, 0};
    fdem::cohesiveJoint::pairState st;
    double W = 0, diss = 0, psi = 0, tPrev[3] = {0, 0, 0}, dPrev[3] = {0, 0, 0};
    const int N = 200000;
    for (int i = 0; i <= N; ++i)
    {
        double d[3], t[3], dp;
        path(double(i)/N, d);
        psi = j.traction(d, n, h, 0, st, t, dp);
        if (i > 0)
        {
            for (int k = 0; k < 3; ++k) W += 0.5*(t[k] + tPrev[k])*(d[k] - dPrev[k]);
        }
        diss += dp;
        for (int k = 0; k < 3; ++k) { tPrev[k] = t[k]; dPrev[k] = d[k]; }
    }
    D = st.D;
    return {{W, psi, diss}};
}

} // End anonymous namespace


TEST(shearPlasticity, energyAlongPaths)
{
    const fdem::cohesiveJoint j = law();
    const double an = j.kn()/h, dtp = gildehaus::c/(j.kt()/h);
    double D1, D2;
    const auto a = drive(j, [&](double s, double d[3])
    {
        d[0] = 10*dtp*s;
        d[1] = -3e7/an*(s < 0.5 ? 2*s : 2*(1 - s));
        d[2] = 0;
    }, D1);
    const auto b = drive(j, [&](double s, double d[3])
    {
        d[0] = 20*dtp*std::sin(2*pi*s);
        d[1] = -2e7/an*(1 + std::sin(12*s));
        d[2] = 0;
    }, D2);
    std::printf("  rising then falling compression: work %.9e, stored + dissipated %.9e "
        "J/m^2 (rel. %.2e, tol 1e-9; D %.3f); cyclic slip: work %.6e, stored + "
        "dissipated %.6e (rel. %.2e, tol 1e-2; D %.3f)\n",
        a[0], a[1] + a[2], (a[1] + a[2])/a[0] - 1, D1,
        b[0], b[1] + b[2], (b[1] + b[2])/b[0] - 1, D2);
    EXPECT_NEAR((a[1] + a[2])/a[0], 1, 1e-9);
    EXPECT_NEAR((b[1] + b[2])/b[0], 1, 1e-2);
    EXPECT_GT(D2, 0.1);
}


TEST(shearPlasticity, plasticSlipTurnsWithTheJoint)
{
    const fdem::cohesiveJoint j = law();
    const double dtp = gildehaus::c/(j.kt()/h);
    // Slip past the peak along x (normal y), then back a little: plastic
    // slip kept, elastic traction below the cap
    fdem::cohesiveJoint::pairState st;
    const double n0[3] = {0, 1, 0};
    double t0[3], dp;
    const double d1[3] = {3*dtp, 0, 0};
    j.traction(d1, n0, h, 0, st, t0, dp);
    const double d2[3] = {2.5*dtp, 0, 0};
    const double e0 = j.traction(d2, n0, h, 0, st, t0, dp);
    // The same state turned through 30 degrees about z
    const double c = std::cos(pi/6), s = std::sin(pi/6);
    fdem::cohesiveJoint::pairState st2 = st;
    const double n1[3] = {-s, c, 0};
    const double d3[3] = {c*2.5*dtp, s*2.5*dtp, 0};
    double t1[3];
    const double e1 = j.traction(d3, n1, h, 0, st2, t1, dp);
    const double m0 = std::hypot(t0[0], t0[1]), m1 = std::hypot(t1[0], t1[1]);
    std::printf("  turned 30 deg: traction %.9e vs %.9e Pa, energy %.9e vs %.9e J/m^2\n",
        m1, m0, e1, e0);
    EXPECT_NEAR(m1/m0, 1, 1e-9);
    EXPECT_NEAR(e1/e0, 1, 1e-9);
    EXPECT_LT(m0, 0.99*gildehaus::c);
}
