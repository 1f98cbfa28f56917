/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)
\*---------------------------------------------------------------------------*/

#include "structuredMesh.H"
#include "error.H"

#include <cmath>

namespace
{

// Add the faces of the cells whose vertices all satisfy onSide(point, s)
// as boundary facets of group s + 1
template<class OnSide>
void addBoundary(fdem::conformingMesh& m, int nSides, OnSide onSide)
{
    const int nv = m.dim + 1;
    for (int c = 0; c < m.nCells(); ++c)
    {
        for (int f = 0; f < nv; ++f)
        {
            std::array<int, 3> v{{-1, -1, -1}};
            int i = 0;
            for (int k = 0; k < nv; ++k)
            {
                if (k != f) v[i++] = m.cells[c][k];
            }
            for (int s = 0; s < nSides; ++s)
            {
                bool all = true;
                for (int q = 0; q < m.dim; ++q) all = all && onSide(v[q], s);
                if (all)
                {
                    m.facets.push_back(v);
                    m.facetGroup.push_back(s + 1);
                    break;
                }
            }
        }
    }
}

} // End anonymous namespace


fdem::conformingMesh fdem::rectangleMesh
(
    double Lx, double Ly, int nx, int ny, double x0, double y0, bool cross
)
{
    if (nx < 1 || ny < 1 || !(Lx > 0) || !(Ly > 0))
    {
        throw error(msg("rectangleMesh: Lx = ", Lx, ", Ly = ", Ly, ", nx = ",
            nx, ", ny = ", ny, ": allowed L > 0, n >= 1"));
    }
    conformingMesh m;
    m.dim = 2;
    std::vector<int> side;   // bit mask: 1 bottom, 2 right, 4 top, 8 left
    auto id = [&](int i, int j) { return j*(nx + 1) + i; };
    for (int j = 0; j <= ny; ++j)
    {
        for (int i = 0; i <= nx; ++i)
        {
            m.x.push_back(x0 + Lx*i/nx);
            m.y.push_back(y0 + Ly*j/ny);
            m.z.push_back(0);
            side.push_back
            (
                (j == 0 ? 1 : 0) | (i == nx ? 2 : 0) | (j == ny ? 4 : 0)
              | (i == 0 ? 8 : 0)
            );
        }
    }
    for (int j = 0; j < ny; ++j)
    {
        for (int i = 0; i < nx; ++i)
        {
            const int a = id(i, j), b = id(i+1, j), c = id(i+1, j+1),
                d = id(i, j+1);
            if (cross)
            {
                const int o = m.nPoints();
                m.x.push_back(x0 + Lx*(i + 0.5)/nx);
                m.y.push_back(y0 + Ly*(j + 0.5)/ny);
                m.z.push_back(0);
                side.push_back(0);
                m.cells.push_back({{a, b, o, -1}});
                m.cells.push_back({{b, c, o, -1}});
                m.cells.push_back({{c, d, o, -1}});
                m.cells.push_back({{d, a, o, -1}});
            }
            else if ((i + j) % 2 == 0)
            {
                m.cells.push_back({{a, b, c, -1}});
                m.cells.push_back({{a, c, d, -1}});
            }
            else
            {
                m.cells.push_back({{a, b, d, -1}});
                m.cells.push_back({{b, c, d, -1}});
            }
        }
    }
    m.cellGroup.assign(m.cells.size(), 1);
    addBoundary(m, 4, [&](int p, int s) { return (side[p] >> s) & 1; });
    m.groupNames[{2, 1}] = "solid";
    m.groupNames[{1, 1}] = "bottom";
    m.groupNames[{1, 2}] = "right";
    m.groupNames[{1, 3}] = "top";
    m.groupNames[{1, 4}] = "left";
    return m;
}


fdem::conformingMesh fdem::boxMesh
(
    double Lx, double Ly, double Lz, int nx, int ny, int nz
)
{
    if (nx < 1 || ny < 1 || nz < 1 || !(Lx > 0) || !(Ly > 0) || !(Lz > 0))
    {
        throw error(msg("boxMesh: L = (", Lx, " ", Ly, " ", Lz, "), n = (",
            nx, " ", ny, " ", nz, "): allowed L > 0, n >= 1"));
    }
    conformingMesh m;
    m.dim = 3;
    const int n[3] = {nx, ny, nz};
    auto id = [&](int i, int j, int k)
    {
        return (k*(ny + 1) + j)*(nx + 1) + i;
    };
    for (int k = 0; k <= nz; ++k)
    {
        for (int j = 0; j <= ny; ++j)
        {
            for (int i = 0; i <= nx; ++i)
            {
                m.x.push_back(Lx*i/nx);
                m.y.push_back(Ly*j/ny);
                m.z.push_back(Lz*k/nz);
            }
        }
    }
    // Kuhn: one tetrahedron per axis permutation, along the main diagonal
    const int perm[6][3] =
        {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    m.cells.reserve(size_t(6)*nx*ny*nz);
    for (int k = 0; k < nz; ++k)
    {
        for (int j = 0; j < ny; ++j)
        {
            for (int i = 0; i < nx; ++i)
            {
                for (const auto& p : perm)
                {
                    int c[3] = {i, j, k};
                    std::array<int, 4> t;
                    t[0] = id(c[0], c[1], c[2]);
                    for (int s = 0; s < 3; ++s)
                    {
                        ++c[p[s]];
                        t[s + 1] = id(c[0], c[1], c[2]);
                    }
                    m.cells.push_back(t);
                }
            }
        }
    }
    m.cellGroup.assign(m.cells.size(), 1);
    addBoundary
    (
        m, 6,
        [&](int q, int s)
        {
            const int idx[3] =
                {q % (nx + 1), (q/(nx + 1)) % (ny + 1), q/((nx + 1)*(ny + 1))};
            const int axis = s/2;
            return idx[axis] == (s % 2 == 0 ? 0 : n[axis]);
        }
    );
    m.groupNames[{3, 1}] = "solid";
    const char* names[6] = {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"};
    for (int s = 0; s < 6; ++s) m.groupNames[{2, s + 1}] = names[s];
    return m;
}


fdem::conformingMesh fdem::discMesh(double R, int nRings, double loadHalfAngle)
{
    if (!(R > 0) || nRings < 1 || !(loadHalfAngle >= 0))
    {
        throw error(msg("discMesh: R = ", R, ", nRings = ", nRings,
            ", loadHalfAngle = ", loadHalfAngle,
            ": allowed R > 0, nRings >= 1, loadHalfAngle >= 0"));
    }
    const double pi = 3.14159265358979323846;
    conformingMesh m;
    m.dim = 2;
    std::vector<int> start(nRings + 1);
    m.x.push_back(0); m.y.push_back(0); m.z.push_back(0);
    start[0] = 0;
    for (int i = 1; i <= nRings; ++i)
    {
        start[i] = m.nPoints();
        for (int j = 0; j < 6*i; ++j)
        {
            const double th = 2*pi*j/(6*i);
            m.x.push_back(R*i/nRings*std::cos(th));
            m.y.push_back(R*i/nRings*std::sin(th));
            m.z.push_back(0);
        }
    }
    for (int j = 0; j < 6; ++j)
    {
        m.cells.push_back({{0, start[1] + j, start[1] + (j + 1) % 6, -1}});
    }
    for (int i = 2; i <= nRings; ++i)
    {
        const int ni = 6*(i - 1), no = 6*i;
        int a = 0, b = 0;
        while (a < ni || b < no)
        {
            // Advance on the ring whose next point comes first in angle
            const bool inner = b >= no || (a < ni && (a + 1)*no < (b + 1)*ni);
            const int pa = start[i-1] + a % ni, pb = start[i] + b % no;
            if (inner)
            {
                m.cells.push_back({{pa, pb, start[i-1] + (a + 1) % ni, -1}});
                ++a;
            }
            else
            {
                m.cells.push_back({{pa, pb, start[i] + (b + 1) % no, -1}});
                ++b;
            }
        }
    }
    m.cellGroup.assign(m.cells.size(), 1);
    const int no = 6*nRings;
    for (int j = 0; j < no; ++j)
    {
        const double th = 2*pi*(j + 0.5)/no;
        int g = 1;
        if (std::abs(th - 0.5*pi) < loadHalfAngle) g = 2;
        if (std::abs(th - 1.5*pi) < loadHalfAngle) g = 3;
        m.facets.push_back({{start[nRings] + j, start[nRings] + (j + 1) % no, -1}});
        m.facetGroup.push_back(g);
    }
    m.groupNames[{2, 1}] = "solid";
    m.groupNames[{1, 1}] = "rim";
    m.groupNames[{1, 2}] = "top";
    m.groupNames[{1, 3}] = "bottom";
    return m;
}
