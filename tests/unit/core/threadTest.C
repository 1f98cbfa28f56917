/*---------------------------------------------------------------------------*\
  fdemFoam: unit tests of the FDEM core

Description
    Thread determinism: 300 steps of a loaded 3D box with joints (and a
    2D rectangle), with 1 and with 2 OpenMP threads, give bitwise
    identical positions and energies.

\*---------------------------------------------------------------------------*/

#include "coreTestTools.H"

#include <gtest/gtest.h>
#include <omp.h>

namespace
{

std::vector<double> run(const fdem::conformingMesh& m, const std::string& lo, const std::string& hi, int threads)
{
    omp_set_num_threads(threads);
    fdem::solidSettings set = fdemTest::settings(1e9, 0.3, 2000, 50e9, 1e3, 0);
    set.gravity = {0, -9.81, 0};
    set.boundaryConditions.push_back({lo, fdem::bcType::fixed});
    set.boundaryConditions.push_back({hi, fdem::bcType::pressure, {true, true, true}, {1e6, 0, 0}, 1e-4});
    fdem::solid s(m, set);
    for (int i = 0; i < 300; ++i) s.step(s.stableTimeStep());
    std::vector<double> r(s.x());
    r.insert(r.end(), s.y().begin(), s.y().end());
    r.insert(r.end(), s.z().begin(), s.z().end());
    r.push_back(s.energy().kinetic);
    r.push_back(s.energy().elastic());
    r.push_back(s.energy().dissipated);
    r.push_back(s.energy().externalWork);
    return r;
}

void compare(const fdem::conformingMesh& m, const std::string& lo, const std::string& hi)
{
    const std::vector<double> a = run(m, lo, hi, 1), b = run(m, lo, hi, 2);
    omp_set_num_threads(2);
    ASSERT_EQ(a.size(), b.size());
    size_t differ = 0;
    for (size_t i = 0; i < a.size(); ++i) differ += (a[i] != b[i]);
    std::printf("  %dD: %zu of %zu values differ between 1 and 2 threads\n", m.dim, differ, a.size());
    EXPECT_EQ(differ, 0u);
}

} // End anonymous namespace


TEST(threads, oneVsTwoBitwise3D)
{
    // Large enough for several chunks per thread
    compare(fdem::boxMesh(1, 1, 1, 8, 8, 8), "ymin", "ymax");
}

TEST(threads, oneVsTwoBitwise2D)
{
    compare(fdem::rectangleMesh(1, 1, 40, 40), "bottom", "top");
}
