/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)
\*---------------------------------------------------------------------------*/

#include "boundaryConditions.H"
#include "error.H"

#include <algorithm>
#include <cmath>

std::string fdem::bcTypeToString(bcType type)
{
    switch (type)
    {
        case bcType::fixed: return "fixed";
        case bcType::velocity: return "velocity";
        case bcType::traction: return "traction";
        case bcType::pressure: return "pressure";
        case bcType::monitor: return "monitor";
    }
    return "unknown";
}


fdem::bcType fdem::bcTypeFromString(const std::string& word)
{
    for (bcType t : {bcType::fixed, bcType::velocity, bcType::traction,
        bcType::pressure, bcType::monitor})
    {
        if (bcTypeToString(t) == word) return t;
    }
    throw error(msg("boundary condition type '", word, "': allowed fixed, "
        "velocity, traction, pressure, monitor"));
}


fdem::boundaryConditions::boundaryConditions
(
    const discretisation& d,
    const std::vector<boundaryConditionSettings>& settings
)
:
    owner_(size_t(d.nNodes_)*3, -1)
{
    if (settings.size() > 127)
    {
        throw error(msg("boundaryConditions: ", settings.size(),
            " conditions: allowed at most 127"));
    }
    for (size_t i = 0; i < settings.size(); ++i)
    {
        const boundaryConditionSettings& s = settings[i];
        condition c;
        c.set = s;
        c.tag = d.findGroup(d.dim_ - 1, s.group);
        // Else a physical point: a monitor, or a point held (fixed,
        // velocity); a surface load needs facets
        const int pointTag = c.tag < 0 ? d.findGroup(0, s.group) : -1;
        if (c.tag < 0 && pointTag < 0)
        {
            throw error(msg("boundary condition ", i, " group '", s.group,
                "': no such facet group or physical point; allowed ",
                d.groupList(d.dim_ - 1), " or the points ", d.groupList(0)));
        }
        if (pointTag >= 0)
        {
            c.tag = pointTag;
            c.name = d.groupName(0, c.tag);
            if (s.type == bcType::traction || s.type == bcType::pressure)
            {
                throw error(msg("boundary condition on the physical point '",
                    c.name, "': type ", bcTypeToString(s.type), " needs "
                    "facets; allowed on a point: fixed, velocity, monitor"));
            }
        }
        else
        {
            c.name = d.groupName(d.dim_ - 1, c.tag);
        }
        for (double v : s.value)
        {
            if (!std::isfinite(v))
            {
                throw error(msg("boundary condition on '", c.name,
                    "' value = ", v, ": allowed finite values"));
            }
        }
        if (!(s.rampTime >= 0))
        {
            throw error(msg("boundary condition on '", c.name,
                "' rampTime = ", s.rampTime, ": allowed >= 0"));
        }
        if (s.type == bcType::fixed || s.type == bcType::velocity)
        {
            // A constraint on no component of the mesh's space holds
            // nothing: a typo (components (), or only z in 2D)
            bool any = false;
            for (int k = 0; k < d.dim_; ++k) any = any || s.components[k];
            if (!any)
            {
                throw error(msg("boundary condition on '", c.name, "' (",
                    bcTypeToString(s.type), "): entry 'components' acts on "
                    "no component of the ", d.dim_, "D mesh: allowed one or "
                    "more of ", d.dim_ == 2 ? "x, y" : "x, y, z"));
            }
        }
        if (pointTag >= 0)
        {
            c.nodes = d.pointGroupNodes(pointTag);
        }
        for (int f = 0; pointTag < 0 && f < int(d.facetGroup_.size()); ++f)
        {
            if (d.facetGroup_[f] == c.tag)
            {
                c.facets.push_back(f);
                for (int q = 0; q < d.dim_; ++q)
                {
                    c.nodes.push_back(d.facetNodes_[f][q]);
                }
            }
        }
        std::sort(c.nodes.begin(), c.nodes.end());
        c.nodes.erase(std::unique(c.nodes.begin(), c.nodes.end()),
            c.nodes.end());

        if (s.type == bcType::fixed || s.type == bcType::velocity)
        {
            for (int n : c.nodes)
            {
                for (int k = 0; k < d.dim_; ++k)
                {
                    if (s.components[k]) owner_[size_t(n)*3 + k] = char(i);
                }
            }
        }
        bc_.push_back(std::move(c));
    }
    for (size_t k = 0; k < owner_.size(); ++k)
    {
        if (owner_[k] >= 0) constrained_.push_back(int(k));
    }
    velocityNow_.assign(bc_.size(), {{0, 0, 0}});
}


std::array<double, 3> fdem::boundaryConditions::valueAt
(
    const int i,
    const double t
) const
{
    const condition& c = bc_[i];
    const double r = ramp(i, t);
    std::array<double, 3> v = c.set.valueOf ? c.set.valueOf(t) : c.set.value;
    for (double& vk : v)
    {
        vk = r*vk;
        if (!std::isfinite(vk))
        {
            throw error(msg("boundary condition on '", c.name, "': value = ",
                vk, " at time ", t, " s: allowed finite values"));
        }
    }
    return v;
}


void fdem::boundaryConditions::setVelocityTime(const double t)
{
    for (int i = 0; i < int(bc_.size()); ++i)
    {
        velocityNow_[i] =
            bc_[i].set.type == bcType::velocity
          ? valueAt(i, t) : std::array<double, 3>{{0, 0, 0}};
    }
}


void fdem::boundaryConditions::addSurfaceLoads
(
    const discretisation& d,
    const double t,
    const std::array<std::vector<double>, 3>& x,
    std::array<std::vector<double>, 3>& f
)
{
    // Serial: boundary facets are few, and two facets of one element may
    // share a node
    const int dim = d.dim_;
    for (int i = 0; i < int(bc_.size()); ++i)
    {
        condition& c = bc_[i];
        const bcType type = c.set.type;
        if (type != bcType::traction && type != bcType::pressure) continue;

        const std::array<double, 3> value = valueAt(i, t);
        c.loadNode.clear();
        for (auto& l : c.loadForce) l.clear();
        c.force = {{0, 0, 0}};
        for (const int fi : c.facets)
        {
            std::array<double, 3> F{{0, 0, 0}};
            if (type == bcType::traction)
            {
                const auto a = d.facetAreaVector(fi, d.X0_);
                const double A =
                    std::sqrt(a[0]*a[0] + a[1]*a[1] + a[2]*a[2]);
                for (int k = 0; k < 3; ++k) F[k] = value[k]*A/dim;
            }
            else
            {
                const auto a = d.facetAreaVector(fi, x);
                for (int k = 0; k < 3; ++k) F[k] = -value[0]*a[k]/dim;
            }
            if (dim == 2) F[2] = 0;
            for (int q = 0; q < dim; ++q)
            {
                const int n = d.facetNodes_[fi][q];
                c.loadNode.push_back(n);
                for (int k = 0; k < dim; ++k)
                {
                    c.loadForce[k].push_back(F[k]);
                    f[k][n] += F[k];
                    c.force[k] += F[k];
                }
                if (dim == 2) c.loadForce[2].push_back(0);
            }
        }
    }
}
