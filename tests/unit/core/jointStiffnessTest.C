/*---------------------------------------------------------------------------*\
  fdemFoam: unit tests of the FDEM core

Description
    Effect of the joint penalty on stiffness: a 2D plane-strain block
    (1 m x 1 m, 4 x 4 squares, 2 triangles each) in uniaxial tension
    (rollers on left and bottom, traction sigma = 1e-4 E on the right),
    relaxed to the static state. Effective modulus E_eff = sigma/eps_xx
    against the plane-strain modulus E' = E/(1 - nu^2), for kn/E = 1, 10,
    100, 1000.

    Series-spring estimate (uniform stress; joint opening delta = t h/kn,
    h = h_A + h_B): vertical joints h = 2a add 2/kn of strain per unit
    stress, the diagonals (h = sqrt(2) a, half normal half shear traction,
    kt = kn) add 1/kn: 1/E_eff = 1/E' + 3/kn, independent of the element
    size a. The uniform stress is statically admissible, so (complementary
    energy) the estimate bounds E_eff from below. Asserted: E_eff/E'
    increases with kn/E, is within 0.5 % of 1 at kn/E = 1000, and
    1 <= E_eff/estimate <= 1.15 for every kn/E (1.05 for kn/E >= 10).

\*---------------------------------------------------------------------------*/

#include "coreTestTools.H"

#include <gtest/gtest.h>

TEST(jointStiffness, effectiveModulusVsPenalty)
{
    const double E = 1e9, nu = 0.25, rho = 1000, sigma = 1e-4*E;
    const double Ep = E/(1 - nu*nu);
    const double c = std::sqrt(E/rho);
    double last = 0;
    std::printf("  joint penalty effect (plane strain, uniaxial stress)\n"
                "  %8s %12s %14s %10s\n", "kn/E", "E_eff/E'", "series 1/(1+3E'/kn)", "ratio");
    for (double r : {1.0, 10.0, 100.0, 1000.0})
    {
        fdem::solidSettings set = fdemTest::settings(E, nu, rho, r*E, 0, 3.0*c);
        set.boundaryConditions.push_back({"left", fdem::bcType::fixed, {true, false, false}});
        set.boundaryConditions.push_back({"bottom", fdem::bcType::fixed, {false, true, false}});
        set.boundaryConditions.push_back({"right", fdem::bcType::traction, {true, true, true}, {sigma, 0, 0}});
        fdem::solid s(fdem::rectangleMesh(1, 1, 4, 4), set);
        auto ux = [&]() { return s.loads()[2].meanDisplacement[0]; };
        const int window = int(0.5/(c*s.stableTimeStep())) + 1;
        fdemTest::relax(s, ux, 1e-6, 400000, window);
        const double Eeff = sigma/ux();
        const double series = 1/(1 + 3*Ep/(r*E));
        std::printf("  %8g %12.4f %14.4f %10.4f\n", r, Eeff/Ep, series, Eeff/Ep/series);
        EXPECT_GT(Eeff, last);
        EXPECT_GT(Eeff/Ep/series, 1 - 1e-3);
        EXPECT_LT(Eeff/Ep/series, r < 10 ? 1.15 : 1.05);
        if (r == 1000.0) { EXPECT_NEAR(Eeff/Ep, 1, 0.005); }
        last = Eeff;
    }
}
