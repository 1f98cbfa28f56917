/*---------------------------------------------------------------------------*\
  fdemFoam: unit tests of the FDEM core

Description
    The element stress laws (material entry 'model'), 2D plane strain and
    3D, joints present (kn = 10 E):
      1. exact at finite strain: a uniform deformation x = F X with 45 %
         compression and shear imposed on all nodes gives every element
         the analytic Cauchy stress of the law to 1e-10 of G:
           stVenantKirchhoff  sigma = F (lambda tr(E) I + 2 G E) F^T / J
           neoHookean         sigma = (G (B - I) + lambda ln J I) / J,
                              B = F F^T (plane strain: B_zz = 1);
         and it is an equilibrium of every interior mesh point (the
         element forces at a point cancel to 1e-10 of an element's).
      2. the forces are the energy's gradient at large strain: a free
         block released from 40 % compression (neoHookean) keeps kinetic +
         elastic energy within 0.5 % at a quarter of the automatic step,
         and the drift is the step's, second order (dt/2 against dt/4:
         4 times, within 25 %; the automatic step is the reference
         state's, stiffer and smaller elements under compression take a
         smaller one).
      3. uniaxial plane-strain compression, stretch l from 1 to 0.2:
         St Venant-Kirchhoff's |sigma_xx| = l (lambda + 2G)(1 - l^2)/2
         peaks at l = 1/sqrt(3) and falls to 0 (the element gives way);
         neoHookean's, (G (l^2 - 1) + lambda ln l)/l, grows monotonically.
         Both to 1e-10 of G against those formulas.

\*---------------------------------------------------------------------------*/

#include "coreTestTools.H"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <map>

namespace
{

const double E = 1e9, nu = 0.3, rho = 1000;
const double lambda = E*nu/((1 + nu)*(1 - 2*nu)), G = E/(2*(1 + nu));

fdem::solidSettings lawSettings(const std::string& model)
{
    fdem::solidSettings set = fdemTest::settings(E, nu, rho, 10*E);
    set.materials["solid"].model = model;
    return set;
}

void impose(fdem::solid& s, const Eigen::Matrix3d& F)
{
    for (int n = 0; n < s.nNodes(); ++n)
    {
        const Eigen::Vector3d x =
            F*Eigen::Vector3d(s.X0()[n], s.Y0()[n], s.Z0()[n]);
        s.x()[n] = x(0); s.y()[n] = x(1); s.z()[n] = x(2);
    }
}

//- The analytic Cauchy stress xx yy zz xy yz xz of a law at F
std::array<double, 6> analytic(const std::string& model, const Eigen::Matrix3d& F)
{
    const double J = F.determinant();
    Eigen::Matrix3d sig;
    if (model == "neoHookean")
    {
        const Eigen::Matrix3d B = F*F.transpose();
        sig = (G*(B - Eigen::Matrix3d::Identity())
             + lambda*std::log(J)*Eigen::Matrix3d::Identity())/J;
    }
    else
    {
        const Eigen::Matrix3d Eg =
            0.5*(F.transpose()*F - Eigen::Matrix3d::Identity());
        const Eigen::Matrix3d S =
            lambda*Eg.trace()*Eigen::Matrix3d::Identity() + 2*G*Eg;
        sig = F*S*F.transpose()/J;
    }
    return {{sig(0, 0), sig(1, 1), sig(2, 2), sig(0, 1), sig(1, 2), sig(0, 2)}};
}

//- Largest element stress error / G, and largest interior force
//  residual / element force, at a uniform F
std::array<double, 2> uniform
(
    const fdem::conformingMesh& mesh,
    const std::string& model,
    const Eigen::Matrix3d& F
)
{
    fdem::solid s(mesh, lawSettings(model));
    impose(s, F);
    fdem::stressField sf;
    s.elementStress(sf);
    const std::array<double, 6> ref = analytic(model, F);
    double err = 0;
    for (int e = 0; e < s.nElements(); ++e)
    {
        for (int c = 0; c < 6; ++c)
        {
            err = std::max(err, std::abs(sf.sigma[c][e] - ref[c])/G);
        }
    }

    // One step from rest: m v/dt = f_n, summed per mesh point
    const double dt = s.stableTimeStep();
    s.step(dt);
    std::map<std::array<double, 3>, Eigen::Vector3d> pointForce;
    double fScale = 0;
    for (int n = 0; n < s.nNodes(); ++n)
    {
        const Eigen::Vector3d f =
            s.mass()[n]/dt*Eigen::Vector3d(s.vx()[n], s.vy()[n], s.vz()[n]);
        fScale = std::max(fScale, f.norm());
        auto it = pointForce.insert
        (
            {{{s.X0()[n], s.Y0()[n], s.Z0()[n]}}, Eigen::Vector3d::Zero()}
        ).first;
        it->second += f;
    }
    double residual = 0;
    for (const auto& pf : pointForce)
    {
        bool interior = true;
        for (int c = 0; c < mesh.dim; ++c)
        {
            interior = interior && pf.first[c] > 1e-9 && pf.first[c] < 1 - 1e-9;
        }
        if (interior) residual = std::max(residual, pf.second.norm());
    }
    return {{err, residual/fScale}};
}

Eigen::Matrix3d finiteF(const int dim)
{
    Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
    F(0, 0) = 0.55; F(0, 1) = 0.2; F(1, 0) = -0.1; F(1, 1) = 1.1;
    if (dim == 3) { F(2, 2) = 0.9; F(0, 2) = 0.1; F(2, 1) = -0.15; }
    return F;
}

} // End anonymous namespace


TEST(stressLaw, uniformFiniteStrainExact)
{
    for (const std::string model : {"stVenantKirchhoff", "neoHookean"})
    {
        const auto r2 = uniform(fdem::rectangleMesh(1, 1, 4, 4), model, finiteF(2));
        const auto r3 = uniform(fdem::boxMesh(1, 1, 1, 3, 3, 3), model, finiteF(3));
        std::printf("  %s at J = %.3f (2D), %.3f (3D): stress error %.2e, %.2e G; "
            "interior residual %.2e, %.2e of an element's force (tol 1e-10)\n",
            model.c_str(), finiteF(2).determinant(), finiteF(3).determinant(),
            r2[0], r3[0], r2[1], r3[1]);
        EXPECT_LT(r2[0], 1e-10);
        EXPECT_LT(r3[0], 1e-10);
        EXPECT_LT(r2[1], 1e-10);
        EXPECT_LT(r3[1], 1e-10);
    }
}


TEST(stressLaw, neoHookeanEnergyAtLargeStrain)
{
    // Released from 40 % compression: the step's error of central
    // differences, second order in dt, is what drifts (not a force that
    // is not the energy's gradient): halving dt quarters it
    auto drift = [](const double fraction, double& kMax)
    {
        fdem::solid s(fdem::rectangleMesh(1, 1, 6, 6), lawSettings("neoHookean"));
        Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
        F(0, 0) = 0.6;
        impose(s, F);
        const double dt = fraction*s.stableTimeStep();
        const int n = int(2500/fraction);
        s.step(dt);
        const double E0 = s.energy().balance();
        double dev = 0;
        kMax = 0;
        for (int i = 0; i < n; ++i)
        {
            s.step(dt);
            dev = std::max(dev, std::abs(s.energy().balance() - E0)/E0);
            kMax = std::max(kMax, s.energy().kinetic/E0);
        }
        return dev;
    };
    double k1, k2;
    const double d1 = drift(0.5, k1), d2 = drift(0.25, k2);
    std::printf("  neoHookean released from 40 %% compression, kinetic up to %.2f E0: "
        "max |K+U - E0|/E0 = %.2e at dt/2, %.2e at dt/4 (ratio %.2f, second order 4 "
        "within 25 %%; tol 5e-3 at dt/4)\n", k1, d1, d2, d1/d2);
    EXPECT_LT(d2, 5e-3);
    EXPECT_NEAR(d1/d2, 4, 1);
    EXPECT_GT(k2, 0.5);
}


TEST(stressLaw, uniaxialCompressionStVenantGivesWayNeoHookeanNot)
{
    fdem::solid sv(fdem::rectangleMesh(1, 1, 2, 2), lawSettings("stVenantKirchhoff"));
    fdem::solid nh(fdem::rectangleMesh(1, 1, 2, 2), lawSettings("neoHookean"));
    double err = 0, lPeak = 1, svPeak = 0, nhLast = 0;
    bool monotone = true;
    for (int i = 0; i <= 80; ++i)
    {
        const double l = 1 - 0.01*i;
        Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
        F(0, 0) = l;
        fdem::stressField a, b;
        impose(sv, F);
        sv.elementStress(a);
        impose(nh, F);
        nh.elementStress(b);
        const double sSv = -a.sigma[0][0], sNh = -b.sigma[0][0];
        err = std::max(err, std::abs(sSv - l*(lambda + 2*G)*(1 - l*l)/2)/G);
        err = std::max(err, std::abs(sNh + (G*(l*l - 1) + lambda*std::log(l))/l)/G);
        if (sSv > svPeak) { svPeak = sSv; lPeak = l; }
        if (i > 0 && !(sNh > nhLast)) monotone = false;
        nhLast = sNh;
    }
    std::printf("  uniaxial compression to l = 0.2: St Venant-Kirchhoff's |sigma_xx| peaks "
        "at l = %.2f (1/sqrt(3) = 0.577), %.3g Pa; neoHookean's monotone %d, %.3g Pa at 0.2; "
        "error %.2e G (tol 1e-10)\n", lPeak, svPeak, int(monotone), nhLast, err);
    EXPECT_LT(err, 1e-10);
    EXPECT_NEAR(lPeak, 1/std::sqrt(3.0), 0.006);
    EXPECT_TRUE(monotone);
}


// ************************************************************************* //
