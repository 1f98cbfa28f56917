/*---------------------------------------------------------------------------*\
  fdemFoam: unit tests of the FDEM fracture models

Description
    One cohesive joint between two triangles (2D, L = 2 mm, h = 2 mm),
    Gildehaus sandstone (report Table 1), k_n = k_t = 10 E. Triangle A is
    fixed, triangle B moves rigidly at a constant velocity (displacement
    control, so the joint opening/slip is prescribed exactly); the speed is
    chosen so that the critical opening (slip) is reached in 20000 steps.
    Measured: the peak reaction per joint length (= peak traction), the
    fracture dissipation energy().fracture per crack area, the energy
    balance, and the failure mode of the crack.

      - mode I (opening), Munjiza's and the linear softening curve:
        dissipation G_I within 3 %, peak f_t within 1 %, mode 1;
      - mode II (slip) at zero normal stress: G_II within 3 %, peak c
        within 1 %, mode 2;
      - mode II at a compressive normal stress sigma_c = 10 MPa (B first
        pressed into A by sigma_c h/k_n): peak c + sigma_c tan(phi) within
        1 %, dissipation G_II (plus the compressive joint energy
        sigma_c^2 h/(2 k_n) released at breaking) within 3 %, mode 2;
      - mixed (opening and slip at 45 degrees): mode 3.

\*---------------------------------------------------------------------------*/

#include "fractureTestTools.H"

#include <gtest/gtest.h>

namespace
{

using namespace fdemTest;

const double L = 2e-3, a = 1e-3, h = 2*a;

struct jointRun
{
    double peak = 0;        // peak |reaction component| / L [Pa]
    double fracture = 0;    // energy().fracture / L [J/m^2]
    double drift = 0;       // energy balance drift / (fracture L)
    int nCracks = 0;
    int mode = -1;
    long steps = 0;
};

jointRun pull
(
    const fdem::jointSettings& js,
    const double dir[2],
    const double sigmaC,
    const double dCrit,
    const int peakComponent
)
{
    fdem::solidSettings set;
    set.materials["solid"] = material(gildehaus::E, gildehaus::nu, gildehaus::rho);
    set.joints = js;
    set.boundaryConditions.push_back({"lower", fdem::bcType::fixed});
    set.boundaryConditions.push_back({"upper", fdem::bcType::velocity});
    fdem::solid probe(twoTriangles(L, a), set);
    const double dt = probe.stableTimeStep();
    const int N = 20000;
    const double v = dCrit/(N*dt);
    set.boundaryConditions[1].value = {v*dir[0], v*dir[1], 0};
    fdem::solid s(twoTriangles(L, a), set);

    // Pre-compression: B (element 1) pressed into A by sigma_c h/k_n
    const double d0 = sigmaC*h/js.kn;
    for (int k = 0; k < 3; ++k) s.y()[s.elementNode(1, k)] -= d0;

    jointRun r;
    double b0 = 0;
    for (long i = 1; i <= 3*N && s.joints().cracks().empty(); ++i)
    {
        s.step(dt);
        if (i == 1) b0 = s.energy().balance();
        if (i > 10)
        {
            r.peak = std::max(r.peak, std::abs(s.loads()[1].force[peakComponent])/L);
        }
        r.steps = i;
    }
    r.fracture = s.energy().fracture/L;
    r.drift = (s.energy().balance() - b0)/s.energy().fracture;
    r.nCracks = int(s.joints().cracks().size());
    if (r.nCracks) r.mode = s.joints().cracks()[0].mode;
    return r;
}

} // End anonymous namespace


TEST(singleJoint, modeIEnergyPeakAndMode)
{
    const double kn = 10*gildehaus::E;
    for (const std::string curve : {"munjiza", "linear"})
    {
        const fdem::jointSettings js = cohesiveGildehaus(kn, curve);
        fdem::modelCoeffs c = js.coeffs;
        c.set("kn", kn);
        const fdem::cohesiveJoint law(c);
        const double dir[2] = {0, 1};
        const jointRun r = pull(js, dir, 0, law.criticalOpening(h), 1);
        std::printf("  mode I, %s (I_z = %.5f): dissipated %.4f J/m^2 vs G_I = %.4f "
            "(ratio %.5f, tol 3 %%); peak %.5e Pa vs f_t %.5e (ratio %.5f, tol 1 %%); "
            "balance drift %.2e; mode %d after %ld steps (delta_p %.3e, delta_c %.3e m)\n",
            curve.c_str(), law.Iz(), r.fracture, gildehaus::GI, r.fracture/gildehaus::GI,
            r.peak, gildehaus::ft, r.peak/gildehaus::ft, r.drift, r.mode, r.steps,
            law.peakOpening(h), law.criticalOpening(h));
        EXPECT_NEAR(r.fracture/gildehaus::GI, 1, 0.03);
        EXPECT_NEAR(r.peak/gildehaus::ft, 1, 0.01);
        EXPECT_LT(std::abs(r.drift), 0.01);
        EXPECT_EQ(r.nCracks, 1);
        EXPECT_EQ(r.mode, 1);
    }
}


TEST(singleJoint, modeIIEnergyPeakAndMode)
{
    const double kn = 10*gildehaus::E;
    const double tanPhi = std::tan(gildehaus::phi*pi/180);
    for (const double sigmaC : {0.0, 10e6})
    {
        const fdem::jointSettings js = cohesiveGildehaus(kn);
        fdem::modelCoeffs c = js.coeffs;
        c.set("kn", kn);
        const fdem::cohesiveJoint law(c);
        const double fs = gildehaus::c + sigmaC*tanPhi;
        const double dir[2] = {1, 0};
        const jointRun r = pull(js, dir, sigmaC, law.criticalSlip(h, fs), 0);
        const double Gref = gildehaus::GII + sigmaC*sigmaC*h/(2*kn);
        std::printf("  mode II, sigma_n = -%.1f MPa: dissipated %.4f J/m^2 vs G_II (+ compressive "
            "energy) = %.4f (ratio %.5f, tol 3 %%); peak %.5e Pa vs c + sigma tan(phi) = %.5e "
            "(ratio %.5f, tol 1 %%); balance drift %.2e; mode %d after %ld steps\n",
            sigmaC/1e6, r.fracture, Gref, r.fracture/Gref, r.peak, fs, r.peak/fs, r.drift,
            r.mode, r.steps);
        EXPECT_NEAR(r.fracture/Gref, 1, 0.03);
        EXPECT_NEAR(r.peak/fs, 1, 0.01);
        EXPECT_LT(std::abs(r.drift), 0.01);
        EXPECT_EQ(r.nCracks, 1);
        EXPECT_EQ(r.mode, 2);
    }
}


TEST(singleJoint, mixedModeAt45Degrees)
{
    const double kn = 10*gildehaus::E;
    const fdem::jointSettings js = cohesiveGildehaus(kn);
    fdem::modelCoeffs c = js.coeffs;
    c.set("kn", kn);
    const fdem::cohesiveJoint law(c);
    const double dir[2] = {std::sqrt(0.5), std::sqrt(0.5)};
    const jointRun r = pull(js, dir, 0, law.criticalOpening(h)*std::sqrt(2.0), 1);
    std::printf("  mixed 45 deg: mode %d after %ld steps, dissipated %.4f J/m^2 "
        "(G_I %.1f, G_II %.1f)\n", r.mode, r.steps, r.fracture, gildehaus::GI,
        gildehaus::GII);
    EXPECT_EQ(r.nCracks, 1);
    EXPECT_EQ(r.mode, 3);
}
