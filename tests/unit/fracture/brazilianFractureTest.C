/*---------------------------------------------------------------------------*\
  fdemFoam: unit tests of the FDEM fracture and grain-based models

Description
    Brazilian discs with cohesive joints (2D plane strain), loaded by two
    rigid platens: velocity boundary conditions (y only, frictionless) on
    the rim arcs within 10 degrees of +y and -y, moving towards each other.

      - homogeneous: Gildehaus sandstone (report Table 1), D = 50 mm,
        12 rings (864 triangles) turned so that a radial line of joints
        runs along the loaded diameter (alignedDisc; with discMesh as it
        is, no joint line follows that diameter and the platen edges shear
        off first, at 2P/(pi D) = 5.6 MPa, before the centre splits at
        6.6 MPa through inclined, mixed-mode joints), k_n = 10 E, platens
        at 0.1 m/s each, until 40 joints are broken.
        The first broken joints lie in the central third of the loaded
        diameter (|y| < R/3, |x| < R/3), and most broken joints (> 50 %)
        are tensile (mode 1);
      - grain-based: the report's Table 4 (quartz grains, intra- and
        inter-grain joint classes), D = 10 mm, 10 rings (600 triangles)
        split into 24 Voronoi-like grains (nearest random seed), platens at
        0.3 m/s each, until 60 joints are broken. The fraction of broken
        joints that are inter-grain is at least twice the fraction of
        inter-grain joints in the mesh;
      - thread determinism: a 2D bar (100 x 50 squares, 10000 triangles,
        several loop chunks) pulled apart fast, 1 and 2 threads: identical
        crack lists (joint, mode, time, position) bitwise.

\*---------------------------------------------------------------------------*/

#include "fractureTestTools.H"

#include <gtest/gtest.h>
#include <omp.h>

namespace
{

using namespace fdemTest;

struct discRun
{
    std::vector<fdem::crack> cracks;
    int nJoints = 0, nInter = 0;
    double peakLoad = 0, time = 0;
    long steps = 0;
};

//- Load a disc until nStop joints are broken (or tEnd)
discRun loadDisc
(
    const fdem::conformingMesh& mesh,
    fdem::solidSettings set,
    const double R,
    const double vPlaten,
    const int nStop,
    const double tEnd
)
{
    set.boundaryConditions.push_back({"top", fdem::bcType::velocity, {false, true, false}, {0, -vPlaten, 0}, 0});
    set.boundaryConditions.push_back({"bottom", fdem::bcType::velocity, {false, true, false}, {0, vPlaten, 0}, 0});
    fdem::solid s(mesh, set);
    discRun r;
    r.nJoints = s.nJoints();
    r.nInter = s.joints().nInterGrain();
    const double dt = s.stableTimeStep();
    while (s.time() < tEnd && int(s.joints().cracks().size()) < nStop)
    {
        s.step(dt);
        ++r.steps;
        r.peakLoad = std::max(r.peakLoad, -s.loads()[0].force[1]);
    }
    r.cracks = s.joints().cracks();
    r.time = s.time();
    (void)R;
    return r;
}

} // End anonymous namespace


TEST(brazilianFracture, homogeneousCentralTensile)
{
    const double R = 0.025, alpha = 10*pi/180;
    const fdem::conformingMesh mesh = alignedDisc(R, 12, alpha + 1e-6);
    fdem::solidSettings set;
    const double cP = std::sqrt(gildehaus::E/gildehaus::rho);
    set.materials["solid"] = material(gildehaus::E, gildehaus::nu, gildehaus::rho, 0, 0.5*cP/R);
    set.joints = cohesiveGildehaus(10*gildehaus::E);
    const discRun r = loadDisc(mesh, set, R, 0.1, 40, 1e-3);

    int nT = 0, nS = 0, nM = 0;
    for (const auto& c : r.cracks)
    {
        nT += c.mode == 1; nS += c.mode == 2; nM += c.mode == 3;
    }
    const int nFirst = std::min<int>(5, r.cracks.size());
    int central = 0;
    for (int i = 0; i < nFirst; ++i)
    {
        const auto& c = r.cracks[i];
        central += std::abs(c.position[1]) < R/3 && std::abs(c.position[0]) < R/3;
        std::printf("  crack %d: joint %d mode %d t = %.4e s at (%.2f, %.2f) mm\n", i, c.joint,
            c.mode, c.time, 1e3*c.position[0], 1e3*c.position[1]);
    }
    const double P = r.peakLoad;
    std::printf("  Brazilian (homogeneous): %zu broken of %d joints after %ld steps (t = %.3e s); "
        "first %d in the central third: %d; tensile %d, shear %d, mixed %d (tensile share %.2f, "
        "need > 0.5); peak load %.4e N/m -> 2P/(pi D) = %.3f MPa (f_t %.1f)\n",
        r.cracks.size(), r.nJoints, r.steps, r.time, nFirst, central, nT, nS, nM,
        double(nT)/std::max<size_t>(1, r.cracks.size()), P, 2*P/(pi*2*R)/1e6, gildehaus::ft/1e6);
    ASSERT_GE(r.cracks.size(), 10u);
    EXPECT_EQ(central, nFirst);
    EXPECT_GT(double(nT)/r.cracks.size(), 0.5);
}


TEST(brazilianFracture, grainBasedInterGrainFailure)
{
    // Report Table 4 (2D microscale Brazilian calibration)
    const double R = 0.005, alpha = 10*pi/180;
    fdem::conformingMesh mesh = fdem::discMesh(R, 10, alpha + 1e-6);
    const int nGrains = 24;
    voronoiGrains(mesh, nGrains, 7);
    fdem::solidSettings set;
    const double E = 83.1e9, nu = 0.17, rho = 2700;
    const double cP = std::sqrt(E/rho);
    for (int g = 1; g <= nGrains; ++g)
    {
        set.materials[std::to_string(g)] = material(E, nu, rho, 1, 0.5*cP/R);
    }
    auto cls = [](double kn, double ft, double c, double GI, double GII)
    {
        fdem::jointSettings j;
        j.kn = kn; j.kc = kn;
        j.model = "cohesive";
        j.coeffs.set("ft", ft); j.coeffs.set("c", c); j.coeffs.set("kMu", 1.27);
        j.coeffs.set("GI", GI); j.coeffs.set("GII", GII);
        return j;
    };
    using sel = fdem::jointClassSettings::selection;
    set.jointClasses.push_back
    (
        {"intraGrain", sel::intraGrain, {}, cls(415.5e9, 48e6, 100e6, 907, 1814)}
    );
    set.jointClasses.push_back
    (
        {"interGrain", sel::interGrain, {}, cls(2.77e9, 12e6, 50e6, 36.3, 907)}
    );
    const discRun r = loadDisc(mesh, set, R, 0.3, 60, 5e-4);

    int nInterBroken = 0;
    for (const auto& c : r.cracks) nInterBroken += c.interGrain;
    const double fMesh = double(r.nInter)/r.nJoints;
    const double fBroken = double(nInterBroken)/std::max<size_t>(1, r.cracks.size());
    std::printf("  Brazilian (grain-based, %d grains): %d of %d joints inter-grain (%.3f); "
        "%zu broken after %ld steps (t = %.3e s), %d inter-grain (%.3f); ratio %.2f (need >= 2); "
        "peak load %.4e N/m\n", nGrains, r.nInter, r.nJoints, fMesh, r.cracks.size(), r.steps,
        r.time, nInterBroken, fBroken, fBroken/fMesh, r.peakLoad);
    ASSERT_GE(r.cracks.size(), 10u);
    EXPECT_GE(fBroken/fMesh, 2.0);
}


namespace
{

std::vector<fdem::crack> pullBar(int threads)
{
    omp_set_num_threads(threads);
    const double Lx = 0.1, Ly = 0.05;
    fdem::solidSettings set;
    set.materials["solid"] = material(gildehaus::E, gildehaus::nu, gildehaus::rho);
    set.joints = cohesiveGildehaus(10*gildehaus::E);
    set.boundaryConditions.push_back({"left", fdem::bcType::velocity, {true, false, false}, {-2, 0, 0}});
    set.boundaryConditions.push_back({"right", fdem::bcType::velocity, {true, false, false}, {2, 0, 0}});
    fdem::solid s(fdem::rectangleMesh(Lx, Ly, 100, 50), set);
    const double dt = s.stableTimeStep();
    for (int i = 0; i < 500 && s.joints().cracks().size() < 200; ++i) s.step(dt);
    return s.joints().cracks();
}

} // End anonymous namespace


TEST(brazilianFracture, threadDeterminism)
{
    const std::vector<fdem::crack> a = pullBar(1), b = pullBar(2);
    omp_set_num_threads(2);
    size_t differ = a.size() != b.size();
    for (size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    {
        differ += a[i].joint != b[i].joint || a[i].mode != b[i].mode
            || a[i].time != b[i].time || a[i].position != b[i].position;
    }
    std::printf("  threads: %zu and %zu broken joints with 1 and 2 threads, %zu differ\n",
        a.size(), b.size(), differ);
    ASSERT_GE(a.size(), 10u);
    EXPECT_EQ(differ, 0u);
}
