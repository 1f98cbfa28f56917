/*---------------------------------------------------------------------------*\
  fdemFoam: benchmark of the FDEM core

Application
    fdemBenchElementSteps

Description
    Element-steps per second of fdem::solid::step for 2D (triangles) and
    3D (tetrahedra) meshes of three sizes (the largest far beyond the
    last-level cache), with 1 and 2 OpenMP threads, beside a STREAM-style
    triad a = b + s c measured in the same run. Prints the estimated bytes
    moved per element-step (from the data layout, compulsory traffic of
    every array touched once per step, no write-allocate) and the fraction
    of the triad bandwidth reached, and the 2-thread/1-thread ratio. Then
    the stress laws side by side (material entry 'model'): element-steps
    per second with neoHookean over stVenantKirchhoff, 1 thread, the same
    meshes (what a scene pays for the law it picks).

Usage
    fdemBenchElementSteps [-quick]

\*---------------------------------------------------------------------------*/

#include "solid.H"
#include "structuredMesh.H"

#include <omp.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <vector>

namespace
{

double now()
{
    return std::chrono::duration<double>
        (std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Triad bandwidth [B/s] (24 B per index: 2 reads, 1 write)
double triad(int threads, size_t n)
{
    omp_set_num_threads(threads);
    std::vector<double> a(n), b(n), c(n);
    #pragma omp parallel for schedule(static)
    for (size_t i = 0; i < n; ++i) { a[i] = 0; b[i] = 1; c[i] = 2; }
    double best = 1e300;
    for (int r = 0; r < 5; ++r)
    {
        const double t0 = now();
        #pragma omp parallel for schedule(static)
        for (size_t i = 0; i < n; ++i) a[i] = b[i] + 3.0*c[i];
        best = std::min(best, now() - t0);
    }
    if (a[n/2] != 7.0) std::printf("triad check failed\n");
    return 24.0*n/best;
}

// Compulsory bytes per step of the data layout (see Description)
double bytesPerStep(const fdem::solid& s)
{
    const double d = s.dim(), nv = d + 1;
    const double nE = s.nElements(), nN = s.nNodes(), nJ = s.nJoints();
    const double elem = nE*(nv*d*8*3 + d*d*8 + 8 + 4);
    const double joint = nJ*(2*d*4 + 16 + 2*d*d*8 + d*d*8);
    const double gather = nN*(4 + 2*d*8) + 2*nJ*d*(4 + d*8);
    const double update = nN*(d*8*6 + 8 + 3);
    return elem + joint + gather + update;
}

struct result { double rate, bytes; };

result run
(
    const fdem::conformingMesh& m,
    const char* fixedGroup,
    int threads,
    double target,
    const char* model = "stVenantKirchhoff"
)
{
    omp_set_num_threads(threads);
    fdem::solidSettings set;
    fdem::materialSettings& mat = set.materials["solid"];
    mat.E = 50e9;
    mat.nu = 0.25;
    mat.rho = 2700;
    mat.damping = 1e3;
    mat.model = model;
    set.joints.kn = 10*50e9;
    set.boundaryConditions.push_back({fixedGroup, fdem::bcType::fixed});
    set.gravity = {0, -9.81, 0};
    fdem::solid s(m, set);
    const double dt = s.stableTimeStep();
    for (auto& v : s.vx()) v = 1e-3;
    s.step(dt);
    const int n = std::max(3, int(target/double(s.nElements())));
    const double t0 = now();
    for (int i = 0; i < n; ++i) s.step(dt);
    const double t = now() - t0;
    return {s.nElements()*double(n)/t, bytesPerStep(s)/s.nElements()};
}

} // End anonymous namespace


int main(int argc, char* argv[])
{
    const bool quick = argc > 1 && std::strcmp(argv[1], "-quick") == 0;
    const size_t nTriad = quick ? 4000000 : 40000000;   // 3 x 320 MB
    const double bw[3] = {0, triad(1, nTriad), triad(2, nTriad)};
    std::printf("STREAM-style triad (3 x %.0f MB): 1 thread %.2f GB/s, 2 threads %.2f GB/s\n\n",
        nTriad*8/1e6, bw[1]/1e9, bw[2]/1e9);

    struct cfg { int dim, n; };
    std::vector<cfg> list = quick
        ? std::vector<cfg>{{2, 20}, {2, 60}, {3, 6}, {3, 12}}
        : std::vector<cfg>{{2, 50}, {2, 300}, {2, 1000}, {3, 12}, {3, 40}, {3, 64}};
    const double target = quick ? 2e6 : 2e7;

    std::printf("%3s %9s %9s %8s %12s %12s %7s %7s %7s\n", "dim", "elements",
        "MB", "B/el-st", "1 thr el/s", "2 thr el/s", "%bw 1", "%bw 2", "2/1");
    for (const cfg& c : list)
    {
        const fdem::conformingMesh m = c.dim == 2
            ? fdem::rectangleMesh(1, 1, c.n, c.n)
            : fdem::boxMesh(1, 1, 1, c.n, c.n, c.n);
        const char* g = c.dim == 2 ? "bottom" : "ymin";
        const result r1 = run(m, g, 1, target);
        const result r2 = run(m, g, 2, target);
        const double nE = m.nCells();
        std::printf("%3d %9.0f %9.1f %8.0f %12.3e %12.3e %6.1f%% %6.1f%% %7.2f\n",
            c.dim, nE, r1.bytes*nE/1e6, r1.bytes, r1.rate, r2.rate,
            100*r1.rate*r1.bytes/bw[1], 100*r2.rate*r2.bytes/bw[2], r2.rate/r1.rate);
    }

    // The stress laws, 1 thread, best of 3 alternating runs each
    std::printf("\n%3s %9s %14s %14s %9s\n", "dim", "elements",
        "stVK el/s", "neoHookean el/s", "NH/stVK");
    for (const cfg& c : list)
    {
        const fdem::conformingMesh m = c.dim == 2
            ? fdem::rectangleMesh(1, 1, c.n, c.n)
            : fdem::boxMesh(1, 1, 1, c.n, c.n, c.n);
        const char* g = c.dim == 2 ? "bottom" : "ymin";
        double sv = 0, nh = 0;
        for (int r = 0; r < 3; ++r)
        {
            sv = std::max(sv, run(m, g, 1, target).rate);
            nh = std::max(nh, run(m, g, 1, target, "neoHookean").rate);
        }
        std::printf("%3d %9d %14.3e %14.3e %9.3f\n", c.dim, m.nCells(), sv, nh, nh/sv);
    }
    return 0;
}
