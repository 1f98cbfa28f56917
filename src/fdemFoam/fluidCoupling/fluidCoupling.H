/*---------------------------------------------------------------------------*\
  fdemFoam: the OpenFOAM side

Class
    Foam::fluidCoupling

Description
    The two-way coupling of the fdemSolid function object with the fluid of
    ibPimpleFoam, once a fluid time step (explicit, staggered):

    1. fluid -> solid: on every solid face exposed to fluid (the boundary
       facets and both faces of every broken joint whose water is not the
       crack flow's) the traction

           t = -(rho_f p + p_back) n + rho_f nu (grad U + grad U^T) n

       (p kinematic, n the face's outward normal) is sampled half a fluid
       cell outside the face and applied as nodal forces, t A / dim on each
       of the face's nodes, held over the solid's sub-steps. This is the
       one fluid force on the solid, and the one the fluid loses to it:
       tests/cases/jetOnSolid checks it against the momentum the jet brings
       (the solver's penalty integral, Foam::immersedBodyForce, is not the
       force on a body that rests on a wall of the fluid mesh). The
       momentum flux through the sample surface is left out: along a wall
       jet it is balanced by the flux along the thin layer below, which
       the sample does not see (with it the tension beside the jet fell
       by 10 %: a tangential load of rho U_t U_n that is not there). A face whose
       sample point is not in the fluid mesh, or lies in solid (alphaSolid
       >= 0.5: a closed crack, a face against another fragment), is not
       wetted and gets nothing; so fluid reaches open cracks and pores but
       not closed ones. A face in a pocket of water that solid closes off
       from the open water (not joined through water cells to an inlet,
       an outlet or the largest body of water: openWater()) is loaded
       but is no mouth of the rock's pore and crack water: a pocket's
       incompressible water takes whatever pressure its walls' motion
       demands (-16 to +250 MPa in one step in the coarse waterJet2D,
       whose crack water, held at it, drove the fragments apart).
       Detached fragments are carried the same way. The walls of an
       enclosed pore of the solid mesh (a hole, fdem::poreChambers) are
       not the fluid's while it is closed: its water is the solid's,
       resolved in its sub-steps (the pore's water, incompressible in
       the fluid, is a stiff spring its once-a-step load does not
       follow); when a wall face's sample is open water (alphaSolid <
       0.5, joined to the open water) the pore is open and the fluid's
       from then on.
    2. solid -> fluid: alphaSolid and Usolid are mapped onto the fluid mesh
       by a run-time selected solidToFluidMapping (conservative).

    3. The water that enters the rock (fdemSolid's poreWater: matrix and
       crack flow, the wetted points held at the fluid's pressure) leaves
       the fluid (fluidMassExchange, default yes). The incompressible
       fluid cannot give a volume in one step without an impulse of
       pressure, the whole water column at once, and the rock's uptake
       follows that pressure: a sink taken explicitly, one step late,
       makes the mouth pressures oscillate and grow (measured: a blow-up
       within 8 steps, and within 16 with the debt paid over 4 us). So the
       sink is implicit in the fluid's pressure: each wetted face's fluid
       cell c and each of its points i are a link that over the next
       step takes

           v = A_i (rho_f p_c + p_back - p_i) + U_i

       (the flow's linkResponse() over the step, in equal shares to the
       point's wetted faces; p_i the point's pressure at the step's
       start): U_i what the point takes held at p_i, A_i what it takes
       more per Pa when all the mouths rise together, from one
       backward-Euler step of the rock's flow with its free points
       answering; ibPimpleFoam's solidInflowCoeff p + solidInflow. (The
       point's own storage and conductance alone, S_i + dt K_ii with its
       neighbours held, overstated a rise's uptake several-fold where the
       pore pressure diffuses further than an element in a step: the
       fluid and the rock's storage then swapped water back and forth,
       the stagnation pressure swung 4-12 MPa every 7 us in the rock
       twice as fine, and the swings cracked it: waterJet2D/README.md.)
       The rock, its mouths held at the fluid's new pressure, takes what
       it takes (the flow's exchanged(), a point's in equal shares to
       its wetted faces); the difference (the mouths' uneven rise, the
       flow's own steps) is owed by the cell and paid a quarter each
       step. Where the cell's pressure is below the cavitation floor
       when the links are made, the rock's mouth is held at the floor
       and the link takes A (p_min - p_i) + dt (K p)_i, explicitly. The
       water is conserved: the fluid loses what the rock gains, late by
       the debt (coupling.dat: waterToRock, waterTaken; measured 0.06 %
       by 120 us in 2D; with the old links 0.2 %, and -23 % by 65 us in
       3D: waterJet3D/README.md). A wet crack at a mouth keeps its own
       conductance in the link (poreFlow::linkResponse). The fluid leaving takes its
       momentum. A restart goes on with the links, the sinks and the
       debts written with the solid's state.
       fluidMassExchange no: the water is created in the rock, as before.

    Pressure sign: pressures positive in compression; the traction pushes
    into the solid. p_back is the back pressure (the initial water
    pressure acting on the rock). Water cavitates instead of pulling: the
    pressure on the solid, rho_f p + p_back, is kept at or above
    minPressure (gauge; -1e5 Pa is vacuum at atmospheric ambient), since
    an incompressible fluid's start-up vortices reach tens of MPa of
    suction that real water cannot sustain.

    4. Fragments the fluid mesh cannot resolve are carried as particles.
       A detached fragment that has left the rock (moved more than its
       size, the eroded ones) and whose equivalent diameter d (of a circle
       in 2D, a sphere in 3D, of its volume V) is below unresolvedCells
       fluid cells is taken out of alphaSolid and Usolid, its faces are
       not sampled, and it gets the force of a particle in the fluid
       (Maxey and Riley's pressure-gradient and drag terms), taken in the
       cell u four fluid cells upstream of its centroid (against the
       water's velocity relative to it; the centroid's cell c where that
       is out of the water):

           F = -rho_f V grad(p)_u + beta_eff (U_u - v),
           beta = rho_f C_d A_p |U_u - v|/2,
           beta_eff = (m/dt)(1 - exp(-beta dt/m)),

       v its mass-mean velocity, m its mass with its added mass, A_p = d
       (2D, per metre) or pi d^2/4, C_d = 1 + 10 Re^(-2/3) for a cylinder
       (White 1991, 1 < Re < 2e5) or Schiller and Naumann's for a sphere
       (24/Re (1 + 0.15 Re^0.687), 0.44 above Re 1000), Re = |U_u - v| d/nu;
       beta_eff is the drag that relaxes v towards U_u over the fluid step
       without overshoot, whatever beta dt/m. The fluid receives -F
       (ibPimpleFoam: fragmentDrag, fragmentDragSource): the drag's part
       in the cell c, implicit in its velocity; the pressure-gradient part
       over c and rings of neighbours holding four times the fragment's
       volume (in one cell smaller than the fragment it would push that
       cell's water up the pressure gradient: a fluid fraction below 0).
       The model's error: the water its drag sets moving reaches ahead of
       it, and a piece thrown through still water feels 0.42 of a body's
       drag (tests/cases/carriedFragment; its own cell's water: 0.24).
       Why: a piece of one or two fluid cells cannot be resolved by the
       immersed body; resolved, it made the incompressible fluid answer
       its motion with GPa in the cells around it and was thrown at 1e4
       m/s (waterJet2D, a 0.04 mm^2 element 1 mm above the surface in the
       jet at 245.4 us: the maxSpeed guard). The force the fragment
       receives (with the fluid's velocity at the step's end) and the
       force the fluid loses (with its velocity of the next step) differ
       by beta_eff times the fluid's change of velocity over a step.

    5. In parallel (the fluid decomposed, every processor with the whole
       solid): each processor maps the solid onto its own cells; a face's
       or a carried fragment's fluid is sampled by the processor whose
       cells hold the sample point, and the samples are summed over the
       processors before any is used, so every processor's solid gets the
       same load, bit for bit, and the serial run's (a point on a face
       between two processors' cells: their mean). The water the rock
       takes leaves the cells of the processor that holds them; a carried
       fragment's reaction is spread over rings of cells that end at the
       processor's boundary (the same force over fewer cells: measured,
       1.3e-4 in the piece's path, tests/cases/parallelCoupled).
    Detached fragments carry an added mass C_a rho_f V (addedMassCoeff):
    with the fluid load lagged one step, a fragment lighter than about
    twice the water it displaces would otherwise gain energy every step
    (the added-mass instability of explicit coupling).

Usage
    The fluid density rho_f is entry rho of constant/transportProperties
    (default 1000), the solver's too (Foam::immersedBodyForce::density).

    Entries of the fdemSolid function object (system/controlDict) used
    here:
    \table
        Property     | Description                         | Required | Default
        backPressure | added to the fluid pressure on the solid [Pa] | no | 0
        minPressure  | lowest pressure the water can pull with: cavitation [Pa, gauge] | no | -1e5
        addedMassCoeff | added-mass coefficient C_a of detached fragments: each carries C_a rho_f V of water along (stabilises the explicit coupling of light fragments); >= 0 | no | 1
        fluidForces  | apply the fluid traction to the solid | no     | yes
        p            | kinematic pressure field name       | no       | p
        U            | velocity field name                 | no       | U
        mapping      | solidToFluidMapping dictionary      | no       | { model exactOverlap; }
        fluidMassExchange | take the water that enters the rock from the fluid (a sink in its continuity) | no | yes
        unresolvedCells | fragments that have left the rock with an equivalent diameter below this many fluid cells are carried as particles (0: every fragment resolved), >= 0 | no | 3
        mapInterval  | map every N-th step, and whenever joints broke since the last map (the mapping can cost more than the solid: rock moves microns per step) | no | 1
    \endtable

SourceFiles
    fluidCoupling.C

\*---------------------------------------------------------------------------*/

#ifndef fluidCoupling_H
#define fluidCoupling_H

#include "fvMesh.H"
#include "volFields.H"
#include "solidToFluidMapping.H"
#include "solid.H"

#include "stateArchive.H"

#include <map>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class fluidCoupling Declaration
\*---------------------------------------------------------------------------*/

class fluidCoupling
{
    // Private data

        //- The fluid mesh
        const fvMesh& mesh_;

        //- Fluid density [kg/m^3]
        scalar rhoFluid_;

        //- Back pressure [Pa]
        scalar backPressure_;

        //- Cavitation: lowest pressure on the solid [Pa, gauge]
        scalar minPressure_;

        //- Added-mass coefficient of detached fragments
        scalar addedMassCoeff_;

        //- Apply the fluid traction to the solid?
        bool fluidForces_;

        //- Field names
        word pName_;
        word UName_;

        //- The solid -> fluid mapping
        autoPtr<solidToFluidMapping> mapping_;

        //- Statistics of the last mapping
        solidToFluidMapping::mappingStatistics lastMap_;

        //- Map every mapInterval_ calls; calls since the last map, and the
        //  number of cracks then
        label mapInterval_;
        label callsSinceMap_;
        label nCracksAtMap_;

        //- Wetted faces and total fluid force on the solid at the last step
        label nWetted_;
        vector fluidForce_;

        //- The same without the cavitation floor: the force the
        //  incompressible fluid exerts (Newton's third law's check)
        vector fluidForceUncavitated_;

        //- The fluid cell of each face's sample point at the last step
        //  (boundary facets, then two per crack): the rock moves microns a
        //  step, so the cell rarely changes and the search is skipped
        std::vector<label> sampleCell_;

        //- Take the water the rock takes from the fluid?
        bool massExchange_;

        //- The wetted faces of the last applyFluidForces: the fluid cell
        //  each was sampled in and its dim mesh points (the flow's); and
        //  those of the faces the solid's last advance used
        std::vector<label> wettedCell_;
        std::vector<int> wettedPoints_;
        std::vector<label> advancedCell_;
        std::vector<int> advancedPoints_;

        //- The links of the fluid's next step: fluid cell, and the water
        //  each takes, linkCoeff rho_f p_c + linkConst [m^3; m^2 in 2D]
        std::vector<label> linkCell_;
        std::vector<scalar> linkCoeff_;
        std::vector<scalar> linkConst_;

        //- Water each fluid cell owes the rock, per cell volume (ordered:
        //  the same sums after a restart)
        std::map<label, scalar> owed_;

        //- The cells given a sink at the last mapInflow
        std::vector<label> sinkCells_;

        //- Water that entered the rock through the wetted faces, and
        //  water the fluid gave, since the start [m^3; m^2 in 2D]
        scalar waterToRock_;
        scalar waterTaken_;

        //- Fragments that have left the rock and are smaller than this
        //  many fluid cells are carried as particles (0: none)
        scalar unresolvedCells_;

        //- The fragments, at the crack count nCracksAtFragments_
        fdem::fragmentInfo fragments_;
        label nCracksAtFragments_;

        //- Per element: of a fragment carried as a particle this step;
        //  their count, volume and the fluid's force on them
        std::vector<char> unresolvedElement_;
        label nUnresolved_;
        label nUnresolvedAtMap_;
        scalar unresolvedVolume_;
        vector unresolvedForce_;

        //- The fluid cells given a fragment drag at the last step (in
        //  order, and as a set)
        std::vector<label> dragCells_;
        labelHashSet dragCellSet_;

        //- This processor's part of the fluid mesh: its bounds (the
        //  mesh's own bounds() are the whole mesh's)
        boundBox localBounds_;

        //- Steps until a face found outside the fluid (or dry: its sample
        //  point outside the mesh) is searched for again: failed searches
        //  are the costly ones
        std::vector<label> skip_;


    // Private Member Functions

        //- A face of the solid the fluid may load: its nodes (dim of
        //  them), outward area vector, whether its traction loads the
        //  solid (else its water pressure is only the flow's boundary
        //  condition), and its place in sampleCell_ and skip_
        struct fluidFace
        {
            int nodes[3];
            vector S;
            bool load;
            label index;
        };

        //- Sample the fluid half a cell outside each face, add the
        //  traction to the solid's external forces and report the water
        //  pressure to the solid's flow. In parallel each processor
        //  samples the points in its part of the fluid mesh and the
        //  samples are summed over the processors: every processor's copy
        //  of the solid gets the same load, the serial run's
        void loadFaces
        (
            fdem::solid& solid,
            const std::vector<fluidFace>& faces,
            const volScalarField& p,
            const volTensorField& gradU,
            const volScalarField& alpha,
            const scalar nu
        );

        //- The size of fluid cell c (2D: of its cross-section) [m]
        scalar cellSize(const label c, const int dim) const;

        //- The cells of open water: water cells (alphaSolid below 0.5)
        //  joined through water cells to an open boundary of the fluid
        //  (a patch of type patch: an inlet or outlet) or to the largest
        //  body of water; a pocket closed off by solid is not
        boolList openWater(const volScalarField& alpha) const;

        //- The fluid mesh's mid-plane z, where a 2D solid is sampled
        scalar midPlane() const;

        //- Sum over the processors, in place (what one processor sampled
        //  and the others left zero comes out the same to the bit on all)
        static void sumOverProcessors(std::vector<scalar>& v);

        //- The fragments carried as particles this step: mark their
        //  elements, give them the fluid's force at their centroid, and
        //  the fluid its reaction (fragmentDrag, fragmentDragSource)
        void carryUnresolvedFragments
        (
            fdem::solid& solid,
            const volScalarField& p,
            const volVectorField& U,
            const scalar nu
        );

        //- Count cell c among the cells given a fragment drag
        void addDragCell(const label c);

        //- The state's list, one for both directions
        template<class Archive>
        void transferState(Archive& ar);

        //- The cell holding p: the cached one, one of its neighbours, or
        //  a search of the mesh; -1 outside the mesh (in parallel: outside
        //  this processor's part of it)
        label findCell(const point& p, const label cached) const;


public:

    // Constructors

        //- From the fluid mesh and the function object's dictionary
        fluidCoupling(const fvMesh& mesh, const dictionary& dict);


    // Member Functions

        //- Set the solid's external forces from the fluid (step 1), on
        //  the faces of the first nCracks broken joints (< 0: all)
        void applyFluidForces(fdem::solid& solid, label nCracks = -1);

        //- Give the detached fragments their added mass (after fragments
        //  changed)
        void updateAddedMass
        (
            fdem::solid& solid,
            const fdem::fragmentInfo& fragments
        ) const;

        //- At the start, after the first mapping: refuse a solid that is
        //  not inside the fluid mesh (more than 1 % of its volume maps
        //  onto no fluid cell) or that covers an inlet (solid in a cell
        //  next to a face of fixed velocity the fluid enters by): a
        //  FatalError with
        //  the numbers. meshName: the solid's mesh file, for the message
        void checkGeometry(const fileName& meshName) const;

        //- Map the solid onto alphaSolid and Usolid (step 2), if due or
        //  forced; returns whether it mapped
        bool mapSolid(const fdem::solid& solid, const bool force = false);

        //- The solid has advanced with the wetted faces of the last
        //  applyFluidForces
        void solidAdvanced();

        //- Book the water the fluid gave in its last step and the rock
        //  took in its last advance; set the sink of the fluid's next
        //  step (step 3)
        void mapInflow(fdem::solid& solid);

        //- The exchange's state for a restart: the links and sinks of the
        //  fluid's next step, the debts, the face searches' caches and
        //  the mapping's schedule (cell labels of this processor's fluid
        //  mesh: a restart with the same decomposition; another one is
        //  refused)
        void writeState(fdem::stateWriter& ar) const;
        void readState(fdem::stateReader& ar);

        //- Water that entered the rock through the wetted faces, and
        //  water the fluid gave (in parallel: this processor's cells;
        //  sum it over the processors), since the start [m^3; m^2 in 2D]
        scalar waterToRock() const { return waterToRock_; }

        //- The cavitation floor on the fluid's kinematic pressure scale,
        //  (minPressure - backPressure)/rho_f [m^2/s^2]
        scalar kinematicVapourPressure() const
        {
            return (minPressure_ - backPressure_)/rhoFluid_;
        }
        scalar waterTaken() const { return waterTaken_; }

        //- Statistics of the last mapping
        const solidToFluidMapping::mappingStatistics& lastMap() const
        {
            return lastMap_;
        }

        //- Wetted faces at the last step
        label nWetted() const { return nWetted_; }

        //- Fragments carried as particles at the last step, their volume
        //  [m^3; m^2 in 2D] and the fluid's force on them [N; N/m in 2D]
        label nUnresolved() const { return nUnresolved_; }
        scalar unresolvedVolume() const { return unresolvedVolume_; }
        const vector& unresolvedForce() const { return unresolvedForce_; }

        //- Total fluid force on the solid at the last step [N; N/m in 2D]
        const vector& fluidForce() const { return fluidForce_; }

        //- The same with the fluid's pressure not bounded by cavitation:
        //  what the incompressible fluid pushes with [N; N/m in 2D]
        const vector& fluidForceUncavitated() const
        {
            return fluidForceUncavitated_;
        }

        //- Whether a point of the solid (2D: x, y) lies within the fluid
        //  mesh's bounds
        bool inFluidDomain(const std::array<double, 3>& c, int dim) const
        {
            const boundBox& bb = mesh_.bounds();
            for (int k = 0; k < dim; ++k)
            {
                if (c[k] < bb.min()[k] || c[k] > bb.max()[k]) return false;
            }
            return true;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
