/*---------------------------------------------------------------------------*\
  fdemFoam: unit tests of the FDEM core

Description
    P-wave speed along a long bar, laterally constrained (rollers on the
    sides): 1D strain, so c = sqrt((lambda + 2G)/rho), in 2D plane strain
    and in 3D. A velocity step at the left end; the arrival time of half
    the step velocity at x = 2 m and x = 8 m gives the speed.
    2D: bar 10 m x 0.05 m, 200 x 1 squares; 3D: bar 10 x 0.1 x 0.1 m,
    100 x 1 x 1 hexahedra of 6 tets. Joints kn = 1000 E. Tolerance 2 %.

\*---------------------------------------------------------------------------*/

#include "coreTestTools.H"

#include <gtest/gtest.h>

namespace
{

//- Arrival-time P-wave speed of a constrained bar along x (see above)
double pWaveSpeed(fdem::solid& s, double L, double v0, double c)
{
    const double xs[2] = {2, 8};
    double tArrive[2] = {-1, -1}, vLast[2] = {0, 0}, tLast = 0;
    const double dt = s.stableTimeStep();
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
    EXPECT_GT(tArrive[0], 0);
    EXPECT_GT(tArrive[1], 0);
    return (xs[1] - xs[0])/(tArrive[1] - tArrive[0]);
}

} // End anonymous namespace


TEST(waveSpeed, pWavePlaneStrainConstrainedBar)
{
    const double E = 1e9, nu = 0.25, rho = 1000, v0 = 1e-3;
    const double L = 10, a = 0.05;
    fdem::solidSettings set = fdemTest::settings(E, nu, rho, 1000*E);
    set.boundaryConditions.push_back({"top", fdem::bcType::fixed, {false, true, false}});
    set.boundaryConditions.push_back({"bottom", fdem::bcType::fixed, {false, true, false}});
    set.boundaryConditions.push_back({"left", fdem::bcType::velocity, {true, false, false}, {v0, 0, 0}});
    fdem::solid s(fdem::rectangleMesh(L, a, int(L/a), 1), set);

    const double M = E*(1 - nu)/((1 + nu)*(1 - 2*nu));
    const double c = std::sqrt(M/rho);
    const double cNum = pWaveSpeed(s, L, v0, c);
    std::printf("  P-wave 2D: c = %.2f m/s, analytic sqrt((lambda+2G)/rho) = %.2f m/s, "
        "error %.2f %% (%ld steps)\n", cNum, c, 100*(cNum/c - 1), s.nSteps());
    EXPECT_NEAR(cNum/c, 1, 0.02);
}


TEST(waveSpeed, pWave3DConstrainedBar)
{
    const double E = 1e9, nu = 0.25, rho = 1000, v0 = 1e-3;
    const double L = 10, a = 0.1;
    fdem::solidSettings set = fdemTest::settings(E, nu, rho, 1000*E);
    for (const char* side : {"ymin", "ymax"})
    {
        set.boundaryConditions.push_back({side, fdem::bcType::fixed, {false, true, false}});
    }
    for (const char* side : {"zmin", "zmax"})
    {
        set.boundaryConditions.push_back({side, fdem::bcType::fixed, {false, false, true}});
    }
    set.boundaryConditions.push_back({"xmin", fdem::bcType::velocity, {true, false, false}, {v0, 0, 0}});
    fdem::solid s(fdem::boxMesh(L, a, a, int(L/a), 1, 1), set);

    const double M = E*(1 - nu)/((1 + nu)*(1 - 2*nu));
    const double c = std::sqrt(M/rho);
    const double cNum = pWaveSpeed(s, L, v0, c);
    std::printf("  P-wave 3D: c = %.2f m/s, analytic sqrt((lambda+2G)/rho) = %.2f m/s, "
        "error %.2f %% (%ld steps)\n", cNum, c, 100*(cNum/c - 1), s.nSteps());
    EXPECT_NEAR(cNum/c, 1, 0.02);
}
