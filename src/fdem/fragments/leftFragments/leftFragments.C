/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)
\*---------------------------------------------------------------------------*/

#include "leftFragments.H"
#include "fragmentFinder.H"

#include <algorithm>
#include <cmath>
#include <cstddef>

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void fdem::leftFragments::build
(
    const fragmentInfo& f,
    const std::vector<double>& V0,
    const std::array<std::vector<double>, 3>& X0,
    const int dim
)
{
    dim_ = dim;
    nv_ = dim + 1;
    start_.assign(1, 0);
    elements_.clear();
    weight_.clear();
    volume_.clear();
    size_.clear();
    centroid0_.clear();
    hasLeft_.clear();
    nLeft_ = 0;
    if (f.nFragments < 2) return;

    std::vector<int> body(f.nFragments, -1);
    int nB = 0;
    for (int i = 0; i < f.nFragments; ++i)
    {
        if (f.detached[i]) body[i] = nB++;
    }
    if (nB == 0) return;

    const int nE = int(f.elementFragment.size());
    start_.assign(nB + 1, 0);
    for (int e = 0; e < nE; ++e)
    {
        const int b = body[f.elementFragment[e]];
        if (b >= 0) ++start_[b + 1];
    }
    for (int b = 0; b < nB; ++b) start_[b + 1] += start_[b];
    elements_.resize(start_[nB]);
    weight_.resize(start_[nB]);
    std::vector<int> fill(start_.begin(), start_.end() - 1);
    volume_.assign(nB, 0.0);
    size_.assign(nB, 0.0);
    centroid0_.assign(nB, {{0, 0, 0}});
    const double fact = dim == 2 ? 2 : 6;
    for (int e = 0; e < nE; ++e)
    {
        const int b = body[f.elementFragment[e]];
        if (b < 0) continue;
        const double v = V0[e];
        weight_[fill[b]] = v;
        elements_[fill[b]++] = e;
        volume_[b] += v;
        for (int k = 0; k < nv_; ++k)
        {
            for (int c = 0; c < 3; ++c)
            {
                centroid0_[b][c] += v*X0[c][e*nv_ + k]/nv_;
            }
        }
        size_[b] = std::max(size_[b], std::pow(fact*v, 1.0/dim));
    }
    for (int b = 0; b < nB; ++b)
    {
        for (int c = 0; c < 3; ++c) centroid0_[b][c] /= volume_[b];
    }
}


void fdem::leftFragments::update(const std::array<std::vector<double>, 3>& x)
{
    const int nB = int(start_.size()) - 1;
    hasLeft_.assign(nB > 0 ? nB : 0, 0);
    nLeft_ = 0;
    for (int b = 0; b < nB; ++b)
    {
        // The volume-weighted centroid, as fdem::solid::motion's
        std::array<double, 3> c{{0, 0, 0}};
        for (int i = start_[b]; i < start_[b + 1]; ++i)
        {
            const int e = elements_[i];
            for (int k = 0; k < nv_; ++k)
            {
                for (int d = 0; d < 3; ++d)
                {
                    c[d] += weight_[i]*x[d][size_t(e)*nv_ + k]/nv_;
                }
            }
        }
        double d2 = 0;
        for (int d = 0; d < 3; ++d)
        {
            const double dd = c[d]/volume_[b] - centroid0_[b][d];
            d2 += dd*dd;
        }
        hasLeft_[b] = std::sqrt(d2) > size_[b];
        nLeft_ += hasLeft_[b];
    }
}


void fdem::leftFragments::zero(std::array<std::vector<double>, 3>& f) const
{
    for (size_t b = 0; b < hasLeft_.size(); ++b)
    {
        if (!hasLeft_[b]) continue;
        for (int i = start_[b]; i < start_[b + 1]; ++i)
        {
            for (int k = 0; k < nv_; ++k)
            {
                const size_t n = size_t(elements_[i])*nv_ + k;
                for (int d = 0; d < dim_; ++d) f[d][n] = 0;
            }
        }
    }
}
