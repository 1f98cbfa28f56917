/*---------------------------------------------------------------------------*\
  fdemFoam: the OpenFOAM side

Class
    Foam::functionObjects::fdemSolid

Group
    grpFdemFoam

Description
    The FDEM solid of fdemFoam as a function object: reads the solid from
    constant/fdemProperties (see Foam::fdemProperties for every entry of
    that file), and after each time step of the application advances it,
    sub-cycling with its own stable step, to the application's time.
    The same object runs the solid-only scenes (fdemSolidFoam, which has
    no fluid mesh) and the coupled ones (ibPimpleFoam): one code path for
    the solid. With a fluid mesh (ibPimpleFoam) each step first applies the
    fluid traction to the solid's wetted faces, then advances the solid,
    then maps alphaSolid and Usolid onto the fluid (Foam::fluidCoupling).

    Strong coupling (couplingScheme strong): the explicit scheme lags the
    solid one step behind the fluid, which a light body with a large
    added mass (a loosened fragment, pulled by the water) cannot follow.
    ibPimpleFoam then calls subIterate() after each pass of its PIMPLE
    loop: the solid goes back to the step's start and is advanced again
    with the new fluid force, updated by a quasi-Newton method or Aitken's
    relaxation (as preCICE and solids4foam update the interface), and
    mapped, and the fluid solved
    again, until the relative change of the force is below the
    tolerance. One pass is the explicit scheme. The update is Aitken's
    relaxation or the interface quasi-Newton IQN-ILS
    (Foam::couplingAcceleration).

    Restart: at each write time of the case the solid's whole state goes
    to <time>/<name>/state (binary, fdem::stateWriter; a new file renamed
    over the old). A start from a later time (startFrom latestTime)
    reads the state of that time and refuses, with a FatalError, a time
    without one, a state cut short, of another mesh or another version.
    The solid advances one time step from its own time (not to the case's
    time, which OpenFOAM restarts from the directory's name), so that a
    restarted solid-only run gives the one-go run's answer to the bit.

    Output:
      - postProcessing/<name>/<startTime>/energy.dat: time, kinetic,
        elastic (elements + joints), damping dissipated, external work,
        the pore and crack water's work, and the balance kinetic +
        elastic + dissipated - external - water [J];
      - postProcessing/<name>/<startTime>/flow.dat (pore-water flow on):
        wet cracks, open cracks, points solved and wetted, inflow rate,
        inflow, added and stored water, largest crack and pore pressure,
        solves (see fdem::poreFlow);
      - postProcessing/<name>/<startTime>/loads.dat: time, then for each
        boundary condition its mean displacement (3) [m] and force (3) [N]
        (the reaction for fixed and velocity groups);
      - postProcessing/<name>/<startTime>/cracks.dat: time, broken joints
        by failure mode (tensile, shear, mixed), total, mixed-mode share;
      - postProcessing/<name>/<startTime>/fragments.dat: time, number of
        fragments, volume detached from the main body [m^3; m^2 in 2D]
        (see fdem::fragmentFinder: minus the fragments anchored by fixed
        groups, or minus the largest when nothing is fixed), the eroded
        volume (detached fragments whose centroid moved more than their
        size, the edge of their largest element) and, coupled, the part
        of it whose centroid left the fluid domain;
      - postProcessing/<name>/<startTime>/coupling.dat (coupled runs):
        time, wetted faces, fluid force on the solid (3) [N; N/m in 2D],
        solid volume, mapped volume, relative mapping error, coupling
        iterations of the step and their last relative force residual;
      - VTK/<name>/<name>_N.vtu, listed in VTK/<name>.pvd, at the write times of this
        function object (see Foam::solidVtkOutput for the fields).
    Progress is logged every step: time, solid sub-steps and step size,
    energies, wall time and the estimated time to the end.

    Sign convention: stress tension positive; sigma1 >= sigma2 >= sigma3;
    pressures positive in compression (README.md).

Usage
    Example of function object specification (system/controlDict):
    \verbatim
    functions
    {
        fdemSolid
        {
            type            fdemSolid;
            libs            (fdemFoam);
            properties      fdemProperties;
            writeControl    writeTime;
            log             yes;
        }
    }
    \endverbatim

    Where the entries comprise:
    \table
        Property     | Description                          | Required | Default
        type         | type name: fdemSolid                 | yes      |
        libs         | library: fdemFoam                    | yes      |
        properties   | dictionary in constant/ describing the solid | no | fdemProperties
        writeControl | when VTK is written (timeStep, writeTime, ...) | no | timeStep
        writeInterval| interval of writeControl             | no       | 1
        log          | progress to standard output          | no       | yes
        writeToFile  | write the .dat files                 | no       | yes
        threads      | OpenMP threads of the solid: auto (the CPUs free of other jobs, measured at the start and every 5 s; OMP_NUM_THREADS, when set, instead) or a number >= 1 | no | auto
        maxSpeed     | divergence guard, checked each time step: largest node speed [m/s] before the run stops (results written); a large value turns it off | no | largest P-wave speed of the materials
        backPressure | added to the fluid pressure on the solid [Pa] (coupled) | no | 0
        fluidForces  | fluid traction on the solid (coupled) | no      | yes
        minPressure  | cavitation: lowest pressure on the solid [Pa, gauge] (coupled) | no | -1e5
        addedMassCoeff | added mass of detached fragments, C_a (coupled) | no | 1
        mapInterval  | map the solid every N-th step (coupled) | no      | 1
        fluidMassExchange | the water that enters the rock's pores and cracks leaves the fluid (coupled, with poreWater; Foam::fluidCoupling) | no | yes
        unresolvedCells | fragments that have left the rock with an equivalent diameter below this many fluid cells leave the immersed body and are carried as particles (coupled; Foam::fluidCoupling); 0: all resolved, >= 0 | no | 3
        mapping      | solid -> fluid mapping (coupled), see solidToFluidMapping | no | { model exactOverlap; }
        couplingScheme | explicit (staggered, once a step) or strong (the solid advanced again within the step until the fluid force on it converges; ibPimpleFoam) | no | explicit
        strongCouplingCoeffs | method (IQNILS or aitken, Foam::couplingAcceleration), maxIterations (>= 1), tolerance (relative force residual, > 0), relaxation (the first update's factor, in (0, 1]) | no | IQNILS, 20, 1e-3, 0.5
    \endtable

See also
    Foam::fdemProperties
    Foam::solidVtkOutput
    Foam::functionObjects::timeFunctionObject
    Foam::functionObjects::writeFile

SourceFiles
    fdemSolid.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_fdemSolid_H
#define functionObjects_fdemSolid_H

#include "timeFunctionObject.H"
#include "writeFile.H"
#include "OFstream.H"
#include "clockTime.H"

#include "fdemProperties.H"
#include "solidVtkOutput.H"
#include "fluidCoupling.H"
#include "couplingAcceleration.H"
#include "solid.H"
#include "threadCount.H"

#include <memory>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                         Class fdemSolid Declaration
\*---------------------------------------------------------------------------*/

class fdemSolid
:
    public timeFunctionObject,
    public writeFile
{
    // Private data

        //- The solid's description
        std::unique_ptr<fdemProperties> properties_;

        //- The FDEM solid
        std::unique_ptr<fdem::solid> solid_;

        //- VTK output
        std::unique_ptr<solidVtkOutput> vtk_;

        //- The coupling with the fluid (none in fdemSolidFoam)
        std::unique_ptr<fluidCoupling> coupling_;
        autoPtr<OFstream> couplingFile_;

        //- The .dat files
        autoPtr<OFstream> energyFile_;
        autoPtr<OFstream> loadsFile_;
        autoPtr<OFstream> cracksFile_;
        autoPtr<OFstream> fragmentsFile_;
        autoPtr<OFstream> flowFile_;
        autoPtr<OFstream> iterationsFile_;

        //- Cracks when the fragments were last found, and what was found:
        //  fragments change only when joints break
        label nCracksAtFragments_;
        label nFragments_;
        scalar detachedVolume_;
        fdem::fragmentInfo fragments_;

        //- Progress to standard output
        bool log_;

        //- Solid sub-steps since the start
        long nSubSteps_;

        //- Wall clock at the start, and the start time, for the ETA
        clockTime clock_;
        scalar startTime_;

        //- Time of the solid's t = 0 (the first run's start; kept by a
        //  restart)
        scalar timeOrigin_;

        //- Wall time spent in the solid, the mapping and the fluid forces
        //  (with the water exchange) [s], for the cost shares reported at
        //  the end
        scalar solidWall_;
        scalar mappingWall_;
        scalar forcesWall_;

        //- Wall time spent writing the tables, the state and the VTK [s]
        scalar outputWall_;

        //- Divergence guard: a node faster than this [m/s] stops the run
        scalar maxSpeed_;

        //- The solid's thread count from the free CPUs (threads auto);
        //  null with a fixed count or OMP_NUM_THREADS
        std::unique_ptr<fdem::threadCount> threadCount_;

        // Strong coupling (sub-iterations, Aitken-relaxed fluid force)

            //- Strongly coupled; most iterations a step, relative force
            //  residual to converge to, the iteration's update
            bool strong_;
            label maxIterations_;
            scalar tolerance_;
            std::unique_ptr<couplingAcceleration> acceleration_;

            //- Time index of the step being iterated, its iterations, the
            //  solid sub-steps of its last pass, its last residual
            label iterationStep_;
            label iteration_;
            int lastSubSteps_;
            scalar lastResidual_;

            //- The force applied (x, then y, then z of every node)
            std::vector<double> applied_;

            //- Cracks at the step's start: the ones whose faces are
            //  loaded in all its passes
            label nCracksAtStep_ = 0;

            //- The solid time the step's passes advance to
            scalar stepTarget_ = 0;

            //- Solid passes in all, steps ended unconverged, most
            //  iterations in a step
            label nIterationsTotal_;
            label nUnconverged_;
            label maxIterationsSeen_;


    // Private Member Functions

        //- Write the headers of the .dat files
        void writeFileHeaders();

        //- The cost by part at the end: printed and written to
        //  postProcessing (cost.dat)
        void reportCost() const;

        //- Warn when cracks can open past the crack flow's largest
        //  aperture and still be narrower than the fluid resolves
        void warnUnresolvedCracks(const fvMesh& mesh) const;

        //- Read couplingScheme and strongCouplingCoeffs
        void readCouplingScheme(const dictionary& dict);

        //- Advance the solid to the solver's time; returns the sub-steps
        int advanceSolid(const scalar target);

        //- Map the solid onto the fluid (forced when strongly coupled)
        void mapSolid();

        //- Stop the run (FatalError, results written) once a solid node
        //  moves faster than maxSpeed_
        void checkDiverged();

        //- Stop the run as diverged, its results written: the fastest
        //  node's speed against maxSpeed (where: the solid's step it was
        //  caught in, or empty)
        void stopDiverged(const std::string& where);

        //- Append the current state to the .dat files
        void writeDatFiles();

        //- Read 'threads' and set the solid's thread count
        void readThreads(const dictionary& dict);

        //- The solid time to advance to at this time step
        scalar solidTarget() const;

        //- The solid's state of a write time: <time>/<name>/state
        fileName stateFile(const fileName& timePath) const;

        //- Write the state at this write time (atomic: a new file renamed
        //  over the old, so a run killed while writing leaves the last
        //  state whole)
        void writeSolidState() const;

        //- Read the state of the start time (a restart)
        void readSolidState(const fileName& file);

        //- Find the fragments again if joints broke since the last time
        void updateFragments();

        //- Eroded volume (detached fragments moved more than their size)
        //  and the part of it carried out of the fluid domain
        std::array<scalar, 2> erodedVolume() const;

        //- No copy construct
        fdemSolid(const fdemSolid&) = delete;

        //- No copy assignment
        void operator=(const fdemSolid&) = delete;


public:

    //- Runtime type information
    TypeName("fdemSolid");


    // Constructors

        //- Construct from Time and dictionary
        fdemSolid
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~fdemSolid() = default;


    // Member Functions

        //- The fdemSolid function objects of runTime's list, unwrapped
        //  from their timeControl (one with write or execute controls)
        static UPtrList<fdemSolid> loaded(const Time& runTime);

        //- Build runTime's function objects now and stop with a
        //  FatalError if controlDict declares an fdemSolid that could not
        //  be built: OpenFOAM turns a FatalError in a function object's
        //  constructor into a warning, and the run would go on without
        //  its solid (the solvers call this before their time loop)
        static void checkLoaded(Time& runTime);

        //- The FDEM solid
        const fdem::solid& solid() const { return *solid_; }

        //- Read the settings and build the solid
        virtual bool read(const dictionary& dict);

        //- Whether the solver must call subIterate() after each pass of
        //  its PIMPLE loop (couplingScheme strong)
        bool stronglyCoupled() const { return strong_ && bool(coupling_); }

        //- Whether it is coupled to the fluid
        bool coupled() const { return bool(coupling_); }

        //- The water's vapour pressure on the solver's kinematic scale,
        //  (minPressure - backPressure)/rho_f [m^2/s^2] (coupled only):
        //  the one cavitation floor of the solid's load and of the
        //  fluid's cavitation (ibPimpleFoam)
        scalar kinematicVapourPressure() const
        {
            return coupling_->kinematicVapourPressure();
        }

        //- One coupling iteration (ibPimpleFoam, coupleImmersedBody.H):
        //  the fluid force on the solid now, Aitken-relaxed against the
        //  one applied last; the solid advanced again from the step's
        //  start with it, and mapped. Returns true when the force has
        //  converged (or maxIterations were done): then the step is over
        bool subIterate();

        //- Advance the solid to the current time (explicit scheme; the
        //  strong scheme's sub-iterations have done it), write the tables
        virtual bool execute();

        //- Write the solid (VTK)
        virtual bool write();

        //- Report the cost shares at the end of the run
        virtual bool end();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
