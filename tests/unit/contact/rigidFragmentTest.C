/*---------------------------------------------------------------------------*\
  fdemFoam: unit tests of the FDEM contact

Description
    Rigid fragments (solidSettings::rigidFragmentVolume, fdem::rigidFragments):
    two 1 x 1 m squares, the lower with its bottom fixed, the upper 1 m
    above it free (a detached fragment of 1 m^2), no contact between them
    over the run.
    - Free rigid body: the upper square starts with V = (1, 2) m/s, a spin
      w = 3 rad/s about its centre and a stretch vx += 0.5 (x - xc) 1/s
      (not rigid). After the first step its velocity is rigid with the
      same momentum and angular momentum (rel. 1e-12), the stretch's
      kinetic energy (analytic, 1/2 sum m |u_perp|^2) is booked as
      dissipated (rel. 1e-9), and over 2000 steps w stays 3 rad/s (rel.
      1e-10, the round-off of 2000 steps) and
      every node-to-node distance of the square stays its start value
      (1e-12 m) while the centre moves at V (1e-12 m). The energy balance
      closes within 1e-9 of the kinetic energy from the second step (the
      start's velocities are not mid-step ones). Deformable (volume 0):
      the stretch makes the distances change (> 1e-4 m), the test's
      control.
    - Under gravity (0, -10) m/s^2 a rigid fragment's centre velocity is
      V0 + g t (rel. 1e-10, round-off of 1000 steps) and it does not
      turn (|w| < 1e-9 rad/s).
    - Pre-stressed (1 MPa), the rigid fragment's frozen strain does no
      work: the balance stays within 1e-4 of the kinetic energy over 2000
      steps (booking the forces the projection cancels as dissipation
      drifted it) and the fragment keeps its velocity (1e-10 m/s, the
      round-off of 2000 steps).
    - rigidFragmentVolume < 0 is refused naming the entry.

\*---------------------------------------------------------------------------*/

#include "contactTestTools.H"

#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

namespace
{

fdem::conformingMesh twoSquares()
{
    const fdem::conformingMesh a = fdem::rectangleMesh(1, 1, 4, 4);
    return fdemContactTest::merge(a, a, "upper_", {{0, 2, 0}});
}

struct bodySums
{
    double M = 0, cx = 0, cy = 0, px = 0, py = 0, L = 0, I = 0;
};

//- Mass, centre, momentum and angular momentum about the centre of the
//  nodes above y = 1.5 (the upper square)
bodySums sums(const fdem::solid& s)
{
    bodySums b;
    const int n = s.nNodes();
    for (int i = 0; i < n; ++i)
    {
        if (s.Y0()[i] < 1.5) continue;
        const double m = s.mass()[i];
        b.M += m;
        b.cx += m*s.x()[i];
        b.cy += m*s.y()[i];
        b.px += m*s.vx()[i];
        b.py += m*s.vy()[i];
    }
    b.cx /= b.M;
    b.cy /= b.M;
    for (int i = 0; i < n; ++i)
    {
        if (s.Y0()[i] < 1.5) continue;
        const double m = s.mass()[i];
        const double rx = s.x()[i] - b.cx, ry = s.y()[i] - b.cy;
        b.L += m*(rx*s.vy()[i] - ry*s.vx()[i]);
        b.I += m*(rx*rx + ry*ry);
    }
    return b;
}

fdem::solidSettings rigidSettings(const double volume)
{
    fdem::solidSettings set =
        fdemContactTest::settings(1e9, 0.25, 2000, 1e10, 1e10, 0);
    set.boundaryConditions.push_back({"bottom", fdem::bcType::fixed});
    set.rigidFragmentVolume = volume;
    return set;
}

//- Largest change of a node-to-node distance of the upper square
double shapeChange
(
    const fdem::solid& s,
    const std::vector<double>& x0,
    const std::vector<double>& y0
)
{
    std::vector<int> up;
    for (int i = 0; i < s.nNodes(); ++i) if (s.Y0()[i] > 1.5) up.push_back(i);
    double worst = 0;
    for (size_t a = 0; a < up.size(); ++a)
    {
        for (size_t b = a + 1; b < up.size(); ++b)
        {
            const int i = up[a], j = up[b];
            const double d0 = std::hypot(x0[i] - x0[j], y0[i] - y0[j]);
            const double d =
                std::hypot(s.x()[i] - s.x()[j], s.y()[i] - s.y()[j]);
            worst = std::max(worst, std::abs(d - d0));
        }
    }
    return worst;
}

} // End anonymous namespace


TEST(rigidFragments, freeBodyKeepsMomentumShapeAndSpin)
{
    const double V[2] = {1, 2}, w = 3, stretch = 0.5;
    for (const double volume : {1.5, 0.0})
    {
        fdem::solid s(twoSquares(), rigidSettings(volume));
        const double xc = 0.5, yc = 2.5;
        double KEstretchPerp = 0;
        for (int i = 0; i < s.nNodes(); ++i)
        {
            if (s.Y0()[i] < 1.5) continue;
            const double rx = s.X0()[i] - xc, ry = s.Y0()[i] - yc;
            s.vx()[i] = V[0] - w*ry + stretch*rx;
            s.vy()[i] = V[1] + w*rx;
        }
        // The stretch's part not rigid: u = (stretch rx, 0) less its
        // rigid projection (no momentum: sum m rx = 0; its angular
        // momentum sum m (-ry stretch rx) = 0 by the square's symmetry)
        for (int i = 0; i < s.nNodes(); ++i)
        {
            if (s.Y0()[i] < 1.5) continue;
            const double rx = s.X0()[i] - xc;
            KEstretchPerp += 0.5*s.mass()[i]*stretch*stretch*rx*rx;
        }
        const bodySums b0 = sums(s);
        const std::vector<double> x0 = s.x(), y0 = s.y();
        const double dt = s.stableTimeStep();
        s.step(dt);
        const bodySums b1 = sums(s);
        // The balance from the second step: the start's velocities are
        // not the leapfrog's mid-step ones (a quarter of the stretch's
        // energy is in the first mid-step kinetic energy)
        s.step(dt);
        const double E1 = s.energy().balance();
        const int nSteps = 2000;
        for (int k = 2; k < nSteps; ++k) s.step(dt);
        const bodySums b2 = sums(s);
        const double shape = shapeChange(s, x0, y0);
        const double t = nSteps*dt;
        std::printf("  rigidFragmentVolume %g: %d rigid; after 1 step P = "
            "(%.15g %.15g) (start %.15g %.15g), L %.15g (start %.15g), w = "
            "L/I %.15g; dissipated %.12g J (stretch's %.12g J); after %d "
            "steps w %.15g, shape change %.3g m, centre (%.15g %.15g) "
            "(V t: %.15g %.15g), balance %.12g J (step 2: %.12g, kinetic "
            "%.6g J)\n", volume, s.nRigidFragments(), b1.px, b1.py, b0.px,
            b0.py, b1.L, b0.L, b1.L/b1.I, s.energy().dissipated,
            KEstretchPerp, nSteps, b2.L/b2.I, shape, b2.cx, b2.cy,
            xc + V[0]*t, yc + V[1]*t, s.energy().balance(), E1,
            s.energy().kinetic);
        if (volume > 0)
        {
            EXPECT_EQ(s.nRigidFragments(), 1);
            EXPECT_NEAR(b1.px, b0.px, 1e-12*std::abs(b0.px));
            EXPECT_NEAR(b1.py, b0.py, 1e-12*std::abs(b0.py));
            EXPECT_NEAR(b1.L, b0.L, 1e-12*std::abs(b0.L));
            EXPECT_NEAR(b1.L/b1.I, w, 1e-12*w);
            EXPECT_NEAR(b2.L/b2.I, w, 1e-10*w);
            EXPECT_NEAR(s.energy().dissipated, KEstretchPerp,
                1e-9*KEstretchPerp);
            EXPECT_LT(shape, 1e-12);
            EXPECT_NEAR(b2.cx, xc + V[0]*t, 1e-12);
            EXPECT_NEAR(b2.cy, yc + V[1]*t, 1e-12);
            EXPECT_LT(std::abs(s.energy().balance() - E1), 1e-9*s.energy().kinetic);
        }
        else
        {
            EXPECT_EQ(s.nRigidFragments(), 0);
            EXPECT_GT(shape, 1e-4);
        }
    }
}


TEST(rigidFragments, fallsUnderGravityWithoutTurning)
{
    fdem::solidSettings set = rigidSettings(1.5);
    set.gravity = {{0, -10, 0}};
    fdem::solid s(twoSquares(), set);
    for (int i = 0; i < s.nNodes(); ++i)
    {
        if (s.Y0()[i] > 1.5) s.vy()[i] = 5;
    }
    const double dt = s.stableTimeStep();
    const int nSteps = 1000;
    for (int k = 0; k < nSteps; ++k) s.step(dt);
    const bodySums b = sums(s);
    const double vy = b.py/b.M, expected = 5 - 10*nSteps*dt;
    std::printf("  after %d steps of %.4g s: centre velocity %.15g m/s "
        "(V0 + g t %.15g), w %.3g rad/s\n", nSteps, dt, vy, expected,
        b.L/b.I);
    EXPECT_NEAR(vy, expected, 1e-10*std::abs(expected));
    EXPECT_LT(std::abs(b.L/b.I), 1e-9);
}


TEST(rigidFragments, preStressedFragmentKeepsItsEnergy)
{
    // Both squares pre-stressed (1 MPa tension in x, the lower one's bottom
    // fixed): the upper, rigid, keeps its frozen strain and its energy;
    // the balance (the lower one vibrating) stays within 1e-4 of the
    // kinetic energy over 2000 steps (the deformable run's drift printed
    // beside it), and the upper square moves at its start velocity (no
    // work on it)
    double drift[2] = {0, 0};
    for (const double volume : {1.5, 0.0})
    {
        fdem::solidSettings set = rigidSettings(volume);
        set.materials["solid"].initialStress = {{1e6, 0, 0, 0, 0, 0}};
        fdem::solid s(twoSquares(), set);
        for (int i = 0; i < s.nNodes(); ++i)
        {
            if (s.Y0()[i] > 1.5) s.vx()[i] = 1;
        }
        const double dt = s.stableTimeStep();
        s.step(dt);
        s.step(dt);
        const double E2 = s.energy().balance();
        for (int k = 2; k < 2000; ++k) s.step(dt);
        const bodySums b = sums(s);
        drift[volume > 0 ? 0 : 1] = s.energy().balance() - E2;
        std::printf("  pre-stressed, rigidFragmentVolume %g: balance %.6g J "
            "after 2 steps, %.6g J after 2000 (kinetic %.6g J, dissipated "
            "%.3g J); upper square's velocity (%.15g %.3g) m/s\n", volume, E2,
            s.energy().balance(), s.energy().kinetic, s.energy().dissipated,
            b.px/b.M, b.py/b.M);
        if (volume > 0)
        {
            EXPECT_EQ(s.nRigidFragments(), 1);
            EXPECT_LT(std::abs(drift[0]), 1e-4*s.energy().kinetic);
            EXPECT_NEAR(b.px/b.M, 1, 1e-10);
            EXPECT_NEAR(b.py/b.M, 0, 1e-10);
        }
    }
    std::printf("  balance drift: rigid %.3g J, all deformable %.3g J\n",
        drift[0], drift[1]);
}


TEST(rigidFragments, negativeVolumeRefused)
{
    bool thrown = false;
    try
    {
        fdem::solid s(twoSquares(), rigidSettings(-1));
    }
    catch (const fdem::error& e)
    {
        thrown = std::string(e.what()).find("rigidFragmentVolume") != std::string::npos;
        std::printf("  refused: %s\n", e.what());
    }
    EXPECT_TRUE(thrown);
}
