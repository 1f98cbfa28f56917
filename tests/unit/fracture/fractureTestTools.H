/*---------------------------------------------------------------------------*\
  fdemFoam: unit tests of the FDEM fracture, grain-based and pore-pressure
  models

Description
    Shared helpers: Gildehaus sandstone (report Table 1) settings, the
    two-triangle single-joint mesh, Voronoi-like grains on a mesh.

\*---------------------------------------------------------------------------*/

#ifndef fdem_fractureTestTools_H
#define fdem_fractureTestTools_H

#include "solid.H"
#include "structuredMesh.H"
#include "cohesiveJoint.H"

#include <cmath>
#include <random>
#include <vector>

namespace fdemTest
{

constexpr double pi = 3.14159265358979323846;

//- Gildehaus sandstone (report Table 1)
struct gildehaus
{
    static constexpr double E = 19.5e9, nu = 0.265, rho = 2000;
    static constexpr double ft = 3.5e6, c = 17.5e6, phi = 23;
    static constexpr double GI = 8.2, GII = 171.7;
};

//- Cohesive joint settings of Table 1 with penalty kn
inline fdem::jointSettings cohesiveGildehaus
(
    double kn,
    const std::string& softening = "munjiza"
)
{
    fdem::jointSettings j;
    j.kn = kn;
    j.model = "cohesive";
    j.coeffs.set("ft", gildehaus::ft);
    j.coeffs.set("c", gildehaus::c);
    j.coeffs.set("phi", gildehaus::phi);
    j.coeffs.set("GI", gildehaus::GI);
    j.coeffs.set("GII", gildehaus::GII);
    j.coeffs.setWord("softening", softening);
    return j;
}

//- Material of E, nu, rho with viscous and mass damping
inline fdem::materialSettings material
(
    double E, double nu, double rho, double mu = 0, double alpha = 0
)
{
    fdem::materialSettings m;
    m.E = E; m.nu = nu; m.rho = rho; m.damping = mu; m.massDamping = alpha;
    return m;
}

//- Two triangles sharing the edge (0,0)-(L,0): A below (apex (L/2,-a)),
//  B above (apex (L/2,a)); one joint of length L and size h = 2a, normal
//  +y from A to B. Facet groups "lower" (A's free edges), "upper" (B's)
inline fdem::conformingMesh twoTriangles(double L, double a)
{
    fdem::conformingMesh m;
    m.dim = 2;
    m.x = {0, L, 0.5*L, 0.5*L};
    m.y = {0, 0, -a, a};
    m.z = {0, 0, 0, 0};
    m.cells = {{{0, 2, 1, -1}}, {{0, 1, 3, -1}}};
    m.cellGroup = {1, 1};
    m.facets = {{{0, 2, -1}}, {{2, 1, -1}}, {{1, 3, -1}}, {{3, 0, -1}}};
    m.facetGroup = {1, 1, 2, 2};
    m.groupNames[{2, 1}] = "solid";
    m.groupNames[{1, 1}] = "lower";
    m.groupNames[{1, 2}] = "upper";
    return m;
}

//- discMesh(R, nRings) turned by 90 degrees, so that a radial line of
//  mesh edges (joints) runs along the loaded diameter (the y axis), with
//  the facet groups top / bottom (rim arcs within loadHalfAngle of +y,
//  -y) and rim made anew
inline fdem::conformingMesh alignedDisc(double R, int nRings, double loadHalfAngle)
{
    fdem::conformingMesh m = fdem::discMesh(R, nRings, 0);
    for (int i = 0; i < m.nPoints(); ++i)
    {
        const double x = m.x[i];
        m.x[i] = -m.y[i];
        m.y[i] = x;
    }
    for (int f = 0; f < m.nFacets(); ++f)
    {
        const double mx = 0.5*(m.x[m.facets[f][0]] + m.x[m.facets[f][1]]);
        const double my = 0.5*(m.y[m.facets[f][0]] + m.y[m.facets[f][1]]);
        const double th = std::atan2(std::abs(mx), std::abs(my));
        m.facetGroup[f] = th < loadHalfAngle ? (my > 0 ? 2 : 3) : 1;
    }
    return m;
}

//- Split the cells of m into nGrains Voronoi-like grains (nearest of
//  nGrains random seeds in the bounding box; fixed seed), cell groups
//  tagged 1..nGrains (unnamed: referred to by tag)
inline void voronoiGrains(fdem::conformingMesh& m, int nGrains, unsigned seed)
{
    double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
    for (int i = 0; i < m.nPoints(); ++i)
    {
        lo[0] = std::min(lo[0], m.x[i]); hi[0] = std::max(hi[0], m.x[i]);
        lo[1] = std::min(lo[1], m.y[i]); hi[1] = std::max(hi[1], m.y[i]);
    }
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<double> sx(nGrains), sy(nGrains);
    for (int g = 0; g < nGrains; ++g)
    {
        sx[g] = lo[0] + u(gen)*(hi[0] - lo[0]);
        sy[g] = lo[1] + u(gen)*(hi[1] - lo[1]);
    }
    for (int c = 0; c < m.nCells(); ++c)
    {
        double cx = 0, cy = 0;
        for (int k = 0; k < 3; ++k)
        {
            cx += m.x[m.cells[c][k]]/3;
            cy += m.y[m.cells[c][k]]/3;
        }
        int best = 0;
        double dBest = 1e300;
        for (int g = 0; g < nGrains; ++g)
        {
            const double d2 = (cx - sx[g])*(cx - sx[g]) + (cy - sy[g])*(cy - sy[g]);
            if (d2 < dBest) { dBest = d2; best = g; }
        }
        m.cellGroup[c] = best + 1;
    }
    m.groupNames.erase({2, 1});
}

} // End namespace fdemTest

#endif
