/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)
\*---------------------------------------------------------------------------*/

#include "contact.H"

#include "error.H"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>

namespace
{

// Pairs per chunk of the pair loop (most candidate pairs are rejected by
// their boxes in ~0.1 us, touching ones cost ~1 us), the fewest chunks
// worth a thread team (its start and barrier cost more than small work,
// far more when another process holds a core), and the fewest active
// elements worth one for the gather
constexpr int pairChunk = 512;
constexpr int minChunks = 4;
constexpr int minGather = 512;

// Default search buffer: a quarter of the mean smallest altitude, so that
// re-detection is needed about every h/8 of motion
double defaultBuffer(const fdem::discretisation& d)
{
    double s = 0;
    for (const double h : d.minAltitude_) s += h;
    return 0.25*s/std::max(1, d.nElements_);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * //

fdem::contact::contact
(
    const discretisation& d,
    const std::string& type,
    const modelCoeffs& coeffs
)
:
    disc_(d),
    dim_(d.dim_),
    model_(contactModel::New(type, coeffs)),
    search_
    (
        d.dim_,
        model_->buffer() > 0 ? model_->buffer() : defaultBuffer(d)
    ),
    nTouching_(0),
    pairsDetection_(-1)
{
    updateTopology(std::vector<char>());
}


fdem::contact::~contact() = default;


// * * * * * * * * * * * * * * * * Topology  * * * * * * * * * * * * * * * //

void fdem::contact::updateTopology(const std::vector<char>& jointBroken)
{
    const discretisation& d = disc_;
    const int nv = dim_ + 1;
    const int nE = d.nElements_;
    if (!jointBroken.empty() && int(jointBroken.size()) != d.nJoints_)
    {
        throw error(msg("contact: jointBroken has ", jointBroken.size(),
            " entries: allowed ", d.nJoints_, " (one per joint) or none"));
    }

    // Free faces and intact face neighbours
    std::vector<char> freeFace(size_t(nE)*nv, 1);
    std::vector<int> nb(size_t(nE)*nv, -1);
    // Elements across a broken joint: never excluded from each other, so
    // that contact takes over at once from a joint that breaks closed (in
    // shear under compression); else the faces would pass through each
    // other until the joints around their points break, and then meet
    // deep in overlap
    std::vector<int> nbBroken(size_t(nE)*nv, -1);
    const int faceSum = dim_*(dim_ + 1)/2;
    for (int j = 0; j < d.nJoints_; ++j)
    {
        const int* jn = &d.jointNodes_[size_t(j)*2*dim_];
        const int eA = jn[0]/nv, eB = jn[1]/nv;
        int fA = faceSum, fB = faceSum;
        for (int p = 0; p < dim_; ++p)
        {
            fA -= jn[2*p] % nv;
            fB -= jn[2*p + 1] % nv;
        }
        if (!jointBroken.empty() && jointBroken[j])
        {
            nbBroken[size_t(eA)*nv + fA] = eB;
            nbBroken[size_t(eB)*nv + fB] = eA;
            continue;
        }
        freeFace[size_t(eA)*nv + fA] = 0;
        freeFace[size_t(eB)*nv + fB] = 0;
        nb[size_t(eA)*nv + fA] = eB;
        nb[size_t(eB)*nv + fB] = eA;
    }
    std::vector<char> active(nE, 0);
    for (int e = 0; e < nE; ++e)
    {
        for (int f = 0; f < nv; ++f) active[e] |= freeFace[size_t(e)*nv + f];
    }

    // One body (a single component over the intact joints) cannot touch
    // itself through its outer surface: then only the faces of broken
    // joints take part, and an intact body has no active element at all,
    // so it pays nothing for contact. Several bodies: every free face.
    {
        std::vector<int> comp(nE);
        std::iota(comp.begin(), comp.end(), 0);
        auto find = [&](int i)
        {
            while (comp[i] != i) i = comp[i] = comp[comp[i]];
            return i;
        };
        int nComponents = nE;
        std::vector<char> crackFace(nE, 0);
        for (int j = 0; j < d.nJoints_; ++j)
        {
            const int* jn = &d.jointNodes_[size_t(j)*2*dim_];
            const int eA = jn[0]/nv, eB = jn[1]/nv;
            if (!jointBroken.empty() && jointBroken[j])
            {
                crackFace[eA] = crackFace[eB] = 1;
                continue;
            }
            const int a = find(eA), b = find(eB);
            if (a != b)
            {
                comp[std::max(a, b)] = std::min(a, b);
                --nComponents;
            }
        }
        if (nComponents == 1)
        {
            active = crackFace;
        }
    }

    // Mesh point -> elements (its star)
    int nPoints = 0;
    for (const int p : d.nodePoint_) nPoints = std::max(nPoints, p + 1);
    std::vector<int> ps(nPoints + 1, 0), pe(d.nNodes_);
    for (const int p : d.nodePoint_) ++ps[p + 1];
    for (int p = 0; p < nPoints; ++p) ps[p + 1] += ps[p];
    {
        std::vector<int> fill(ps.begin(), ps.end() - 1);
        for (int n = 0; n < d.nNodes_; ++n) pe[fill[d.nodePoint_[n]]++] = n/nv;
    }

    // Exclusions: active elements of one star connected by intact joints
    // within the star (union-find over the star)
    std::vector<std::array<int, 2>> ex;
    std::vector<int> root;
    for (int p = 0; p < nPoints; ++p)
    {
        const int* S = &pe[ps[p]];
        const int n = ps[p + 1] - ps[p];
        int nA = 0;
        for (int i = 0; i < n; ++i) nA += active[S[i]];
        if (nA < 2) continue;
        root.resize(n);
        std::iota(root.begin(), root.end(), 0);
        auto find = [&](int i)
        {
            while (root[i] != i) i = root[i] = root[root[i]];
            return i;
        };
        for (int i = 0; i < n; ++i)
        {
            for (int f = 0; f < nv; ++f)
            {
                const int o = nb[size_t(S[i])*nv + f];
                if (o < 0) continue;
                for (int k = 0; k < n; ++k)
                {
                    if (S[k] == o)
                    {
                        const int a = find(i), b = find(k);
                        if (a != b) root[std::max(a, b)] = std::min(a, b);
                    }
                }
            }
        }
        for (int i = 0; i < n; ++i)
        {
            if (!active[S[i]]) continue;
            for (int k = 0; k < n; ++k)
            {
                if (k != i && active[S[k]] && find(i) == find(k))
                {
                    bool acrossCrack = false;
                    for (int f = 0; f < nv; ++f)
                    {
                        acrossCrack = acrossCrack
                         || nbBroken[size_t(S[i])*nv + f] == S[k];
                    }
                    if (!acrossCrack) ex.push_back({{S[i], S[k]}});
                }
            }
        }
    }
    std::vector<int> start(nE + 1, 0), list(ex.size());
    for (const auto& q : ex) ++start[q[0] + 1];
    for (int e = 0; e < nE; ++e) start[e + 1] += start[e];
    {
        std::vector<int> fill(start.begin(), start.end() - 1);
        for (const auto& q : ex) list[fill[q[0]]++] = q[1];
    }
    setTopology(active, freeFace, start, list);
}


void fdem::contact::setTopology
(
    const std::vector<char>& active,
    const std::vector<char>& freeFace,
    const std::vector<int>& excludedStart,
    const std::vector<int>& excluded
)
{
    const int nE = disc_.nElements_;
    const int nv = dim_ + 1;
    if
    (
        int(active.size()) != nE || freeFace.size() != size_t(nE)*nv
     || int(excludedStart.size()) != nE + 1
     || size_t(excludedStart.back()) != excluded.size()
    )
    {
        throw error("contact::setTopology: inconsistent sizes (active: "
            "nElements, freeFace: nElements*(dim+1), excludedStart: "
            "nElements+1)");
    }
    active_ = active;
    freeFace_ = freeFace;
    activeList_.clear();
    for (int e = 0; e < nE; ++e) if (active_[e]) activeList_.push_back(e);

    // Sorted, unique per element: binary search in excluded()
    excludedStart_.assign(nE + 1, 0);
    excluded_.clear();
    for (int e = 0; e < nE; ++e)
    {
        std::vector<int> l
            (excluded.begin() + excludedStart[e], excluded.begin() + excludedStart[e + 1]);
        std::sort(l.begin(), l.end());
        l.erase(std::unique(l.begin(), l.end()), l.end());
        excluded_.insert(excluded_.end(), l.begin(), l.end());
        excludedStart_[e + 1] = int(excluded_.size());
    }
    search_.invalidate();
    pairsDetection_ = -1;
}


bool fdem::contact::excluded(const int a, const int b) const
{
    const auto first = excluded_.begin() + excludedStart_[a];
    const auto last = excluded_.begin() + excludedStart_[a + 1];
    return std::binary_search(first, last, b);
}


void fdem::contact::buildPairs()
{
    const int nv = dim_ + 1;
    const int nE = disc_.nElements_;
    std::vector<std::array<int, 2>> old;
    old.swap(pairs_);
    for (const auto& p : search_.pairs())
    {
        if (!excluded(p[0], p[1])) pairs_.push_back(p);
    }
    const int nP = int(pairs_.size());

    // History and reference energy of the pairs that stay: merge of two
    // sorted lists, O(n); a new pair's reference is set when first
    // evaluated
    constexpr int nH = 2*4*3;
    const bool keepHistory =
        model_->hasHistory() && history_.size() == old.size()*nH;
    const bool keepEntry = entryEnergy_.size() == old.size();
    std::vector<double> h(model_->hasHistory() ? size_t(nP)*nH : 0, 0.0);
    std::vector<double> w(nP, std::numeric_limits<double>::quiet_NaN());
    size_t o = 0;
    for (int p = 0; p < nP; ++p)
    {
        while (o < old.size() && old[o] < pairs_[p]) ++o;
        if (o < old.size() && old[o] == pairs_[p])
        {
            if (keepHistory)
            {
                std::copy
                (
                    history_.begin() + o*nH, history_.begin() + (o + 1)*nH,
                    h.begin() + size_t(p)*nH
                );
            }
            if (keepEntry) w[p] = entryEnergy_[o];
        }
    }
    history_.swap(h);
    entryEnergy_.swap(w);
    elementSlotStart_.assign(nE + 1, 0);
    for (const auto& p : pairs_)
    {
        ++elementSlotStart_[p[0] + 1];
        ++elementSlotStart_[p[1] + 1];
    }
    for (int e = 0; e < nE; ++e) elementSlotStart_[e + 1] += elementSlotStart_[e];
    elementSlot_.resize(2*size_t(nP));
    {
        std::vector<int> fill(elementSlotStart_.begin(), elementSlotStart_.end() - 1);
        for (int p = 0; p < nP; ++p)
        {
            elementSlot_[fill[pairs_[p][0]]++] = 2*p;
            elementSlot_[fill[pairs_[p][1]]++] = 2*p + 1;
        }
    }
    for (auto& c : buf_) c.assign(2*size_t(nP)*nv, 0.0);
    pairsDetection_ = search_.nDetections();
}


// * * * * * * * * * * * * * * * * Forces  * * * * * * * * * * * * * * * * //

std::array<double, 2> fdem::contact::addForces
(
    const std::array<std::vector<double>, 3>& x,
    const std::array<std::vector<double>, 3>& v,
    const std::vector<double>& mass,
    const double dt,
    std::array<std::vector<double>, 3>& f
)
{
    nTouching_ = 0;
    if (activeList_.empty()) return {{0, 0}};

    const auto t0 = std::chrono::steady_clock::now();
    search_.update(x, activeList_);
    if (pairsDetection_ != search_.nDetections()) buildPairs();
    searchWall_ += std::chrono::duration<double>
    (
        std::chrono::steady_clock::now() - t0
    ).count();
    const int nP = int(pairs_.size());
    if (nP == 0) return {{0, 0}};

    const int nv = dim_ + 1;
    const int D = dim_;
    const contactModel& model = *model_;
    double* hist = history_.empty() ? nullptr : history_.data();

    // Pass 1: pairs into their own buffer slots
    // in fixed chunks, chunk sums added in chunk order: thread-independent
    const int nChunks = (nP + pairChunk - 1)/pairChunk;
    std::vector<std::array<double, 3>> part(nChunks);
    #pragma omp parallel for schedule(dynamic, 1) if(nChunks >= minChunks)
    for (int ch = 0; ch < nChunks; ++ch)
    {
        std::array<double, 3> acc{{0, 0, 0}};
        const int end = std::min(nP, (ch + 1)*pairChunk);
        for (int p = ch*pairChunk; p < end; ++p)
        {
            contactPairInput in;
            contactPairOutput out;
            const int a = pairs_[p][0], b = pairs_[p][1];
            for (int k = 0; k < nv; ++k)
            {
                const int na = a*nv + k, nb = b*nv + k;
                for (int c = 0; c < 3; ++c)
                {
                    const bool u = c < D;
                    in.xa[k][c] = u ? x[c][na] : 0.0;
                    in.xb[k][c] = u ? x[c][nb] : 0.0;
                    in.va[k][c] = u ? v[c][na] : 0.0;
                    in.vb[k][c] = u ? v[c][nb] : 0.0;
                }
                in.ma[k] = mass[na];
                in.mb[k] = mass[nb];
                in.freeA[k] = freeFace_[size_t(a)*nv + k];
                in.freeB[k] = freeFace_[size_t(b)*nv + k];
            }
            in.dt = dt;
            double* h = hist ? hist + size_t(p)*24 : nullptr;
            if (h)
            {
                std::copy(h, h + 24, &in.history[0][0][0]);
            }
            else
            {
                std::fill(&in.history[0][0][0], &in.history[0][0][0] + 24, 0.0);
            }
            model.pair(D, in, out);

            // A pair that entered overlapping (see contact.H): potential
            // g(W) = (W - W_r)^2/(W + W_r), W_r the least W since it
            // entered, force -g'(W) grad W; W_r = 0 for the others
            double& Wr = entryEnergy_[p];
            if (std::isnan(Wr)) Wr = out.energy;
            if (Wr > 0)
            {
                const double W = out.energy;
                if (W <= Wr)
                {
                    Wr = W;
                    out = contactPairOutput();
                    std::copy
                    (
                        &in.history[0][0][0], &in.history[0][0][0] + 24,
                        &out.history[0][0][0]
                    );
                }
                else
                {
                    const double s = (W - Wr)*(W + 3*Wr)/((W + Wr)*(W + Wr));
                    for (int k = 0; k < nv; ++k)
                    {
                        for (int c = 0; c < D; ++c)
                        {
                            out.fa[k][c] *= s;
                            out.fb[k][c] *= s;
                        }
                    }
                    out.frictionPower *= s;
                    out.energy = (W - Wr)*(W - Wr)/(W + Wr);
                }
            }
            if (h) std::copy(&out.history[0][0][0], &out.history[0][0][0] + 24, h);
            const size_t sa = size_t(2*p)*nv, sb = size_t(2*p + 1)*nv;
            for (int k = 0; k < nv; ++k)
            {
                for (int c = 0; c < D; ++c)
                {
                    buf_[c][sa + k] = out.fa[k][c];
                    buf_[c][sb + k] = out.fb[k][c];
                }
            }
            acc[0] += out.energy;
            acc[1] += out.frictionPower;
            acc[2] += out.touching ? 1.0 : 0.0;
        }
        part[ch] = acc;
    }
    std::array<double, 3> sums{{0, 0, 0}};
    for (int ch = 0; ch < nChunks; ++ch)
    {
        for (int k = 0; k < 3; ++k) sums[k] += part[ch][k];
    }
    nTouching_ = int(sums[2]);
    if (nTouching_ == 0) return {{0, 0}};

    // Pass 2: each active element gathers onto its own nodes, fixed order
    const int nA = int(activeList_.size());
    #pragma omp parallel for schedule(static) if(nA >= minGather)
    for (int i = 0; i < nA; ++i)
    {
        const int e = activeList_[i];
        for (int q = elementSlotStart_[e]; q < elementSlotStart_[e + 1]; ++q)
        {
            const size_t s = size_t(elementSlot_[q])*nv;
            for (int k = 0; k < nv; ++k)
            {
                for (int c = 0; c < D; ++c) f[c][e*nv + k] += buf_[c][s + k];
            }
        }
    }
    return {{sums[0], sums[1]}};
}


// ************************************************************************* //
