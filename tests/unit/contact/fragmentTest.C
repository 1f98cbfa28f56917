/*---------------------------------------------------------------------------*\
  fdemFoam: unit tests of the FDEM contact

Description
    Fragments: a 1 x 1 m square (8 x 8 squares of 2 triangles, bottom
    fixed) with the row of joints on y = 0.5 broken splits into 2
    fragments of 0.5 m^2 each (tol 1e-12); the detached volume is the
    upper one, 0.5 (the lower touches the fixed bottom); without a fixed
    group it is total - largest = 0.5. Also: the broken faces become
    contact surfaces (the elements along the crack are active and pairs
    across it are contact pairs), and fragmentFinder on a plain joint list
    (3 elements in a chain, middle joint broken: 2 fragments).

\*---------------------------------------------------------------------------*/

#include "contactTestTools.H"
#include "contact.H"
#include "fragmentFinder.H"

#include <gtest/gtest.h>

TEST(fragments, rowOfBrokenJointsSplitsInTwo)
{
    const fdem::conformingMesh m = fdem::rectangleMesh(1, 1, 8, 8);
    for (int fixed = 1; fixed >= 0; --fixed)
    {
        fdem::solidSettings set =
            fdemContactTest::settings(1e9, 0.25, 2000, 1e10, 2.77e9, 0.3);
        if (fixed) set.boundaryConditions.push_back({"bottom", fdem::bcType::fixed});
        fdem::solid s(m, set);
        int nBroken = 0;
        for (int j = 0; j < s.nJoints(); ++j)
        {
            const auto p = s.jointNodes(j);
            bool onLine = true;
            for (int q = 0; q < 2*s.dim(); ++q)
            {
                onLine = onLine && std::abs(s.Y0()[p[q]] - 0.5) < 1e-12;
            }
            if (onLine) { s.setJointBroken(j); ++nBroken; }
        }
        const fdem::fragmentInfo fi = s.fragments();
        std::printf("  %s: %d joints broken, %d fragments, volumes %.15g "
            "%.15g, detached %.15g (tol 1e-12)\n", fixed ? "bottom fixed" :
            "free", nBroken, fi.nFragments, fi.volume[0],
            fi.nFragments > 1 ? fi.volume[1] : -1.0, fi.detachedVolume);
        EXPECT_EQ(nBroken, 8);
        ASSERT_EQ(fi.nFragments, 2);
        EXPECT_NEAR(fi.volume[0], 0.5, 1e-12);
        EXPECT_NEAR(fi.volume[1], 0.5, 1e-12);
        EXPECT_NEAR(fi.detachedVolume, 0.5, 1e-12);
        if (fixed)
        {
            EXPECT_TRUE(fi.anchored[0]);   // lower half holds element 0
            EXPECT_FALSE(fi.anchored[1]);
        }

        // Contact sees the crack after the next step
        const int before = int(s.contactPtr()->activeElements().size());
        s.step(s.stableTimeStep());
        const fdem::contact& c = *s.contactPtr();
        int across = 0;
        for (const auto& p : c.pairs())
        {
            across += fi.elementFragment[p[0]] != fi.elementFragment[p[1]];
        }
        std::printf("  active elements %d -> %d, contact pairs across the "
            "crack %d\n", before, int(c.activeElements().size()), across);
        // Intact: one body, nothing active; split in two: every element
        // with a free face (32 on the outer surface, 16 on the crack)
        EXPECT_EQ(before, 0);
        EXPECT_EQ(int(c.activeElements().size()), 48);
        EXPECT_GE(across, 16);
    }
}

TEST(fragments, finderOnJointList)
{
    fdem::fragmentFinder ff(3, {{{0, 1}}, {{1, 2}}});
    const fdem::fragmentInfo all = ff.find({}, {1.0, 2.0, 4.0});
    EXPECT_EQ(all.nFragments, 1);
    EXPECT_EQ(all.detachedVolume, 0.0);
    const fdem::fragmentInfo fi = ff.find({0, 1}, {1.0, 2.0, 4.0});
    EXPECT_EQ(fi.nFragments, 2);
    EXPECT_EQ(fi.elementFragment, (std::vector<int>{0, 0, 1}));
    EXPECT_EQ(fi.largest, 1);
    EXPECT_EQ(fi.detachedVolume, 3.0);
    const fdem::fragmentInfo fa = ff.find({0, 1}, {1.0, 2.0, 4.0}, {1, 0, 0});
    EXPECT_EQ(fa.detachedVolume, 4.0);
}
