/*---------------------------------------------------------------------------*\
  fdemFoam: unit tests of the FDEM core

Description
    Patch test: a uniform deformation x = F X imposed on the boundary nodes
    (fixed there) is reproduced in the interior: the free nodes, started
    off the field by a perturbation, relax (mass damping) back onto it to
    1e-10 relative, and every element carries the analytic St
    Venant-Kirchhoff stress. Joints present (kn = 10 E).

\*---------------------------------------------------------------------------*/

#include "coreTestTools.H"

#include <gtest/gtest.h>

#include <Eigen/Dense>

namespace
{

void patchTest(const fdem::conformingMesh& mesh, const std::vector<std::string>& groups)
{
    const double E = 1e9, nu = 0.3, rho = 1000;
    const int d = mesh.dim;
    fdem::solidSettings set = fdemTest::settings(E, nu, rho, 10*E, 0, 0);
    set.materials["solid"].massDamping = 2*3.14*std::sqrt(E/rho)/1.0;
    for (const auto& g : groups)
    {
        set.boundaryConditions.push_back({g, fdem::bcType::fixed});
    }
    fdem::solid s(mesh, set);

    Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
    F(0, 0) += 1e-3; F(0, 1) += 4e-4; F(1, 0) -= 2e-4; F(1, 1) -= 5e-4;
    if (d == 3) { F(2, 2) += 3e-4; F(0, 2) += 1e-4; F(2, 1) -= 2e-4; }

    // Boundary nodes (fixed): on the field; others: perturbed
    std::vector<char> onBoundary(s.nNodes(), 0);
    for (const auto& f : s.boundaryFacetNodes())
    {
        for (int q = 0; q < d; ++q) onBoundary[f[q]] = 1;
    }
    auto field = [&](int n)
    {
        return Eigen::Vector3d(F*Eigen::Vector3d(s.X0()[n], s.Y0()[n], s.Z0()[n]));
    };
    for (int n = 0; n < s.nNodes(); ++n)
    {
        Eigen::Vector3d x = field(n);
        if (!onBoundary[n]) x += 1e-4*Eigen::Vector3d(std::sin(n), std::cos(3*n), d == 3 ? std::sin(7*n) : 0);
        s.x()[n] = x(0); s.y()[n] = x(1); s.z()[n] = x(2);
    }
    auto error = [&]()
    {
        double e = 0, u = 0;
        for (int n = 0; n < s.nNodes(); ++n)
        {
            const Eigen::Vector3d X(s.X0()[n], s.Y0()[n], s.Z0()[n]);
            const Eigen::Vector3d x(s.x()[n], s.y()[n], s.z()[n]);
            e = std::max(e, (x - field(n)).norm());
            u = std::max(u, (field(n) - X).norm());
        }
        return e/u;
    };
    const double e0 = error();
    long steps = 0;
    while (error() > 1e-11 && steps < 40000)
    {
        s.step(s.stableTimeStep());
        ++steps;
    }
    const double e = error();
    std::printf("  patch %dD: %d elements %d joints, error %.2e -> %.2e after %ld steps\n",
        d, s.nElements(), s.nJoints(), e0, e, steps);
    EXPECT_GT(e0, 1e-3);
    EXPECT_LT(e, 1e-10);

    // Analytic Cauchy stress of F (plane strain: F_zz = 1)
    const Eigen::Matrix3d Eg = 0.5*(F.transpose()*F - Eigen::Matrix3d::Identity());
    const double lambda = E*nu/((1 + nu)*(1 - 2*nu)), G = E/(2*(1 + nu));
    const Eigen::Matrix3d S = lambda*Eg.trace()*Eigen::Matrix3d::Identity() + 2*G*Eg;
    const Eigen::Matrix3d sig = F*S*F.transpose()/F.determinant();
    const double ref[6] = {sig(0,0), sig(1,1), sig(2,2), sig(0,1), sig(1,2), sig(0,2)};
    const double scale = sig.norm();
    fdem::stressField sf;
    s.elementStress(sf);
    double maxErr = 0;
    for (int el = 0; el < s.nElements(); ++el)
    {
        for (int c = 0; c < 6; ++c)
        {
            maxErr = std::max(maxErr, std::abs(sf.sigma[c][el] - ref[c])/scale);
        }
    }
    std::printf("  patch %dD: max stress error / |sigma| = %.2e\n", d, maxErr);
    EXPECT_LT(maxErr, 1e-6);   // displacement error 1e-10 x (h/L)^-1 x E
}

} // End anonymous namespace


TEST(patch, uniformStrain2D)
{
    patchTest(fdem::rectangleMesh(1, 1, 4, 4), {"left", "right", "bottom", "top"});
}

TEST(patch, uniformStrain3D)
{
    patchTest(fdem::boxMesh(1, 1, 1, 3, 3, 3), {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"});
}
