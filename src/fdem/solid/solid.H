/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)

Class
    fdem::solid

Description
    The FDEM solid (Munjiza's combined finite-discrete element method, the
    elastic part): linear triangles (2D plane strain in x-y, per unit
    thickness 1 m) or linear tetrahedra (3D), each element owning its own
    dim+1 nodes, tied to its neighbours by penalty joint elements on every
    interior facet. Finite-strain St Venant-Kirchhoff elements with viscous
    damping stress mu*sym(L); explicit central-difference (leapfrog)
    integration at an automatic stable time step.

    Node numbering ("owned nodes"): node = element*(dim+1) + k, k the
    vertex of the element, so elements write only their own nodes.

    Sign convention: stress tension positive; principal stresses ordered
    sigma1 >= sigma2 >= sigma3; differential stress sigma1 - sigma3;
    pressures positive in compression. SI units. Tensors as 6 components
    xx yy zz xy yz xz. See src/fdem/README.md.

    Time levels (leapfrog): positions at t_n = time(), velocities at
    t_n - dt/2 (the last step's mid-step); energies and loads refer to the
    last completed step's t_n (velocity taken as the mean of the two
    half-step velocities around it).

Usage
    \code
    fdem::solid s(mesh, settings);
    for (...)
    {
        // fluid coupling: add nodal forces [N], persistent until cleared
        s.clearExternalForces();
        s.externalForceX()[node] += ...;
        s.advance(deltaT);               // sub-cycles with stableTimeStep()
        s.elementStress(stress);
        const fdem::energies& e = s.energy();
        for (const fdem::groupLoad& l : s.loads()) { ... }
    }
    \endcode

SourceFiles
    solid.C

\*---------------------------------------------------------------------------*/

#ifndef fdem_solid_H
#define fdem_solid_H

#include "solidSettings.H"
#include "conformingMesh.H"
#include "materialConstants.H"
#include "elementMaterial.H"
#include "fragmentFinder.H"
#include "rigidFragments.H"
#include "leftFragments.H"
#include "jointSet.H"

#include <array>
#include <cmath>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

namespace fdem
{

class discretisation;
class contact;
class boundaryConditions;
class poreFlow;

//- Wall time [s] of the solid's steps by part, since the start of this
//  run (the water's own in fdem::flowStatistics)
struct partTimes
{
    //- Element forces, joint forces (with the gather), contact (with its
    //  search), the water's per-step pressures, forces and solves
    double elements = 0;
    double joints = 0;
    double contact = 0;
    double water = 0;

    //- All of the steps: the rest is boundary conditions and the update
    double total = 0;
};


//- Energies [J] (per metre thickness in 2D)
struct energies
{
    //- Kinetic energy at t_n
    double kinetic = 0;

    //- Elastic energy in the elements at t_n (incl. in-situ pre-stress work)
    double elasticElements = 0;

    //- Elastic energy in the joints at t_n
    double elasticJoints = 0;

    //- Damping dissipation, time-integrated since the start
    double dissipated = 0;

    //- Work of tractions, pressures, gravity, external (fluid) forces and
    //  prescribed motion (reactions), time-integrated since the start
    double externalWork = 0;

    //- Contact penalty energy at t_n (friction dissipation is in
    //  dissipated)
    double contact = 0;

    //- Fracture dissipation of the cohesive joints (damage growth and the
    //  stored energy of joints at breaking), time-integrated since the
    //  start; included in dissipated
    double fracture = 0;

    //- elasticElements + elasticJoints
    double elastic() const { return elasticElements + elasticJoints; }

    //- Work of the pore and crack water on the solid (fdem::poreFlow:
    //  the drained matrix's Biot pore force and the crack water's push),
    //  time-integrated since the start; the undrained model's pore
    //  energy is in elasticElements instead
    double waterWork = 0;

    //- kinetic + elastic + dissipated - externalWork - waterWork:
    //  constant (the initial value) when energy is conserved
    double balance() const
    {
        return kinetic + elastic() + contact + dissipated - externalWork
            - waterWork;
    }
};


//- Load on one boundary-condition group (for loads.dat)
struct groupLoad
{
    //- Group name
    std::string name;

    //- Boundary condition type
    bcType type = bcType::monitor;

    //- Mean displacement of the group's nodes [m]
    std::array<double, 3> meanDisplacement{{0, 0, 0}};

    //- Total force [N]: the reaction (force the constraint exerts on the
    //  body) for fixed/velocity groups, the applied force for traction and
    //  pressure groups, zero for monitor groups
    std::array<double, 3> force{{0, 0, 0}};
};


//- Element stresses (Cauchy, elastic part incl. in-situ stress)
struct stressField
{
    //- xx yy zz xy yz xz [Pa]; in 2D plane strain zz included, yz = xz = 0
    std::array<std::vector<double>, 6> sigma;

    //- Most tensile principal stress [Pa]
    std::vector<double> sigma1;

    //- Most compressive principal stress [Pa]
    std::vector<double> sigma3;
};


class solid
{
public:

    // Constructors

        //- Construct from a conforming mesh and settings; throws
        //  fdem::error on invalid settings or mesh
        solid(const conformingMesh& mesh, const solidSettings& settings);

        //- Destructor
        ~solid();

        solid(const solid&) = delete;
        solid& operator=(const solid&) = delete;


    // Time stepping

        //- Whether contact has active elements (free faces of several
        //  bodies, or crack faces): only then does its penalty limit the
        //  step
        bool contactActive() const;

        //- Stable time step [s]: safetyFactor times the critical-step
        //  estimate (see README: minimum altitude, P-wave modulus, joint
        //  penalties, damping)
        double stableTimeStep() const;

        //- Largest P-wave speed of the materials, sqrt(M/rho) [m/s]: a
        //  node faster than that has a strain above 1 (v = sigma/(rho c))
        double maxWaveSpeed() const;

        //- Largest node speed [m/s]; infinity if any is not finite
        double maxNodeSpeed() const;

        //- Stop a step (fdem::error) where a node velocity component
        //  exceeds this [m/s] or is not a number: the blow-up is caught
        //  before the next forces overflow (default: no limit)
        void setSpeedLimit(double v) { speedLimit_ = v; }

        //- Take the stable step with contact active from now on, whether
        //  or not it is (the same steps for every pass of a strongly
        //  coupled step, whatever breaks in it)
        void setContactStepAlways(bool on) { contactStepAlways_ = on; }

        //- One explicit step of dt [s]; throws fdem::error if
        //  dt > stableTimeStep() or dt <= 0
        void step(double dt);

        //- Sub-cycle with equal steps <= stableTimeStep() (or <= maxStep
        //  if > 0; a maxStep above the stable step throws fdem::error) to
        //  reach exactly time() + deltaT; returns the number of sub-steps
        int advance(double deltaT, double maxStep = -1);

        //- Save the state (the restart's, writeState, in memory), and go
        //  back to it: the strongly coupled sub-iterations advance a step
        //  again from its start with a new fluid load. The external
        //  (fluid) forces are inputs, not state
        void saveState();
        void restoreState();

        //- Write the whole state for a restart (binary, stateArchive.H):
        //  positions, velocities, forces, time and step count, energies,
        //  joint history, cracks, contact pairs and their history, pore
        //  water, boundary-condition reactions; the mesh's sizes first
        void writeState(std::ostream& os) const;

        //- Read a state writeState wrote; throws fdem::error (naming
        //  'what', the file) for another version, mesh or physics
        void readState(std::istream& is, const std::string& what);

        //- Current time [s]
        double time() const { return time_; }

        //- The quasi-static mode (its residual after the last level)
        const dynamicRelaxation& relaxation() const { return relax_; }

        //- Number of steps taken
        long nSteps() const { return nSteps_; }


    // Sizes

        //- 2 or 3
        int dim() const { return dim_; }

        //- Nodes per element, dim+1
        int nElementNodes() const { return dim_ + 1; }

        int nElements() const;
        int nNodes() const;
        int nJoints() const;
        int nBoundaryFacets() const;

        //- The mesh point of an owned node (the nodes of the elements at
        //  a point share it)
        int nodePoint(int node) const;


    // Node fields (SoA over owned nodes; z components 0 in 2D)

        //- Reference coordinates [m]
        const std::vector<double>& X0() const;
        const std::vector<double>& Y0() const;
        const std::vector<double>& Z0() const;

        //- Current coordinates [m] (writable: initial conditions, tests)
        std::vector<double>& x() { return x_[0]; }
        std::vector<double>& y() { return x_[1]; }
        std::vector<double>& z() { return x_[2]; }
        const std::vector<double>& x() const { return x_[0]; }
        const std::vector<double>& y() const { return x_[1]; }
        const std::vector<double>& z() const { return x_[2]; }

        //- Velocities [m/s] at the last mid-step (writable: initial
        //  conditions)
        std::vector<double>& vx() { return v_[0]; }
        std::vector<double>& vy() { return v_[1]; }
        std::vector<double>& vz() { return v_[2]; }
        const std::vector<double>& vx() const { return v_[0]; }
        const std::vector<double>& vy() const { return v_[1]; }
        const std::vector<double>& vz() const { return v_[2]; }

        //- Lumped nodal mass [kg]
        const std::vector<double>& mass() const;

        //- Added (virtual) mass per node [kg]: inertia of the fluid a
        //  body drags along, added to the mass in the velocity update and
        //  the kinetic energy (not to gravity). It stabilises the explicit
        //  coupling of light detached fragments. Empty: none. The
        //  velocities are kept; the kinetic energy of the added mass (the
        //  water's, moving with the fragment) is booked as external work
        void setAddedMass(const std::vector<double>& m);

        //- The added mass per node of setAddedMass (empty: none)
        const std::vector<double>& addedMass() const { return addedMass_; }


    // External (fluid) forces: added every step, kept until cleared

        //- Nodal external force [N], writable; sized nNodes()
        std::vector<double>& externalForceX() { return fExt_[0]; }
        std::vector<double>& externalForceY() { return fExt_[1]; }
        std::vector<double>& externalForceZ() { return fExt_[2]; }

        //- Set all external forces to zero
        void clearExternalForces();

        //- Set the external forces (x, y, z arrays of nNodes; z ignored
        //  in 2D)
        void setExternalForces(const std::array<std::vector<double>, 3>& f);


    // Elements

        //- Owned node of vertex k of element e: e*(dim+1) + k
        int elementNode(int e, int k) const { return e*(dim_ + 1) + k; }

        //- Cell physical group tag of each element
        const std::vector<int>& elementGroup() const;

        //- Name of a cell group tag (its tag as a string if unnamed)
        std::string elementGroupName(int tag) const;

        //- Reference volume [m^3] (area [m^2] in 2D) of each element
        const std::vector<double>& elementVolume() const;

        //- Cauchy stress (elastic + in-situ, no viscous part) of every
        //  element at the current positions; resizes the fields
        void elementStress(stressField& s) const;


    // Boundary facets (exposed faces: for fluid pressure)

        //- Owned nodes of each boundary facet (dim of them used)
        const std::vector<std::array<int, 3>>& boundaryFacetNodes() const;

        //- Facet physical group tag of each boundary facet
        const std::vector<int>& boundaryFacetGroup() const;

        //- Name of a facet group tag (its tag as a string if unnamed)
        std::string facetGroupName(int tag) const;

        //- Current outward area vector [m^2] (normal times area; per metre
        //  thickness in 2D) of boundary facet i
        std::array<double, 3> boundaryFacetAreaVector(int i) const;


    // Joints

        //- Matched owned-node pairs of joint j: pair p is
        //  (jointNodes(j)[2p], jointNodes(j)[2p+1]), dim pairs
        std::array<int, 6> jointNodes(int j) const;

        //- The joints: classes, laws, damage, what broke (fdem::jointSet:
        //  joints().cracks(), jointDamage(j), nTensile(), ...)
        const jointSet& joints() const { return *joints_; }

        //- Joint state: joints().broken()[j] != 0 once joint j is broken
        //  (all intact at construction). The fracture law marks joints with
        //  setJointBroken(); contact and fragments follow at the next step
        //  (a broken joint's faces become contact surfaces). The joint
        //  law itself must stop carrying tension on a broken joint.
        const std::vector<char>& jointBroken() const
        {
            return joints_->broken();
        }
        void setJointBroken(int j, bool broken = true);


    // Contact and fragments

        //- The contact (nullptr for contactModel "none")
        const contact* contactPtr() const { return contact_.get(); }

        //- Fragments over the intact joints; anchored: elements with a
        //  node in a "fixed" group (see fragmentFinder for the detached
        //  volume)
        fragmentInfo fragments() const;

        //- Where the fragments f are now: per fragment its centroid [m]
        //  (volume mean of its elements' centroids), its centroid's
        //  displacement from the reference [m], and its size [m] (its
        //  largest element's (dim! V)^(1/dim), the edge of a right
        //  simplex of that volume)
        struct fragmentMotion
        {
            std::vector<std::array<double, 3>> centroid;
            std::vector<double> displacement;
            std::vector<double> size;

            //- Whether fragment i has left the rock: detached, and moved
            //  more than its size (the eroded fragments; the rule of
            //  fdem::leftFragments too)
            bool hasLeft(const fragmentInfo& f, const int i) const
            {
                return f.detached[i] && displacement[i] > size[i];
            }
        };
        fragmentMotion motion(const fragmentInfo& f) const;

        //- Number of fragments moving as rigid bodies now
        //  (solidSettings::rigidFragmentVolume)
        int nRigidFragments() const { return rigid_.nBodies(); }

        //- Number of detached fragments that have left the rock (moved
        //  more than their size; fdem::leftFragments): with the water in
        //  the rock, its pore and crack water no longer pushes them
        int nLeftFragments() const { return left_.nLeft(); }




    // Pore pressure and pore-water flow

        //- Whether any material has pore pressure
        bool poroActive() const { return poroActive_; }

        //- The pore-water flow (matrix of biotDrained materials, cracks);
        //  nullptr when neither is on
        const poreFlow* flowPtr() const { return flow_.get(); }
        poreFlow* flowPtr() { return flow_.get(); }

        //- Wetted faces for the flow's boundary condition (the fluid
        //  coupling, every fluid step): forget them, and add one, by its
        //  owned nodes (n) and its water pressure [Pa]. No-ops without
        //  flow
        void clearWetted();
        void addWetted(const int* nodes, int n, double p);

        //- Whether the water of the crack flow loads the faces of joint j
        //  (then the fluid coupling must not: one load)
        bool crackFlowLoads(int j) const;

        //- Pore pressure [Pa] (positive compressive) of every element at
        //  the current positions (p0, 0 by default, where a material has
        //  none); resizes p
        void elementPorePressure(std::vector<double>& p) const;


    // Output

        //- Energies at the last completed step
        const energies& energy() const { return energy_; }

        //- Wall time of the steps by part (elements, joints, contact, the
        //  water), since the start of this run; the contact's search
        const partTimes& times() const { return times_; }
        double contactSearchWall() const;

        //- Loads per boundary-condition group, in settings order
        std::vector<groupLoad> loads() const;


private:

    // Private data

        //- 2 or 3
        int dim_;

        //- Owned-node discretisation (elements, joints, boundary facets)
        std::unique_ptr<discretisation> disc_;

        //- The joints (classes, laws, history, what broke)
        std::unique_ptr<jointSet> joints_;

        //- Fracture dissipation of the last force evaluation [J]
        double fractureStep_ = 0;

        //- Compression energy the joints breaking in the last force
        //  evaluation held, released (dissipated, not fracture) [J]
        double releasedStep_ = 0;

        //- Pore pressure: any material has it; alpha p per element at the
        //  last force evaluation
        bool poroActive_ = false;
        std::vector<double> elementAlphaP_;

        //- Boundary conditions
        std::unique_ptr<boundaryConditions> bcs_;

        //- Material of each element (index into materials_) and materials
        std::vector<int> elementMaterial_;
        std::vector<materialConstants> materials_;
        std::vector<std::string> materialNames_;

        //- Stress laws (one per model named by the materials), the
        //  elements of each (empty lists where one law has them all)
        std::vector<std::unique_ptr<elementMaterial>> stressLaws_;
        std::vector<std::vector<int>> lawElements_;

        //- The element kernel's inputs
        elementKernelData elementData() const;

        //- Lumped nodal mass rho V0/(dim+1)
        std::vector<double> mass_;

        //- Current positions, velocities, internal+external forces
        std::array<std::vector<double>, 3> x_, v_, f_;

        //- External (fluid) forces, persistent
        std::array<std::vector<double>, 3> fExt_;

        //- Added mass per node (empty: none)
        std::vector<double> addedMass_;

        //- Per-joint pair forces (on the first node of each pair)
        std::array<std::vector<double>, 3> jointForce_;

        //- Gravity
        std::array<double, 3> gravity_;

        //- Gravity that varies in time (empty: gravity_ stays)
        std::function<std::array<double, 3>(double)> gravityOf_;

        //- gravity_ at time t from gravityOf_ (checked finite)
        void updateGravity(double t);

        //- Critical step estimate (without the safety factor): without
        //  and with active contact; and the factor
        double dtCritical_;
        double dtCriticalContact_ = 0;
        double safetyFactor_;
        bool contactStepAlways_ = false;

        double time_;
        long nSteps_;

        //- Node velocity components above it stop the step
        double speedLimit_ = HUGE_VAL;

        energies energy_;

        //- Wall time by part
        partTimes times_;

        //- Small detached fragments moved rigidly, the volume up to which
        //  they are, and whether joints broke since they were found
        rigidFragments rigid_;
        double rigidFragmentVolume_;
        bool fragmentsStale_ = true;

        //- The fragments that have left the rock (with the water in the
        //  rock: its water no longer pushes them)
        leftFragments left_;

        //- Velocities of the rigid nodes before and after the update
        //  (for the energy books), in rigid_.nodes() order
        std::array<std::vector<double>, 3> rigidVm_, rigidVp_;

        //- Contact (none: nullptr)
        std::unique_ptr<contact> contact_;

        //- Quasi-static mode (off: dynamic)
        dynamicRelaxation relax_;
        dynamicRelaxation::sums relaxSums_;

        //- Pore-water flow (none: nullptr), and the water's nodal forces
        std::unique_ptr<poreFlow> flow_;
        std::array<std::vector<double>, 3> fWater_;

        //- The state saved by saveState() (writeState's bytes)
        std::string saved_;


    // Private member functions

        //- Internal forces into f_ (overwritten); returns element elastic
        //  energy, viscous damping power, joint elastic energy
        template<int Dim> std::array<double, 3> computeForces();
        //- One step; Relax: a dynamic-relaxation step (constraints held,
        //  time not advanced, adaptive damping; relax_'s sums)
        template<int Dim, bool Relax = false> void stepDim(double dt);

        //- The applied loads per node at time t on the current positions:
        //  surface loads, gravity, external forces
        std::array<std::vector<double>, 3> appliedLoads(double t);

        //- advance() in the quasi-static mode: the load level of
        //  time() + deltaT, relaxed; returns the relaxation steps
        template<int Dim> int advanceQuasiStatic(double deltaT);

        //- The rigid and the left fragments of the current fragments (when
        //  joints broke)
        void updateFragmentModels();
        template<int Dim> void elementStressDim(stressField& s) const;
        void estimateCriticalStep();

        //- The state of writeState/readState: one list for both
        template<class Archive> void transferState(Archive& ar);
};

} // End namespace fdem

#endif
