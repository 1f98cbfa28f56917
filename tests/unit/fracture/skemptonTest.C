/*---------------------------------------------------------------------------*\
  fdemFoam: unit tests of the FDEM pore-pressure model

Description
    Skempton's undrained response, 3D: a box of 3 x 3 x 3 hexahedra (162
    tetrahedra, elastic joints k_n = 100 E), Gildehaus sandstone (E, nu)
    with biotUndrained, B = 0.9, nu_u = nu/0.6 (default), p0 = 0.1 MPa,
    loaded by a pressure P = 10 MPa on all six faces (ramped), relaxed
    with mass damping. Checked per element (mean and worst):
      - dp = p - p0 = B P = -B d sigma_mean (Skempton), within 1 %;
      - the total mean stress equals -P within 1 % (equilibrium);
      - the undrained bulk modulus sigma_mean/ln J = K_u =
        2G(1 + nu_u)/(3(1 - 2nu_u)) = K + alpha^2 M, within 1 %.

\*---------------------------------------------------------------------------*/

#include "fractureTestTools.H"

#include <gtest/gtest.h>

#include <memory>

using namespace fdemTest;

namespace
{

//- The 3 x 3 x 3 box of Gildehaus (E, nu) with biotUndrained (B, p0 and,
//  if given, pMin), pressure P on all six faces (ramped), relaxed by mass
//  damping over 8 ramp times
std::unique_ptr<fdem::solid> relaxedBox
(
    double B,
    double p0,
    double P,
    const double* pMin = nullptr
)
{
    const double E = gildehaus::E, nu = gildehaus::nu, rho = gildehaus::rho;
    const double Lb = 0.01, cP = std::sqrt(E/rho);
    fdem::solidSettings set;
    fdem::materialSettings m = material(E, nu, rho, 0, 3*cP/Lb);
    m.poroModel = "biotUndrained";
    m.poroCoeffs.set("B", B);
    m.poroCoeffs.set("p0", p0);
    if (pMin) m.poroCoeffs.set("pMin", *pMin);
    set.materials["solid"] = m;
    set.joints.kn = 100*E;
    const double tRamp = 20*Lb/cP;
    for (const char* g : {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"})
    {
        set.boundaryConditions.push_back({g, fdem::bcType::pressure, {true, true, true}, {P, 0, 0}, tRamp});
    }
    auto s = std::make_unique<fdem::solid>(fdem::boxMesh(Lb, Lb, Lb, 3, 3, 3), set);
    const double dt = s->stableTimeStep();
    const long n = long(8*tRamp/dt);
    for (long i = 0; i < n; ++i) s->step(dt);
    return s;
}

//- ln J of element e (current over reference volume)
double elementLnJ(const fdem::solid& s, const int e)
{
    double V[2];
    for (int c = 0; c < 2; ++c)
    {
        double X[4][3];
        for (int k = 0; k < 4; ++k)
        {
            const int nd = s.elementNode(e, k);
            X[k][0] = c ? s.x()[nd] : s.X0()[nd];
            X[k][1] = c ? s.y()[nd] : s.Y0()[nd];
            X[k][2] = c ? s.z()[nd] : s.Z0()[nd];
        }
        double u[3], v[3], w[3];
        for (int d = 0; d < 3; ++d)
        {
            u[d] = X[1][d] - X[0][d]; v[d] = X[2][d] - X[0][d]; w[d] = X[3][d] - X[0][d];
        }
        V[c] = u[0]*(v[1]*w[2] - v[2]*w[1]) - u[1]*(v[0]*w[2] - v[2]*w[0])
             + u[2]*(v[0]*w[1] - v[1]*w[0]);
    }
    return std::log(V[1]/V[0]);
}

} // End anonymous namespace


TEST(skempton, undrainedHydrostatic3D)
{
    const double E = gildehaus::E, nu = gildehaus::nu;
    const double B = 0.9, p0 = 0.1e6, P = 10e6;
    const auto box = relaxedBox(B, p0, P);
    const fdem::solid& s = *box;
    ASSERT_TRUE(s.poroActive());

    fdem::stressField sf;
    s.elementStress(sf);
    std::vector<double> p;
    s.elementPorePressure(p);

    const double G = E/(2*(1 + nu)), nuU = nu/0.6;
    const double Ku = 2*G*(1 + nuU)/(3*(1 - 2*nuU));
    double worstSk = 0, worstSm = 0, worstK = 0, meanSk = 0;
    for (int e = 0; e < s.nElements(); ++e)
    {
        const double sm = (sf.sigma[0][e] + sf.sigma[1][e] + sf.sigma[2][e])/3;
        const double sk = (p[e] - p0)/(-B*sm);
        const double K = sm/elementLnJ(s, e);
        worstSk = std::max(worstSk, std::abs(sk - 1));
        worstSm = std::max(worstSm, std::abs(sm/(-P) - 1));
        worstK = std::max(worstK, std::abs(K/Ku - 1));
        meanSk += sk/s.nElements();
    }
    std::printf("  Skempton 3D: dp/(-B dsigma_m) mean %.6f, worst |dev| %.2e (tol 1 %%); "
        "sigma_m/(-P) worst |dev| %.2e; K_eff/K_u worst |dev| %.2e (K_u = %.4e Pa); "
        "dp/(B P) element 0 = %.6f\n",
        meanSk, worstSk, worstSm, worstK, Ku, (p[0] - p0)/(B*P));
    EXPECT_LT(worstSk, 0.01);
    EXPECT_LT(worstSm, 0.01);
    EXPECT_LT(worstK, 0.01);
}


// The same box pulled (P = -10 MPa on all faces): undrained, p would fall
// by B P = 9 MPa, but the pore water cavitates at pMin = -0.1 MPa. Checked
// per element: p = pMin (to 1e-9 of B P), and past the cavitation strain
// the box responds drained: (sigma_m - alpha (p0 - pMin))/ln J = K =
// E/(3(1 - 2nu)) within 1 % (undrained it would be K_u, 1.6 K here).
TEST(skempton, cavitationBoundsSuction3D)
{
    const double E = gildehaus::E, nu = gildehaus::nu;
    const double B = 0.9, p0 = 0.1e6, pMin = -0.1e6, P = -10e6;
    const auto box = relaxedBox(B, p0, P, &pMin);
    const fdem::solid& s = *box;

    fdem::stressField sf;
    s.elementStress(sf);
    std::vector<double> p;
    s.elementPorePressure(p);
    const double nuU = nu/0.6;
    const double alpha = 3*(nuU - nu)/(B*(1 - 2*nu)*(1 + nuU));
    const double K = E/(3*(1 - 2*nu));
    double worstP = 0, worstK = 0;
    for (int e = 0; e < s.nElements(); ++e)
    {
        const double sm = (sf.sigma[0][e] + sf.sigma[1][e] + sf.sigma[2][e])/3;
        worstP = std::max(worstP, std::abs(p[e] - pMin));
        worstK = std::max
        (
            worstK, std::abs((sm - alpha*(p0 - pMin))/elementLnJ(s, e)/K - 1)
        );
    }
    std::printf("  cavitation: worst |p - pMin| %.3e Pa (tol %.1e); drained K "
        "worst |dev| %.2e (tol 1 %%; K = %.4e Pa)\n",
        worstP, 1e-9*B*std::abs(P), worstK, K);
    EXPECT_LT(worstP, 1e-9*B*std::abs(P));
    EXPECT_LT(worstK, 0.01);
}
