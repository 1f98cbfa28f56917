/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)
\*---------------------------------------------------------------------------*/

#include "contactSearch.H"
#include "error.H"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace
{

// Fewest list entries worth a thread team (light per-entry work)
constexpr int minParallel = 4096;

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * //

fdem::contactSearch::contactSearch(const int dim, const double buffer)
:
    dim_(dim),
    buffer_(buffer),
    cellSize_(0),
    invalid_(true),
    nDetections_(0)
{
    if (dim_ != 2 && dim_ != 3)
    {
        throw error(msg("contactSearch dim = ", dim_, ": allowed 2 or 3"));
    }
    if (!(buffer_ > 0) || !std::isfinite(buffer_))
    {
        throw error(msg("contact search buffer = ", buffer_,
            ": allowed > 0 [m]"));
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * //

double fdem::contactSearch::maxDisplacement
(
    const std::array<std::vector<double>, 3>& x
) const
{
    const int nv = dim_ + 1;
    const int nE = int(elements_.size());
    const int D = dim_;
    double m2 = 0;

    // max is exact in any order: thread-independent
    #pragma omp parallel for schedule(static) reduction(max:m2) \
        if(nE >= minParallel)
    for (int i = 0; i < nE; ++i)
    {
        const int e = elements_[i];
        for (int k = 0; k < nv; ++k)
        {
            const int n = e*nv + k;
            double d2 = 0;
            for (int c = 0; c < D; ++c)
            {
                const double d = x[c][n] - xDetect_[c][size_t(i)*nv + k];
                d2 += d*d;
            }
            m2 = std::max(m2, d2);
        }
    }
    return std::sqrt(m2);
}


bool fdem::contactSearch::update
(
    const std::array<std::vector<double>, 3>& x,
    const std::vector<int>& elements
)
{
    if
    (
        invalid_ || elements != elements_
     || maxDisplacement(x) > 0.5*buffer_
    )
    {
        detect(x, elements);
        return true;
    }
    return false;
}


void fdem::contactSearch::detect
(
    const std::array<std::vector<double>, 3>& x,
    const std::vector<int>& elements
)
{
    const int nv = dim_ + 1;
    const int D = dim_;
    const int nE = int(elements.size());
    elements_ = elements;
    invalid_ = false;
    ++nDetections_;
    pairs_.clear();

    for (auto& c : xDetect_) c.resize(size_t(nE)*nv);
    std::vector<double> lo[3], hi[3];
    for (int c = 0; c < 3; ++c)
    {
        lo[c].assign(nE, 0.0);
        hi[c].assign(nE, 0.0);
    }

    // Boxes, positions at detection, largest extent
    double ext = 0;
    #pragma omp parallel for schedule(static) reduction(max:ext) \
        if(nE >= minParallel)
    for (int i = 0; i < nE; ++i)
    {
        const int e = elements[i];
        for (int c = 0; c < D; ++c)
        {
            double l = x[c][e*nv], h = l;
            for (int k = 0; k < nv; ++k)
            {
                const double v = x[c][e*nv + k];
                xDetect_[c][size_t(i)*nv + k] = v;
                l = std::min(l, v);
                h = std::max(h, v);
            }
            lo[c][i] = l;
            hi[c][i] = h;
            ext = std::max(ext, h - l);
        }
    }
    if (nE < 2) return;
    cellSize_ = ext + buffer_;

    // Cell of each box centre, hashed into ~2n buckets (power of two)
    std::vector<std::array<long long, 3>> cell(nE);
    size_t nB = 1;
    while (nB < size_t(2*nE)) nB <<= 1;
    const size_t mask = nB - 1;
    auto hash = [mask](const std::array<long long, 3>& k)
    {
        std::uint64_t h = std::uint64_t(k[0])*0x9E3779B97F4A7C15ull;
        h ^= std::uint64_t(k[1])*0xC2B2AE3D27D4EB4Full + (h >> 29);
        h ^= std::uint64_t(k[2])*0x165667B19E3779F9ull + (h >> 31);
        h ^= h >> 33;
        return size_t(h) & mask;
    };
    std::vector<int> start(nB + 1, 0), item(nE);
    std::vector<size_t> bucket(nE);
    for (int i = 0; i < nE; ++i)
    {
        std::array<long long, 3> k{{0, 0, 0}};
        for (int c = 0; c < D; ++c)
        {
            k[c] = static_cast<long long>
            (
                std::floor(0.5*(lo[c][i] + hi[c][i])/cellSize_)
            );
        }
        cell[i] = k;
        bucket[i] = hash(k);
        ++start[bucket[i] + 1];
    }
    for (size_t b = 0; b < nB; ++b) start[b + 1] += start[b];
    {
        std::vector<int> fill(start.begin(), start.end() - 1);
        for (int i = 0; i < nE; ++i) item[fill[bucket[i]]++] = i;
    }

    // Candidates of list entry i: partners j > i in the 3^dim cells
    const double buf = buffer_;
    auto scan = [&](const int i, auto&& emit)
    {
        const int rz = D == 3 ? 1 : 0;
        for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -rz; dz <= rz; ++dz)
        {
            const std::array<long long, 3> k
                {{cell[i][0] + dx, cell[i][1] + dy, cell[i][2] + dz}};
            const size_t b = hash(k);
            for (int q = start[b]; q < start[b + 1]; ++q)
            {
                const int j = item[q];
                if (j <= i || cell[j] != k) continue;
                bool near = true;
                for (int c = 0; c < D && near; ++c)
                {
                    near = lo[c][j] - hi[c][i] <= buf
                        && lo[c][i] - hi[c][j] <= buf;
                }
                if (near) emit(j);
            }
        }
    };

    std::vector<int> count(nE + 1, 0);
    #pragma omp parallel for schedule(dynamic, 256) if(nE >= minParallel)
    for (int i = 0; i < nE; ++i)
    {
        int n = 0;
        scan(i, [&](int) { ++n; });
        count[i + 1] = n;
    }
    for (int i = 0; i < nE; ++i) count[i + 1] += count[i];
    pairs_.resize(count[nE]);
    #pragma omp parallel for schedule(dynamic, 256) if(nE >= minParallel)
    for (int i = 0; i < nE; ++i)
    {
        int p = count[i];
        const int e = elements[i];
        scan(i, [&](int j) { pairs_[p++] = {{e, elements[j]}}; });
        std::sort(pairs_.begin() + count[i], pairs_.begin() + count[i + 1]);
    }
}


// ************************************************************************* //
