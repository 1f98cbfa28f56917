/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)
\*---------------------------------------------------------------------------*/

#include "discretisation.H"
#include "error.H"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <set>

namespace
{

// A cell face (dim vertices, sorted) and who it belongs to
struct faceKey
{
    std::array<int, 3> v;   // sorted mesh points; unused = -1
    int element;
    int face;               // local face = index of the opposite vertex

    bool operator<(const faceKey& o) const
    {
        if (v != o.v) return v < o.v;
        return element < o.element;
    }
};

// Facet area vector (2D: length times right-hand normal) from points
std::array<double, 3> areaVector
(
    int dim,
    const std::array<std::array<double, 3>, 3>& p
)
{
    if (dim == 2)
    {
        const double tx = p[1][0] - p[0][0], ty = p[1][1] - p[0][1];
        return {{ty, -tx, 0}};
    }
    const double ax = p[1][0] - p[0][0], ay = p[1][1] - p[0][1],
        az = p[1][2] - p[0][2];
    const double bx = p[2][0] - p[0][0], by = p[2][1] - p[0][1],
        bz = p[2][2] - p[0][2];
    return {{0.5*(ay*bz - az*by), 0.5*(az*bx - ax*bz), 0.5*(ax*by - ay*bx)}};
}

} // End anonymous namespace


fdem::discretisation::discretisation(const conformingMesh& mesh)
:
    dim_(mesh.dim),
    nElements_(mesh.nCells()),
    nNodes_(mesh.nCells()*(mesh.dim + 1)),
    nJoints_(0),
    groupNames_(mesh.groupNames)
{
    if (dim_ != 2 && dim_ != 3)
    {
        throw error(msg("mesh dim = ", dim_, ": allowed 2 or 3"));
    }
    const int nv = dim_ + 1;
    const int np = mesh.nPoints();
    if
    (
        int(mesh.y.size()) != np || int(mesh.z.size()) != np
     || int(mesh.cellGroup.size()) != mesh.nCells()
     || int(mesh.facetGroup.size()) != mesh.nFacets()
    )
    {
        throw error("mesh: inconsistent array sizes (x, y, z, cellGroup, "
            "facetGroup)");
    }
    if (nElements_ == 0)
    {
        throw error("mesh: no cells");
    }

    // Elements: owned nodes, orientation, Dm^-1, volume, altitude
    std::vector<std::array<int, 4>> cells(mesh.cells);
    for (auto& c : X0_) c.resize(nNodes_);
    nodePoint_.resize(nNodes_);
    elementGroup_ = mesh.cellGroup;
    V0_.resize(nElements_);
    minAltitude_.resize(nElements_);
    for (auto& c : DmInv_) c.assign(nElements_, 0.0);

    for (int e = 0; e < nElements_; ++e)
    {
        std::array<int, 4>& c = cells[e];
        for (int k = 0; k < nv; ++k)
        {
            if (c[k] < 0 || c[k] >= np)
            {
                throw error(msg("mesh cell ", e, " vertex ", k, " = ", c[k],
                    ": allowed 0..", np - 1));
            }
        }
        Eigen::Matrix3d Dm = Eigen::Matrix3d::Identity();
        auto fill = [&]()
        {
            for (int k = 1; k < nv; ++k)
            {
                Dm(0, k-1) = mesh.x[c[k]] - mesh.x[c[0]];
                Dm(1, k-1) = mesh.y[c[k]] - mesh.y[c[0]];
                if (dim_ == 3) Dm(2, k-1) = mesh.z[c[k]] - mesh.z[c[0]];
            }
        };
        fill();
        double det = Dm.topLeftCorner(dim_, dim_).determinant();
        if (det < 0)
        {
            std::swap(c[1], c[2]);
            fill();
            det = -det;
        }
        const double V = det/(dim_ == 2 ? 2.0 : 6.0);

        // Largest face area -> smallest altitude dim*V/area
        double maxArea = 0;
        for (int f = 0; f < nv; ++f)
        {
            std::array<std::array<double, 3>, 3> p{};
            int i = 0;
            for (int k = 0; k < nv; ++k)
            {
                if (k == f) continue;
                p[i++] = {{mesh.x[c[k]], mesh.y[c[k]], mesh.z[c[k]]}};
            }
            const auto a = areaVector(dim_, p);
            maxArea = std::max
            (
                maxArea, std::sqrt(a[0]*a[0] + a[1]*a[1] + a[2]*a[2])
            );
        }
        if (!(V > 1e-14*std::pow(maxArea, double(dim_)/(dim_ - 1))))
        {
            throw error(msg("mesh cell ", e, ": degenerate (volume ", V,
                "); cells must have positive volume"));
        }
        V0_[e] = V;
        minAltitude_[e] = dim_*V/maxArea;

        Eigen::MatrixXd inv = Dm.topLeftCorner(dim_, dim_).inverse();
        for (int r = 0; r < dim_; ++r)
        {
            for (int s = 0; s < dim_; ++s)
            {
                DmInv_[r*dim_ + s][e] = inv(r, s);
            }
        }
        for (int k = 0; k < nv; ++k)
        {
            const int n = e*nv + k;
            nodePoint_[n] = c[k];
            X0_[0][n] = mesh.x[c[k]];
            X0_[1][n] = mesh.y[c[k]];
            X0_[2][n] = dim_ == 3 ? mesh.z[c[k]] : 0.0;
        }
    }

    // Physical points: every element's copy of the mesh point
    if (mesh.groupPoints.size() != mesh.groupPointTags.size())
    {
        throw error("mesh: inconsistent array sizes (groupPoints, "
            "groupPointTags)");
    }
    groupPointTags_ = mesh.groupPointTags;
    groupPointNodes_.resize(mesh.groupPoints.size());
    for (size_t i = 0; i < mesh.groupPoints.size(); ++i)
    {
        for (int n = 0; n < nNodes_; ++n)
        {
            if (nodePoint_[n] == mesh.groupPoints[i])
            {
                groupPointNodes_[i].push_back(n);
            }
        }
    }

    // All cell faces, sorted: equal neighbours are interior facets
    std::vector<faceKey> faces;
    faces.reserve(size_t(nElements_)*nv);
    for (int e = 0; e < nElements_; ++e)
    {
        for (int f = 0; f < nv; ++f)
        {
            faceKey k{{{-1, -1, -1}}, e, f};
            int i = 0;
            for (int v = 0; v < nv; ++v)
            {
                if (v != f) k.v[i++] = cells[e][v];
            }
            std::sort(k.v.begin(), k.v.begin() + dim_);
            faces.push_back(k);
        }
    }
    std::sort(faces.begin(), faces.end());

    // Owned node of element e at mesh point p
    auto ownedNode = [&](int e, int p)
    {
        for (int k = 0; k < nv; ++k)
        {
            if (cells[e][k] == p) return e*nv + k;
        }
        return -1;
    };
    auto nodeCoord = [&](int n)
    {
        return std::array<double, 3>{{X0_[0][n], X0_[1][n], X0_[2][n]}};
    };

    for (size_t i = 0; i < faces.size(); )
    {
        size_t j = i + 1;
        while (j < faces.size() && faces[j].v == faces[i].v) ++j;
        if (j - i > 2)
        {
            throw error(msg("mesh: facet of cell ", faces[i].element,
                " is shared by ", j - i, " cells: allowed at most 2"));
        }
        if (j - i == 2)
        {
            const faceKey& A = faces[i];
            const faceKey& B = faces[i + 1];
            std::array<int, 6> pairs{};
            std::array<std::array<double, 3>, 3> p{};
            for (int q = 0; q < dim_; ++q)
            {
                pairs[2*q] = ownedNode(A.element, A.v[q]);
                pairs[2*q + 1] = ownedNode(B.element, A.v[q]);
                p[q] = nodeCoord(pairs[2*q]);
            }
            std::array<double, 3> a = areaVector(dim_, p);
            const int opp = A.element*nv + A.face;
            const auto xo = nodeCoord(opp);
            const double side =
                a[0]*(xo[0] - p[0][0]) + a[1]*(xo[1] - p[0][1])
              + a[2]*(xo[2] - p[0][2]);
            if (side > 0)
            {
                // Normal points into A: reverse the pair order
                std::swap(pairs[0], pairs[2]);
                std::swap(pairs[1], pairs[3]);
            }
            const double area =
                std::sqrt(a[0]*a[0] + a[1]*a[1] + a[2]*a[2]);
            const double hA = dim_*V0_[A.element]/area;
            const double hB = dim_*V0_[B.element]/area;
            for (int q = 0; q < 2*dim_; ++q) jointNodes_.push_back(pairs[q]);
            jointArea_.push_back(area);
            jointSize_.push_back(hA + hB);
            ++nJoints_;
        }
        i = j;
    }

    // Node -> joint-pair CSR (ascending joint order: deterministic sums)
    nodePairStart_.assign(nNodes_ + 1, 0);
    for (int s = 0; s < int(jointNodes_.size()); ++s)
    {
        ++nodePairStart_[jointNodes_[s] + 1];
    }
    for (int n = 0; n < nNodes_; ++n)
    {
        nodePairStart_[n + 1] += nodePairStart_[n];
    }
    nodePair_.resize(jointNodes_.size());
    {
        std::vector<int> fill(nodePairStart_.begin(), nodePairStart_.end() - 1);
        for (int s = 0; s < int(jointNodes_.size()); ++s)
        {
            nodePair_[fill[jointNodes_[s]]++] = s;
        }
    }

    // Boundary facets: find the (first) cell face with the same vertices
    for (int bf = 0; bf < mesh.nFacets(); ++bf)
    {
        faceKey k{{{-1, -1, -1}}, -1, -1};
        for (int q = 0; q < dim_; ++q) k.v[q] = mesh.facets[bf][q];
        std::sort(k.v.begin(), k.v.begin() + dim_);
        auto it = std::lower_bound(faces.begin(), faces.end(), k);
        if (it == faces.end() || it->v != k.v)
        {
            throw error(msg("mesh boundary facet ", bf, " (group ",
                mesh.facetGroup[bf], "): its vertices are no face of any "
                "cell"));
        }
        const int e = it->element;
        std::array<int, 3> nodes{{-1, -1, -1}};
        for (int q = 0; q < dim_; ++q)
        {
            nodes[q] = ownedNode(e, mesh.facets[bf][q]);
        }
        facetNodes_.push_back(nodes);
        facetGroup_.push_back(mesh.facetGroup[bf]);
        facetElement_.push_back(e);
        facetOpposite_.push_back(e*nv + it->face);
    }
}


std::array<double, 3> fdem::discretisation::facetAreaVector
(
    const int f,
    const std::array<std::vector<double>, 3>& x
) const
{
    std::array<std::array<double, 3>, 3> p{};
    for (int q = 0; q < dim_; ++q)
    {
        const int n = facetNodes_[f][q];
        p[q] = {{x[0][n], x[1][n], dim_ == 3 ? x[2][n] : 0.0}};
    }
    std::array<double, 3> a = areaVector(dim_, p);
    const int o = facetOpposite_[f];
    const double side =
        a[0]*(x[0][o] - p[0][0]) + a[1]*(x[1][o] - p[0][1])
      + (dim_ == 3 ? a[2]*(x[2][o] - p[0][2]) : 0.0);
    if (side > 0)
    {
        a = {{-a[0], -a[1], -a[2]}};
    }
    return a;
}


std::string fdem::discretisation::groupName(int groupDim, int tag) const
{
    auto it = groupNames_.find({groupDim, tag});
    if (it != groupNames_.end()) return it->second;
    return std::to_string(tag);
}


int fdem::discretisation::findGroup
(
    int groupDim,
    const std::string& nameOrTag
) const
{
    for (const auto& g : groupNames_)
    {
        if (g.first.first == groupDim && g.second == nameOrTag)
        {
            return g.first.second;
        }
    }
    const std::vector<int>& tags =
        groupDim == dim_ ? elementGroup_
      : groupDim == 0 ? groupPointTags_ : facetGroup_;
    for (int t : std::set<int>(tags.begin(), tags.end()))
    {
        if (std::to_string(t) == nameOrTag) return t;
    }
    return -1;
}


std::vector<int> fdem::discretisation::pointGroupNodes(const int tag) const
{
    std::vector<int> nodes;
    for (size_t i = 0; i < groupPointTags_.size(); ++i)
    {
        if (groupPointTags_[i] != tag) continue;
        nodes.insert
        (
            nodes.end(), groupPointNodes_[i].begin(), groupPointNodes_[i].end()
        );
    }
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    return nodes;
}


std::string fdem::discretisation::groupList(int groupDim) const
{
    const std::vector<int>& tags =
        groupDim == dim_ ? elementGroup_
      : groupDim == 0 ? groupPointTags_ : facetGroup_;
    std::string s;
    for (int t : std::set<int>(tags.begin(), tags.end()))
    {
        s += (s.empty() ? "" : " ") + groupName(groupDim, t);
    }
    return "(" + s + ")";
}
