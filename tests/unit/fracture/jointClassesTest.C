/*---------------------------------------------------------------------------*\
  fdemFoam: unit tests of the FDEM fracture, grain-based and pore-pressure
  models

Description
    Joint classes beyond intra- and inter-grain, selected by the phases of
    the cell groups they join. A bar of three grains along x (quartz,
    feldspar, quartz: groups of 4 x 2 squares of 1 mm, 2 triangles each)
    with the classes
      quartzFeldspar  between (quartz feldspar), ft 1 MPa, G_I 0.05 J/m^2
                      (the weak one, brittle)
      quartzGrains    within quartz, Gildehaus (ft 3.5 MPa)
      intraGrain      the rest inside a grain (feldspar), ft 10 MPa
    and 'joints' left with none:
      - the counts: the two grain boundaries' 2 x 2 edges (4) are
        quartzFeldspar, the 2 x 18 interior edges of the quartz grains
        quartzGrains, the feldspar's 18 intraGrain, 'joints' none;
      - pulled along x slowly (the peak reached after ~100 wave transits
        of the bar), the bar breaks at the weak class's strength: the
        peak reaction up to the first crack is ft Ly = 2000 N/m to 3 %,
        and that crack is of class quartzFeldspar, inter-grain, at x = 4
        or 8 mm.

\*---------------------------------------------------------------------------*/

#include "fractureTestTools.H"

#include <gtest/gtest.h>

using namespace fdemTest;

namespace
{

fdem::jointSettings cohesive(const double ft)
{
    fdem::jointSettings j = cohesiveGildehaus(10*gildehaus::E);
    j.coeffs.set("ft", ft);
    return j;
}

} // End anonymous namespace


TEST(jointClasses, selectedByPhase)
{
    const double Lx = 12e-3, Ly = 2e-3;
    fdem::conformingMesh m = fdem::rectangleMesh(Lx, Ly, 12, 2);
    for (int c = 0; c < m.nCells(); ++c)
    {
        double cx = 0;
        for (int k = 0; k < 3; ++k) cx += m.x[m.cells[c][k]]/3;
        m.cellGroup[c] = cx < 4e-3 ? 1 : cx < 8e-3 ? 2 : 3;
    }
    m.groupNames[{2, 1}] = "grainA";
    m.groupNames[{2, 2}] = "grainB";
    m.groupNames[{2, 3}] = "grainC";

    fdem::solidSettings set;
    fdem::materialSettings quartz =
        material(gildehaus::E, gildehaus::nu, gildehaus::rho);
    quartz.phase = "quartz";
    fdem::materialSettings feldspar = quartz;
    feldspar.phase = "feldspar";
    set.materials["grainA"] = quartz;
    set.materials["grainB"] = feldspar;
    set.materials["grainC"] = quartz;
    set.joints = cohesive(gildehaus::ft);
    // The weak class brittle (critical opening ~0.1 um, below the bar's
    // elongation at the peak) so that it breaks soon after its peak
    fdem::jointSettings weak = cohesive(1e6);
    weak.coeffs.set("GI", 0.05);
    weak.coeffs.set("GII", 2);
    using sel = fdem::jointClassSettings::selection;
    set.jointClasses =
    {
        {"quartzFeldspar", sel::between, {"feldspar", "quartz"}, weak},
        {"quartzGrains", sel::within, {"quartz"}, cohesive(gildehaus::ft)},
        {"intraGrain", sel::intraGrain, {}, cohesive(10e6)}
    };
    fdem::boundaryConditionSettings fixed, pulled;
    fixed.group = "left";
    fixed.type = fdem::bcType::fixed;
    pulled.group = "right";
    pulled.type = fdem::bcType::velocity;
    pulled.components = {{true, false, false}};
    set.boundaryConditions = {fixed, pulled};

    fdem::solid probe(m, set);
    const std::vector<std::string> names =
        {"joints", "quartzFeldspar", "quartzGrains", "intraGrain"};
    ASSERT_EQ(probe.joints().classNames(), names);
    std::vector<int> n(4, 0);
    for (const unsigned char c : probe.joints().jointClass()) ++n[c];
    std::printf("  joints by class: joints %d, quartzFeldspar %d, "
        "quartzGrains %d, intraGrain %d (expected 0 4 36 18)\n",
        n[0], n[1], n[2], n[3]);
    EXPECT_EQ(n, (std::vector<int>{0, 4, 36, 18}));
    EXPECT_EQ(probe.joints().nInterGrain(), 4);

    // Peak strain ft/E over ~100 transits of the bar
    const double dt = probe.stableTimeStep();
    const double cP = std::sqrt(gildehaus::E/gildehaus::rho);
    const double tPeak = 100*Lx/cP;
    const double v = 1e6/gildehaus::E*Lx/tPeak;
    set.boundaryConditions[1].value = {v, 0, 0};
    fdem::solid s(m, set);
    double peak = 0, atCrack = 0;
    const long nMax = long(3*tPeak/dt);
    long i = 0;
    for (; i < nMax && s.joints().cracks().empty(); ++i)
    {
        s.step(dt);
        peak = std::max(peak, -s.loads()[0].force[0]);
        if (!s.joints().cracks().empty()) atCrack = peak;
    }
    ASSERT_FALSE(s.joints().cracks().empty()) << "no crack after " << i << " steps";
    const fdem::crack& c = s.joints().cracks()[0];
    std::printf("  first crack after %ld steps (%.1f us): class %d, "
        "inter-grain %d, x = %.3f mm; peak reaction %.1f N/m vs ft Ly = "
        "%.1f (ratio %.4f, tol 3 %%)\n", i, 1e6*i*dt, c.jointClass,
        int(c.interGrain), 1e3*c.position[0], atCrack, 1e6*Ly,
        atCrack/(1e6*Ly));
    EXPECT_NEAR(atCrack/(1e6*Ly), 1, 0.03);
    EXPECT_EQ(c.jointClass, 1);
    EXPECT_TRUE(c.interGrain);
    const double dx = std::min
    (
        std::abs(c.position[0] - 4e-3), std::abs(c.position[0] - 8e-3)
    );
    EXPECT_LT(dx, 1e-6);
}


// ************************************************************************* //
