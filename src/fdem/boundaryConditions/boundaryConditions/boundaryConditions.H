/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)

Class
    fdem::boundaryConditions

Description
    Boundary conditions on facet physical groups, on the owned nodes of the
    boundary facets:
      - fixed, velocity: kinematic constraints of node components; each
        constrained node component has one owner (the last condition in
        settings order), which records the reaction;
      - traction: dead load per reference area, lumped area/dim per node;
      - pressure: follower load -p n A on the current facet (p > 0
        compressive, pushing into the body), lumped area/dim per node;
      - monitor: nothing but the loads report.
    Values ramp linearly over rampTime when it is > 0.

SourceFiles
    boundaryConditions.C

\*---------------------------------------------------------------------------*/

#ifndef fdem_boundaryConditions_H
#define fdem_boundaryConditions_H

#include "solidSettings.H"
#include "discretisation.H"

#include <array>
#include <vector>

namespace fdem
{

class boundaryConditions
{
public:

    //- One condition, resolved on the discretisation
    struct condition
    {
        boundaryConditionSettings set;
        std::string name;
        int tag;

        //- Boundary facets of the group
        std::vector<int> facets;

        //- Unique owned nodes of the group, ascending
        std::vector<int> nodes;

        //- Surface loads: node and force of each facet-node contribution
        //  at the last evaluation
        std::vector<int> loadNode;
        std::array<std::vector<double>, 3> loadForce;

        //- Reaction (constraints) or applied force (loads) [N]
        std::array<double, 3> force{{0, 0, 0}};
    };

    //- The conditions in settings order
    std::vector<condition> bc_;

    //- Owner condition of each node component (node*3 + c), -1 if free
    std::vector<signed char> owner_;

    //- Constrained node components (node*3 + c), ascending
    std::vector<int> constrained_;


    //- Resolve the groups; throws fdem::error on unknown groups/values
    boundaryConditions
    (
        const discretisation& d,
        const std::vector<boundaryConditionSettings>& settings
    );

    //- Ramp factor of condition i at time t
    double ramp(int i, double t) const
    {
        const double r = bc_[i].set.rampTime;
        return (r > 0 && t < r) ? t/r : 1.0;
    }

    //- Prescribed velocity component c of condition i at time t
    double velocity(int i, int c, double t) const
    {
        return bc_[i].set.type == bcType::velocity
            ? ramp(i, t)*bc_[i].set.value[c] : 0.0;
    }

    //- Evaluate the surface loads at time t on the current positions x
    //  and add them to f
    void addSurfaceLoads
    (
        const discretisation& d,
        double t,
        const std::array<std::vector<double>, 3>& x,
        std::array<std::vector<double>, 3>& f
    );
};

} // End namespace fdem

#endif
