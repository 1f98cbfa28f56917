/*---------------------------------------------------------------------------*\
  fdemFoam: the OpenFOAM side

Class
    Foam::fdemProperties

Description
    Reads constant/fdemProperties, the solid's description in OpenFOAM
    dictionary syntax, into the FDEM core's settings (fdem::solidSettings)
    and the mesh (fdem::conformingMesh from gmsh). Every entry is checked
    here: an invalid one is a FatalIOError that names the file, the entry,
    the value and what is allowed.

    Sign convention: stress tension positive; pressures positive in
    compression (see README.md).

Usage
    \verbatim
    mesh            "constant/disc.msh";   // gmsh .msh 2.2/4.x, or any format gmsh reads

    materials                              // one per cell physical group
    {
        rock                               // group name (or tag)
        {
            E               19.5e9;        // Young's modulus [Pa]
            nu              0.265;         // Poisson's ratio
            rho             2000;          // density [kg/m^3]
            damping         0;             // viscous damping mu [Pa s]
            massDamping     0;             // mass damping alpha [1/s]
            initialStress   (0 0 0 0 0 0); // in-situ (xx xy xz yy yz zz) [Pa]
            initialVelocity (0 0 0);       // of the group's nodes at t = 0 [m/s]
            phase           quartz;        // for joint classes (default: group name)
            model           stVenantKirchhoff; // stress law: stVenantKirchhoff | neoHookean
            poroModel       none;          // none | biotUndrained | biotDrained
            biotUndrainedCoeffs
            {
                B           0.8;           // Skempton's coefficient
                nuU         0.44;          // undrained Poisson's ratio (nu/0.6)
                p0          0.1e6;         // initial (back) pore pressure [Pa]
            }
            biotDrainedCoeffs              // Darcy flow of the pore water
            {
                permeability 1e-12;        // intrinsic [m^2]
                porosity    0.22;          // with Ks: Biot-Gassmann storage
                Ks          37e9;          // grain bulk modulus [Pa]
                // or B, nuU as biotUndrained's
                p0          0;             // initial pore pressure [Pa]
                forchheimer 2e7;           // non-Darcy beta [1/m] (0: Darcy)
            }
        }
    }

    joints
    {
        kn              1.95e12;           // normal penalty [Pa]
        kt              1.95e12;           // tangential penalty [Pa]
        kc              1.95e12;           // contact penalty [Pa] (GBM class)
        model           cohesive;          // elastic | cohesive
        cohesiveCoeffs
        {
            ft          3.5e6;             // tensile strength [Pa]
            c           17.5e6;            // cohesion [Pa]
            phi         23;                // friction angle [deg] (or kMu)
            GI          8.2;               // mode I energy [J/m^2]
            GII         171.7;             // mode II energy [J/m^2]
            softening   munjiza;           // munjiza | linear
        }
        // Grain-based model: joints inside one cell group and between two
        // (optional; each as 'joints', missing entries taken from joints)
        intraGrain { kn 415.5e9; cohesiveCoeffs { ft 48e6; ... } }
        interGrain { kn 2.77e9;  cohesiveCoeffs { ft 12e6; ... } }
        // More classes, by the phases (materials' 'phase') they join;
        // first match first, before intraGrain and interGrain
        classes
        {
            quartzFeldspar { between (quartz feldspar); cohesiveCoeffs { ft 8e6; ... } }
            feldspar       { within feldspar; kn 300e9; }
        }
    }

    contact
    {
        model           penalty;           // none | penalty
        penaltyCoeffs
        {
            kc          1.95e12;           // contact penalty [Pa]
            friction    0.6;               // Coulomb coefficient
        }
    }

    boundaryConditions                     // one per facet physical group
    {
        bottom  { type fixed; }
        top     { type velocity; value (0 -0.1 0); components (y); rampTime 1e-5; }
        // a value may be any Function1 of time: a platen that stops, holds
        jaw     { type velocity; components (y);
                  value table ((0 (0 -0.1 0)) (1e-4 (0 -0.1 0)) (1.0001e-4 (0 0 0)) (1 (0 0 0))); }
        side    { type pressure; value 5e6; }
        face    { type traction; value (0 1e6 0); }
        probe   { type monitor; }                 // a facet group or a Physical Point
    }

    poreWater                              // pore and crack water (optional)
    {
        viscosity       1e-3;              // [Pa s]
        bulkModulus     2.2e9;             // [Pa]
        density         1000;              // [kg/m^3] (Forchheimer)
        pMin            -1e5;              // cavitation [Pa, gauge]
        interval        10;                // solid steps between flow solves
        enclosedPores   yes;               // the mesh's holes hold water
        crackFlow       cubicLaw;          // none | cubicLaw
        cubicLawCoeffs
        {
            residualAperture 1e-5;         // [m]
            maxAperture 2e-4;              // open water beyond [m]
            friction    0.1;               // turbulent, along the crack
            mouthLoss   1;                 // velocity heads at a mouth
        }
    }

    gravity         (0 0 0);               // [m/s^2]; or a Function1 of time
    quasiStatic                            // static states (optional)
    {
        enabled         yes;               // each time step a load level
        tolerance       1e-4;              // out-of-balance / reference force
        maxIterations   1000000;           // relaxation steps per level
    }
    safetyFactor    0.5;                   // on the critical time step
    rigidFragmentVolume 0;                 // detached fragments up to this [m^3; m^2 in 2D] move rigidly
    deltaT          1e-9;                  // solid step [s] (default: automatic)
    vtkFormat       binary;                // binary | ascii
    \endverbatim

    Where the entries comprise:
    \table
        Property        | Description                          | Required | Default
        mesh            | mesh file, relative to the case: a gmsh .msh (2.2, 4.0, 4.1), or any format gmsh reads (converted by the gmsh program first) | yes      |
        materials       | dictionary of cell groups            | yes      |
        E               | Young's modulus [Pa], > 0            | yes      |
        nu              | Poisson's ratio, in (-1, 0.5)        | yes      |
        rho             | density [kg/m^3], > 0                | yes      |
        damping         | viscous damping mu [Pa s], >= 0      | no       | 0
        massDamping     | mass-proportional damping [1/s], >= 0 | no      | 0
        initialStress   | in-situ stress, symmTensor (xx xy xz yy yz zz) [Pa], tension positive | no | 0
        initialVelocity | velocity of the group's nodes at the start [m/s] (a thrown fragment; a restart reads the state instead) | no | (0 0 0)
        phase           | the group's phase (mineral), which joint classes select by | no | the group's name
        model (materials) | stress law of the elements: stVenantKirchhoff (S = lambda tr(E) I + 2 G E) or neoHookean (compressible, W = G/2 (tr C - 3) - G ln J + lambda/2 (ln J)^2: its energy grows without bound as J -> 0, an element resists being crushed; stiffer under compression than the stable step assumes: a smaller safetyFactor where elements are crushed), both from E, nu | no | stVenantKirchhoff
        poroModel       | pore pressure: none, biotUndrained or biotDrained (Darcy flow) | no | none
        biotUndrainedCoeffs | B (0 < B <= 1), nuU (nu < nuU < 0.5), p0 [Pa, compression positive], pMin [Pa] < p0 | with biotUndrained | nuU = nu/0.6, p0 = 0, pMin = -1e5
        biotDrainedCoeffs | permeability [m^2] >= 0; B and nuU as biotUndrained, or porosity (0..1) and Ks [Pa] (Biot-Gassmann); p0 [Pa]; forchheimer beta [1/m] >= 0 | with biotDrained | p0 = 0, forchheimer 0 (Darcy)
        joints          | joint penalties                      | yes      |
        kn              | normal penalty [Pa], > 0             | yes      |
        kt              | tangential penalty [Pa], > 0         | no       | kn
        kc              | contact penalty of the class [Pa]    | no       |
        model (joints)  | joint law: elastic or cohesive       | no       | elastic
        cohesiveCoeffs  | ft, c [Pa], phi [deg] or kMu, GI, GII [J/m^2], softening (munjiza, linear) | with cohesive |
        intraGrain, interGrain | joint classes of the grain-based model: the joints inside one cell group, between two | no | joints
        classes         | more joint classes, each a dictionary as joints (missing entries from joints) with its selection; a joint takes the first class that selects it (classes in order, then intraGrain, interGrain), else joints | no |
        between         | (classes) the joints between two cell groups of these two phases (the same twice: grain boundaries of one phase) | one of |
        within          | (classes) the joints inside one cell group of this phase | them |
        contact         | contact model and its Coeffs         | no       | none
        model (contact) | none or penalty                      | no       | none
        penaltyCoeffs   | kc [Pa], friction, kt, stickFactor, buffer [m] | with penalty |
        boundaryConditions | dictionary of facet groups, or gmsh Physical Points (fixed, velocity, monitor: a probe, a pinned point; the point must be a mesh vertex: Point{..} In Surface{..}) | no | none
        type            | fixed, velocity, traction, pressure, monitor | yes |
        value           | vector [m/s or Pa]; scalar [Pa] for pressure; either a Function1 of time (constant, table, ramps, square, ...; times the rampTime ramp) | for velocity, traction, pressure |
        components      | list of x, y, z acted on (fixed, velocity) | no | (x y z)
        rampTime        | linear ramp of the value [s], >= 0   | no       | 0
        porePressure    | pore pressure on the group's points [Pa] (a drained boundary of the flow) | no | impermeable
        poreWater       | the pore and crack water: flow of biotDrained materials and cracks | no |
        viscosity       | water viscosity [Pa s], > 0          | no       | 1e-3
        bulkModulus     | water bulk modulus [Pa], > 0         | no       | 2.2e9
        density         | water density [kg/m^3], > 0 (Forchheimer's term) | no | 1000
        pMin            | cavitation of the pore and crack water [Pa] | no | -1e5
        interval        | solid steps between implicit flow solves, >= 1 | no | 10
        enclosedPores   | switch: the water of the mesh's holes (pores, void grains) is held in them, its pressure following their volume in the solid's sub-steps, given to the cracks at their walls, the fluid's once the fluid's open water reaches it (fdem::poreChambers); no: the holes are surface the fluid loads | no | yes
        crackFlow       | crack flow law: none or cubicLaw     | no       | none
        cubicLawCoeffs  | residualAperture [m] > 0, maxAperture [m] > residualAperture, the water's inertia: friction >= 0 (Darcy-Weisbach, rough turbulent), mouthLoss >= 0 (velocity heads a mouth costs) | with cubicLaw | maxAperture 1e-4, friction 0, mouthLoss 0
        gravity         | gravity vector [m/s^2], or a Function1 of time | no  | (0 0 0)
        quasiStatic     | each time step a load level relaxed to its static state (dynamic relaxation, adaptive damping: fdem::dynamicRelaxation); solid-only runs, no pore-water flow or rigid fragments | no | off
        enabled (quasiStatic) | switch                         | no       | yes
        tolerance (quasiStatic) | static when the out-of-balance force is below this times the reactions and loads, in (0, 1) | no | 1e-4
        maxIterations (quasiStatic) | relaxation steps per level, >= 1 (more: the run stops, results written) | no | 1000000
        safetyFactor    | time-step safety factor, in (0, 1]   | no       | 0.5
        rigidFragmentVolume | detached fragments of up to this reference volume [m^3; m^2 per metre in 2D] move as rigid bodies with their added mass (fdem::rigidFragments); 0: none, >= 0 | no | 0
        deltaT          | solid time step [s]; above the stable step is refused | no | automatic
        vtkFormat       | binary or ascii                      | no       | binary
    \endtable

SourceFiles
    fdemProperties.C

\*---------------------------------------------------------------------------*/

#ifndef fdemProperties_H
#define fdemProperties_H

#include "IOdictionary.H"
#include "Time.H"

#include "solidSettings.H"
#include "conformingMesh.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class fdemProperties Declaration
\*---------------------------------------------------------------------------*/

class fdemProperties
:
    public IOdictionary
{
    // Private data

        //- The mesh file, absolute
        fileName meshFile_;

        //- The settings of the FDEM core
        fdem::solidSettings settings_;

        //- Write VTK in ASCII (else appended binary)
        bool vtkAscii_;

        //- User solid time step [s]; <= 0: automatic
        scalar deltaT_;


    // Private Member Functions

        //- Read one material sub-dictionary
        static fdem::materialSettings readMaterial(const dictionary& dict);

        //- Read a joint class (joints, intraGrain, interGrain, classes'
        //  entries), allowing the entries that select its joints
        static fdem::jointSettings readJointClass
        (
            const dictionary& dict,
            const wordList& selection
        );

        //- The <model>Coeffs sub-dictionary of a selected model, as the
        //  core's modelCoeffs (scalars and words); empty if absent
        static fdem::modelCoeffs readCoeffs
        (
            const dictionary& dict,
            const word& model
        );

        //- Read one boundary-condition sub-dictionary
        static fdem::boundaryConditionSettings readBoundaryCondition
        (
            const dictionary& dict
        );

        //- Read all entries
        void readSettings();


public:

    //- Runtime type information
    TypeName("fdemProperties");


    // Constructors

        //- Read constant/<dictName>
        fdemProperties(const Time& runTime, const word& dictName);


    // Member Functions

        //- The mesh file
        const fileName& meshFile() const { return meshFile_; }

        //- The settings of the FDEM core
        const fdem::solidSettings& settings() const { return settings_; }

        //- Read the mesh; FatalIOError on a mesh that cannot be read
        fdem::conformingMesh readMesh() const;

        //- VTK in ASCII?
        bool vtkAscii() const { return vtkAscii_; }

        //- User solid time step [s]; <= 0: automatic
        scalar deltaT() const { return deltaT_; }


    // Checked reading (used by the other dictionaries of fdemFoam too)

        //- Scalar entry > lower (strict) or >= lower
        static scalar getAbove
        (
            const dictionary& dict,
            const word& key,
            const scalar lower,
            const bool strict = true
        );

        //- As getAbove, with a default when the entry is missing
        static scalar getAboveOrDefault
        (
            const dictionary& dict,
            const word& key,
            const scalar deflt,
            const scalar lower,
            const bool strict = true
        );

        //- Refuse an entry of dict not in allowed (a misspelt optional
        //  entry would silently be its default): a FatalIOError naming it,
        //  the nearest allowed one and the list. nearOnly: refuse only an
        //  entry within a misspelling of an allowed one (a dictionary's top
        //  level, whose other entries may be $variables)
        static void checkEntries
        (
            const dictionary& dict,
            const wordList& allowed,
            const bool nearOnly = false
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
