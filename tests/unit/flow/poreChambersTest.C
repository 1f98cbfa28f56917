/*---------------------------------------------------------------------------*\
  fdemFoam: unit tests of the pore-water flow (src/fdem/flow)

Description
    fdem::poreChambers, the water of a mesh's enclosed pores, on a square
    plate of 4 x 4 cells with one a hole (a pore of area (L/4)^2) and a second hole cut by the outer surface (open):
      - the holes found: one chamber, its area (L/4)^2 to round-off, the
        notch in the outer surface no chamber;
      - its push is the gradient of the water's energy: with the nodes
        moved at random (1e-3 of the cell; each copy of a wall point on
        its own, as a joint's elasticity parts them), the nodal forces
        against the central differences of K_f (W - V)^2/(2W) over every
        node's coordinates, 1e-6 relative;
      - in the solid, a plate whose pore is squeezed (the pore's water at
        10 MPa at the start: its water 1 + 10 MPa/K_f times its volume)
        vibrates about the state it pushes to, its energy kept: the
        balance (kinetic + elastic - the water's work) within 1e-3 of the
        water's energy K_f (W - V)^2/(2W) over 2000 steps, the pore
        pressure bounded;
      - the water it gives the cracks at its wall leaves it: a wet crack
        from the pore takes water and the pore's water falls by as much
        (1e-12 of the pore's water), the flow's inflow; a restart state
        carries its water, what it gave and whether it is open, to the
        bit.

\*---------------------------------------------------------------------------*/

#include "flowTestTools.H"
#include "poreChambers.H"
#include "stateArchive.H"

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <sstream>

using namespace fdemTest;

namespace
{

//- [0, L]^2 in n x n squares with the squares of the hole (ix, iy) left
//  out; its facets all of its boundary edges, group "wall"
fdem::conformingMesh plateWithHoles
(
    const double L,
    const int n,
    const std::vector<std::array<int, 2>>& holes
)
{
    const fdem::conformingMesh full = fdem::rectangleMesh(L, L, n, n);
    fdem::conformingMesh m = full;
    m.cells.clear();
    m.cellGroup.clear();
    const double h = L/n;
    for (int c = 0; c < full.nCells(); ++c)
    {
        double xc = 0, yc = 0;
        for (int k = 0; k < 3; ++k)
        {
            xc += full.x[full.cells[c][k]]/3;
            yc += full.y[full.cells[c][k]]/3;
        }
        bool out = false;
        for (const auto& ho : holes)
        {
            out = out || (int(xc/h) == ho[0] && int(yc/h) == ho[1]);
        }
        if (out) continue;
        m.cells.push_back(full.cells[c]);
        m.cellGroup.push_back(full.cellGroup[c]);
    }
    std::map<std::pair<int, int>, int> edges;
    for (const auto& c : m.cells)
    {
        for (int k = 0; k < 3; ++k)
        {
            const int a = c[k], b = c[(k + 1)%3];
            ++edges[{std::min(a, b), std::max(a, b)}];
        }
    }
    m.facets.clear();
    m.facetGroup.clear();
    for (const auto& e : edges)
    {
        if (e.second != 1) continue;
        m.facets.push_back({{e.first.first, e.first.second, -1}});
        m.facetGroup.push_back(1);
    }
    m.groupNames.clear();
    m.groupNames[{1, 1}] = "wall";
    m.groupNames[{2, full.cellGroup[0]}] = "solid";
    return m;
}


//- Moves every node (each copy of a point on its own)
void moveNodes
(
    const fdem::discretisation& d,
    const std::vector<std::array<double, 2>>& u,
    std::array<std::vector<double>, 3>& x
)
{
    for (int n = 0; n < d.nNodes_; ++n)
    {
        for (int c = 0; c < 2; ++c) x[c][n] = d.X0_[c][n] + u[n][c];
    }
}

} // End anonymous namespace


TEST(poreChambers, holesFoundAndPushIsTheEnergysGradient)
{
    const double L = 4e-3;
    const int n = 4;
    // (1, 1) enclosed; (3, 3) a notch in the corner, cut by the surface
    const fdem::conformingMesh mesh = plateWithHoles(L, n, {{1, 1}, {3, 3}});
    const fdem::discretisation d(mesh);
    // (the water's energy without the cavitation bound)
    fdem::poreFluidSettings fluid;
    fluid.pMin = -HUGE_VAL;
    int nPoints = 0;
    for (const int p : d.nodePoint_) nPoints = std::max(nPoints, p + 1);
    fdem::poreChambers ch(d, fluid, std::vector<double>(nPoints, 0.0));

    ASSERT_EQ(ch.nChambers(), 1);
    EXPECT_NEAR(ch.chamberVolume(0), (L/n)*(L/n), 1e-12*L*L);

    std::mt19937 gen(7);
    std::uniform_real_distribution<double> r(-1e-3*L/n, 1e-3*L/n);
    std::vector<std::array<double, 2>> u(d.nNodes_);
    for (auto& ui : u) ui = {{r(gen), r(gen)}};
    std::array<std::vector<double>, 3> x = d.X0_;
    moveNodes(d, u, x);

    const double W = ch.water(0);
    const double K = fluid.bulkModulus;
    auto energy = [&](const std::vector<std::array<double, 2>>& uu)
    {
        std::array<std::vector<double>, 3> xx = d.X0_;
        moveNodes(d, uu, xx);
        ch.update(xx);
        const double V = ch.chamberVolume(0);
        return K*(W - V)*(W - V)/(2*W);
    };
    ch.update(x);
    std::array<std::vector<double>, 3> f;
    for (auto& c : f) c.assign(d.nNodes_, 0.0);
    ch.addForces(x, f);

    // The force on each node against -dE/du
    double worst = 0, largest = 0;
    const double eps = 1e-7*L/n;
    for (int i = 0; i < d.nNodes_; ++i)
    {
        for (int c = 0; c < 2; ++c)
        {
            std::vector<std::array<double, 2>> up = u, um = u;
            up[i][c] += eps;
            um[i][c] -= eps;
            const double dE = (energy(up) - energy(um))/(2*eps);
            worst = std::max(worst, std::abs(f[c][i] + dE));
            largest = std::max(largest, std::abs(dE));
        }
    }
    ASSERT_GT(largest, 0);
    EXPECT_LT(worst, 1e-6*largest)
        << "worst |F + dE/du| " << worst << " of " << largest;
}


TEST(poreChambers, squeezedPoreVibratesEnergyKept)
{
    const double L = 4e-3;
    const int n = 4;
    const fdem::conformingMesh mesh = plateWithHoles(L, n, {{1, 1}});
    fdem::solidSettings set;
    fdem::materialSettings m;
    m.E = 20e9; m.nu = 0.25; m.rho = 2000;
    set.materials["solid"] = m;
    set.joints.kn = 100*m.E;
    set.flow.crackFlowModel = "cubicLaw";
    set.flow.crackFlowCoeffs.set("residualAperture", 1e-5);
    set.flow.fluid.pMin = -1e12;
    fdem::solid s(mesh, set);
    fdem::poreChambers* ch = s.flowPtr()->chambers();
    ASSERT_TRUE(ch != nullptr);
    ASSERT_EQ(ch->nChambers(), 1);
    const double W = ch->water(0);
    const double K = set.flow.fluid.bulkModulus;

    // Squeezed by 0.1 %: the pore's water at ~2 K_f 1e-3
    for (int node = 0; node < s.nNodes(); ++node)
    {
        s.x()[node] = 0.5*L + 0.999*(s.x()[node] - 0.5*L);
        s.y()[node] = 0.5*L + 0.999*(s.y()[node] - 0.5*L);
    }
    auto waterEnergy = [&]()
    {
        const double V = ch->chamberVolume(0);
        return K*(W - V)*(W - V)/(2*W);
    };
    const double dt = s.stableTimeStep();
    s.step(dt);
    const double e0 = s.energy().balance() + s.energy().waterWork + waterEnergy();
    double worst = 0, pMax = 0;
    for (int k = 0; k < 2000; ++k)
    {
        s.step(dt);
        const double e = s.energy().balance() + s.energy().waterWork + waterEnergy();
        worst = std::max(worst, std::abs(e - e0));
        pMax = std::max(pMax, std::abs(ch->pressure(0)));
    }
    EXPECT_LT(worst, 1e-3*e0) << "drift " << worst << " of " << e0
        << " J, the water's energy at the end " << waterEnergy()
        << ", pressure up to " << pMax;
    EXPECT_LT(pMax, 1e8);
}


TEST(poreChambers, waterGivenToTheCracksLeavesThePore)
{
    const double L = 4e-3;
    const int n = 4;
    const fdem::conformingMesh mesh = plateWithHoles(L, n, {{1, 1}});
    const fdem::discretisation d(mesh);
    fdem::materialSettings m;
    m.E = 20e9; m.nu = 0.25; m.rho = 2000;
    fdem::flowSettings flow;
    flow.crackFlowModel = "cubicLaw";
    flow.crackFlowCoeffs.set("residualAperture", 1e-5);
    flow.interval = 1;
    const std::vector<fdem::materialConstants> materials
    {
        fdem::materialConstants::from(m, flow.fluid, "solid")
    };
    fdem::poreFlow f(d, flow, std::vector<int>(d.nElements_, 0), materials, {}, {});
    fdem::poreChambers* ch = f.chambers();
    ASSERT_TRUE(ch != nullptr);

    // The pore squeezed by 0.1 % (its water at ~4.4 MPa), a crack from
    // its corner (2, 1) mm along y = 1 mm to x = 3 mm, in the rock
    std::array<std::vector<double>, 3> x = d.X0_;
    for (int node = 0; node < d.nNodes_; ++node)
    {
        for (int c = 0; c < 2; ++c) x[c][node] = 0.5*L + 0.999*(x[c][node] - 0.5*L);
    }
    std::vector<double> damage(d.nJoints_, 0.0);
    const std::vector<int> crack = jointsOnLine(d, L/n, 2*L/n, 3*L/n);
    ASSERT_EQ(crack.size(), 1u);
    for (const int j : crack) damage[j] = 1;

    f.update(x);
    const double W0 = ch->water(0), p0 = ch->pressure(0);
    EXPECT_GT(p0, 1e6);
    double inflow = 0;
    for (int k = 0; k < 20; ++k)
    {
        const double before = f.statistics().inflow;
        f.update(x);
        f.solve(x, 1e-9, damage);
        inflow += f.statistics().inflow - before;
    }
    EXPECT_EQ(f.statistics().nWetCracks, 1);
    // The crack filled towards the pore's pressure from the pore
    EXPECT_GT(ch->given(), 0);
    EXPECT_NEAR(W0 - ch->water(0), ch->given(), 1e-12*W0);
    EXPECT_NEAR(ch->given(), inflow, 1e-12*W0);
    const int far = pointAt(mesh, 3*L/n, L/n);
    EXPECT_GT(f.pointPressure(far), 0.1*p0);
    EXPECT_LE(f.pointPressure(far), ch->pressure(0)*(1 + 1e-9));

    // A restart goes on with the pore's water: a flow read from the state
    // written now has the same water, pressure and opening
    std::stringstream state;
    fdem::stateWriter out(state);
    f.transferState(out);
    ch->open(0);
    fdem::poreFlow g(d, flow, std::vector<int>(d.nElements_, 0), materials, {}, {});
    fdem::stateReader in(state, "poreChambersTest");
    g.transferState(in);
    EXPECT_EQ(g.chambers()->nClosed(), 1);
    EXPECT_EQ(g.chambers()->water(0), ch->water(0));
    EXPECT_EQ(g.chambers()->given(), ch->given());
}
