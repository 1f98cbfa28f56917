/*---------------------------------------------------------------------------*\
  fdemFoam: unit tests of the FDEM contact

Description
    Two elastic blocks thrown at each other (2D triangles and 3D
    tetrahedra), offset sideways so that faces overlap partly, with a
    sliding component and friction mu_c = 0.3:
        E = 1 GPa, nu = 0.25, rho = 2000 kg/m^3, k_n = 10 GPa,
        k_c = 2.77 GPa (the report's weaker contact penalty),
        block A at (+2, 0, 0) m/s, block B at (-1, -0.3, 0) m/s.
    Asserted:
      - linear momentum conserved every step to 1e-12 relative to sum m|v|;
      - peak penetration < 1 % of the element size h;
      - no energy gained: kinetic + elastic + contact after the collision
        (blocks apart) <= before x (1 + 1e-3);
      - the blocks rebound (relative normal velocity reversed).

\*---------------------------------------------------------------------------*/

#include "contactTestTools.H"
#include "contact.H"

#include <gtest/gtest.h>

namespace
{

void collide(int dim)
{
    using namespace fdemContactTest;
    const double L = 0.1, H = 0.05, gap = 1e-3;
    fdem::conformingMesh m = dim == 2
        ? merge(fdem::rectangleMesh(L, H, 8, 4), fdem::rectangleMesh(L, H, 8, 4),
            "b_", {{L + gap, 0.01, 0}})
        : merge(fdem::boxMesh(L, H, H, 4, 2, 2), fdem::boxMesh(L, H, H, 4, 2, 2),
            "b_", {{L + gap, 0.01, 0.005}});
    const double h = dim == 2 ? L/8 : L/4;
    fdem::solidSettings set = settings(1e9, 0.25, 2000, 1e10, 2.77e9, 0.3);
    fdem::solid s(m, set);
    const int nE = s.nElements()/2;
    const int nv = dim + 1;
    std::vector<int> faceA, faceB;
    for (int n = 0; n < s.nNodes(); ++n)
    {
        const bool inA = n/nv < nE;
        if (inA && std::abs(s.X0()[n] - L) < 1e-12) faceA.push_back(n);
        if (!inA && std::abs(s.X0()[n] - (L + gap)) < 1e-12) faceB.push_back(n);
        s.vx()[n] = inA ? 2.0 : -1.0;
        s.vy()[n] = inA ? 0.0 : -0.3;
    }
    const auto P0 = momentum(s);
    const double dt = s.stableTimeStep();
    const double c = std::sqrt(1.2e9/2000);
    const double T = gap/3 + 6*L/c;
    const long nSteps = long(T/dt);
    double E0 = -1, maxPen = 0, maxDP = 0, maxRise = 0;
    long touchingSteps = 0;
    for (long i = 0; i < nSteps; ++i)
    {
        s.step(dt);
        if (i == 0) E0 = mechanical(s);
        const auto P = momentum(s);
        for (int q = 0; q < 3; ++q)
        {
            maxDP = std::max(maxDP, std::abs(P[q] - P0[q])/P0[3]);
        }
        // Penetration: A's face node ahead of the nearest (in y, z) node
        // of B's face, within h/2 sideways
        for (const int na : faceA)
        {
            double best = 1e300, xb = 0;
            for (const int nb : faceB)
            {
                const double dy = s.y()[na] - s.y()[nb];
                const double dz = s.z()[na] - s.z()[nb];
                const double d2 = dy*dy + dz*dz;
                if (d2 < best) { best = d2; xb = s.x()[nb]; }
            }
            if (best < 0.25*h*h) maxPen = std::max(maxPen, s.x()[na] - xb);
        }
        touchingSteps += s.contactPtr()->nTouching() > 0;
        const fdem::energies& e = s.energy();
        maxRise = std::max(maxRise, (mechanical(s) + e.dissipated - E0)/E0);
    }
    const double E1 = mechanical(s);
    double vA = 0, vB = 0, mA = 0, mB = 0;
    for (int n = 0; n < s.nNodes(); ++n)
    {
        const double mm = s.mass()[n];
        if (n/nv < nE) { vA += mm*s.vx()[n]; mA += mm; }
        else { vB += mm*s.vx()[n]; mB += mm; }
    }
    vA /= mA; vB /= mB;
    std::printf("  %dD: %ld steps (dt %.3g s), touching %ld steps; momentum "
        "error %.3g (tol 1e-12); peak penetration %.4g h (tol 0.01 h); "
        "energy before %.6g J, after %.6g J, ratio %.6f (tol <= 1.001), max "
        "(E + dissipated)/E0 - 1 during %.3g; friction+damping dissipated "
        "%.4g J; mean vx A %.4g, B %.4g m/s\n", dim, nSteps, dt,
        touchingSteps, maxDP, maxPen/h, E0, E1, E1/E0, maxRise,
        s.energy().dissipated, vA, vB);
    EXPECT_LT(maxDP, 1e-12);
    EXPECT_GT(touchingSteps, 10);
    EXPECT_LT(maxPen, 0.01*h);
    EXPECT_GT(maxPen, 0.0);
    EXPECT_LE(E1, E0*(1 + 1e-3));
    EXPECT_EQ(s.contactPtr()->nTouching(), 0);   // apart at the end
    EXPECT_LT(vA, vB);                           // rebound
}

} // End anonymous namespace


TEST(collision, twoBlocks2D)
{
    collide(2);
}

TEST(collision, twoBlocks3D)
{
    collide(3);
}
