/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)
\*---------------------------------------------------------------------------*/

#include "poreFlow.H"
#include "simplexElement.H"
#include "jointFrame.H"
#include "error.H"
#include "unionFind.H"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

// * * * * * * * * * * * * * * * Linear solver * * * * * * * * * * * * * * //

struct fdem::poreFlow::linearSolver
{
    //- Free point -> row, and row -> point
    std::vector<int> row;
    std::vector<int> point;

    //- The matrix and its factorisation
    Eigen::SparseMatrix<double> A;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
    bool analysed = false;
};


namespace
{

//- Seconds since t0, and t0 set to now
double lap(std::chrono::steady_clock::time_point& t0)
{
    const auto t = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(t - t0).count();
    t0 = t;
    return s;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * //

fdem::poreFlow::poreFlow
(
    const discretisation& d,
    const flowSettings& settings,
    const std::vector<int>& elementMaterial,
    const std::vector<materialConstants>& materials,
    const std::vector<int>& fixedPoints,
    const std::vector<double>& fixedValues
)
:
    d_(d),
    dim_(d.dim_),
    nPoints_(0),
    fluid_(settings.fluid),
    interval_(settings.interval),
    dtSinceSolve_(0),
    stepsSinceSolve_(0),
    solver_(new linearSolver),
    patternChanged_(true)
{
    if (!(fluid_.viscosity > 0) || !std::isfinite(fluid_.viscosity))
    {
        throw error(msg("poreFluid entry 'viscosity' = ", fluid_.viscosity,
            ": allowed > 0 [Pa s]"));
    }
    if (!(fluid_.bulkModulus > 0) || !std::isfinite(fluid_.bulkModulus))
    {
        throw error(msg("poreFluid entry 'bulkModulus' = ",
            fluid_.bulkModulus, ": allowed > 0 [Pa]"));
    }
    if (!std::isfinite(fluid_.pMin))
    {
        throw error(msg("poreFluid entry 'pMin' = ", fluid_.pMin,
            ": allowed a finite pressure [Pa]"));
    }
    if (interval_ < 1)
    {
        throw error(msg("flow entry 'interval' = ", interval_,
            ": allowed an integer >= 1 (solid steps between flow solves)"));
    }
    if (settings.crackFlowModel != "none")
    {
        crackModel_ =
            crackFlowModel::New
            (
                settings.crackFlowModel, settings.crackFlowCoeffs
            );
    }

    const int nv = dim_ + 1;
    const int nE = d.nElements_;
    for (const int pt : d.nodePoint_) nPoints_ = std::max(nPoints_, pt + 1);
    if (!(fluid_.density > 0) || !std::isfinite(fluid_.density))
    {
        throw error(msg("poreFluid entry 'density' = ", fluid_.density,
            ": allowed > 0 [kg/m^3]"));
    }

    // Per element constants; mobility -1 marks the elements not drained
    alpha_.assign(nE, 0.0);
    invM_.assign(nE, 0.0);
    mobility_.assign(nE, -1.0);
    p0_.assign(nE, 0.0);
    pElement_.assign(nE, 0.0);
    biotAlpha_.assign(nE, 0.0);
    for (int e = 0; e < nE; ++e)
    {
        const poroConstants& pc = materials[elementMaterial[e]].poro;
        biotAlpha_[e] = pc.active() ? pc.alpha : 0.0;
        p0_[e] = pc.p0;
        pElement_[e] = pc.p0;
        if (pc.drained)
        {
            drained_.push_back(e);
            alpha_[e] = pc.alpha;
            invM_[e] = 1/pc.M;
            mobility_[e] = pc.permeability/fluid_.viscosity;
            forchheimer_.push_back(pc.forchheimer);
            anyForchheimer_ = anyForchheimer_ || pc.forchheimer > 0;
        }
    }
    lnJ_.assign(nE, 0.0);

    // Initial pressure of a point: the mean p0 of its elements
    pInit_.assign(nPoints_, 0.0);
    {
        std::vector<int> n(nPoints_, 0);
        for (int node = 0; node < d.nNodes_; ++node)
        {
            const int i = d.nodePoint_[node];
            pInit_[i] += p0_[node/nv];
            ++n[i];
        }
        for (int i = 0; i < nPoints_; ++i)
        {
            if (n[i]) pInit_[i] /= n[i];
        }
    }

    // Point -> drained elements
    pointDrainedStart_.assign(nPoints_ + 1, 0);
    for (const int e : drained_)
    {
        for (int k = 0; k < nv; ++k) ++pointDrainedStart_[d.nodePoint_[e*nv + k] + 1];
    }
    std::partial_sum
    (
        pointDrainedStart_.begin(), pointDrainedStart_.end(),
        pointDrainedStart_.begin()
    );
    pointDrained_.resize(pointDrainedStart_.back());
    {
        std::vector<int> fill(pointDrainedStart_.begin(), pointDrainedStart_.end() - 1);
        for (const int e : drained_)
        {
            for (int k = 0; k < nv; ++k)
            {
                pointDrained_[fill[d.nodePoint_[e*nv + k]]++] = e;
            }
        }
    }

    // Matrix storage and conductance (reference configuration): linear
    // elements, grad N_k = row k-1 of Dm^-1 (k >= 1), grad N_0 = -sum.
    // The conductance's pattern (CSR over the points) is fixed; each
    // element keeps its slots and its V grad N_a . grad N_b
    matrixS_.assign(nPoints_, 0.0);
    std::vector<std::vector<int>> rows(nPoints_);
    const int nv2 = nv*nv;
    elementGrad_.assign(drained_.size()*nv*dim_, 0.0);
    elementGeo_.assign(drained_.size()*nv2, 0.0);
    for (size_t q = 0; q < drained_.size(); ++q)
    {
        const int e = drained_[q];
        const double V = d.V0_[e];
        double* g = &elementGrad_[q*nv*dim_];
        for (int k = 1; k <= dim_; ++k)
        {
            for (int c = 0; c < dim_; ++c)
            {
                g[k*dim_ + c] = d.DmInv_[(k - 1)*dim_ + c][e];
                g[c] -= g[k*dim_ + c];
            }
        }
        int pt[4];
        for (int k = 0; k < nv; ++k)
        {
            pt[k] = d.nodePoint_[e*nv + k];
            matrixS_[pt[k]] += V*invM_[e]/nv;
        }
        for (int a = 0; a < nv; ++a)
        {
            for (int b = 0; b < nv; ++b)
            {
                double gg = 0;
                for (int c = 0; c < dim_; ++c) gg += g[a*dim_ + c]*g[b*dim_ + c];
                elementGeo_[q*nv2 + a*nv + b] = V*gg;
                rows[pt[a]].push_back(pt[b]);
            }
        }
    }
    kStart_.assign(nPoints_ + 1, 0);
    for (int i = 0; i < nPoints_; ++i)
    {
        auto& r = rows[i];
        std::sort(r.begin(), r.end());
        r.erase(std::unique(r.begin(), r.end()), r.end());
        kStart_[i + 1] = kStart_[i] + int(r.size());
    }
    kCol_.resize(kStart_.back());
    for (int i = 0; i < nPoints_; ++i)
    {
        std::copy(rows[i].begin(), rows[i].end(), kCol_.begin() + kStart_[i]);
    }
    elementSlot_.assign(drained_.size()*nv2, 0);
    for (size_t q = 0; q < drained_.size(); ++q)
    {
        const int e = drained_[q];
        for (int a = 0; a < nv; ++a)
        {
            const int i = d.nodePoint_[e*nv + a];
            for (int b = 0; b < nv; ++b)
            {
                const int jj = d.nodePoint_[e*nv + b];
                elementSlot_[q*nv2 + a*nv + b] = int
                (
                    std::lower_bound
                    (
                        kCol_.begin() + kStart_[i], kCol_.begin() + kStart_[i + 1], jj
                    ) - kCol_.begin()
                );
            }
        }
    }
    kVal_.assign(kStart_.back(), 0.0);
    effectiveMobility_.assign(drained_.size(), 0.0);
    for (size_t q = 0; q < drained_.size(); ++q)
    {
        effectiveMobility_[q] = mobility_[drained_[q]];
    }
    assembleMatrix();

    // Points: those of drained elements are solved for from the start
    inSystem_.assign(nPoints_, 0);
    W_.assign(nPoints_, 0.0);
    C_.assign(nPoints_, 0.0);
    S_ = matrixS_;
    p_.assign(nPoints_, 0.0);
    for (int i = 0; i < nPoints_; ++i)
    {
        if (pointDrainedStart_[i + 1] > pointDrainedStart_[i])
        {
            inSystem_[i] = 1;
            p_[i] = pInit_[i];
            W_[i] = S_[i]*p_[i];
        }
    }

    wet_.assign(d.nJoints_, 0);
    wetSum_.assign(nPoints_, 0.0);
    wetCount_.assign(nPoints_, 0);
    wettedFlux_.assign(nPoints_, 0.0);
    exchanged_.assign(nPoints_, 0.0);
    diagK_.assign(nPoints_, 0.0);
    conductionFlux_.assign(nPoints_, 0.0);

    if (fixedPoints.size() != fixedValues.size())
    {
        throw error(msg("poreFlow: ", fixedPoints.size(), " fixed points and ",
            fixedValues.size(), " values: allowed as many of each"));
    }
    for (size_t q = 0; q < fixedPoints.size(); ++q)
    {
        if (fixedPoints[q] < 0 || fixedPoints[q] >= nPoints_)
        {
            throw error(msg("poreFlow: fixed point ", fixedPoints[q],
                ": allowed 0..", nPoints_ - 1));
        }
    }
    fixedPoint_ = fixedPoints;
    fixedValue_ = fixedValues;

    stats_.stored = std::accumulate(W_.begin(), W_.end(), 0.0);

    // The water of the enclosed pores: only a mesh with holes pays
    if (settings.poreChambers)
    {
        chambers_.reset(new poreChambers(d, fluid_, pInit_));
        if (chambers_->nChambers() == 0) chambers_.reset();
    }
}


fdem::poreFlow::~poreFlow() = default;


// * * * * * * * * * * * * * * * * * State * * * * * * * * * * * * * * * * //

// * * * * * * * * * * * * * * Matrix conductance  * * * * * * * * * * * * //

void fdem::poreFlow::assembleMatrix()
{
    std::fill(kVal_.begin(), kVal_.end(), 0.0);
    const int nv2 = (dim_ + 1)*(dim_ + 1);
    for (size_t q = 0; q < drained_.size(); ++q)
    {
        const double m = effectiveMobility_[q];
        for (int k = 0; k < nv2; ++k)
        {
            kVal_[elementSlot_[q*nv2 + k]] += m*elementGeo_[q*nv2 + k];
        }
    }
}


void fdem::poreFlow::forchheimerMobility()
{
    // |q| from |grad p| by Forchheimer, beta rho q^2 + (mu/k) q = |grad p|:
    // the mobility q/|grad p| = 2/(mu/k + sqrt((mu/k)^2 + 4 beta rho
    // |grad p|)), Darcy's k/mu at small gradients
    const int nv = dim_ + 1;
    const double rho = fluid_.density;
    for (size_t q = 0; q < drained_.size(); ++q)
    {
        const int e = drained_[q];
        if (!(forchheimer_[q] > 0) || !(mobility_[e] > 0)) continue;
        const double* g = &elementGrad_[q*nv*dim_];
        double gp[3] = {0, 0, 0};
        for (int k = 0; k < nv; ++k)
        {
            const double pk = p_[d_.nodePoint_[e*nv + k]];
            for (int c = 0; c < dim_; ++c) gp[c] += pk*g[k*dim_ + c];
        }
        const double G = std::sqrt(gp[0]*gp[0] + gp[1]*gp[1] + gp[2]*gp[2]);
        const double r = 1/mobility_[e];
        effectiveMobility_[q] =
            2/(r + std::sqrt(r*r + 4*forchheimer_[q]*rho*G));
    }
}


// * * * * * * * * * * * * * * * Wetted faces  * * * * * * * * * * * * * * * //

void fdem::poreFlow::clearWetted()
{
    std::fill(wetSum_.begin(), wetSum_.end(), 0.0);
    std::fill(wetCount_.begin(), wetCount_.end(), 0);
}


void fdem::poreFlow::addWetted(const int* nodes, const int n, const double p)
{
    for (int k = 0; k < n; ++k)
    {
        const int i = d_.nodePoint_[nodes[k]];
        wetSum_[i] += p;
        ++wetCount_[i];
    }
}


void fdem::poreFlow::clearExchanged()
{
    std::fill(exchanged_.begin(), exchanged_.end(), 0.0);
}


double fdem::poreFlow::admittance(const int i, const double dt) const
{
    return inSystem_[i] ? S_[i] + dt*diagK_[i] : 0.0;
}


void fdem::poreFlow::linkResponse(const double dt)
{
    // One backward-Euler step of dt from the present state, the imposed
    // points held: (S + dt K) p = W - C on the free points, twice: the
    // imposed points at their present pressures (what they take held),
    // and raised together by 1 Pa from 0 (what a rise adds, with the
    // free points' answer). The free points are those of the last solve.
    linkAdmittance_.assign(nPoints_, 0.0);
    linkUptake_.assign(nPoints_, 0.0);
    if (!(dt > 0) || imposed_.size() != size_t(nPoints_)) return;
    const int Dim = dim_;
    std::vector<int> row(nPoints_, -1);
    std::vector<int> point;
    // (the vapour points of the last solve held at pMin, not rising:
    // otherwise an emptied crack's deficit, at -1e10 Pa, is an uptake)
    const bool vapourKnown = vapour_.size() == size_t(nPoints_);
    auto isVapour = [&](const int i) { return vapourKnown && vapour_[i]; };
    for (int i = 0; i < nPoints_; ++i)
    {
        if (inSystem_[i] && !imposed_[i] && !isVapour(i))
        {
            row[i] = int(point.size());
            point.push_back(i);
        }
    }
    const int n = int(point.size());

    // K p over a point's row: matrix and cracks
    auto rowK = [&](const int i, const auto& value)
    {
        double s = 0;
        for (int q = kStart_[i]; q < kStart_[i + 1]; ++q)
        {
            s += kVal_[q]*value(kCol_[q]);
        }
        return s;
    };
    std::vector<std::vector<std::pair<int, double>>> crackRow(nPoints_);
    for (size_t c = 0; c < crackPts_.size(); ++c)
    {
        for (int a = 0; a < Dim; ++a)
        {
            for (int b = 0; b < Dim; ++b)
            {
                crackRow[crackPts_[c][a]].emplace_back
                (
                    crackPts_[c][b], crackK_[c][a*3 + b]
                );
            }
        }
    }
    auto rowKAll = [&](const int i, const auto& value)
    {
        double s = rowK(i, value);
        for (const auto& kv : crackRow[i]) s += kv.second*value(kv.first);
        return s;
    };

    Eigen::VectorXd held, rise;
    if (n > 0)
    {
        std::vector<Eigen::Triplet<double>> t;
        t.reserve(size_t(n)*(2*dim_ + 4));
        Eigen::MatrixXd b = Eigen::MatrixXd::Zero(n, 2);
        auto add = [&](const int r, const int jj, const double v)
        {
            if (row[jj] >= 0)
            {
                t.emplace_back(r, row[jj], dt*v);
            }
            else if (imposed_[jj])
            {
                b(r, 0) -= dt*v*p_[jj];
                b(r, 1) -= dt*v;
            }
            else if (isVapour(jj))
            {
                b(r, 0) -= dt*v*fluid_.pMin;
            }
        };
        for (int r = 0; r < n; ++r)
        {
            const int i = point[r];
            t.emplace_back(r, r, S_[i]);
            b(r, 0) += W_[i] - C_[i];
            for (int q = kStart_[i]; q < kStart_[i + 1]; ++q)
            {
                add(r, kCol_[q], kVal_[q]);
            }
            for (const auto& kv : crackRow[i]) add(r, kv.first, kv.second);
        }
        Eigen::SparseMatrix<double> A(n, n);
        A.setFromTriplets(t.begin(), t.end());
        Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(A);
        if (ldlt.info() != Eigen::Success)
        {
            throw error(msg("poreFlow: the exchange links' matrix (", n,
                " points) could not be factorised"));
        }
        held = ldlt.solve(b.col(0));
        rise = ldlt.solve(b.col(1));
    }
    for (int i = 0; i < nPoints_; ++i)
    {
        if (!inSystem_[i] || !imposed_[i]) continue;
        linkUptake_[i] = dt*rowKAll
        (
            i,
            [&](const int j)
            {
                return
                    row[j] >= 0 ? held[row[j]]
                  : isVapour(j) ? fluid_.pMin
                  : p_[j];
            }
        );
        linkAdmittance_[i] = S_[i] + dt*rowKAll
        (
            i,
            [&](const int j)
            {
                return row[j] >= 0 ? rise[row[j]] : (imposed_[j] ? 1.0 : 0.0);
            }
        );
    }
    // A wet crack at a mouth adds its own conductance, dt K^crack_ii: its
    // water and the mouth cell's are one body of water whose pressure the
    // crack's faces (their give is not in the flow's storage) follow
    // within the step; the rise's response alone is the crack's storage,
    // and once cracks opened the fluid's pressure at their mouths swung
    // step by step (waterJet2D coarse: 59.6, -8.1, 86.6, -411, 837 MPa
    // at the stagnation point) and diverged at 87.9 us (with it 118.5
    // us; the water created in the rock instead: 120 us)
    for (size_t c = 0; c < crackPts_.size(); ++c)
    {
        for (int a = 0; a < Dim; ++a)
        {
            const int i = crackPts_[c][a];
            if (inSystem_[i] && imposed_[i])
            {
                linkAdmittance_[i] += dt*crackK_[c][a*3 + a];
            }
        }
    }
}


bool fdem::poreFlow::wettedPressure(const int i, double& p) const
{
    // A closed pore's point is held at its water's pressure (the fluid
    // does not wet its walls)
    const int c = chambers_ ? chambers_->closedChamberOfPoint(i) : -1;
    if (c >= 0)
    {
        p = chambers_->pressure(c);
        return true;
    }
    if (wetCount_[i] > 0)
    {
        p = wetSum_[i]/wetCount_[i];
        return true;
    }
    return false;
}


// * * * * * * * * * * * * * * * * Every step  * * * * * * * * * * * * * * //

template<int Dim>
void fdem::poreFlow::crackCapacity(const std::array<std::vector<double>, 3>& x)
{
    // Serial over the wet cracks: few, and their pairs share points
    const int* jn = d_.jointNodes_.data();
    pairOpening_.resize(wetList_.size()*Dim);
    for (size_t c = 0; c < wetList_.size(); ++c)
    {
        const int j = wetList_[c];
        double delta[Dim][3], n[3];
        jointFrame<Dim>(jn, j, x[0].data(), x[1].data(), x[2].data(), delta, n);
        const double a = pushShare_[c]*d_.jointArea_[j]/Dim;
        for (int p = 0; p < Dim; ++p)
        {
            const double dn =
                delta[p][0]*n[0] + delta[p][1]*n[1] + delta[p][2]*n[2];
            pairOpening_[c*Dim + p] = dn;
            if (wet_[j] != 1) continue;
            C_[d_.nodePoint_[jn[(j*Dim + p)*2]]] += a*dn;
        }
    }
}


void fdem::poreFlow::capacity(const std::array<std::vector<double>, 3>& x)
{
    const int nv = dim_ + 1;
    const int nD = int(drained_.size());

    // ln J of the drained elements; an inverted one (J <= 0: the
    // fragmentation crushed it) has no pore volume and stops the run
    int inverted = -1;
    double invertedJ = 0;
    #pragma omp parallel for schedule(static) if(nD >= 8192)
    for (int q = 0; q < nD; ++q)
    {
        const int e = drained_[q];
        typedef simplexElement<2> e2;
        typedef simplexElement<3> e3;
        double J = 0;
        if (dim_ == 2)
        {
            double xe[3][2];
            e2::mat DmInv;
            for (int k = 0; k < 3; ++k)
            {
                for (int c = 0; c < 2; ++c) xe[k][c] = x[c][e*nv + k];
            }
            for (int r = 0; r < 2; ++r)
            {
                for (int s = 0; s < 2; ++s) DmInv(r, s) = d_.DmInv_[r*2 + s][e];
            }
            J = e2::J(xe, DmInv);
        }
        else
        {
            double xe[4][3];
            e3::mat DmInv;
            for (int k = 0; k < 4; ++k)
            {
                for (int c = 0; c < 3; ++c) xe[k][c] = x[c][e*nv + k];
            }
            for (int r = 0; r < 3; ++r)
            {
                for (int s = 0; s < 3; ++s) DmInv(r, s) = d_.DmInv_[r*3 + s][e];
            }
            J = e3::J(xe, DmInv);
        }
        if (J > 0)
        {
            lnJ_[e] = std::log(J);
        }
        else
        {
            #pragma omp critical(poreFlowInverted)
            {
                inverted = e;
                invertedJ = J;
            }
        }
    }
    if (inverted >= 0)
    {
        throw error(msg("poreFlow: element ", inverted, " is inverted (J = ",
            invertedJ, "): the pore water has no volume there. The solid"
            " step or its loads crushed it (the fragmentation phase; see the"
            " energy balance in energy.dat)"));
    }

    // Matrix capacity per point (gather), then the cracks' (serial)
    #pragma omp parallel for schedule(static) if(nPoints_ >= 8192)
    for (int i = 0; i < nPoints_; ++i)
    {
        double c = 0;
        for (int q = pointDrainedStart_[i]; q < pointDrainedStart_[i + 1]; ++q)
        {
            const int e = pointDrained_[q];
            c += alpha_[e]*d_.V0_[e]*lnJ_[e];
        }
        C_[i] = c/nv;
    }
    if (dim_ == 2) crackCapacity<2>(x); else crackCapacity<3>(x);
}


void fdem::poreFlow::pressures()
{
    const int nv = dim_ + 1;

    // Pressures at fixed water; the drained elements' means. A point
    // without storage (only on open cracks: the fluid's water) keeps the
    // pressure it was given (W - C = 0 there: 0/0 otherwise)
    #pragma omp parallel for schedule(static) if(nPoints_ >= 8192)
    for (int i = 0; i < nPoints_; ++i)
    {
        if (inSystem_[i] && S_[i] > 0) p_[i] = (W_[i] - C_[i])/S_[i];
    }
    for (const int e : drained_)
    {
        double s = 0;
        for (int k = 0; k < nv; ++k) s += pointPressure(d_.nodePoint_[e*nv + k]);
        pElement_[e] = s/nv;
    }
}


void fdem::poreFlow::update(const std::array<std::vector<double>, 3>& x)
{
    auto t0 = std::chrono::steady_clock::now();
    capacity(x);
    pressures();
    if (chambers_) chambers_->update(x);
    stats_.stepWall += lap(t0);
}


void fdem::poreFlow::setElementAlphaP(std::vector<double>& elementAlphaP) const
{
    for (const int e : drained_) elementAlphaP[e] = alpha_[e]*pElement_[e];
}


void fdem::poreFlow::forces
(
    const std::array<std::vector<double>, 3>& x,
    std::array<std::vector<double>, 3>& f
)
{
    auto t0 = std::chrono::steady_clock::now();
    for (auto& c : f) std::fill(c.begin(), c.end(), 0.0);
    const int nv = dim_ + 1;
    const int nD = int(drained_.size());

    // Biot pore force of the drained elements: each writes its own nodes
    #pragma omp parallel for schedule(static) if(nD >= 8192)
    for (int q = 0; q < nD; ++q)
    {
        const int e = drained_[q];
        const double aDp = alpha_[e]*(pElement_[e] - p0_[e]);
        if (dim_ == 2)
        {
            double xe[3][2], fe[3][2];
            simplexElement<2>::mat DmInv;
            for (int k = 0; k < 3; ++k)
            {
                for (int c = 0; c < 2; ++c) xe[k][c] = x[c][e*nv + k];
            }
            for (int r = 0; r < 2; ++r)
            {
                for (int s = 0; s < 2; ++s) DmInv(r, s) = d_.DmInv_[r*2 + s][e];
            }
            simplexElement<2>::poreForces(xe, DmInv, d_.V0_[e], aDp, fe);
            for (int k = 0; k < 3; ++k)
            {
                for (int c = 0; c < 2; ++c) f[c][e*nv + k] = fe[k][c];
            }
        }
        else
        {
            double xe[4][3], fe[4][3];
            simplexElement<3>::mat DmInv;
            for (int k = 0; k < 4; ++k)
            {
                for (int c = 0; c < 3; ++c) xe[k][c] = x[c][e*nv + k];
            }
            for (int r = 0; r < 3; ++r)
            {
                for (int s = 0; s < 3; ++s) DmInv(r, s) = d_.DmInv_[r*3 + s][e];
            }
            simplexElement<3>::poreForces(xe, DmInv, d_.V0_[e], aDp, fe);
            for (int k = 0; k < 4; ++k)
            {
                for (int c = 0; c < 3; ++c) f[c][e*nv + k] = fe[k][c];
            }
        }
    }

    if (dim_ == 2) crackForces<2>(x, f); else crackForces<3>(x, f);
    if (chambers_) chambers_->addForces(x, f);
    stats_.stepWall += lap(t0);
}


template<int Dim>
void fdem::poreFlow::crackForces
(
    const std::array<std::vector<double>, 3>& x,
    std::array<std::vector<double>, 3>& f
) const
{
    // Crack water pushing the faces apart, its share of p A/dim on each
    // pair: node a (element A) along -n, node b along +n (n from A to B).
    // Serial: few cracks, sharing nodes
    const int* jn = d_.jointNodes_.data();
    for (size_t c = 0; c < wetList_.size(); ++c)
    {
        const int j = wetList_[c];
        if (wet_[j] != 1) continue;
        double delta[Dim][3], n[3];
        jointFrame<Dim>(jn, j, x[0].data(), x[1].data(), x[2].data(), delta, n);
        const double a = pushShare_[c]*d_.jointArea_[j]/Dim;
        for (int p = 0; p < Dim; ++p)
        {
            const int na = jn[(j*Dim + p)*2], nb = jn[(j*Dim + p)*2 + 1];
            const double F = pointPressure(d_.nodePoint_[na])*a;
            for (int c = 0; c < Dim; ++c)
            {
                f[c][na] -= F*n[c];
                f[c][nb] += F*n[c];
            }
        }
    }
}


// * * * * * * * * * * * * * * * * * Solve * * * * * * * * * * * * * * * * //

bool fdem::poreFlow::wetNewCracks(const std::vector<double>& damage)
{
    if (!crackModel_) return false;
    bool any = false;
    for (int j = 0; j < d_.nJoints_ && !any; ++j)
    {
        any = damage[j] > 0 && !wet_[j];
    }
    if (!any) return false;

    // Components of the points over the cracked joints; a component is
    // wet with a wetted or fixed point, a drained point or a wet crack
    std::vector<int> parent(nPoints_);
    std::iota(parent.begin(), parent.end(), 0);
    const int* jn = d_.jointNodes_.data();
    for (int j = 0; j < d_.nJoints_; ++j)
    {
        if (!(damage[j] > 0) && !wet_[j]) continue;
        const int r0 = findRoot(parent, d_.nodePoint_[jn[j*dim_*2]]);
        for (int p = 1; p < dim_; ++p)
        {
            const int r = findRoot(parent, d_.nodePoint_[jn[(j*dim_ + p)*2]]);
            if (r != r0) parent[r] = r0;
        }
    }
    std::vector<char> water(nPoints_, 0);
    for (int i = 0; i < nPoints_; ++i)
    {
        // (a wetted point: the fluid's or a closed pore's)
        double pw;
        if (inSystem_[i] || wettedPressure(i, pw)) water[findRoot(parent, i)] = 1;
    }
    for (const int i : fixedPoint_) water[findRoot(parent, i)] = 1;

    bool added = false;
    for (int j = 0; j < d_.nJoints_; ++j)
    {
        if (!(damage[j] > 0) || wet_[j]) continue;
        if (!water[findRoot(parent, d_.nodePoint_[jn[j*dim_*2]])]) continue;
        wet_[j] = 1;
        wetList_.push_back(j);
        pushShare_.push_back(0);
        crackDamage_.push_back(0);
        added = true;
        for (int p = 0; p < dim_; ++p)
        {
            const int i = d_.nodePoint_[jn[(j*dim_ + p)*2]];
            if (!inSystem_[i])
            {
                inSystem_[i] = 1;
                p_[i] = pInit_[i];
            }
        }
    }
    return added;
}


void fdem::poreFlow::solve
(
    const std::array<std::vector<double>, 3>& x,
    const double dt,
    const std::vector<double>& damage
)
{
    auto t0 = std::chrono::steady_clock::now();
    const double stepWall = stats_.stepWall;
    // The water the closed pores' points give the cracks leaves the pores
    std::vector<double> before;
    if (chambers_)
    {
        for (const int i : chambers_->points()) before.push_back(exchanged_[i]);
    }
    if (dim_ == 2) solveDim<2>(x, dt, damage); else solveDim<3>(x, dt, damage);
    if (chambers_)
    {
        size_t q = 0;
        for (const int i : chambers_->points())
        {
            const int c = chambers_->closedChamberOfPoint(i);
            const double taken = exchanged_[i] - before[q++];
            if (c >= 0 && taken != 0) chambers_->give(c, taken);
        }
    }
    // The solve's own updates are the solve's
    stats_.solveWall += lap(t0) - (stats_.stepWall - stepWall);
    stats_.stepWall = stepWall;
}


template<int Dim>
void fdem::poreFlow::solveDim
(
    const std::array<std::vector<double>, 3>& x,
    const double dt,
    const std::vector<double>& damage
)
{
    dtSinceSolve_ = 0;
    stepsSinceSolve_ = 0;
    if (!(dt > 0)) return;
    const int* jn = d_.jointNodes_.data();
    // A closed pore's water given to the cracks stays in the rock's water:
    // no energy in from outside
    auto fromChamber = [&](const int i)
    {
        return chambers_ && chambers_->closedChamberOfPoint(i) >= 0;
    };

    // The network: cracks that joined, or left as open water (opened past
    // the largest aperture: the fluid's), change the water of their
    // points so that the pressure there stays (saturated microcracks; the
    // open crack's water joins the fluid): booked in 'added'
    const size_t nWetBefore = wetList_.size();
    const bool grew = wetNewCracks(damage);
    const std::vector<double> pKeep(p_);
    const int nvE = Dim + 1;
    for (size_t c = 0; c < wetList_.size(); ++c)
    {
        const int j = wetList_[c];
        const double a = 0.5*
        (
            biotAlpha_[jn[j*Dim*2]/nvE] + biotAlpha_[jn[j*Dim*2 + 1]/nvE]
        );
        crackDamage_[c] = std::min(std::max(damage[j], 0.0), 1.0);
        pushShare_[c] = a + (1 - a)*crackDamage_[c];
    }
    capacity(x);
    std::vector<char> touched(nPoints_, 0);
    for (size_t c = nWetBefore; c < wetList_.size(); ++c)
    {
        const int j = wetList_[c];
        for (int p = 0; p < Dim; ++p) touched[d_.nodePoint_[jn[(j*Dim + p)*2]]] = 1;
    }
    bool changed = grew;
    if (crackModel_)
    {
        const double wMax = crackModel_->aperture(HUGE_VAL);
        for (size_t c = 0; c < wetList_.size(); ++c)
        {
            const int j = wetList_[c];
            if (wet_[j] != 1) continue;
            double mean = 0;
            for (int p = 0; p < Dim; ++p) mean += pairOpening_[c*Dim + p]/Dim;
            if (crackModel_->aperture(mean) >= wMax)
            {
                wet_[j] = 2;
                changed = true;
                for (int p = 0; p < Dim; ++p)
                {
                    touched[d_.nodePoint_[jn[(j*Dim + p)*2]]] = 1;
                }
            }
        }
        if (changed) capacity(x);
    }
    patternChanged_ = patternChanged_ || changed;

    // Storage with the current apertures
    S_ = matrixS_;
    const double invKf = 1/fluid_.bulkModulus;
    for (size_t c = 0; c < wetList_.size(); ++c)
    {
        const int j = wetList_[c];
        if (wet_[j] != 1) continue;
        const double a = d_.jointArea_[j]/Dim;
        for (int p = 0; p < Dim; ++p)
        {
            const int i = d_.nodePoint_[jn[(j*Dim + p)*2]];
            S_[i] += a*crackModel_->aperture(pairOpening_[c*Dim + p])*invKf;
        }
    }
    double addedNow = 0;
    for (int i = 0; i < nPoints_; ++i)
    {
        if (!touched[i] || !inSystem_[i]) continue;
        const double Wnew = C_[i] + S_[i]*pKeep[i];
        addedNow += Wnew - W_[i];
        // (the saturated microcracks' water comes at the point's pressure)
        energyIn_ += std::max(pKeep[i], fluid_.pMin)*(Wnew - W_[i]);
        W_[i] = Wnew;
    }
    stats_.added += addedNow;
    const double storedMid = std::accumulate(W_.begin(), W_.end(), 0.0);

    // Forchheimer: the matrix's mobility from the current gradients
    // (lagged, Picard)
    if (anyForchheimer_)
    {
        forchheimerMobility();
        assembleMatrix();
    }

    // Crack conductance along each wet crack (linear elements on the
    // facet, reference geometry), added to the matrix's
    std::vector<std::array<int, 3>>& crackPts = crackPts_;
    std::vector<std::array<double, 9>>& crackK = crackK_;
    crackPts.clear();
    crackK.clear();
    std::vector<double> crackW, crackT, crackA;
    const double mu = fluid_.viscosity;
    for (size_t c = 0; c < wetList_.size(); ++c)
    {
        const int j = wetList_[c];
        if (wet_[j] != 1) continue;
        double w3 = 0, wMean = 0;
        for (int p = 0; p < Dim; ++p)
        {
            const double w = crackModel_->conductingAperture
            (
                pairOpening_[c*Dim + p], crackDamage_[c]
            );
            w3 += crackModel_->transmissivity(w, mu)/Dim;
            wMean += w/Dim;
        }
        crackW.push_back(wMean);
        crackT.push_back(w3);
        crackA.push_back(d_.jointArea_[j]);
        std::array<int, 3> pt{{-1, -1, -1}};
        std::array<double, 9> k{};
        double X[3][3] = {};
        for (int p = 0; p < Dim; ++p)
        {
            const int a = jn[(j*Dim + p)*2];
            pt[p] = d_.nodePoint_[a];
            for (int q = 0; q < 3; ++q) X[p][q] = d_.X0_[q][a];
        }
        if (Dim == 2)
        {
            const double L = d_.jointArea_[j];
            const double g = w3/L;
            k = {{g, -g, 0, -g, g, 0, 0, 0, 0}};
        }
        else
        {
            // grad_s N on the triangle: cotangent weights, K_ab = -T
            // cot(angle opposite ab)/2
            for (int a = 0; a < 3; ++a)
            {
                const int b = (a + 1)%3, o = (a + 2)%3;
                double u[3], v[3];
                for (int q = 0; q < 3; ++q)
                {
                    u[q] = X[a][q] - X[o][q];
                    v[q] = X[b][q] - X[o][q];
                }
                const double dot = u[0]*v[0] + u[1]*v[1] + u[2]*v[2];
                const double cx = u[1]*v[2] - u[2]*v[1];
                const double cy = u[2]*v[0] - u[0]*v[2];
                const double cz = u[0]*v[1] - u[1]*v[0];
                const double cr = std::sqrt(cx*cx + cy*cy + cz*cz);
                const double kab = cr > 0 ? -0.5*w3*dot/cr : 0;
                k[a*3 + b] += kab;
                k[b*3 + a] += kab;
                k[a*3 + a] -= kab;
                k[b*3 + b] -= kab;
            }
        }
        crackPts.push_back(pt);
        crackK.push_back(k);
    }

    // Wetted (imposed) points; the free ones numbered
    std::vector<double> pD(nPoints_, 0.0);
    std::vector<char> isD(nPoints_, 0);
    int nWetted = 0;
    for (int i = 0; i < nPoints_; ++i)
    {
        if (inSystem_[i] && wettedPressure(i, pD[i]))
        {
            isD[i] = 1;
        }
    }
    for (size_t q = 0; q < fixedPoint_.size(); ++q)
    {
        const int i = fixedPoint_[q];
        if (!inSystem_[i]) continue;
        isD[i] = 1;
        pD[i] = fixedValue_[q];
    }
    imposed_ = isD;

    // The water's inertia in the cracks: each segment's share of its
    // laminar conductance at the gradient of the present pressures (the
    // wetted points' new ones; lagged, Picard)
    const size_t nInertial =
        crackModel_ && crackModel_->inertial() ? crackPts.size() : 0;
    for (size_t c = 0; c < nInertial; ++c)
    {
        double pe[3] = {0, 0, 0};
        int nMouths = 0;
        for (int a = 0; a < Dim; ++a)
        {
            const int i = crackPts[c][a];
            pe[a] = isD[i] ? pD[i] : std::max(p_[i], fluid_.pMin);
            nMouths += isD[i];
        }
        // |grad p|^2 on the segment: p^T K p/(T A), grad p being uniform
        double pKp = 0;
        for (int a = 0; a < Dim; ++a)
        {
            for (int bb = 0; bb < Dim; ++bb)
            {
                pKp += pe[a]*crackK[c][a*3 + bb]*pe[bb];
            }
        }
        if (!(crackT[c] > 0) || !(crackA[c] > 0)) continue;
        const double G = std::sqrt(std::max(pKp, 0.0)/(crackT[c]*crackA[c]));
        const double L = Dim == 2 ? crackA[c] : std::sqrt(crackA[c]);
        const double share = crackModel_->inertialShare
        (
            crackW[c], G, L, nMouths, mu, fluid_.density
        );
        if (share < 1)
        {
            for (double& k : crackK[c]) k *= share;
        }
    }

    // S p + dt K p = W - C on the free points, the wetted ones known; a
    // free point whose water would go below the cavitation pressure is
    // vapour instead, held at pMin, its water changed only by what flows
    // in (an active set, Elrod's cavitation of a lubricating film): water
    // does not pull the water behind it harder than pMin. (Without it a
    // crack opened behind a lifting fragment reached -1e10 Pa and drew 360
    // times its mouth cell's water from the fluid in a step: waterJet2D
    // coarse at 113 us, the fluid then at -1.8e11 Pa)
    const double pMin = fluid_.pMin;
    vapour_.assign(nPoints_, 0);
    // (K p)_i, matrix and cracks, at the points a filter takes: what
    // flows out of each
    auto applyK = [&](const auto& pressure, const auto& take)
    {
        std::vector<double> q(nPoints_, 0.0);
        for (int i = 0; i < nPoints_; ++i)
        {
            if (!take(i)) continue;
            for (int k = kStart_[i]; k < kStart_[i + 1]; ++k)
            {
                q[i] += kVal_[k]*pressure(kCol_[k]);
            }
        }
        for (size_t c = 0; c < crackPts.size(); ++c)
        {
            for (int a = 0; a < Dim; ++a)
            {
                const int i = crackPts[c][a];
                if (!take(i)) continue;
                for (int bb = 0; bb < Dim; ++bb)
                {
                    q[i] += crackK[c][a*3 + bb]*pressure(crackPts[c][bb]);
                }
            }
        }
        return q;
    };
    auto vapourOutflow = [&](const auto& pressure)
    {
        return applyK(pressure, [&](const int i) { return vapour_[i] == 1; });
    };
    linearSolver& ls = *solver_;
    std::vector<int> row(nPoints_, -1);
    std::vector<int> point;
    Eigen::VectorXd sol;
    int n = 0;
    for (int pass = 0; ; ++pass)
    {
        row.assign(nPoints_, -1);
        point.clear();
        nWetted = 0;
        for (int i = 0; i < nPoints_; ++i)
        {
            if (!inSystem_[i]) continue;
            if (isD[i])
            {
                ++nWetted;
                continue;
            }
            if (vapour_[i]) continue;
            row[i] = int(point.size());
            point.push_back(i);
        }
        if (row != ls.row)
        {
            patternChanged_ = true;
            ls.row = row;
            ls.point = point;
        }
        n = int(point.size());
        auto known = [&](const int jj, double& v)
        {
            if (isD[jj]) { v = pD[jj]; return true; }
            if (vapour_[jj]) { v = pMin; return true; }
            return false;
        };

        std::vector<Eigen::Triplet<double>> t;
        t.reserve(size_t(n)*(2*dim_ + 4));
        Eigen::VectorXd b(n);
        for (int r = 0; r < n; ++r)
        {
            const int i = point[r];
            t.emplace_back(r, r, S_[i]);
            b[r] = W_[i] - C_[i];
            for (int q = kStart_[i]; q < kStart_[i + 1]; ++q)
            {
                const int jj = kCol_[q];
                const double v = dt*kVal_[q];
                double pk;
                if (row[jj] >= 0) t.emplace_back(r, row[jj], v);
                else if (known(jj, pk)) b[r] -= v*pk;
            }
        }
        for (size_t c = 0; c < crackPts.size(); ++c)
        {
            for (int a = 0; a < Dim; ++a)
            {
                const int i = crackPts[c][a];
                const int r = row[i];
                if (r < 0) continue;
                for (int bb = 0; bb < Dim; ++bb)
                {
                    const int jj = crackPts[c][bb];
                    const double v = dt*crackK[c][a*3 + bb];
                    double pk;
                    if (row[jj] >= 0) t.emplace_back(r, row[jj], v);
                    else if (known(jj, pk)) b[r] -= v*pk;
                }
            }
        }
        sol.resize(0);
        if (n > 0)
        {
            ls.A.resize(n, n);
            ls.A.setFromTriplets(t.begin(), t.end());
            if (patternChanged_ || !ls.analysed)
            {
                ls.ldlt.analyzePattern(ls.A);
                ls.analysed = true;
                patternChanged_ = false;
            }
            ls.ldlt.factorize(ls.A);
            if (ls.ldlt.info() != Eigen::Success)
            {
                throw error(msg("poreFlow: the flow matrix (", n, " points) could"
                    " not be factorised"));
            }
            sol = ls.ldlt.solve(b);
        }

        // The set: free points below pMin turn to vapour; vapour points the
        // water that flows in at pMin would fill go back to the free ones
        auto pressureAt = [&](const int j)
        {
            double pk = 0;
            return row[j] >= 0 ? sol[row[j]] : (known(j, pk) ? pk : 0.0);
        };
        std::vector<char> next(vapour_);
        bool changed = false;
        for (int r = 0; r < n; ++r)
        {
            if (sol[r] < pMin)
            {
                next[point[r]] = 1;
                changed = true;
            }
        }
        if (pass > 0)
        {
            const std::vector<double> out = vapourOutflow(pressureAt);
            for (int i = 0; i < nPoints_; ++i)
            {
                if (vapour_[i] && W_[i] - dt*out[i] > C_[i] + S_[i]*pMin)
                {
                    next[i] = 0;
                    changed = true;
                }
            }
        }
        // (a set that cycles is left at its last solve: the water is
        // conserved all the same, a point may end a little below pMin)
        if (!changed || pass >= 50)
        {
            break;
        }
        vapour_.swap(next);
    }

    // New pressures and water
    for (int r = 0; r < n; ++r)
    {
        const int i = point[r];
        p_[i] = sol[r];
        W_[i] = C_[i] + S_[i]*p_[i];
    }
    // The wetted points' own water changes too (its storage at the new
    // imposed pressure): water the fluid gives as well
    std::fill(wettedFlux_.begin(), wettedFlux_.end(), 0.0);
    std::fill(conductionFlux_.begin(), conductionFlux_.end(), 0.0);
    for (int i = 0; i < nPoints_; ++i)
    {
        if (!isD[i]) continue;
        p_[i] = pD[i];
        const double Wnew = C_[i] + S_[i]*p_[i];
        exchanged_[i] += Wnew - W_[i];
        if (!fromChamber(i)) energyIn_ += pD[i]*(Wnew - W_[i]);
        wettedFlux_[i] = (Wnew - W_[i])/dt;
        W_[i] = Wnew;
    }
    // Vapour points: at pMin, their water changed by what flowed in; the
    // rest of their capacity is vapour (p_ below pMin records how much)
    const bool anyVapour =
        std::find(vapour_.begin(), vapour_.end(), 1) != vapour_.end();
    if (anyVapour)
    {
        for (int i = 0; i < nPoints_; ++i)
        {
            if (vapour_[i]) p_[i] = pMin;
        }
        const std::vector<double> out =
            vapourOutflow([&](const int j) { return p_[j]; });
        for (int i = 0; i < nPoints_; ++i)
        {
            if (vapour_[i]) W_[i] -= dt*out[i];
        }
    }
    const double storedAfter = std::accumulate(W_.begin(), W_.end(), 0.0);
    stats_.inflow += storedAfter - storedMid;
    stats_.stored = storedAfter;

    // Flow rate from each wetted point into the rock: its storage change
    // and (K p)_i to the free points; their sum is the change of the
    // stored water (the rows of K sum to 0)
    stats_.inflowRate = 0;
    for (int i = 0; i < nPoints_; ++i)
    {
        if (!isD[i]) continue;
        double q = 0;
        for (int k = kStart_[i]; k < kStart_[i + 1]; ++k) q += kVal_[k]*p_[kCol_[k]];
        wettedFlux_[i] += q;
        conductionFlux_[i] += q;
        exchanged_[i] += q*dt;
        if (!fromChamber(i)) energyIn_ += pD[i]*q*dt;
    }
    for (size_t c = 0; c < crackPts.size(); ++c)
    {
        for (int a = 0; a < Dim; ++a)
        {
            const int i = crackPts[c][a];
            if (!isD[i]) continue;
            for (int bb = 0; bb < Dim; ++bb)
            {
                const double q = crackK[c][a*3 + bb]*p_[crackPts[c][bb]];
                wettedFlux_[i] += q;
                conductionFlux_[i] += q;
                exchanged_[i] += q*dt;
                if (!fromChamber(i)) energyIn_ += pD[i]*q*dt;
            }
        }
    }
    for (int i = 0; i < nPoints_; ++i) stats_.inflowRate += wettedFlux_[i];

    for (int i = 0; anyVapour && i < nPoints_; ++i)
    {
        if (vapour_[i] && S_[i] > 0) p_[i] = (W_[i] - C_[i])/S_[i];
    }

    // The flow's dissipation over the step, dt p^T K p at the pressures
    // it ran at (vapour at pMin)
    {
        auto pe = [&](const int j) { return vapour_[j] ? pMin : p_[j]; };
        const std::vector<double> Kp =
            applyK(pe, [&](const int i) { return inSystem_[i] == 1; });
        double D = 0;
        for (int i = 0; i < nPoints_; ++i) D += pe(i)*Kp[i];
        flowDissipation_ += dt*D;
    }

    // Each point's own conductance (the diagonal of K): its admittance
    for (int i = 0; i < nPoints_; ++i)
    {
        if (!inSystem_[i]) continue;
        double k = 0;
        for (int q = kStart_[i]; q < kStart_[i + 1]; ++q)
        {
            if (kCol_[q] == i) k += kVal_[q];
        }
        diagK_[i] = k;
    }
    for (size_t c = 0; c < crackPts.size(); ++c)
    {
        for (int a = 0; a < Dim; ++a)
        {
            diagK_[crackPts[c][a]] += crackK[c][a*3 + a];
        }
    }

    // Element pressures of the new state
    const int nv = Dim + 1;
    for (const int e : drained_)
    {
        double s = 0;
        for (int k = 0; k < nv; ++k) s += pointPressure(d_.nodePoint_[e*nv + k]);
        pElement_[e] = s/nv;
    }

    // Statistics
    ++stats_.nSolves;
    stats_.lastDt = dt;
    stats_.nPoints = n + nWetted;
    stats_.nWetted = nWetted;
    stats_.nWetCracks = 0;
    stats_.nOpenCracks = 0;
    stats_.maxCrackPressure = 0;
    for (const int j : wetList_)
    {
        if (wet_[j] == 1)
        {
            ++stats_.nWetCracks;
            stats_.maxCrackPressure =
                std::max(stats_.maxCrackPressure, crackPressure(j));
        }
        else
        {
            ++stats_.nOpenCracks;
        }
    }
    stats_.maxPorePressure = 0;
    for (const int e : drained_)
    {
        stats_.maxPorePressure = std::max(stats_.maxPorePressure, pElement_[e]);
    }
}


// * * * * * * * * * * * * * * * * * Access  * * * * * * * * * * * * * * * //

double fdem::poreFlow::waterEnergy() const
{
    // (W - C)^2/(2S) at each point, continued linearly below pMin, where
    // the water pushes with pMin (vapour)
    double E = 0;
    for (int i = 0; i < nPoints_; ++i)
    {
        if (!inSystem_[i] || !(S_[i] > 0)) continue;
        E += storedWaterEnergy(W_[i] - C_[i], S_[i], 0, fluid_.pMin);
    }
    return E + (chambers_ ? chambers_->waterEnergy() : 0.0);
}


double fdem::poreFlow::crackPressure(const int j) const
{
    if (wet_[j] != 1) return 0;
    double p = -HUGE_VAL;
    for (int q = 0; q < dim_; ++q)
    {
        p = std::max
        (
            p, pointPressure(d_.nodePoint_[d_.jointNodes_[(j*dim_ + q)*2]])
        );
    }
    return p;
}


double fdem::poreFlow::maxCrackAperture() const
{
    return crackModel_ ? crackModel_->aperture(HUGE_VAL) : 0;
}


double fdem::poreFlow::crackWaterPenalty(const double h) const
{
    if (!crackModel_) return 0;
    return fluid_.bulkModulus*h/crackModel_->minAperture();
}


// ************************************************************************* //
