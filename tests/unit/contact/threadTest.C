/*---------------------------------------------------------------------------*\
  fdemFoam: unit tests of the FDEM contact

Description
    Thread determinism of the contact: a 2D plate (20 x 20 squares, 800
    triangles) with every joint broken (all elements active, ~6000 contact
    pairs, enough for a thread team in the pair loop and the gather) under
    a ramped pressure and gravity, and the 2D collision of two blocks, 150
    steps each with 1 and with 2 OpenMP threads: positions, velocities and
    energies bitwise identical (tol 0).

\*---------------------------------------------------------------------------*/

#include "contactTestTools.H"
#include "contact.H"

#include <gtest/gtest.h>
#include <omp.h>

namespace
{

std::vector<double> run(int threads, bool broken)
{
    omp_set_num_threads(threads);
    using namespace fdemContactTest;
    const fdem::conformingMesh m = broken
        ? fdem::rectangleMesh(0.1, 0.1, 20, 20)
        : merge(fdem::rectangleMesh(0.1, 0.05, 8, 4), fdem::rectangleMesh(0.1, 0.05, 8, 4),
            "b_", {{0.1 + 1e-5, 0.01, 0}});
    fdem::solidSettings set = settings(1e9, 0.25, 2000, 1e10, 2.77e9, 0.3);
    if (broken)
    {
        set.gravity = {0, -9.81, 0};
        set.boundaryConditions.push_back({"bottom", fdem::bcType::fixed});
        set.boundaryConditions.push_back({"top", fdem::bcType::pressure, {true, true, true}, {2e6, 0, 0}, 1e-5});
    }
    fdem::solid s(m, set);
    if (broken)
    {
        for (int j = 0; j < s.nJoints(); ++j) s.setJointBroken(j);
    }
    else
    {
        for (int n = 0; n < s.nNodes(); ++n)
        {
            const bool inA = n < s.nNodes()/2;
            s.vx()[n] = inA ? 2.0 : -1.0;
            s.vy()[n] = inA ? 0.0 : -0.3;
        }
    }
    long touching = 0;
    for (int i = 0; i < 150; ++i)
    {
        s.step(s.stableTimeStep());
        touching = std::max(touching, long(s.contactPtr()->nTouching()));
    }
    std::printf("  %s, %d threads: %zu pairs, up to %ld touching\n",
        broken ? "broken plate" : "collision", threads,
        s.contactPtr()->pairs().size(), touching);
    EXPECT_GT(touching, 0);
    std::vector<double> r(s.x());
    for (const auto* f : {&s.y(), &s.vx(), &s.vy()}) r.insert(r.end(), f->begin(), f->end());
    r.push_back(s.energy().kinetic);
    r.push_back(s.energy().elastic());
    r.push_back(s.energy().contact);
    r.push_back(s.energy().dissipated);
    return r;
}

void compare(bool broken)
{
    const std::vector<double> a = run(1, broken), b = run(2, broken);
    omp_set_num_threads(2);
    ASSERT_EQ(a.size(), b.size());
    size_t differ = 0;
    for (size_t i = 0; i < a.size(); ++i) differ += (a[i] != b[i]);
    std::printf("  %zu of %zu values differ between 1 and 2 threads (tol 0)\n",
        differ, a.size());
    EXPECT_EQ(differ, 0u);
}

} // End anonymous namespace


TEST(contactThreads, brokenPlateBitwise)
{
    compare(true);
}

TEST(contactThreads, collisionBitwise)
{
    compare(false);
}
