/*---------------------------------------------------------------------------*\
  fdemFoam: unit tests of the pore-water flow (src/fdem/flow)

Description
    Steady matrix flow through a porous column of length L (biotDrained
    elements, fdem::poreFlow on its own, the solid at rest) between two
    drained ends at p1 and p2:
      - Darcy: q = (k/mu)(p1 - p2)/L per unit area, exact for linear
        elements (tolerance 1e-9), the pressure linear;
      - Forchheimer: beta rho q^2 + (mu/k) q = (p1 - p2)/L, the mobility
        taken from the last solve's gradient: within 1e-6 after 30 solves
        (Picard), at beta rho k q/mu = 9.5 (far from Darcy: a tenth
        of its flux).

\*---------------------------------------------------------------------------*/

#include "flowTestTools.H"

#include <gtest/gtest.h>

using namespace fdemTest;

namespace
{

//- Flux per unit area through the column after nSolves long steps
double steadyFlux(const double k, const double beta, const int nSolves, double* linear = nullptr)
{
    const double L = 0.01, b = 0.002, p1 = 50e6, p2 = 0;
    const fdem::conformingMesh mesh = fdem::rectangleMesh(b, L, 2, 20);
    const fdem::discretisation d(mesh);
    fdem::flowSettings flow;
    fdem::materialSettings m;
    m.E = 20e9; m.nu = 0.25; m.rho = 2000;
    m.poroModel = "biotDrained";
    m.poroCoeffs = fdem::modelCoeffs("biotDrainedCoeffs");
    m.poroCoeffs.set("permeability", k);
    m.poroCoeffs.set("porosity", 0.2);
    m.poroCoeffs.set("Ks", 37e9);
    m.poroCoeffs.set("forchheimer", beta);
    std::vector<fdem::materialConstants> materials
        {fdem::materialConstants::from(m, flow.fluid, "solid")};
    const std::vector<int> elementMaterial(d.nElements_, 0);
    std::vector<int> fixed;
    std::vector<double> values;
    for (int i = 0; i < mesh.nPoints(); ++i)
    {
        if (mesh.y[i] < 1e-12) { fixed.push_back(i); values.push_back(p2); }
        if (mesh.y[i] > L - 1e-12) { fixed.push_back(i); values.push_back(p1); }
    }
    fdem::poreFlow f(d, flow, elementMaterial, materials, fixed, values);
    const std::vector<double> damage(d.nJoints_, 0.0);
    for (int s = 0; s < nSolves; ++s)
    {
        f.update(d.X0_);
        f.solve(d.X0_, 1e6, damage);
    }
    double q = 0;
    for (int i = 0; i < mesh.nPoints(); ++i)
    {
        if (mesh.y[i] > L - 1e-12) q += f.wettedFlux(i);
    }
    if (linear)
    {
        *linear = 0;
        for (int i = 0; i < mesh.nPoints(); ++i)
        {
            const double pe = p2 + (p1 - p2)*mesh.y[i]/L;
            *linear = std::max(*linear, std::abs(f.pointPressure(i) - pe)/p1);
        }
    }
    return q/b;
}

} // End anonymous namespace


TEST(darcy, steadyDarcyAndForchheimer)
{
    const double k = 1e-12, mu = 1e-3, rho = 1000, G = 50e6/0.01;
    double linear;
    const double qD = steadyFlux(k, 0, 1, &linear);
    const double qDe = k/mu*G;
    const double beta = 2e7;
    const double qF = steadyFlux(k, beta, 30);
    const double r = mu/k;
    const double qFe = 2*G/(r + std::sqrt(r*r + 4*beta*rho*G));
    std::printf("  Darcy: q %.9e m/s against k/mu dp/L = %.9e (rel. %.2e, tol 1e-9), "
        "linear profile worst %.2e; Forchheimer (beta %.1e 1/m): q %.9e against %.9e "
        "(rel. %.2e, tol 1e-6; beta rho k q/mu = %.1f, Darcy's q %.1f x)\n",
        qD, qDe, qD/qDe - 1, linear, beta, qF, qFe, qF/qFe - 1,
        beta*rho*k*qFe/mu, qDe/qFe);
    EXPECT_NEAR(qD/qDe, 1, 1e-9);
    EXPECT_LT(linear, 1e-9);
    EXPECT_NEAR(qF/qFe, 1, 1e-6);
}
