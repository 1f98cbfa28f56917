/*---------------------------------------------------------------------------*\
  fdemFoam: unit tests of the FDEM contact

Description
    Broad phase (contactSearch):
      - on random triangles (2D) and tetrahedra (3D), the candidate pairs
        equal exactly those of a brute-force O(n^2) check with the same
        criterion (boxes less than a buffer apart); in particular every
        pair of overlapping boxes is a candidate;
      - re-detection only after motion > buffer/2: all nodes moved by
        0.45 buffer -> no detection; one node moved by 0.55 buffer -> one;
      - linear: at constant density, 4x the elements give 4x the
        candidates (ratio within 3.6..4.4); detection times are printed,
        not asserted.

\*---------------------------------------------------------------------------*/

#include "contactSearch.H"

#include <gtest/gtest.h>

#include <chrono>
#include <random>
#include <set>

namespace
{

// n random simplices of size ~h in a box of side L (density n h^dim/L^dim)
std::array<std::vector<double>, 3> randomSimplices
(
    int dim, int n, double L, double h, unsigned seed
)
{
    std::mt19937 g(seed);
    std::uniform_real_distribution<double> U(0, 1);
    const int nv = dim + 1;
    std::array<std::vector<double>, 3> x;
    for (auto& c : x) c.assign(size_t(n)*nv, 0.0);
    for (int e = 0; e < n; ++e)
    {
        double c0[3] = {L*U(g), L*U(g), dim == 3 ? L*U(g) : 0.0};
        for (int k = 0; k < nv; ++k)
        {
            for (int q = 0; q < dim; ++q)
            {
                x[q][e*nv + k] = c0[q] + h*(U(g) - 0.5);
            }
        }
    }
    return x;
}

std::set<std::array<int, 2>> bruteForce
(
    int dim, int n, const std::array<std::vector<double>, 3>& x, double buf,
    long& nOverlap
)
{
    const int nv = dim + 1;
    std::vector<double> lo[3], hi[3];
    for (int q = 0; q < dim; ++q)
    {
        lo[q].resize(n); hi[q].resize(n);
        for (int e = 0; e < n; ++e)
        {
            double l = x[q][e*nv], h = l;
            for (int k = 0; k < nv; ++k)
            {
                l = std::min(l, x[q][e*nv + k]);
                h = std::max(h, x[q][e*nv + k]);
            }
            lo[q][e] = l; hi[q][e] = h;
        }
    }
    std::set<std::array<int, 2>> s;
    nOverlap = 0;
    for (int a = 0; a < n; ++a)
    {
        for (int b = a + 1; b < n; ++b)
        {
            bool near = true, over = true;
            for (int q = 0; q < dim; ++q)
            {
                near = near && lo[q][b] - hi[q][a] <= buf && lo[q][a] - hi[q][b] <= buf;
                over = over && lo[q][b] <= hi[q][a] && lo[q][a] <= hi[q][b];
            }
            if (near) s.insert({{a, b}});
            nOverlap += over;
        }
    }
    return s;
}

void compareBruteForce(int dim, int n, double L, double h)
{
    const auto x = randomSimplices(dim, n, L, h, 7u + dim);
    std::vector<int> all(n);
    for (int e = 0; e < n; ++e) all[e] = e;
    const double buf = 0.2*h;
    fdem::contactSearch s(dim, buf);
    EXPECT_TRUE(s.update(x, all));
    long nOverlap = 0;
    const auto ref = bruteForce(dim, n, x, buf, nOverlap);
    const std::set<std::array<int, 2>> got(s.pairs().begin(), s.pairs().end());
    std::printf("  %dD, %d elements: %zu candidates (brute force %zu, "
        "overlapping boxes %ld), cell %.3g\n", dim, n, got.size(), ref.size(),
        nOverlap, s.cellSize());
    EXPECT_EQ(got.size(), s.pairs().size());    // no duplicates
    EXPECT_TRUE(got == ref);
    EXPECT_GT(ref.size(), size_t(n));           // not a trivial case
}

} // End anonymous namespace


TEST(search, equalsBruteForce2D)
{
    compareBruteForce(2, 3000, 1.0, 0.03);
}

TEST(search, equalsBruteForce3D)
{
    compareBruteForce(3, 2000, 1.0, 0.08);
}


TEST(search, redetectOnlyAfterHalfBuffer)
{
    const int n = 500;
    const double h = 0.03, buf = 0.2*h;
    auto x = randomSimplices(2, n, 1.0, h, 3u);
    std::vector<int> all(n);
    for (int e = 0; e < n; ++e) all[e] = e;
    fdem::contactSearch s(2, buf);
    s.update(x, all);
    EXPECT_EQ(s.nDetections(), 1);

    // Every node by 0.45 buffer in a varying direction: no detection
    for (size_t i = 0; i < x[0].size(); ++i)
    {
        const double a = 0.37*double(i);
        x[0][i] += 0.45*buf*std::cos(a);
        x[1][i] += 0.45*buf*std::sin(a);
    }
    EXPECT_FALSE(s.update(x, all));
    EXPECT_EQ(s.nDetections(), 1);
    EXPECT_NEAR(s.maxDisplacement(x), 0.45*buf, 1e-12);

    // One node 0.55 buffer from where it was at detection: detection
    x[0][17] += 0.55*buf - 0.45*buf*std::cos(0.37*17);
    x[1][17] -= 0.45*buf*std::sin(0.37*17);
    std::printf("  max displacement %.4g buffer -> redetect\n",
        s.maxDisplacement(x)/buf);
    EXPECT_TRUE(s.update(x, all));
    EXPECT_EQ(s.nDetections(), 2);
    EXPECT_FALSE(s.update(x, all));
}


TEST(search, linearInElements)
{
    // Same density: n in side L, 4n in side 2L (2D)
    long counts[2];
    double times[2];
    for (int r = 0; r < 2; ++r)
    {
        const int n = 20000*(r == 0 ? 1 : 4);
        const double L = r == 0 ? 1.0 : 2.0;
        const auto x = randomSimplices(2, n, L, 0.005, 11u + r);
        std::vector<int> all(n);
        for (int e = 0; e < n; ++e) all[e] = e;
        fdem::contactSearch s(2, 0.001);
        const auto t0 = std::chrono::steady_clock::now();
        s.detect(x, all);
        const auto t1 = std::chrono::steady_clock::now();
        counts[r] = long(s.pairs().size());
        times[r] = std::chrono::duration<double>(t1 - t0).count();
        std::printf("  %d elements: %ld candidates, detection %.3g ms\n",
            n, counts[r], 1e3*times[r]);
    }
    const double ratio = double(counts[1])/double(counts[0]);
    std::printf("  candidates ratio %.3f (4 expected), time ratio %.2f "
        "(printed only)\n", ratio, times[1]/times[0]);
    EXPECT_GT(ratio, 3.6);
    EXPECT_LT(ratio, 4.4);
}
