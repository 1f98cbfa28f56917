/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)

Class
    fdem::solidSettings (and the structs it is made of)

Description
    Everything fdem::solid needs besides the mesh: materials per cell
    physical group, joint penalties, boundary conditions per facet physical
    group, gravity and the time-step safety factor. Plain data; solid
    checks it on construction and throws fdem::error on invalid entries.

    Sign convention (the whole FDEM core):
        - stress is tension positive (continuum mechanics, as OpenFOAM's
          solidDisplacementFoam);
        - principal stresses are ordered algebraically,
          sigma1 >= sigma2 >= sigma3 (sigma1 most tensile, sigma3 most
          compressive); differential stress = sigma1 - sigma3;
        - pressures (pore, fluid, confining, boundary pressure) are positive
          in compression.
    SI units throughout. Tensors as 6 components in the order
    xx yy zz xy yz xz.

Usage
    \code
    fdem::solidSettings s;
    s.materials["rock"] = {50e9, 0.25, 2700};          // E, nu, rho
    s.joints.kn = 100*50e9;                           // Pa
    s.boundaryConditions.push_back
        ({"bottom", fdem::bcType::fixed});
    s.boundaryConditions.push_back
        ({"top", fdem::bcType::velocity, {false, true, false}, {0, -0.1, 0}});
    s.boundaryConditions.push_back
        ({"left", fdem::bcType::pressure, {true, true, true}, {1e6, 0, 0}});
    \endcode

\*---------------------------------------------------------------------------*/

#ifndef fdem_solidSettings_H
#define fdem_solidSettings_H

#include "modelCoeffs.H"
#include "dynamicRelaxation.H"

#include <array>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace fdem
{

//- Elastic material of one cell physical group
struct materialSettings
{
    //- Young's modulus [Pa], > 0
    double E = 0;

    //- Poisson's ratio [-], in (-1, 0.5)
    double nu = 0;

    //- Density [kg/m^3], > 0
    double rho = 0;

    //- Viscous damping coefficient mu [Pa s] (Y-Geo's "mass damping
    //  coefficient"): damping stress mu*sym(L), L = Fdot F^-1; >= 0
    double damping = 0;

    //- Mass-proportional damping alpha [1/s]: nodal force -alpha m v; >= 0.
    //  Not in the report; for dynamic relaxation to a static state
    double massDamping = 0;

    //- Initial (in-situ) stress [Pa], xx yy zz xy yz xz, tension positive;
    //  added to the constitutive stress (as a second Piola-Kirchhoff
    //  pre-stress, so it rotates with the body). With pore pressure it is
    //  the total stress; the effective stress is initialStress + alpha p0 I
    std::array<double, 6> initialStress{{0, 0, 0, 0, 0, 0}};

    //- Initial velocity [m/s] of the group's nodes at the start (a
    //  thrown fragment; not applied on a restart, which reads the state)
    std::array<double, 3> initialVelocity{{0, 0, 0}};

    //- Stress law of the elements (src/fdem/materials):
    //  "stVenantKirchhoff" or "neoHookean", and its coefficients
    //  (<model>Coeffs)
    std::string model = "stVenantKirchhoff";
    modelCoeffs coeffs{"stVenantKirchhoffCoeffs"};

    //- Phase (mineral) of the group, for the joint classes that select
    //  by phase (jointClassSettings::between, within); empty: the group's
    //  own name
    std::string phase;

    //- Pore-pressure model (src/fdem/poro): "none", "biotUndrained"
    //  (no flow) or "biotDrained" (Darcy flow of the pore water,
    //  src/fdem/flow)
    std::string poroModel = "none";

    //- Its coefficients (<model>Coeffs); biotUndrained: B (Skempton),
    //  nuU (optional, default nu/0.6), p0 [Pa] (optional, default 0)
    modelCoeffs poroCoeffs{"biotUndrainedCoeffs"};
};


//- Joint (interface) elements between all pairs of neighbouring elements,
//  or one class of them (grain-based model: solidSettings::jointClasses)
struct jointSettings
{
    //- Normal penalty k_n [Pa], > 0 (report Table 4: 415.5 GPa, 2.77 GPa)
    double kn = 0;

    //- Tangential penalty k_t [Pa]; < 0: take k_n
    double kt = -1;

    //- Joint law (src/fdem/joints): "elastic" (never breaks) or
    //  "cohesive" (Munjiza's fracture law)
    std::string model = "elastic";

    //- Its coefficients (<model>Coeffs); kn, kt above are added unless
    //  given here. cohesive: ft, c [Pa], phi [deg] or kMu, GI, GII
    //  [J/m^2], softening (munjiza | linear), modeThreshold
    modelCoeffs coeffs{"cohesiveCoeffs"};

    //- Contact penalty k_c [Pa] of this class (report Table 4); < 0: not
    //  given. Not used by the joint law: a pass-through for the contact
    //  (jointSet::classContactPenalty)
    double kc = -1;
};


//- A class of joints with their own law (grain-based model): which joints,
//  by the cell groups and phases (materialSettings::phase) of their two
//  elements
struct jointClassSettings
{
    //- Which joints it takes
    enum class selection
    {
        intraGrain, //!< both elements in one cell group
        interGrain, //!< the elements in two cell groups
        between,    //!< in two cell groups of the phases (phases[0], [1])
        within      //!< in one cell group of the phase phases[0]
    };

    //- Name (messages, the cracks' output)
    std::string name;

    selection select = selection::interGrain;

    //- The phases of between (two) and within (one)
    std::vector<std::string> phases;

    //- Its penalties and law
    jointSettings joints;
};


//- Boundary condition types
enum class bcType
{
    fixed,      //!< velocity 0 on the masked components
    velocity,   //!< prescribed velocity (rigid platen) on masked components
    traction,   //!< surface traction vector [Pa] per reference area
    pressure,   //!< normal pressure [Pa] (value[0]), positive compressive
    monitor     //!< no load; only reports mean displacement / force
};

//- Parse "fixed", "velocity", "traction", "pressure", "monitor";
//  throws fdem::error naming the word and the allowed ones
bcType bcTypeFromString(const std::string& word);

//- The word of a bcType
std::string bcTypeToString(bcType type);


//- One boundary condition on a facet physical group
struct boundaryConditionSettings
{
    //- Facet physical group: its name, or its tag written as a string
    std::string group;

    //- Type
    bcType type = bcType::monitor;

    //- Components acted on (fixed, velocity); x y z
    std::array<bool, 3> components{{true, true, true}};

    //- Value: velocity [m/s], traction [Pa], or pressure [Pa] in value[0]
    std::array<double, 3> value{{0, 0, 0}};

    //- Linear ramp time [s] of a velocity, traction or pressure; 0: none
    double rampTime = 0;

    //- A value that varies in time (the OpenFOAM side: a Function1): the
    //  value at time t [s], in place of value (times the ramp); empty:
    //  value. Called from one thread
    std::function<std::array<double, 3>(double)> valueOf;

    //- Pore pressure imposed on the group's points [Pa] (drained
    //  boundary of the pore-water flow, src/fdem/flow); without it the
    //  group is impermeable
    bool hasPorePressure = false;
    double porePressure = 0;
};


//- The pore water, shared by the matrix flow (biotDrained) and the crack
//  flow
struct poreFluidSettings
{
    //- Dynamic viscosity [Pa s], > 0 (water at 20 C)
    double viscosity = 1e-3;

    //- Bulk modulus [Pa], > 0 (water)
    double bulkModulus = 2.2e9;

    //- Density [kg/m^3], > 0 (for Forchheimer's inertial term)
    double density = 1000;

    //- Cavitation: the pore and crack water pulls at most down to this
    //  pressure [Pa, gauge] (vacuum at atmospheric ambient)
    double pMin = -1e5;
};


//- Flow of the pore water (src/fdem/flow): Darcy flow in the materials
//  with poroModel biotDrained, cubic-law flow in the cracks, both with
//  the water pressure on the wetted faces as the boundary condition
struct flowSettings
{
    //- The water
    poreFluidSettings fluid;

    //- Crack flow model (src/fdem/flow): "none" or "cubicLaw"
    std::string crackFlowModel = "none";

    //- Its coefficients (<model>Coeffs); cubicLaw: residualAperture,
    //  maxAperture [m]
    modelCoeffs crackFlowCoeffs{"cubicLawCoeffs"};

    //- Solid steps between the implicit flow solves, >= 1 (between
    //  them the pressures follow the volume changes undrained)
    int interval = 10;

    //- The water of the mesh's enclosed pores (holes) as chambers whose
    //  pressure follows their volume (fdem::poreChambers); off: the holes
    //  are the fluid's as any surface
    bool poreChambers = true;
};


//- All settings of an fdem::solid
struct solidSettings
{
    //- Materials by cell physical group name (or tag as a string)
    std::map<std::string, materialSettings> materials;

    //- Joint penalties and law (the default class)
    jointSettings joints;

    //- Joint classes (grain-based model), each joint the first class in
    //  this list that selects it, else joints
    std::vector<jointClassSettings> jointClasses;

    //- Boundary conditions, applied in order (a later constraint on the
    //  same node component overrides an earlier one)
    std::vector<boundaryConditionSettings> boundaryConditions;

    //- Gravity [m/s^2]
    std::array<double, 3> gravity{{0, 0, 0}};

    //- Gravity that varies in time (a Function1 on the OpenFOAM side):
    //  the gravity at time t [s], in place of gravity; empty: gravity
    std::function<std::array<double, 3>(double)> gravityOf;

    //- Time-step safety factor on the critical-step estimate, in (0, 1]
    double safetyFactor = 0.5;

    //- Detached fragments of reference volume [m^3] (area [m^2] in 2D) up
    //  to this move as rigid bodies (fdem::rigidFragments); 0: none, all
    //  deformable. >= 0
    double rigidFragmentVolume = 0;

    //- Contact model (src/fdem/contact): "none" (no contact, costs
    //  nothing) or a registered contactModel, e.g. "penalty"
    std::string contactModel = "none";

    //- Its coefficients (<model>Coeffs), e.g. penalty: kc [Pa], friction
    modelCoeffs contactCoeffs{"penaltyCoeffs"};

    //- Pore-water flow (matrix and cracks); off unless a material is
    //  biotDrained or a crack flow model is selected
    flowSettings flow;

    //- Quasi-static mode: each advance is a load level relaxed to its
    //  static state (fdem::dynamicRelaxation); off: dynamic
    quasiStaticSettings quasiStatic;
};

} // End namespace fdem

#endif
