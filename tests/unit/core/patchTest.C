/*---------------------------------------------------------------------------*\
  fdemFoam: unit tests of the FDEM core

Description
    Patch test, 2D and 3D, joints present (kn = 10 E):
      1. exact: a uniform deformation x = F X (finite, non-symmetric F)
         imposed on all nodes is an equilibrium of every interior mesh
         point: the element forces of all owned nodes at a point cancel to
         1e-10 of the element nodal force, the joints carry nothing (their
         pairs stay coincident), and every element has the analytic St
         Venant-Kirchhoff Cauchy stress to 1e-10.
      2. relaxed: with x = F X fixed on the boundary nodes and the interior
         started off the field, the interior relaxes (mass damping) to the
         penalty solution, whose distance from F X is the joint opening
         sigma h/kn: it is first order in 1/kn (the deviation ratio
         between kn = 100 E and 1000 E is 10 within 15 %).

\*---------------------------------------------------------------------------*/

#include "coreTestTools.H"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <map>

namespace
{

const double E = 1e9, nu = 0.3, rho = 1000;

Eigen::Matrix3d deformation(int d)
{
    Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
    F(0, 0) += 1e-3; F(0, 1) += 4e-4; F(1, 0) -= 2e-4; F(1, 1) -= 5e-4;
    if (d == 3) { F(2, 2) += 3e-4; F(0, 2) += 1e-4; F(2, 1) -= 2e-4; }
    return F;
}

void setField(fdem::solid& s, const Eigen::Matrix3d& F, double perturb)
{
    std::vector<char> onBoundary(s.nNodes(), 0);
    for (const auto& f : s.boundaryFacetNodes())
    {
        for (int q = 0; q < s.dim(); ++q) onBoundary[f[q]] = 1;
    }
    for (int n = 0; n < s.nNodes(); ++n)
    {
        Eigen::Vector3d x = F*Eigen::Vector3d(s.X0()[n], s.Y0()[n], s.Z0()[n]);
        if (!onBoundary[n])
        {
            x += perturb*Eigen::Vector3d(std::sin(n), std::cos(3*n), s.dim() == 3 ? std::sin(7*n) : 0);
        }
        s.x()[n] = x(0); s.y()[n] = x(1); s.z()[n] = x(2);
    }
}

void exactPatch(const fdem::conformingMesh& mesh)
{
    const int d = mesh.dim;
    fdem::solid s(mesh, fdemTest::settings(E, nu, rho, 10*E));
    const Eigen::Matrix3d F = deformation(d);
    setField(s, F, 0);

    // One step from rest: m v/dt = f_n
    const double dt = s.stableTimeStep();
    s.step(dt);
    std::map<std::array<double, 3>, Eigen::Vector3d> pointForce;
    double fScale = 0;
    for (int n = 0; n < s.nNodes(); ++n)
    {
        const Eigen::Vector3d f = s.mass()[n]/dt*Eigen::Vector3d(s.vx()[n], s.vy()[n], s.vz()[n]);
        fScale = std::max(fScale, f.norm());
        auto it = pointForce.insert
        (
            {{{s.X0()[n], s.Y0()[n], s.Z0()[n]}}, Eigen::Vector3d::Zero()}
        ).first;
        it->second += f;
    }
    double residual = 0;
    int nInterior = 0;
    for (const auto& pf : pointForce)
    {
        bool interior = true;
        for (int c = 0; c < d; ++c)
        {
            interior = interior && pf.first[c] > 1e-9 && pf.first[c] < 1 - 1e-9;
        }
        if (interior)
        {
            residual = std::max(residual, pf.second.norm());
            ++nInterior;
        }
    }

    const Eigen::Matrix3d Eg = 0.5*(F.transpose()*F - Eigen::Matrix3d::Identity());
    const double lambda = E*nu/((1 + nu)*(1 - 2*nu)), G = E/(2*(1 + nu));
    const Eigen::Matrix3d S = lambda*Eg.trace()*Eigen::Matrix3d::Identity() + 2*G*Eg;
    const Eigen::Matrix3d sig = F*S*F.transpose()/F.determinant();
    const double ref[6] = {sig(0,0), sig(1,1), sig(2,2), sig(0,1), sig(1,2), sig(0,2)};
    fdem::stressField sf;
    // Stress on the imposed field (before the step moved it)
    setField(s, F, 0);
    s.elementStress(sf);
    double maxErr = 0;
    for (int el = 0; el < s.nElements(); ++el)
    {
        for (int c = 0; c < 6; ++c)
        {
            maxErr = std::max(maxErr, std::abs(sf.sigma[c][el] - ref[c])/sig.norm());
        }
    }
    std::printf("  patch %dD exact: %d elements, %d joints, %d interior points: "
        "residual/f = %.2e, joint energy %.1e J, stress error %.2e\n",
        d, s.nElements(), s.nJoints(), nInterior, residual/fScale,
        s.energy().elasticJoints, maxErr);
    EXPECT_GT(nInterior, 0);
    EXPECT_LT(residual, 1e-10*fScale);
    EXPECT_LT(maxErr, 1e-10);
    EXPECT_EQ(s.energy().elasticJoints, 0.0);
}

double relaxedDeviation(const fdem::conformingMesh& mesh, const std::vector<std::string>& groups, double knOverE)
{
    const int d = mesh.dim;
    fdem::solidSettings set = fdemTest::settings(E, nu, rho, knOverE*E, 0, 2000);
    for (const auto& g : groups) set.boundaryConditions.push_back({g, fdem::bcType::fixed});
    fdem::solid s(mesh, set);
    const Eigen::Matrix3d F = deformation(d);
    setField(s, F, 1e-4);
    auto deviation = [&]()
    {
        double e = 0, u = 0;
        for (int n = 0; n < s.nNodes(); ++n)
        {
            const Eigen::Vector3d X(s.X0()[n], s.Y0()[n], s.Z0()[n]);
            const Eigen::Vector3d x(s.x()[n], s.y()[n], s.z()[n]);
            e = std::max(e, (x - F*X).norm());
            u = std::max(u, (F*X - X).norm());
        }
        return e/u;
    };
    const long steps = fdemTest::relax(s, deviation, 1e-8, 100000, 500);
    std::printf("  patch %dD relaxed, kn/E = %g: |x - F X|/|u| = %.3e (%ld steps)\n",
        d, knOverE, deviation(), steps);
    return deviation();
}

} // End anonymous namespace


TEST(patch, uniformStrainExact2D)
{
    exactPatch(fdem::rectangleMesh(1, 1, 4, 4));
}

TEST(patch, uniformStrainExact3D)
{
    exactPatch(fdem::boxMesh(1, 1, 1, 3, 3, 3));
}

TEST(patch, relaxedPenaltyConvergence2D)
{
    const auto m = fdem::rectangleMesh(1, 1, 4, 4);
    const std::vector<std::string> g{"left", "right", "bottom", "top"};
    const double r = relaxedDeviation(m, g, 100)/relaxedDeviation(m, g, 1000);
    std::printf("  deviation ratio kn/E 100 : 1000 = %.2f (first order: 10)\n", r);
    EXPECT_NEAR(r, 10, 1.5);
}
