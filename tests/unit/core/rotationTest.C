/*---------------------------------------------------------------------------*\
  fdemFoam: unit tests of the FDEM core

Description
    Rigid rotation by 90 degrees applied to all nodes gives no stress
    (below 1e-8 E) and no joint energy: the strain measure (Green-Lagrange)
    and the joint openings are rotation invariant. 2D (about z) and 3D
    (about the axis (1,1,1)).

\*---------------------------------------------------------------------------*/

#include "coreTestTools.H"

#include <gtest/gtest.h>

#include <Eigen/Dense>

namespace
{

void rotationTest(const fdem::conformingMesh& mesh, const Eigen::Matrix3d& R)
{
    const double E = 1e10;
    fdem::solid s(mesh, fdemTest::settings(E, 0.25, 2500, 100*E));
    for (int n = 0; n < s.nNodes(); ++n)
    {
        const Eigen::Vector3d x = R*Eigen::Vector3d(s.X0()[n], s.Y0()[n], s.Z0()[n]);
        s.x()[n] = x(0); s.y()[n] = x(1); s.z()[n] = x(2);
    }
    fdem::stressField sf;
    s.elementStress(sf);
    double m = 0;
    for (int e = 0; e < s.nElements(); ++e)
    {
        for (int c = 0; c < 6; ++c) m = std::max(m, std::abs(sf.sigma[c][e]));
    }
    s.step(s.stableTimeStep());
    double V = 0;
    for (double v : s.elementVolume()) V += v;
    std::printf("  rotation %dD: max |sigma|/E = %.2e, elastic energy/(E V) = %.2e\n",
        mesh.dim, m/E, s.energy().elastic()/(E*V));
    EXPECT_LT(m, 1e-8*E);
    EXPECT_LT(s.energy().elastic(), 1e-20*E*V);
}

} // End anonymous namespace


TEST(rotation, rigid90degrees2D)
{
    Eigen::Matrix3d R;
    R << 0, -1, 0, 1, 0, 0, 0, 0, 1;
    rotationTest(fdem::rectangleMesh(2, 1, 6, 3), R);
}

TEST(rotation, rigid90degrees3D)
{
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(0.5*3.14159265358979323846, Eigen::Vector3d(1, 1, 1).normalized())
       .toRotationMatrix();
    rotationTest(fdem::boxMesh(2, 1, 1, 4, 2, 2), R);
}
