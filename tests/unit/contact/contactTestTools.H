/*---------------------------------------------------------------------------*\
  fdemFoam: unit tests of the FDEM contact

Description
    Shared helpers of the contact tests: merging two meshes into one (two
    bodies), settings with contact, momentum and energy sums.

\*---------------------------------------------------------------------------*/

#ifndef fdem_contactTestTools_H
#define fdem_contactTestTools_H

#include "solid.H"
#include "structuredMesh.H"

#include <array>
#include <cmath>
#include <string>

namespace fdemContactTest
{

//- a and b (shifted by d) as one mesh; b's facet groups renamed
//  prefix+name, tags + 100; same cell group
inline fdem::conformingMesh merge
(
    fdem::conformingMesh a,
    const fdem::conformingMesh& b,
    const std::string& prefix,
    const std::array<double, 3>& d = {{0, 0, 0}}
)
{
    const int off = a.nPoints();
    for (int p = 0; p < b.nPoints(); ++p)
    {
        a.x.push_back(b.x[p] + d[0]);
        a.y.push_back(b.y[p] + d[1]);
        a.z.push_back(b.z[p] + (a.dim == 3 ? d[2] : 0.0));
    }
    for (int c = 0; c < b.nCells(); ++c)
    {
        std::array<int, 4> v = b.cells[c];
        for (int k = 0; k <= a.dim; ++k) v[k] += off;
        a.cells.push_back(v);
        a.cellGroup.push_back(b.cellGroup[c]);
    }
    for (int f = 0; f < b.nFacets(); ++f)
    {
        std::array<int, 3> v = b.facets[f];
        for (int k = 0; k < a.dim; ++k) v[k] += off;
        a.facets.push_back(v);
        a.facetGroup.push_back(b.facetGroup[f] + 100);
    }
    for (const auto& g : b.groupNames)
    {
        if (g.first.first == a.dim - 1)
        {
            a.groupNames[{g.first.first, g.first.second + 100}] = prefix + g.second;
        }
    }
    return a;
}

//- One material "solid", joints kn, contact "penalty" (kc, friction)
inline fdem::solidSettings settings
(
    double E, double nu, double rho, double kn, double kc, double mu,
    double damping = 0, const std::string& model = "penalty"
)
{
    fdem::solidSettings s;
    fdem::materialSettings m;
    m.E = E; m.nu = nu; m.rho = rho; m.damping = damping;
    s.materials["solid"] = m;
    s.joints.kn = kn;
    s.contactModel = model;
    s.contactCoeffs.set("kc", kc);
    s.contactCoeffs.set("friction", mu);
    return s;
}

//- Linear momentum and sum of m|v| (for a relative error)
inline std::array<double, 4> momentum(const fdem::solid& s)
{
    std::array<double, 4> P{{0, 0, 0, 0}};
    for (int n = 0; n < s.nNodes(); ++n)
    {
        const double m = s.mass()[n];
        P[0] += m*s.vx()[n];
        P[1] += m*s.vy()[n];
        P[2] += m*s.vz()[n];
        P[3] += m*std::sqrt(s.vx()[n]*s.vx()[n] + s.vy()[n]*s.vy()[n]
            + s.vz()[n]*s.vz()[n]);
    }
    return P;
}

//- Mechanical energy kinetic + elastic + contact at the last step
inline double mechanical(const fdem::solid& s)
{
    const fdem::energies& e = s.energy();
    return e.kinetic + e.elastic() + e.contact;
}

} // End namespace fdemContactTest

#endif
