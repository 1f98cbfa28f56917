/*---------------------------------------------------------------------------*\
  fdemFoam: unit tests of the FDEM contact

Description
    An intact elastic bar (2D 0.5 x 0.05 m, 40 x 4 squares; 3D 0.4 x 0.05
    x 0.05, 8 x 1 x 1 cubes), left end fixed, a pressure ramped on the
    right end and gravity, 400 steps with contact "penalty" (k_c = 415.5
    GPa) and with contact "none", at the same time step: only the surface
    elements are active, no pair touches (every pair of them is either
    joined through intact joints around a shared point, hence excluded,
    or apart), so positions and energies are bitwise identical (tol 0)
    and the contact energy is 0.

\*---------------------------------------------------------------------------*/

#include "contactTestTools.H"
#include "contact.H"

#include <gtest/gtest.h>

namespace
{

void intact(const fdem::conformingMesh& m, const std::string& lo, const std::string& hi)
{
    auto run = [&](const std::string& model, double dt, std::vector<double>& r,
        long& maxTouching, size_t& nPairs, int& nActive)
    {
        fdem::solidSettings set =
            fdemContactTest::settings(10e9, 0.25, 2700, 100e9, 415.5e9, 0.6, 0, model);
        set.gravity = {0, -9.81, 0};
        set.boundaryConditions.push_back({lo, fdem::bcType::fixed});
        set.boundaryConditions.push_back({hi, fdem::bcType::pressure, {true, true, true}, {5e6, 0, 0}, 1e-5});
        fdem::solid s(m, set);
        maxTouching = 0;
        for (int i = 0; i < 400; ++i)
        {
            s.step(dt > 0 ? dt : s.stableTimeStep());
            if (s.contactPtr())
            {
                maxTouching = std::max(maxTouching, long(s.contactPtr()->nTouching()));
                EXPECT_EQ(s.energy().contact, 0.0);
            }
        }
        nPairs = s.contactPtr() ? s.contactPtr()->pairs().size() : 0;
        nActive = s.contactPtr() ? int(s.contactPtr()->activeElements().size()) : 0;
        r = s.x();
        r.insert(r.end(), s.y().begin(), s.y().end());
        r.insert(r.end(), s.z().begin(), s.z().end());
        r.push_back(s.energy().kinetic);
        r.push_back(s.energy().elastic());
        r.push_back(s.energy().externalWork);
        return s.stableTimeStep();
    };
    std::vector<double> a, b;
    long tA, tB;
    size_t pA, pB;
    int nA, nB;
    const double dt = run("penalty", -1, a, tA, pA, nA);
    run("none", dt, b, tB, pB, nB);
    size_t differ = 0;
    for (size_t i = 0; i < a.size(); ++i) differ += (a[i] != b[i]);
    std::printf("  %dD: %d of %d elements active, %zu contact pairs, max "
        "touching %ld; %zu of %zu values differ from contact none (tol 0)\n",
        m.dim, nA, m.nCells(), pA, tA, differ, a.size());
    EXPECT_EQ(nA, 0);
    EXPECT_EQ(tA, 0);
    EXPECT_EQ(differ, 0u);
}

} // End anonymous namespace


TEST(intact, barSameAsNoContact2D)
{
    intact(fdem::rectangleMesh(0.5, 0.05, 40, 4), "left", "right");
}

TEST(intact, barSameAsNoContact3D)
{
    intact(fdem::boxMesh(0.4, 0.05, 0.05, 8, 1, 1), "xmin", "xmax");
}
