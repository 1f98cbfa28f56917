/*---------------------------------------------------------------------------*\
  fdemFoam: unit tests of the FDEM core

Description
    2D plane-strain cantilever, L = 4 m, H = 1 m, clamped at x = 0, shear
    traction P/H on the free end (P = 1e-5 E per metre thickness). Static
    state by dynamic relaxation (mass damping ~ critical for the first
    mode). Mesh 32 x 8 squares, 4 crossed triangles each (1024 elements).
    Beam theory (Timoshenko, plane strain):
        delta = P L^3/(3 E' I) + P L/(kappa G A),
        E' = E/(1 - nu^2), kappa = 5/6.
    The quasi-static mode (solidSettings::quasiStatic) finds the same
    state with no damping given.
    Joints kn = 1000 E would cost a 20x smaller step; instead kn = 50 E
    and the joints are accounted for by the series-spring modulus E_eff
    (1/E_eff = 1/E' + c/kn, c measured by jointStiffnessTest); tolerance 3 %.

\*---------------------------------------------------------------------------*/

#include "coreTestTools.H"

#include <gtest/gtest.h>

namespace
{

double cantilever(int ny, double knOverE, double& ref, bool quasiStatic = false)
{
    const double E = 1e9, nu = 0.25, rho = 1000, L = 4, H = 1;
    const double Ep = E/(1 - nu*nu), I = H*H*H/12, G = E/(2*(1 + nu));
    const double omega1 = 3.516/(L*L)*std::sqrt(Ep*I/(rho*H));
    // By hand: mass damping ~ critical for the first mode; quasi-static:
    // none (the mode finds its own)
    fdem::solidSettings set = fdemTest::settings
    (
        E, nu, rho, knOverE*E, 0, quasiStatic ? 0 : 1.6*omega1
    );
    set.quasiStatic.on = quasiStatic;
    set.quasiStatic.tolerance = 1e-6;
    const double P = 1e-5*E;
    set.boundaryConditions.push_back({"left", fdem::bcType::fixed});
    set.boundaryConditions.push_back({"right", fdem::bcType::traction, {true, true, true}, {0, -P/H, 0}});
    fdem::solid s(fdem::rectangleMesh(L, H, 4*ny, ny, 0, 0, true), set);
    auto tip = [&]() { return s.loads()[1].meanDisplacement[1]; };
    const int window = int(0.25/(omega1*s.stableTimeStep())) + 1;
    const long steps =
        quasiStatic
      ? long(s.advance(1.0)) : fdemTest::relax(s, tip, 1e-5, 200000, window);

    // Series-spring correction of the joints (axial fibres dominate)
    const double cJoint = 3.0;
    const double EpEff = 1/(1/Ep + cJoint/(knOverE*E));
    ref = P*L*L*L/(3*EpEff*I) + P*L/(5.0/6.0*G*H);
    std::printf("  cantilever%s ny = %d: %d elements, tip deflection %.5e m, beam theory %.5e m "
        "(E_eff/E' = %.4f), ratio %.4f, %ld steps\n",
        quasiStatic ? " (quasi-static mode)" : "", ny, s.nElements(), -tip(), ref, EpEff/Ep, -tip()/ref, steps);
    return -tip();
}

//- The hand-damped run, once for both tests
double handDamped(double& ref)
{
    static double r = 0;
    static const double d = cantilever(8, 50, r);
    ref = r;
    return d;
}

} // End anonymous namespace


TEST(cantilever, staticTipDeflectionPlaneStrain)
{
    double ref;
    const double d = handDamped(ref);
    EXPECT_NEAR(d/ref, 1, 0.03);
}

// The same static state from the quasi-static mode (dynamic relaxation
// with Underwood's adaptive damping, residual 1e-6 of the reactions), no
// damping chosen by hand: the tip within 3 % of beam theory and within
// 0.5 % of the hand-damped relaxation
TEST(cantilever, quasiStaticModeWithoutHandDamping)
{
    double ref;
    const double byHand = handDamped(ref);
    const double d = cantilever(8, 50, ref, true);
    EXPECT_NEAR(d/ref, 1, 0.03);
    EXPECT_NEAR(d/byHand, 1, 0.005);
}

TEST(cantilever, DISABLED_meshConvergence)
{
    double ref;
    for (int ny : {2, 4, 8, 12}) cantilever(ny, 50, ref);
}
