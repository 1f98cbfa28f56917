/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)

Function
    fdem::jointKernel

Description
    Joint forces without atomics, in two passes:
      1. per joint (parallel): pair openings, current facet normal (from
         the pair midpoints), traction from the law, nodal quadrature with
         weight area/dim -> force on node a of each pair, into a per-pair
         buffer (node b gets minus it);
      2. per node (parallel): gather the pair forces through the
         node -> pair CSR list, in fixed order.
    Law is the concrete law type where known (devirtualised), else
    jointLaw.

\*---------------------------------------------------------------------------*/

#ifndef fdem_jointKernel_H
#define fdem_jointKernel_H

#include "discretisation.H"
#include "deterministicSum.H"

#include <cmath>

namespace fdem
{

//- Pass 1: pair forces into buf; returns the joint elastic energy
template<int Dim, class Law>
inline double jointPairForces
(
    const discretisation& d,
    Law& law,
    const std::array<std::vector<double>, 3>& x,
    std::array<std::vector<double>, 3>& buf
)
{
    const int* jn = d.jointNodes_.data();
    const double* xx = x[0].data();
    const double* xy = x[1].data();
    const double* xz = x[2].data();
    double* bx = buf[0].data();
    double* by = buf[1].data();
    double* bz = buf[2].data();

    const auto sums = chunkedLoop<1>
    (
        d.nJoints_,
        [&](const int j, std::array<double, 1>& acc)
        {
            double m[Dim][3], delta[Dim][3];
            for (int p = 0; p < Dim; ++p)
            {
                const int a = jn[(j*Dim + p)*2], b = jn[(j*Dim + p)*2 + 1];
                m[p][0] = 0.5*(xx[a] + xx[b]);
                m[p][1] = 0.5*(xy[a] + xy[b]);
                m[p][2] = Dim == 3 ? 0.5*(xz[a] + xz[b]) : 0.0;
                delta[p][0] = xx[b] - xx[a];
                delta[p][1] = xy[b] - xy[a];
                delta[p][2] = Dim == 3 ? xz[b] - xz[a] : 0.0;
            }
            double n[3];
            if constexpr (Dim == 2)
            {
                n[0] = m[1][1] - m[0][1];
                n[1] = -(m[1][0] - m[0][0]);
                n[2] = 0;
            }
            else
            {
                const double u[3] =
                    {m[1][0] - m[0][0], m[1][1] - m[0][1], m[1][2] - m[0][2]};
                const double w[3] =
                    {m[2][0] - m[0][0], m[2][1] - m[0][1], m[2][2] - m[0][2]};
                n[0] = u[1]*w[2] - u[2]*w[1];
                n[1] = u[2]*w[0] - u[0]*w[2];
                n[2] = u[0]*w[1] - u[1]*w[0];
            }
            const double nn = std::sqrt(n[0]*n[0] + n[1]*n[1] + n[2]*n[2]);
            if (nn > 0)
            {
                n[0] /= nn; n[1] /= nn; n[2] /= nn;
            }
            const double w = d.jointArea_[j]/Dim;
            const double h = d.jointSize_[j];
            double e = 0;
            for (int p = 0; p < Dim; ++p)
            {
                double t[3];
                e += law.traction(j*Dim + p, delta[p], n, h, t);
                const int s = j*Dim + p;
                bx[s] = w*t[0];
                by[s] = w*t[1];
                if constexpr (Dim == 3) bz[s] = w*t[2];
            }
            acc[0] += w*e;
        }
    );
    return sums[0];
}


//- Pass 2: add the pair forces to the node forces f
template<int Dim>
inline void jointGather
(
    const discretisation& d,
    const std::array<std::vector<double>, 3>& buf,
    std::array<std::vector<double>, 3>& f
)
{
    const int* start = d.nodePairStart_.data();
    const int* pair = d.nodePair_.data();
    const int n = d.nNodes_;

    #pragma omp parallel for schedule(static)
    for (int i = 0; i < n; ++i)
    {
        double s[Dim] = {};
        for (int k = start[i]; k < start[i + 1]; ++k)
        {
            const int slot = pair[k] >> 1;
            const double sign = (pair[k] & 1) ? -1.0 : 1.0;
            for (int c = 0; c < Dim; ++c) s[c] += sign*buf[c][slot];
        }
        for (int c = 0; c < Dim; ++c) f[c][i] += s[c];
    }
}

} // End namespace fdem

#endif
