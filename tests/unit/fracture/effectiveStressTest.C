/*---------------------------------------------------------------------------*\
  fdemFoam: unit tests of the FDEM fracture models

Description
    The cohesive joint under pore pressure (Terzaghi's effective stress):
    one pair of a Gildehaus joint (report Table 1), k_n = k_t = 10 E,
    h = 1 mm, driven by prescribed openings and slips at fixed alpha p.

      - elastic: the transmitted traction and the stored energy do not
        depend on alpha p, to round-off;
      - tensile peak: damage starts where the total normal traction is
        f_t - alpha p and the largest transmitted one is max(f_t - alpha
        p, 0) (alpha p = 2, 0, -1 MPa: compressive pore pressure starts
        the crack earlier, suction later), within 1e-3 f_t (the opening
        steps: 3.5e-4 f_t); with alpha p = 10 MPa damage starts while the
        total traction is still compressive (-6.5 MPa) and the joint
        carries no tension;
      - shear strength: at total normal traction -20 MPa and alpha p =
        8 MPa the slip cap is c + (20 - 8) MPa tan(phi), within 1e-3
        just past the peak slip, and 0.999 of it is elastic, undamaged;
      - energy: at fixed damage (unloading from a softened state) the
        transmitted normal traction is the derivative of the returned
        stored energy with respect to the opening, within 1e-6 of f_t
        (central differences): the joint's forces have a potential.

\*---------------------------------------------------------------------------*/

#include "fractureTestTools.H"

#include <gtest/gtest.h>

namespace
{

using namespace fdemTest;

const double h = 1e-3;
const double n[3] = {0, 1, 0};

fdem::cohesiveJoint law()
{
    fdem::modelCoeffs c = cohesiveGildehaus(10*gildehaus::E).coeffs;
    c.set("kn", 10*gildehaus::E);
    return fdem::cohesiveJoint(c);
}

//- Transmitted normal traction and stored energy at opening dn, slip s
//  (along x) and pore push aP; st carries the damage history
double normalTraction
(
    const fdem::cohesiveJoint& j,
    double dn,
    double s,
    double aP,
    fdem::cohesiveJoint::pairState& st,
    double* energy = nullptr,
    double* shear = nullptr
)
{
    const double delta[3] = {s, dn, 0};
    double t[3], diss;
    const double e = j.traction(delta, n, h, aP, st, t, diss);
    if (energy) *energy = e;
    if (shear) *shear = t[0];
    return t[1];
}

} // End anonymous namespace


TEST(effectiveStress, elasticUnchanged)
{
    const fdem::cohesiveJoint j = law();
    const double an = j.kn()/h;
    for (const double sigma : {-30e6, -5e6, 0.0, 1e6})
    {
        fdem::cohesiveJoint::pairState s0, s1;
        double e0, e1;
        const double t0 = normalTraction(j, sigma/an, 0, 0, s0, &e0);
        const double t1 = normalTraction(j, sigma/an, 0, 1.5e6, s1, &e1);
        std::printf("  total %.1f MPa: traction %.6e vs %.6e Pa (alpha p 0, "
            "1.5 MPa), energy %.6e vs %.6e J/m^2\n",
            sigma/1e6, t0, t1, e0, e1);
        EXPECT_NEAR(t1, t0, 1e-9*gildehaus::ft);
        EXPECT_NEAR(e1, e0, 1e-9*std::max(std::abs(e0), 1e-3));
        EXPECT_EQ(s1.D, 0);
    }
}


TEST(effectiveStress, tensilePeakShifted)
{
    const fdem::cohesiveJoint j = law();
    const double an = j.kn()/h;
    for (const double aP : {2e6, 0.0, -1e6, 10e6})
    {
        fdem::cohesiveJoint::pairState st;
        double peak = -1e300, atFirstDamage = 0;
        // From 20 MPa of total compression to well past the peak
        const double d0 = -20e6/an, d1 = j.criticalOpening(h);
        const int N = 1000000;
        for (int i = 0; i <= N; ++i)
        {
            const double dn = d0 + (d1 - d0)*i/N;
            const double D0 = st.D;
            const double t = normalTraction(j, dn, 0, aP, st);
            if (st.D < 1) peak = std::max(peak, t);     // broken: nothing
            if (D0 == 0 && st.D > 0) atFirstDamage = an*dn;
        }
        const double expected = std::max(gildehaus::ft - aP, 0.0);
        const double start = gildehaus::ft - aP;
        std::printf("  alpha p %.1f MPa: peak total traction %.6e Pa vs "
            "max(f_t - alpha p, 0) = %.6e (tol 1e-3 f_t); first damage at "
            "total %.4e Pa vs f_t - alpha p = %.4e\n",
            aP/1e6, peak, expected, atFirstDamage, start);
        EXPECT_NEAR(peak, expected, 1e-3*gildehaus::ft);
        EXPECT_NEAR(atFirstDamage, start, 1e-3*gildehaus::ft);
    }
}


TEST(effectiveStress, shearStrengthOnEffectiveNormal)
{
    const fdem::cohesiveJoint j = law();
    const double an = j.kn()/h;
    const double aP = 8e6, sigma = -20e6;
    double tau;
    // Slip just past the peak, opening at total -20 MPa: the cap
    const double fs = gildehaus::c + (-sigma - aP)*j.tanPhi();
    fdem::cohesiveJoint::pairState st2;
    const double slip = 1.0001*fs*h/j.kt();
    normalTraction(j, sigma/an, slip, aP, st2, nullptr, &tau);
    std::printf("  slip cap %.6e Pa vs c + (20 - 8) MPa tan(phi) = %.6e (damage %.2e)\n",
        tau, fs, st2.D);
    EXPECT_GT(st2.D, 0);
    EXPECT_NEAR(tau/fs, 1, 1e-3);
    // Just below the cap: elastic, no damage
    fdem::cohesiveJoint::pairState st3;
    normalTraction(j, sigma/an, 0.999*fs*h/j.kt(), aP, st3, nullptr, &tau);
    EXPECT_EQ(st3.D, 0);
    EXPECT_NEAR(tau, 0.999*fs, 1e-9*fs);
}


TEST(effectiveStress, tractionIsEnergyDerivative)
{
    const fdem::cohesiveJoint j = law();
    const double aP = 3e6;
    // Soften to D ~ 0.3, then unload: D fixed below that opening
    fdem::cohesiveJoint::pairState st;
    const double dp = j.peakOpening(h) - aP*h/j.kn();
    const double dSoft = dp + 0.3*(j.criticalOpening(h) - j.peakOpening(h));
    normalTraction(j, dSoft, 0, aP, st);
    const double D = st.D;
    double worst = 0;
    for (const double f : {-2.0, -0.5, 0.2, 0.5, 0.9})
    {
        const double dn = f*dSoft, eps = 1e-6*dSoft;
        fdem::cohesiveJoint::pairState a = st, b = st, c = st;
        double ea, eb;
        const double t = normalTraction(j, dn, 0, aP, c);
        normalTraction(j, dn + eps, 0, aP, a, &ea);
        normalTraction(j, dn - eps, 0, aP, b, &eb);
        const double dEdd = (ea - eb)/(2*eps);
        worst = std::max(worst, std::abs(dEdd - t));
        std::printf("  D %.3f, opening %.3f x: traction %.6e Pa, dE/d(delta) %.6e\n",
            D, f, t, dEdd);
        EXPECT_EQ(c.D, D);
    }
    EXPECT_LT(worst, 1e-6*gildehaus::ft);
}
