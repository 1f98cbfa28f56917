/*---------------------------------------------------------------------------*\
  fdemFoam: benchmark

Application
    fdemBenchStability

Description
    Stability map of the solid's explicit step (issue 11 part 3): for
    kn/E = 1, 10, 100, 1000 (elastic joints, kt = kn), 2D (8 x 4 squares of
    2 triangles) and 3D (3 x 2 x 2 cubes of 6 tetrahedra), E = 19.5 GPa,
    nu = 0.265, rho = 2000 kg/m^3, 1 mm elements, no damping:
      - the report's eq. 11, sqrt(V rho/max(E, kn)), with V^(1/dim) as
        its length (V_min the smallest element volume, its area in 2D: as
        written, sqrt(V ...) is no time in 3D);
      - the solid's estimate at safetyFactor 1 (solid.C
        estimateCriticalStep: h_min/sqrt(dim) sqrt(rho/(M + k)));
      - the exact critical step 2/omega_max of the linearised system
        (power iteration, as tests/unit/core/coreTestTools.H);
      - the largest stable step measured: runs of central differences
        (leapfrog, the solid's own scheme) of nSteps steps from a random
        perturbation of 1e-9 of the element size, the solid's forces (a
        step from rest is the force evaluation, so that steps above the
        solid's own limit, which it refuses, can be run), bisected to
        1e-4: stable when the largest displacement stays below 100 times
        the initial one.
    The largest stable safetyFactor is the measured step over the
    estimate. Prints a Markdown table.

Usage
    fdemBenchStability [nSteps (4000)]

\*---------------------------------------------------------------------------*/

#include "solid.H"
#include "structuredMesh.H"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace
{

fdem::solidSettings settings(double E, double kn)
{
    fdem::solidSettings s;
    fdem::materialSettings m;
    m.E = E; m.nu = 0.265; m.rho = 2000;
    s.materials["solid"] = m;
    s.joints.kn = kn;
    s.joints.kt = kn;
    s.safetyFactor = 1;
    return s;
}


//- M^-1 f at positions x (velocities zero): one solid step from rest of
//  length dt0 is v = dt0 f/m
void acceleration
(
    fdem::solid& s, const std::vector<double> x[3], double dt0,
    std::vector<double> a[3]
)
{
    std::vector<double>* xs[3] = {&s.x(), &s.y(), &s.z()};
    std::vector<double>* vs[3] = {&s.vx(), &s.vy(), &s.vz()};
    for (int c = 0; c < 3; ++c)
    {
        *xs[c] = x[c];
        std::fill(vs[c]->begin(), vs[c]->end(), 0.0);
    }
    s.step(dt0);
    for (int c = 0; c < 3; ++c)
    {
        a[c].resize(x[c].size());
        for (size_t i = 0; i < a[c].size(); ++i) a[c][i] = (*vs[c])[i]/dt0;
    }
}


//- Perturbation of the rest positions (deterministic)
void perturbed(const fdem::solid& s, double amp, std::vector<double> x[3])
{
    x[0] = s.X0(); x[1] = s.Y0(); x[2] = s.Z0();
    for (int c = 0; c < s.dim(); ++c)
    {
        for (size_t i = 0; i < x[c].size(); ++i)
        {
            x[c][i] += amp*std::sin(1.3*(i + 7*c) + 0.7*(i + 7*c)*(i + 7*c));
        }
    }
}


//- A leapfrog run of nSteps at dt: bounded?
bool stable(fdem::solid& s, double dt, double dt0, double amp, long nSteps)
{
    std::vector<double> x[3], v[3], a[3];
    perturbed(s, amp, x);
    for (int c = 0; c < 3; ++c) v[c].assign(x[c].size(), 0.0);
    const std::vector<double>* X[3] = {&s.X0(), &s.Y0(), &s.Z0()};
    for (long n = 0; n < nSteps; ++n)
    {
        acceleration(s, x, dt0, a);
        double u = 0;
        for (int c = 0; c < s.dim(); ++c)
        {
            for (size_t i = 0; i < x[c].size(); ++i)
            {
                v[c][i] += dt*a[c][i];
                x[c][i] += dt*v[c][i];
                u = std::max(u, std::abs(x[c][i] - (*X[c])[i]));
            }
        }
        if (!(u < 100*amp)) return false;
    }
    return true;
}


//- 2/omega_max by power iteration on M^-1 K
double exactCriticalStep(fdem::solid& s, double dt0, double amp)
{
    std::vector<double> x[3], a[3], u[3];
    perturbed(s, 1, u);
    const std::vector<double>* X[3] = {&s.X0(), &s.Y0(), &s.Z0()};
    for (int c = 0; c < 3; ++c)
    {
        for (size_t i = 0; i < u[c].size(); ++i) u[c][i] -= (*X[c])[i];
    }
    double lambda = 0;
    for (int it = 0; it < 400; ++it)
    {
        double nrm = 0;
        for (int c = 0; c < s.dim(); ++c) for (double w : u[c]) nrm += w*w;
        nrm = std::sqrt(nrm);
        for (int c = 0; c < 3; ++c)
        {
            x[c] = *X[c];
            for (size_t i = 0; i < x[c].size(); ++i)
            {
                u[c][i] /= nrm;
                if (c < s.dim()) x[c][i] += amp*u[c][i];
            }
        }
        acceleration(s, x, dt0, a);
        double num = 0;
        for (int c = 0; c < s.dim(); ++c)
        {
            for (size_t i = 0; i < u[c].size(); ++i)
            {
                const double w = -a[c][i]/amp;
                num += w*u[c][i];
                u[c][i] = w;
            }
        }
        lambda = num;
    }
    return 2/std::sqrt(lambda);
}

} // End anonymous namespace


int main(int argc, char* argv[])
{
    const long nSteps = argc > 1 ? std::atol(argv[1]) : 4000;
    const double E = 19.5e9, h = 1e-3, amp = 1e-9*h;
    std::printf("| dim | kn/E | eq. 11, V^(1/dim) sqrt(rho/max(E, kn)) [s] | estimate, safetyFactor 1 [s] "
        "| exact 2/omega_max [s] | largest stable, measured [s] | largest stable "
        "safetyFactor | measured / eq. 11 |\n"
        "|---|---|---|---|---|---|---|---|\n");
    for (int dim = 2; dim <= 3; ++dim)
    {
        for (const double r : {1.0, 10.0, 100.0, 1000.0})
        {
            fdem::conformingMesh m = dim == 2
                ? fdem::rectangleMesh(8*h, 4*h, 8, 4)
                : fdem::boxMesh(3*h, 2*h, 2*h, 3, 2, 2);
            fdem::solid s(m, settings(E, r*E));
            const double est = s.stableTimeStep();
            double Vmin = 1e300;
            for (const double V : s.elementVolume()) Vmin = std::min(Vmin, V);
            const double eq11 =
                std::pow(Vmin, 1.0/dim)*std::sqrt(2000/std::max(E, r*E));
            const double dt0 = 0.5*est;
            const double exact = exactCriticalStep(s, dt0, amp);
            double lo = 0.5*est, hi = 4*est;
            if (!stable(s, lo, dt0, amp, nSteps))
            {
                std::printf("| %d | %g | unstable at 0.5 x the estimate |\n", dim, r);
                continue;
            }
            while (hi - lo > 1e-4*lo)
            {
                const double mid = 0.5*(lo + hi);
                (stable(s, mid, dt0, amp, nSteps) ? lo : hi) = mid;
            }
            std::printf("| %d | %g | %.4g | %.4g | %.4g | %.4g | %.3f | %.3f |\n",
                dim, r, eq11, est, exact, lo, lo/est, lo/eq11);
            std::fflush(stdout);
        }
    }
    return 0;
}
