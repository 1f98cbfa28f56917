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
    jointLaw; one law per joint class (grain-based model: intra-grain and
    inter-grain joints), per-pair history in jointPairState.

\*---------------------------------------------------------------------------*/

#ifndef fdem_jointKernel_H
#define fdem_jointKernel_H

#include "discretisation.H"
#include "deterministicSum.H"
#include "jointLaw.H"
#include "jointFrame.H"

#include <cmath>

namespace fdem
{

//- Per-joint inputs and outputs of pass 1 (nullptr: absent)
struct jointKernelData
{
    //- Class (index into the laws) of each joint; nullptr: all class 0
    const unsigned char* jointClass = nullptr;

    //- Broken flags per joint: a broken joint transmits nothing
    const char* broken = nullptr;

    //- alpha p per element [Pa] (pore pressure), for the effective stress
    const double* elementAlphaP = nullptr;

    //- Per joint: the crack carries water (fdem::poreFlow), whose
    //  pressure pushes its faces on its own: its law sees no alpha p (the
    //  bond's traction is then the effective one). nullptr: none
    const char* wet = nullptr;

    //- Per-pair history (laws that can break); nullptr: none kept
    jointPairState* state = nullptr;

    //- Output per joint: failure mode (1, 2, 3) if the joint broke in
    //  this evaluation, else left as it is (laws that can break)
    signed char* breaking = nullptr;

    //- In-situ stress carried by each joint (6 per joint: xx yy zz xy yz
    //  xz, the mean of its two elements' initial stress); nullptr: none.
    //  The joint then carries the traction t0 = S0 n at zero opening: its
    //  law sees the opening plus the offset h (t0_n n/kn + t0_t/kt), and
    //  the stored energy is counted from that pre-stressed state, so a
    //  body with initialStress and matching boundary loads starts in
    //  equilibrium. invKn, invKt: 1/kn, 1/kt per joint class [1/Pa].
    const double* jointS0 = nullptr;
    double invKn[2] = {0, 0};
    double invKt[2] = {0, 0};
};


//- Pass 1: pair forces into buf; returns the joint elastic energy, the
//  energy dissipated by damage in this evaluation (incl. the stored energy
//  of joints breaking now, less its compression), the number of joints
//  breaking now and the compression energy they held. A joint breaks when
//  one of its pairs reaches D >= 1; it then transmits nothing from this
//  evaluation on and its stored energy is released: dissipated, its
//  compression not as fracture. The contact that takes over does not
//  take that energy over (fdem::contact: a pair enters with its overlap
//  as its reference), since released as a spring it made shattering
//  fragments gain energy, the more the stiffer the contact.
template<int Dim, class Law>
inline std::array<double, 4> jointPairForces
(
    const discretisation& d,
    const Law* const* laws,
    const jointKernelData& in,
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
    constexpr int nv = Dim + 1;

    return chunkedLoop<4>
    (
        d.nJoints_,
        [&](const int j, std::array<double, 4>& acc)
        {
            if (in.broken && in.broken[j])
            {
                for (int p = 0; p < Dim; ++p)
                {
                    const int s = j*Dim + p;
                    bx[s] = 0;
                    by[s] = 0;
                    if constexpr (Dim == 3) bz[s] = 0;
                }
                return;
            }
            const Law& law = *laws[in.jointClass ? in.jointClass[j] : 0];
            double delta[Dim][3], n[3];
            jointFrame<Dim>(jn, j, xx, xy, xz, delta, n);
            double alphaP = 0;
            if (in.elementAlphaP && !(in.wet && in.wet[j]))
            {
                alphaP = 0.5*
                (
                    in.elementAlphaP[jn[j*Dim*2]/nv]
                  + in.elementAlphaP[jn[j*Dim*2 + 1]/nv]
                );
            }
            const double w = d.jointArea_[j]/Dim;
            const double h = d.jointSize_[j];
            double e = 0, diss = 0;
            if (in.jointS0)
            {
                // Pre-stress offset of the opening (current normal)
                const double* S = in.jointS0 + size_t(j)*6;
                const double t0[3] =
                {
                    S[0]*n[0] + S[3]*n[1] + S[5]*n[2],
                    S[3]*n[0] + S[1]*n[1] + S[4]*n[2],
                    S[5]*n[0] + S[4]*n[1] + S[2]*n[2]
                };
                const double t0n = t0[0]*n[0] + t0[1]*n[1] + t0[2]*n[2];
                const int k = in.jointClass ? in.jointClass[j] : 0;
                double e0 = t0n*t0n*in.invKn[k];
                for (int c = 0; c < Dim; ++c)
                {
                    const double tt = t0[c] - t0n*n[c];
                    const double off =
                        h*(t0n*n[c]*in.invKn[k] + tt*in.invKt[k]);
                    for (int p = 0; p < Dim; ++p) delta[p][c] += off;
                    e0 += tt*tt*in.invKt[k];
                }
                // Energy from the pre-stressed state: minus the stored
                // energy at zero opening (elastic part), per pair
                e -= Dim*0.5*h*e0;
            }
            int brokenPair = -1;
            jointPairState dummy;
            double eCompression = 0;
            for (int p = 0; p < Dim; ++p)
            {
                const int s = j*Dim + p;
                jointPairState& st = in.state ? in.state[s] : dummy;
                double t[3], dp;
                e += law.traction(delta[p], n, h, alphaP, st, t, dp);
                diss += dp;
                eCompression += law.compressionEnergy(delta[p], n, h);
                if (brokenPair < 0 && st.D >= 1) brokenPair = p;
                bx[s] = w*t[0];
                by[s] = w*t[1];
                if constexpr (Dim == 3) bz[s] = w*t[2];
            }
            if (brokenPair >= 0)
            {
                // Broken now: nothing transmitted, stored energy released
                // as dissipation, its compression (a penalty's, not a
                // crack's) apart
                for (int p = 0; p < Dim; ++p)
                {
                    const int s = j*Dim + p;
                    bx[s] = 0;
                    by[s] = 0;
                    if constexpr (Dim == 3) bz[s] = 0;
                }
                if (in.breaking)
                {
                    in.breaking[j] = static_cast<signed char>
                    (
                        law.mode(in.state[j*Dim + brokenPair])
                    );
                }
                const double eC = w*std::min
                (
                    std::max(eCompression, 0.0), std::max(e, 0.0)
                );
                acc[1] += w*(diss + e) - eC;
                acc[2] += 1;
                acc[3] += eC;
            }
            else
            {
                acc[0] += w*e;
                acc[1] += w*diss;
            }
        }
    );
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

    #pragma omp parallel for schedule(static) if(n >= minParallelChunks*loopChunk)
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
