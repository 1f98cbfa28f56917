/*---------------------------------------------------------------------------*\
  fdemFoam: unit tests of the pore-water flow (src/fdem/flow)

Description
    A fragment that has left the rock (fdem::leftFragments) is no longer
    pushed by the rock's pore water. A 1 x 1 m drained square (4 x 4
    squares of 2 triangles, bottom fixed, 10 MPa of pore pressure held on
    its left side) with the joints on y = 0.5 broken: its upper half is a
    detached fragment of size 0.25 m (its largest element's edge). Two
    steps from rest (the first's flow solve sets the pressures):
      - the upper half in place (detached, not left): the Biot force of
        its elements on the left side moves its nodes (|v| > 0), as the
        crack water wedging a loosened piece out must;
      - the upper half lifted 0.3 m (more than its size: it has left):
        nLeftFragments() is 1 and its nodes stay at rest (v = 0 exactly:
        no water force, rigidly translated, no gravity), while the lower
        half's left-side nodes move as before (the water still acts on
        the rock; their velocities equal the in-place run's, 1e-12).

\*---------------------------------------------------------------------------*/

#include "flowTestTools.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace fdemTest;

TEST(leftFragments, aFragmentThatLeftIsNotPushedByTheRocksWater)
{
    const fdem::conformingMesh mesh = fdem::rectangleMesh(1, 1, 4, 4);
    double upperSpeed[2] = {0, 0}, lowerSpeed[2] = {0, 0};
    int nLeft[2] = {-1, -1};
    const double lifts[2] = {0.0, 0.3};
    for (int run = 0; run < 2; ++run)
    {
        fdem::solidSettings set;
        const fdem::materialSettings m = drainedRock(10e9, 0.25, 1e-12, 0.2, 36e9);
        set.materials["solid"] = m;
        set.joints.kn = 1000*m.E;
        set.flow.interval = 1;
        set.boundaryConditions.push_back({"bottom", fdem::bcType::fixed});
        fdem::boundaryConditionSettings left{"left", fdem::bcType::monitor};
        left.hasPorePressure = true;
        left.porePressure = 10e6;
        set.boundaryConditions.push_back(left);
        fdem::solid s(mesh, set);

        for (int j = 0; j < s.nJoints(); ++j)
        {
            const auto p = s.jointNodes(j);
            bool onLine = true;
            for (int q = 0; q < 2*s.dim(); ++q)
            {
                onLine = onLine && std::abs(s.Y0()[p[q]] - 0.5) < 1e-12;
            }
            if (onLine) s.setJointBroken(j);
        }
        for (int n = 0; n < s.nNodes(); ++n)
        {
            // The upper half's nodes: their element's centroid above 0.5
            const int e = n/3;
            double yc = 0;
            for (int k = 0; k < 3; ++k) yc += s.Y0()[3*e + k]/3;
            if (yc > 0.5) s.y()[n] += lifts[run];
        }
        // The first step's flow solve sets the pressures, the second's
        // forces act on them
        s.step(s.stableTimeStep());
        s.step(s.stableTimeStep());
        nLeft[run] = s.nLeftFragments();
        for (int n = 0; n < s.nNodes(); ++n)
        {
            const int e = n/3;
            double yc = 0;
            for (int k = 0; k < 3; ++k) yc += s.Y0()[3*e + k]/3;
            const double v = std::hypot(s.vx()[n], s.vy()[n]);
            double& worst = yc > 0.5 ? upperSpeed[run] : lowerSpeed[run];
            worst = std::max(worst, v);
        }
    }
    std::printf("  upper half in place: %d left, its largest node speed "
        "%.4g m/s after two steps; lifted 0.3 m: %d left, %.4g m/s; the "
        "lower half's %.10g and %.10g m/s\n", nLeft[0], upperSpeed[0],
        nLeft[1], upperSpeed[1], lowerSpeed[0], lowerSpeed[1]);
    EXPECT_EQ(nLeft[0], 0);
    EXPECT_GT(upperSpeed[0], 0);
    EXPECT_EQ(nLeft[1], 1);
    EXPECT_EQ(upperSpeed[1], 0);
    EXPECT_GT(lowerSpeed[1], 0);
    EXPECT_NEAR(lowerSpeed[1], lowerSpeed[0], 1e-12*lowerSpeed[0]);
}
