/*---------------------------------------------------------------------------*\
  fdemFoam: unit tests of the FDEM core

Description
    Energy conservation of a free 2D block (1 m x 1 m, 6 x 6 squares,
    joints kn = 10 E) started with a velocity field (first stretch mode):
      - undamped: kinetic + elastic stays within 0.5 % of its value after
        the first step over 10,000 steps;
      - viscous (mu) and mass (alpha) damping: kinetic + elastic +
        dissipated stays within 0.5 %, with most energy dissipated.

\*---------------------------------------------------------------------------*/

#include "coreTestTools.H"

#include <gtest/gtest.h>

namespace
{

// Returns {max relative deviation of the balance, final dissipated / E0}
std::array<double, 2> run(double mu, double alpha)
{
    const double E = 1e9, rho = 1000;
    fdem::solid s(fdem::rectangleMesh(1, 1, 6, 6), fdemTest::settings(E, 0.25, rho, 10*E, mu, alpha));
    const double pi = 3.14159265358979323846;
    for (int n = 0; n < s.nNodes(); ++n)
    {
        s.vx()[n] = 0.1*std::cos(pi*s.X0()[n]);
        s.vy()[n] = 0.05*std::cos(pi*s.Y0()[n]);
    }
    const double dt = s.stableTimeStep();
    s.step(dt);
    const double E0 = s.energy().balance();
    double dev = 0;
    for (int i = 0; i < 10000; ++i)
    {
        s.step(dt);
        dev = std::max(dev, std::abs(s.energy().balance() - E0)/E0);
    }
    return {{dev, s.energy().dissipated/E0}};
}

} // End anonymous namespace


TEST(energy, undampedFreeVibration)
{
    const auto r = run(0, 0);
    std::printf("  undamped: max |K+U - E0|/E0 = %.2e over 10000 steps\n", r[0]);
    EXPECT_LT(r[0], 5e-3);
}

TEST(energy, viscousDampingBalance)
{
    // mu: damping ratio ~0.02 of the lowest mode (omega ~ pi c / L)
    const double c = std::sqrt(1.2e9/1000);
    const auto r = run(0.04*1.2e9/(3.14159*c), 0);
    std::printf("  viscous: max |K+U+D - E0|/E0 = %.2e, dissipated %.3f E0\n", r[0], r[1]);
    EXPECT_LT(r[0], 5e-3);
    EXPECT_GT(r[1], 0.5);
}

TEST(energy, massDampingBalance)
{
    const auto r = run(0, 50);
    std::printf("  mass damping: max |K+U+D - E0|/E0 = %.2e, dissipated %.3f E0\n", r[0], r[1]);
    EXPECT_LT(r[0], 5e-3);
    EXPECT_GT(r[1], 0.5);
}
