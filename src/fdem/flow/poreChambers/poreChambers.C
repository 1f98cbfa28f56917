/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)
\*---------------------------------------------------------------------------*/

#include "poreChambers.H"
#include "error.H"
#include "unionFind.H"

#include <algorithm>
#include <cmath>
#include <numeric>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * //

fdem::poreChambers::poreChambers
(
    const discretisation& d,
    const poreFluidSettings& fluid,
    const std::vector<double>& pInit
)
:
    d_(d),
    bulkModulus_(fluid.bulkModulus),
    pMin_(fluid.pMin),
    given_(0)
{
    const int dim = d.dim_;
    const int nFacets = int(d.facetNodes_.size());
    const int nPoints = int(pInit.size());

    // Components of the boundary facets through their mesh points
    std::vector<int> parent(nPoints);
    std::iota(parent.begin(), parent.end(), 0);
    auto root = [&](const int i) { return findRoot(parent, i); };
    for (int f = 0; f < nFacets; ++f)
    {
        const int r0 = root(d.nodePoint_[d.facetNodes_[f][0]]);
        for (int k = 1; k < dim; ++k)
        {
            const int r = root(d.nodePoint_[d.facetNodes_[f][k]]);
            if (r != r0) parent[r] = r0;
        }
    }

    // Each component's enclosed volume seen from outside the solid
    std::vector<int> component(nPoints, -1);
    std::vector<double> enclosed;
    std::vector<int> facetComponent(nFacets);
    for (int f = 0; f < nFacets; ++f)
    {
        int& c = component[root(d.nodePoint_[d.facetNodes_[f][0]])];
        if (c < 0)
        {
            c = int(enclosed.size());
            enclosed.push_back(0);
        }
        facetComponent[f] = c;
        const std::array<double, 3> S = d.facetAreaVector(f, d.X0_);
        for (int k = 0; k < dim; ++k)
        {
            const int n = d.facetNodes_[f][k];
            for (int q = 0; q < dim; ++q)
            {
                enclosed[c] -= d.X0_[q][n]*S[q]/(dim*dim);
            }
        }
    }

    // Holes: a positive volume, beyond the round-off of the largest
    double largest = 0;
    for (const double v : enclosed) largest = std::max(largest, std::abs(v));
    std::vector<int> chamberOf(enclosed.size(), -1);
    for (size_t c = 0; c < enclosed.size(); ++c)
    {
        if (enclosed[c] > 1e-10*largest)
        {
            chamberOf[c] = int(p0_.size());
            p0_.push_back(0);
            V_.push_back(enclosed[c]);
        }
    }
    const int nC = nChambers();

    facetChamber_.assign(nFacets, -1);
    pointChamber_.assign(nPoints, -1);
    facetStart_.assign(nC + 1, 0);
    pointStart_.assign(nC + 1, 0);
    for (int f = 0; f < nFacets; ++f)
    {
        const int c = chamberOf[facetComponent[f]];
        facetChamber_[f] = c;
        if (c < 0) continue;
        ++facetStart_[c + 1];
        for (int k = 0; k < dim; ++k)
        {
            int& pc = pointChamber_[d.nodePoint_[d.facetNodes_[f][k]]];
            if (pc < 0)
            {
                pc = c;
                ++pointStart_[c + 1];
            }
        }
    }
    std::partial_sum(facetStart_.begin(), facetStart_.end(), facetStart_.begin());
    std::partial_sum(pointStart_.begin(), pointStart_.end(), pointStart_.begin());
    facet_.resize(facetStart_.back());
    point_.resize(pointStart_.back());
    std::vector<int> fill(facetStart_.begin(), facetStart_.end() - 1);
    for (int f = 0; f < nFacets; ++f)
    {
        if (facetChamber_[f] >= 0) facet_[fill[facetChamber_[f]]++] = f;
    }
    fill.assign(pointStart_.begin(), pointStart_.end() - 1);
    for (int i = 0; i < nPoints; ++i)
    {
        const int c = pointChamber_[i];
        if (c < 0) continue;
        point_[fill[c]++] = i;
        p0_[c] += pInit[i];
    }
    for (auto& xb : xbar_) xb.assign(nC, 0.0);
    for (int c = 0; c < nC; ++c)
    {
        const int np = std::max(1, pointStart_[c + 1] - pointStart_[c]);
        p0_[c] /= np;
    }
    // The reference point of each chamber: the mean of its facet nodes
    std::vector<int> nNodes(nC, 0);
    for (int f = 0; f < nFacets; ++f)
    {
        const int c = facetChamber_[f];
        if (c < 0) continue;
        for (int k = 0; k < dim; ++k)
        {
            const int n = d.facetNodes_[f][k];
            for (int r = 0; r < dim; ++r) xbar_[r][c] += d.X0_[r][n];
            ++nNodes[c];
        }
    }
    for (int c = 0; c < nC; ++c)
    {
        for (int r = 0; r < dim; ++r) xbar_[r][c] /= nNodes[c];
        V_[c] = volume(c, d.X0_);
    }

    // Saturated at the start: the water fills each pore at p0
    W_ = V_;
    p_ = p0_;
    open_.assign(nC, 0);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * //

void fdem::poreChambers::facetVolume
(
    const int c,
    const int f,
    const std::array<std::vector<double>, 3>& x,
    double& V,
    double g[3][3]
) const
{
    // The signed volume of the simplex of the facet and the chamber's
    // reference point xbar (the facet's share of V) and its gradient by
    // each facet node: the push is the exact gradient of V even where a
    // joint's elasticity parts the copies of a wall point (with -p S/dim
    // on each node it is not, and the water's energy drifted by 1 % of
    // the motion's in 2000 steps of a vibrating pore)
    const int dim = d_.dim_;
    double y[3][3] = {};
    for (int k = 0; k < dim; ++k)
    {
        const int n = d_.facetNodes_[f][k];
        for (int r = 0; r < dim; ++r) y[k][r] = x[r][n] - xbar_[r][c];
    }
    const std::array<double, 3> S = d_.facetAreaVector(f, x);
    if (dim == 2)
    {
        // S = sigma J(y_1 - y_0), J(v) = (v_y, -v_x)
        const double Jx = y[1][1] - y[0][1], Jy = -(y[1][0] - y[0][0]);
        const double sigma = S[0]*Jx + S[1]*Jy >= 0 ? 1.0 : -1.0;
        // V_f = -(sigma/2) y_0 . J y_1
        V = -0.5*sigma*(y[0][0]*y[1][1] - y[0][1]*y[1][0]);
        g[0][0] = -0.5*sigma*y[1][1];
        g[0][1] = 0.5*sigma*y[1][0];
        g[1][0] = 0.5*sigma*y[0][1];
        g[1][1] = -0.5*sigma*y[0][0];
    }
    else
    {
        auto cross = [](const double* u, const double* v, double* w)
        {
            w[0] = u[1]*v[2] - u[2]*v[1];
            w[1] = u[2]*v[0] - u[0]*v[2];
            w[2] = u[0]*v[1] - u[1]*v[0];
        };
        // S = sigma (y_1 - y_0) x (y_2 - y_0)/2; V_f = -(sigma/6) y_0 . (y_1 x y_2)
        double e1[3], e2[3], n[3];
        for (int r = 0; r < 3; ++r)
        {
            e1[r] = y[1][r] - y[0][r];
            e2[r] = y[2][r] - y[0][r];
        }
        cross(e1, e2, n);
        const double sigma =
            S[0]*n[0] + S[1]*n[1] + S[2]*n[2] >= 0 ? 1.0 : -1.0;
        cross(y[1], y[2], g[0]);
        cross(y[2], y[0], g[1]);
        cross(y[0], y[1], g[2]);
        V = 0;
        for (int r = 0; r < 3; ++r) V += y[0][r]*g[0][r];
        V *= -sigma/6;
        for (int k = 0; k < 3; ++k)
        {
            for (int r = 0; r < 3; ++r) g[k][r] *= -sigma/6;
        }
    }
}


double fdem::poreChambers::volume
(
    const int c,
    const std::array<std::vector<double>, 3>& x
) const
{
    double V = 0;
    for (int q = facetStart_[c]; q < facetStart_[c + 1]; ++q)
    {
        double Vf, g[3][3];
        facetVolume(c, facet_[q], x, Vf, g);
        V += Vf;
    }
    return V;
}


void fdem::poreChambers::update(const std::array<std::vector<double>, 3>& x)
{
    const int nC = nChambers();
    #pragma omp parallel for schedule(static) if(nC >= 256)
    for (int c = 0; c < nC; ++c)
    {
        if (open_[c]) continue;
        V_[c] = volume(c, x);
        p_[c] = p0_[c] + bulkModulus_*(W_[c] - V_[c])/W_[c];
    }
}


void fdem::poreChambers::addForces
(
    const std::array<std::vector<double>, 3>& x,
    std::array<std::vector<double>, 3>& f
) const
{
    // -dE/dx = p dV/dx, E the water's energy. A facet's nodes are its own
    // element's, and the facets of one element on holes that share its
    // vertex are in one chamber (joined through the point): a chamber a
    // thread
    const int dim = d_.dim_;
    const int nC = nChambers();
    #pragma omp parallel for schedule(static) if(nC >= 256)
    for (int c = 0; c < nC; ++c)
    {
        if (open_[c]) continue;
        const double p = pressure(c);
        for (int q = facetStart_[c]; q < facetStart_[c + 1]; ++q)
        {
            const int fc = facet_[q];
            double Vf, g[3][3];
            facetVolume(c, fc, x, Vf, g);
            for (int k = 0; k < dim; ++k)
            {
                const int n = d_.facetNodes_[fc][k];
                for (int r = 0; r < dim; ++r) f[r][n] += p*g[k][r];
            }
        }
    }
}


void fdem::poreChambers::give(const int c, const double dW)
{
    W_[c] -= dW;
    given_ += dW;
    // (an emptied chamber is vapour: its pressure stays at pMin)
    W_[c] = std::max(W_[c], 1e-12*V_[c]);
}


double fdem::poreChambers::waterEnergy() const
{
    double E = 0;
    for (int c = 0; c < nChambers(); ++c)
    {
        if (open_[c]) continue;
        E += storedWaterEnergy(W_[c] - V_[c], W_[c]/bulkModulus_, p0_[c], pMin_);
    }
    return E;
}


int fdem::poreChambers::nClosed() const
{
    return int(std::count(open_.begin(), open_.end(), 0));
}


std::array<double, 2> fdem::poreChambers::pressureRange() const
{
    std::array<double, 2> r{{HUGE_VAL, -HUGE_VAL}};
    for (int c = 0; c < nChambers(); ++c)
    {
        if (open_[c]) continue;
        r[0] = std::min(r[0], pressure(c));
        r[1] = std::max(r[1], pressure(c));
    }
    if (r[0] > r[1]) r = {{0, 0}};
    return {{r[1], r[0]}};
}
