/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)
\*---------------------------------------------------------------------------*/

#include "rigidFragments.H"
#include "fragmentFinder.H"

#include <Eigen/Dense>

#include <cmath>

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void fdem::rigidFragments::build
(
    const fragmentInfo& f,
    const double maxVolume,
    const int nodesPerElement,
    const std::vector<char>& constrained
)
{
    start_.clear();
    nodes_.clear();
    nodeBody_.clear();
    if (!(maxVolume > 0) || f.nFragments < 2) return;

    // Candidate fragments: detached and small enough
    std::vector<int> body(f.nFragments, -1);
    std::vector<char> refused(f.nFragments, 0);
    const int nE = int(f.elementFragment.size());
    for (int e = 0; e < nE; ++e)
    {
        const int i = f.elementFragment[e];
        for (int k = 0; k < nodesPerElement; ++k)
        {
            const size_t n = size_t(e)*nodesPerElement + k;
            if (n < constrained.size() && constrained[n]) refused[i] = 1;
        }
    }
    int nB = 0;
    for (int i = 0; i < f.nFragments; ++i)
    {
        if (f.detached[i] && !refused[i] && f.volume[i] <= maxVolume)
        {
            body[i] = nB++;
        }
    }
    if (nB == 0) return;

    // Nodes per body (counting sort: deterministic, by node number)
    nodeBody_.assign(size_t(nE)*nodesPerElement, -1);
    start_.assign(nB + 1, 0);
    for (int e = 0; e < nE; ++e)
    {
        const int b = body[f.elementFragment[e]];
        if (b < 0) continue;
        for (int k = 0; k < nodesPerElement; ++k)
        {
            nodeBody_[size_t(e)*nodesPerElement + k] = b;
        }
        start_[b + 1] += nodesPerElement;
    }
    for (int b = 0; b < nB; ++b) start_[b + 1] += start_[b];
    nodes_.resize(start_[nB]);
    std::vector<int> fill(start_.begin(), start_.end() - 1);
    for (int n = 0; n < int(nodeBody_.size()); ++n)
    {
        const int b = nodeBody_[n];
        if (b >= 0) nodes_[fill[b]++] = n;
    }
}


template<int Dim>
double fdem::rigidFragments::project
(
    std::array<std::vector<double>, 3>& x,
    std::array<std::vector<double>, 3>& v,
    const std::vector<double>& mass,
    const std::vector<double>& addedMass,
    const double dt
) const
{
    using vec = Eigen::Vector3d;
    double removed = 0;
    for (int b = 0; b + 1 < int(start_.size()); ++b)
    {
        const int i0 = start_[b], i1 = start_[b + 1];
        auto nodeMass = [&](const int n)
        {
            return mass[n] + (addedMass.empty() ? 0.0 : addedMass[n]);
        };
        auto pos = [&](const int n)
        {
            return vec(x[0][n], x[1][n], Dim == 3 ? x[2][n] : 0.0);
        };
        auto vel = [&](const int n)
        {
            return vec(v[0][n], v[1][n], Dim == 3 ? v[2][n] : 0.0);
        };

        // Mass, centre of mass, momentum
        double M = 0;
        vec c = vec::Zero(), P = vec::Zero();
        for (int i = i0; i < i1; ++i)
        {
            const int n = nodes_[i];
            const double mn = nodeMass(n);
            M += mn;
            c += mn*pos(n);
            P += mn*vel(n);
        }
        if (!(M > 0)) continue;
        c /= M;
        const vec V = P/M;

        // Angular momentum and inertia about c
        vec L = vec::Zero();
        Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
        for (int i = i0; i < i1; ++i)
        {
            const int n = nodes_[i];
            const double mn = nodeMass(n);
            const vec r = pos(n) - c;
            L += mn*r.cross(vel(n));
            I += mn*(r.squaredNorm()*Eigen::Matrix3d::Identity() - r*r.transpose());
        }
        vec w = vec::Zero();
        if (Dim == 2)
        {
            if (I(2, 2) > 0) w.z() = L.z()/I(2, 2);
        }
        else
        {
            // A body of collinear nodes has no inertia about its line:
            // the least-squares angular velocity
            w = I.completeOrthogonalDecomposition().solve(L);
        }

        // The rotation of the step, exactly (Rodrigues)
        const double theta = w.norm()*dt;
        const vec k = theta > 0 ? vec(w/w.norm()) : vec(0, 0, 1);
        const double cs = std::cos(theta), sn = std::sin(theta);
        for (int i = i0; i < i1; ++i)
        {
            const int n = nodes_[i];
            const double mn = nodeMass(n);
            const vec r = pos(n) - c;
            removed += 0.5*mn*(vel(n) - (V + w.cross(r))).squaredNorm();
            const vec rNew = r*cs + k.cross(r)*sn + k*(k.dot(r))*(1 - cs);
            const vec xNew = c + dt*V + rNew;
            // The velocity at the new positions: the next step's momenta
            // about them are exactly M V and I w (at the old ones the
            // field would not be rigid there, and w would drift by
            // (w dt)^2 a step)
            const vec vNew = V + w.cross(rNew);
            for (int d = 0; d < Dim; ++d)
            {
                v[d][n] = vNew[d];
                if (dt > 0) x[d][n] = xNew[d];
            }
        }
    }
    return removed;
}


// * * * * * * * * * * * * * Explicit Instantiation  * * * * * * * * * * * * //

template double fdem::rigidFragments::project<2>
(
    std::array<std::vector<double>, 3>&, std::array<std::vector<double>, 3>&,
    const std::vector<double>&, const std::vector<double>&, double
) const;
template double fdem::rigidFragments::project<3>
(
    std::array<std::vector<double>, 3>&, std::array<std::vector<double>, 3>&,
    const std::vector<double>&, const std::vector<double>&, double
) const;
