/*---------------------------------------------------------------------------*\
  fdemFoam: unit tests of the FDEM core

Description
    P-wave speed along a long bar, 2D plane strain, laterally constrained
    (rollers on top and bottom): 1D strain, so c = sqrt((lambda + 2G)/rho).
    A velocity step at the left end; the arrival time of half the step
    velocity at x = 2 m and x = 8 m gives the speed. Bar 10 m x 0.05 m,
    200 x 1 squares, joints kn = 1000 E. Tolerance 2 %.

\*---------------------------------------------------------------------------*/

#include "coreTestTools.H"

#include <gtest/gtest.h>

TEST(waveSpeed, pWavePlaneStrainConstrainedBar)
{
    const double E = 1e9, nu = 0.25, rho = 1000, v0 = 1e-3;
    const double L = 10, a = 0.05;
    fdem::solidSettings set = fdemTest::settings(E, nu, rho, 1000*E);
    set.boundaryConditions.push_back({"top", fdem::bcType::fixed, {false, true, false}});
    set.boundaryConditions.push_back({"bottom", fdem::bcType::fixed, {false, true, false}});
    set.boundaryConditions.push_back({"left", fdem::bcType::velocity, {true, false, false}, {v0, 0, 0}});
    fdem::solid s(fdem::rectangleMesh(L, a, int(L/a), 1), set);

    const double xs[2] = {2, 8};
    double tArrive[2] = {-1, -1}, vLast[2] = {0, 0}, tLast = 0;
    const double dt = s.stableTimeStep();
    const double M = E*(1 - nu)/((1 + nu)*(1 - 2*nu));
    const double c = std::sqrt(M/rho);
    while (tArrive[1] < 0 && s.time() < 1.2*L/c)
    {
        s.step(dt);
        for (int k = 0; k < 2; ++k)
        {
            double v = 0; int cnt = 0;
            for (int n = 0; n < s.nNodes(); ++n)
            {
                if (std::abs(s.X0()[n] - xs[k]) < 1e-9) { v += s.vx()[n]; ++cnt; }
            }
            v /= cnt;
            // Velocities live at mid-steps: t - dt/2
            const double t = s.time() - 0.5*dt;
            if (tArrive[k] < 0 && v >= 0.5*v0)
            {
                tArrive[k] = tLast + (0.5*v0 - vLast[k])/(v - vLast[k])*(t - tLast);
            }
            vLast[k] = v;
        }
        tLast = s.time() - 0.5*dt;
    }
    const double cNum = (xs[1] - xs[0])/(tArrive[1] - tArrive[0]);
    std::printf("  P-wave: c = %.2f m/s, analytic sqrt((lambda+2G)/rho) = %.2f m/s, "
        "error %.2f %% (%ld steps)\n", cNum, c, 100*(cNum/c - 1), s.nSteps());
    ASSERT_GT(tArrive[0], 0);
    ASSERT_GT(tArrive[1], 0);
    EXPECT_NEAR(cNum/c, 1, 0.02);
}
