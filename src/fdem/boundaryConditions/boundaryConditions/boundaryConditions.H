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
    Values ramp linearly over rampTime when it is > 0, and follow a
    function of time where the settings give one (valueOf).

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

    //- Value of condition i at time t: the ramp times valueOf(t) or
    //  value; throws fdem::error for a value that is not finite
    std::array<double, 3> valueAt(int i, double t) const;

    //- The prescribed velocities at time t, for velocity(i, c): set once,
    //  read by the threads of a step (a time function need not be
    //  thread safe)
    void setVelocityTime(double t);

    //- Prescribed velocity component c of condition i at the time of the
    //  last setVelocityTime
    double velocity(int i, int c) const { return velocityNow_[i][c]; }

    //- The velocities of setVelocityTime, per condition (0 but for
    //  velocity conditions)
    std::vector<std::array<double, 3>> velocityNow_;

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
