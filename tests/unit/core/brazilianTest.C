/*---------------------------------------------------------------------------*\
  fdemFoam: unit tests of the FDEM core

Description
    Elastic Brazilian disc (2D, D = 2 m, t = 1 m): uniform pressure on two
    diametral rim patches of half-angle alpha = 7.5 deg at +y and -y,
    resultant P = p 2R sin(alpha) each. Static state by dynamic
    relaxation. The stress at the centre (mean over elements within 0.1 R)
    is compared with sigma_xx = 2P/(pi D t) (tensile, perpendicular to the
    load), tolerance 5 %; Hondros' distributed-load value
    2P/(pi D t) (1 - 4 alpha^2/3 + ...) is printed beside it.
    sigma_yy = -6P/(pi D t) is checked to 5 % too. Mesh: 16 rings
    (1536 triangles), joints kn = 100 E.

\*---------------------------------------------------------------------------*/

#include "coreTestTools.H"

#include <gtest/gtest.h>

TEST(brazilian, centreStressElasticDisc)
{
    const double pi = 3.14159265358979323846;
    const double E = 1e9, nu = 0.25, rho = 1000, R = 1, alpha = 7.5*pi/180;
    const double c = std::sqrt(E/rho);
    fdem::solidSettings set = fdemTest::settings(E, nu, rho, 100*E, 0, 2.0*c/R);
    const double p = 1e-4*E;
    set.boundaryConditions.push_back({"top", fdem::bcType::pressure, {true, true, true}, {p, 0, 0}});
    set.boundaryConditions.push_back({"bottom", fdem::bcType::pressure, {true, true, true}, {p, 0, 0}});
    fdem::solid s(fdem::discMesh(R, 16, alpha + 1e-6), set);

    fdem::stressField sf;
    auto centre = [&](int comp)
    {
        s.elementStress(sf);
        double sum = 0, V = 0;
        for (int e = 0; e < s.nElements(); ++e)
        {
            double cx = 0, cy = 0;
            for (int k = 0; k < 3; ++k)
            {
                cx += s.X0()[s.elementNode(e, k)]/3;
                cy += s.Y0()[s.elementNode(e, k)]/3;
            }
            if (cx*cx + cy*cy < 0.01*R*R)
            {
                sum += sf.sigma[comp][e]*s.elementVolume()[e];
                V += s.elementVolume()[e];
            }
        }
        return sum/V;
    };
    const int window = int(0.5*R/(c*s.stableTimeStep())) + 1;
    const long steps = fdemTest::relax(s, [&]() { return centre(0); }, 1e-5, 100000, window);

    const double P = p*2*R*std::sin(alpha);
    const double ref = 2*P/(pi*2*R);
    const double sxx = centre(0), syy = centre(1);
    std::printf("  Brazilian: sigma_xx(centre) = %.5e Pa, 2P/(pi D t) = %.5e Pa, ratio %.4f "
        "(Hondros %.4f); sigma_yy ratio to -6P/(pi D t) %.4f; %ld steps\n",
        sxx, ref, sxx/ref, 1 - 4*alpha*alpha/3, syy/(-3*ref), steps);
    EXPECT_NEAR(sxx/ref, 1, 0.05);
    EXPECT_NEAR(syy/(-3*ref), 1, 0.05);
}
