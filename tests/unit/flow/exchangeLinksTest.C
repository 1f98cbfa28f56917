/*---------------------------------------------------------------------------*\
  fdemFoam: unit tests of the pore-water flow (src/fdem/flow)

Description
    The rock's answer to its wetted points over a fluid step,
    fdem::poreFlow::linkResponse, which the fluid coupling's implicit
    water exchange uses: a porous column (biotDrained, Gildehaus' 1e-12
    m^2, 0.2 mm elements), its top wetted, taken from one state by three
    identical flows over one step dt = 0.3 us (a fluid step of
    waterJet2D; the pore pressure diffuses ~1.6 mm in it, eight
    elements):
      - superposition: the water each top point takes with the top held
        is linkUptake, and with the top raised by dp is linkUptake + dp
        linkAdmittance, to round-off (tolerance 1e-9 of the uptake);
      - the neighbours answer: the own storage and conductance, the old
        link S_i + dt K_ii, overstates a rise's uptake (measured 16.5
        times here); the response with the free points answering is
        below it (need < 0.5 of it at this step).

\*---------------------------------------------------------------------------*/

#include "flowTestTools.H"

#include <gtest/gtest.h>

using namespace fdemTest;

namespace
{

struct column
{
    fdem::conformingMesh mesh;
    fdem::discretisation d;
    fdem::flowSettings flow;
    std::vector<fdem::materialConstants> materials;
    std::unique_ptr<fdem::poreFlow> f;
    std::vector<int> topNodes;
    std::vector<double> damage;

    column()
    :
        mesh(fdem::rectangleMesh(0.002, 0.01, 10, 50)),
        d(mesh)
    {
        const fdem::materialSettings m = drainedRock(19.5e9, 0.265, 1e-12, 0.22, 37e9);
        materials.push_back(fdem::materialConstants::from(m, flow.fluid, "solid"));
        const std::vector<int> elementMaterial(d.nElements_, 0);
        f.reset(new fdem::poreFlow(d, flow, elementMaterial, materials, {}, {}));
        for (int i = 0; i < mesh.nPoints(); ++i)
        {
            if (mesh.y[i] > 0.01 - 1e-12) topNodes.push_back(nodeOfPoint(d, i));
        }
        damage.assign(d.nJoints_, 0.0);
    }

    //- One solve of dt with the top at p
    void step(const double p, const double dt)
    {
        f->clearWetted();
        for (const int n : topNodes) f->addWetted(&n, 1, p);
        f->update(d.X0_);
        f->solve(d.X0_, dt, damage);
    }
};

} // End anonymous namespace


TEST(exchangeLinks, superpositionAndNeighbours)
{
    const double dt = 3e-7, p0 = 5e6, dp = 2e6;
    column held, raised, probe;
    // The same history for the three: the top at 5 MPa for 1 us in 10
    // solves
    for (column* c : {&held, &raised, &probe})
    {
        for (int s = 0; s < 10; ++s) c->step(p0, 1e-7);
        c->f->clearExchanged();
    }
    probe.f->linkResponse(dt);
    held.step(p0, dt);
    raised.step(p0 + dp, dt);

    double worst = 0, uptake = 0, link = 0, own = 0;
    for (const int n : held.topNodes)
    {
        const int i = held.d.nodePoint_[n];
        const double U = probe.f->linkUptake(i);
        const double A = probe.f->linkAdmittance(i);
        uptake += std::abs(raised.f->exchanged()[i]);
        worst = std::max(worst, std::abs(held.f->exchanged()[i] - U));
        worst = std::max(worst, std::abs(raised.f->exchanged()[i] - (U + dp*A)));
        link += A;
        own += probe.f->admittance(i, dt);
    }
    std::printf("  linkResponse: the top's uptake held and raised by %.0f MPa "
        "against one solve, worst %.2e of the uptake %.3e m^2 (tol 1e-9); "
        "a rise's uptake %.3e m^2/Pa, the own conductance's %.3e (%.2f x)\n",
        dp/1e6, worst/uptake, uptake, link, own, own/link);
    EXPECT_LT(worst, 1e-9*uptake);
    EXPECT_GT(link, 0);
    EXPECT_LT(link, 0.5*own);
}
