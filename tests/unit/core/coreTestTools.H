/*---------------------------------------------------------------------------*\
  fdemFoam: unit tests of the FDEM core

Description
    Shared helpers of the core tests: settings, static relaxation, the
    exact critical step by power iteration.

\*---------------------------------------------------------------------------*/

#ifndef fdem_coreTestTools_H
#define fdem_coreTestTools_H

#include "solid.H"
#include "structuredMesh.H"

#include <cmath>
#include <vector>

namespace fdemTest
{

//- Settings with one material "solid"
inline fdem::solidSettings settings
(
    double E, double nu, double rho, double kn,
    double mu = 0, double alpha = 0
)
{
    fdem::solidSettings s;
    fdem::materialSettings m;
    m.E = E; m.nu = nu; m.rho = rho; m.damping = mu; m.massDamping = alpha;
    s.materials["solid"] = m;
    s.joints.kn = kn;
    return s;
}

//- Max |v| over all nodes
inline double maxSpeed(const fdem::solid& s)
{
    double v = 0;
    for (int n = 0; n < s.nNodes(); ++n)
    {
        v = std::max(v, std::sqrt(s.vx()[n]*s.vx()[n] + s.vy()[n]*s.vy()[n]
            + s.vz()[n]*s.vz()[n]));
    }
    return v;
}

//- Step until the kinetic energy has decayed: relative change of a
//  monitored quantity q() below tol over a window, or maxSteps
template<class Q>
inline long relax(fdem::solid& s, Q q, double tol, long maxSteps, int window = 200)
{
    const double dt = s.stableTimeStep();
    double last = q();
    for (long i = 1; i <= maxSteps; ++i)
    {
        s.step(dt);
        if (i % window == 0)
        {
            const double now = q();
            if (std::abs(now - last) <= tol*std::abs(now)) return i;
            last = now;
        }
    }
    return maxSteps;
}

//- Exact critical step 2/omega_max of the linearised, undamped system by
//  power iteration, using one step from rest as the force evaluation
inline double criticalStep(fdem::solid& s, int iters = 300)
{
    const int n = s.nNodes(), d = s.dim();
    std::vector<double> X[3] = {s.X0(), s.Y0(), s.Z0()};
    std::vector<double> u(size_t(n)*d);
    for (size_t i = 0; i < u.size(); ++i) u[i] = std::sin(1.3*i + 0.7*i*i);
    const double dt = s.stableTimeStep();
    const double eps = 1e-9;
    double lambda = 0;
    for (int it = 0; it < iters; ++it)
    {
        double nu = 0;
        for (double a : u) nu += a*a;
        nu = std::sqrt(nu);
        for (double& a : u) a /= nu;
        std::vector<double>* xs[3] = {&s.x(), &s.y(), &s.z()};
        std::vector<double>* vs[3] = {&s.vx(), &s.vy(), &s.vz()};
        for (int i = 0; i < n; ++i)
        {
            for (int c = 0; c < d; ++c)
            {
                (*xs[c])[i] = X[c][i] + eps*u[size_t(i)*d + c];
                (*vs[c])[i] = 0;
            }
        }
        s.step(dt);
        // v = dt f/m = -dt eps (M^-1 K u)
        double num = 0;
        std::vector<double> w(u.size());
        for (int i = 0; i < n; ++i)
        {
            for (int c = 0; c < d; ++c)
            {
                w[size_t(i)*d + c] = -(*vs[c])[i]/(dt*eps);
            }
        }
        for (size_t i = 0; i < u.size(); ++i) num += w[i]*u[i];
        lambda = num;
        u = w;
    }
    for (int i = 0; i < n; ++i)
    {
        s.x()[i] = X[0][i]; s.y()[i] = X[1][i]; s.z()[i] = X[2][i];
        s.vx()[i] = 0; s.vy()[i] = 0; s.vz()[i] = 0;
    }
    return 2/std::sqrt(lambda);
}

} // End namespace fdemTest

#endif
