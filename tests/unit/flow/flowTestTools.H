/*---------------------------------------------------------------------------*\
  fdemFoam: unit tests of the pore-water flow (src/fdem/flow)

Description
    Shared helpers: the owned node of a mesh point, the joints along a
    line of a rectangle mesh.

\*---------------------------------------------------------------------------*/

#ifndef fdem_flowTestTools_H
#define fdem_flowTestTools_H

#include "solid.H"
#include "poreFlow.H"
#include "discretisation.H"
#include "structuredMesh.H"

#include <cmath>
#include <vector>

namespace fdemTest
{

constexpr double pi = 3.14159265358979323846;

//- An owned node at mesh point i
inline int nodeOfPoint(const fdem::discretisation& d, const int i)
{
    for (int n = 0; n < d.nNodes_; ++n)
    {
        if (d.nodePoint_[n] == i) return n;
    }
    return -1;
}

//- A drained porous rock (biotDrained): E, nu, rho 2000, its
//  permeability, porosity, grain modulus Ks and Forchheimer beta
inline fdem::materialSettings drainedRock
(
    const double E,
    const double nu,
    const double k,
    const double porosity,
    const double Ks,
    const double beta = 0
)
{
    fdem::materialSettings m;
    m.E = E; m.nu = nu; m.rho = 2000;
    m.poroModel = "biotDrained";
    m.poroCoeffs = fdem::modelCoeffs("biotDrainedCoeffs");
    m.poroCoeffs.set("permeability", k);
    m.poroCoeffs.set("porosity", porosity);
    m.poroCoeffs.set("Ks", Ks);
    if (beta > 0) m.poroCoeffs.set("forchheimer", beta);
    return m;
}


//- The mesh point nearest (x, y)
inline int pointAt(const fdem::conformingMesh& m, const double x, const double y)
{
    int best = -1;
    double d2 = HUGE_VAL;
    for (int i = 0; i < m.nPoints(); ++i)
    {
        const double r = (m.x[i] - x)*(m.x[i] - x) + (m.y[i] - y)*(m.y[i] - y);
        if (r < d2) { d2 = r; best = i; }
    }
    return best;
}

//- Joints (2D) whose two points lie on y = y0 within |x| <= xMax
inline std::vector<int> jointsOnLine
(
    const fdem::discretisation& d,
    const double y0,
    const double xMin,
    const double xMax
)
{
    std::vector<int> js;
    const double tol = 1e-9;
    for (int j = 0; j < d.nJoints_; ++j)
    {
        bool on = true;
        for (int p = 0; p < 2; ++p)
        {
            const int a = d.jointNodes_[(j*2 + p)*2];
            on = on && std::abs(d.X0_[1][a] - y0) < tol
              && d.X0_[0][a] >= xMin - tol && d.X0_[0][a] <= xMax + tol;
        }
        if (on) js.push_back(j);
    }
    return js;
}

} // End namespace fdemTest

#endif
