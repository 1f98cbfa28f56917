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
    Run per joint class over its joints (a jointList) with the class's
    concrete law (jointLawKernel<Law>: the law's traction inlined), the
    per-pair history the law's own (Law::pairState, stateStride doubles a
    pair in one flat array).

\*---------------------------------------------------------------------------*/

#ifndef fdem_jointKernel_H
#define fdem_jointKernel_H

#include "discretisation.H"
#include "deterministicSum.H"
#include "jointLaw.H"
#include "jointFrame.H"

#include <cmath>
#include <type_traits>

namespace fdem
{

//- Per-joint inputs and outputs of pass 1 (nullptr: absent)
struct jointKernelData
{
    //- Broken flags per joint: a broken joint transmits nothing
    const char* broken = nullptr;

    //- alpha p per element [Pa] (pore pressure), for the effective stress
    const double* elementAlphaP = nullptr;

    //- Per joint: the crack carries water (fdem::poreFlow), whose
    //  pressure pushes its faces on its own: its law sees no alpha p (the
    //  bond's traction is then the effective one). nullptr: none
    const char* wet = nullptr;

    //- Per-pair history, stateStride doubles a pair (pair p of joint j at
    //  (j dim + p) stateStride), each law reading its own stateSize() of
    //  them; nullptr: no law of the solid keeps any
    double* state = nullptr;
    int stateStride = 0;

    //- Output per joint: failure mode (1, 2, 3) if the joint broke in
    //  this evaluation, else left as it is (laws that can break)
    signed char* breaking = nullptr;

    //- In-situ stress carried by each joint (6 per joint: xx yy zz xy yz
    //  xz, the mean of its two elements' initial stress); nullptr: none.
    //  The joint then carries the traction t0 = S0 n at zero opening: its
    //  law sees the opening plus its offset (jointLaw::inSituOffset), and
    //  the stored energy is counted from that pre-stressed state, so a
    //  body with initialStress and matching boundary loads starts in
    //  equilibrium.
    const double* jointS0 = nullptr;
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
    const Law& law,
    const jointKernelData& in,
    const jointList& joints,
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
        joints.n,
        [&](const int i, std::array<double, 4>& acc)
        {
            const int j = joints[i];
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
                // (in 2D in the plane: an out-of-plane shear pre-stress
                // loads no joint)
                const double t0[3] =
                {
                    S[0]*n[0] + S[3]*n[1] + S[5]*n[2],
                    S[3]*n[0] + S[1]*n[1] + S[4]*n[2],
                    Dim == 2 ? 0.0 : S[5]*n[0] + S[4]*n[1] + S[2]*n[2]
                };
                double off[3], e0;
                law.inSituOffset(t0, n, h, off, e0);
                for (int c = 0; c < Dim; ++c)
                {
                    for (int p = 0; p < Dim; ++p) delta[p][c] += off[c];
                }
                // Energy from the pre-stressed state: minus the stored
                // energy at zero opening (elastic part), per pair
                e -= Dim*e0;
            }
            int brokenPair = -1;
            double eCompression = 0;
            for (int p = 0; p < Dim; ++p)
            {
                const int s = j*Dim + p;
                auto&& st = Law::stateOf
                (
                    in.state ? in.state + size_t(s)*in.stateStride : nullptr
                );
                double t[3], dp;
                e += law.traction(delta[p], n, h, alphaP, st, t, dp);
                diss += dp;
                eCompression += law.compressionEnergy(delta[p], n, h);
                if (brokenPair < 0 && Law::damageOf(st) >= 1) brokenPair = p;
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
                        law.modeOf
                        (
                            Law::stateOf
                            (
                                in.state + size_t(j*Dim + brokenPair)
                               *in.stateStride
                            )
                        )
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

//- Base of a concrete joint law Law (final, deriving from it): the
//  jointLaw interface from Law's inline members, the kernel run with Law.
//  Law provides: pairState (a struct of doubles, empty for no history),
//  static pairState stateOf(double*) (a reference into the state array,
//  or a value for an empty state), static damageOf(const pairState&),
//  modeOf(const pairState&), traction(..., pairState&, ...),
//  compressionEnergy(delta, n, h), inSituOffset(...)
template<class Law>
class jointLawKernel
:
    public jointLaw
{
    const Law& law() const { return static_cast<const Law&>(*this); }

public:

    int stateSize() const override
    {
        using S = typename Law::pairState;
        static_assert
        (
            std::is_empty<S>::value || sizeof(S) % sizeof(double) == 0,
            "a joint law's pair state is a struct of doubles"
        );
        return std::is_empty<S>::value ? 0 : int(sizeof(S)/sizeof(double));
    }

    double damage(const double* state) const override
    {
        return Law::damageOf(Law::stateOf(const_cast<double*>(state)));
    }

    failureMode mode(const double* state) const override
    {
        return law().modeOf(Law::stateOf(const_cast<double*>(state)));
    }

    std::array<double, 4> pairForces
    (
        const int dim,
        const discretisation& d,
        const jointKernelData& in,
        const jointList& joints,
        const std::array<std::vector<double>, 3>& x,
        std::array<std::vector<double>, 3>& buf
    ) const override
    {
        return dim == 2
          ? jointPairForces<2>(d, law(), in, joints, x, buf)
          : jointPairForces<3>(d, law(), in, joints, x, buf);
    }
};

} // End namespace fdem

#endif
