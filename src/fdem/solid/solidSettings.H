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

#include <array>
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
    //  pre-stress, so it rotates with the body)
    std::array<double, 6> initialStress{{0, 0, 0, 0, 0, 0}};
};


//- Joint (interface) elements between all pairs of neighbouring elements
struct jointSettings
{
    //- Normal penalty k_n [Pa], > 0 (report Table 4: 415.5 GPa, 2.77 GPa)
    double kn = 0;

    //- Tangential penalty k_t [Pa]; < 0: take k_n
    double kt = -1;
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
};


//- All settings of an fdem::solid
struct solidSettings
{
    //- Materials by cell physical group name (or tag as a string)
    std::map<std::string, materialSettings> materials;

    //- Joint penalties
    jointSettings joints;

    //- Boundary conditions, applied in order (a later constraint on the
    //  same node component overrides an earlier one)
    std::vector<boundaryConditionSettings> boundaryConditions;

    //- Gravity [m/s^2]
    std::array<double, 3> gravity{{0, 0, 0}};

    //- Time-step safety factor on the critical-step estimate, in (0, 1]
    double safetyFactor = 0.5;
};

} // End namespace fdem

#endif
