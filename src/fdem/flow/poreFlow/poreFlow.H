/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)

Class
    fdem::poreFlow

Description
    The water in the rock: Darcy flow in the porous matrix (materials with
    poroModel biotDrained) and cubic-law flow along the cracks (a
    crackFlowModel), one pressure field on the mesh points, implicit in
    time, with the water pressure of the wetted faces as its boundary
    condition. Crow's (1973) jet water that wedges cracks open and
    Rehbinder's (1977) seepage through the pores are its two mechanisms.

    Discretisation (vertex-centred, linear finite elements, lumped
    storage). Each mesh point i holds a water volume W_i (relative to the
    reference state) in a pore volume of capacity C_i and storage S_i:

        p_i = (W_i - C_i)/S_i
        C_i = sum_e alpha_e V_e ln J_e/(dim+1)        (drained elements)
            + sum_c f_c A_c delta_n,c,i/dim           (wet cracks)
        S_i = sum_e V_e/(M_e (dim+1)) + sum_c A_c w_c,i/(dim K_f)

    e the drained elements and c the wet cracks (joints) at the point,
    V_e, A_c reference volume and facet area, delta_n,c,i the opening of
    the crack's node pair at the point, w its hydraulic aperture, f_c the
    share of its faces the water pushes on (below). Held W
    this is Biot's undrained response (p = -M alpha eps_vol = -B K_u
    eps_vol) and the stiffness K_f/w of the water trapped in a crack.

    Matrix flow is Darcy's, or Forchheimer's where the material has a
    coefficient beta [1/m] (biotDrained 'forchheimer'): at the gradients
    under a jet (1e10 Pa/m) the pore water's inertia limits the flow,

        grad p = -(mu/k) q - beta rho |q| q,

    the mobility q/|grad p| taken from the gradient at the last solve
    (Picard, lagged).

    Flow (every 'interval' solid steps, over the time dt since the last
    solve), backward Euler, unconditionally stable:

        S_i p_i + dt sum_j K_ij p_j = W_i - C_i   (free points),
        p_i = p_wet,i                             (wetted points),

    K = sum_e (k_e/mu) V_e grad N grad N (matrix) + sum_c T(w_c) A_c
    grad_s N grad_s N (cracks, along the facet; T = w^3/(12 mu) for the
    cubic law, w the conducting aperture of the crack's opening and
    damage), W updated from the solution. Between solves the pressures
    follow the volume changes at fixed W (the undrained split of Kim,
    Tchelepi and Juanes 2011: stable). Water is conserved to round-off:
    the W of the free points changes only by the flux from the wetted
    points. A sparse LDL^T (Eigen) solves it.

    Which cracks carry water: a joint past its peak (damaged) or broken
    whose points are connected, through such joints, to a wetted point or
    a drained (porous) element. Once wet a crack stays wet. A crack
    joining the network takes the water its residual aperture holds at
    the point's pressure (the rock is saturated: that water was in the
    microcracks; booked in 'added'). A crack opened beyond the model's
    largest aperture is open water, resolved by the fluid mesh: it leaves
    the network and the fluid coupling loads its faces.

    Forces on the solid (the water's, booked as its work): a drained
    element gets the Biot pore force, Kirchhoff -alpha (p_e - p0) I with
    p_e the mean of its points' pressures; each node pair of a wet crack
    gets f_c p_i A/dim pushing its faces apart, f_c = alpha + (1 - alpha)
    D (alpha the mean Biot coefficient of its two elements, 0 where dry;
    D its damage, 1 broken): a crack that has just started is pushed as
    the porous rock around it was (its joint's effective stress sigma_n +
    alpha p, continuous), a broken one on all of its faces (Terzaghi), and
    in between on the share the damage has opened. The force is the
    derivative of the water's energy (W - C)^2/(2S) at fixed f_c. p below the water's
    cavitation pressure pMin acts as pMin (vapour): the water does not
    pull harder. In the flow too: a free point whose water would fall
    below pMin in a solve is vapour, held at pMin, its water changed by
    what flows in until that fills it (an active set, as Elrod's
    cavitating film; re-solved until the set stays): an emptied crack
    draws water at the rate pMin allows, not at the -1e10 Pa its deficit
    would give.

    The water of the mesh's enclosed pores (holes: void grains, pores) is
    a third body, fdem::poreChambers (enclosedPores, default on; only a
    mesh with holes has any): each hole's pressure follows its volume in
    the solid's sub-steps and pushes its walls; its wall points are
    points of imposed pressure, the hole's, for the cracks, and the water
    they take leaves the hole (pore breakthrough).

    Wetted points: the fluid coupling reports each wetted face with its
    water pressure (addWetted); a point's value is the mean over its faces.
    Boundary groups with a porePressure are wetted points always. The
    water each such point of imposed pressure gives the rock (its storage
    change and its flux (K p)_i) is counted point by point (exchanged(),
    summing to the inflow to round-off) for the fluid coupling, which
    takes it from the fluid; linkResponse() is what it needs to take it
    implicitly (Foam::fluidCoupling): the rock's answer over the fluid's
    step, its free points answering.

SourceFiles
    poreFlow.C

\*---------------------------------------------------------------------------*/

#ifndef fdem_poreFlow_H
#define fdem_poreFlow_H

#include "discretisation.H"
#include "solidSettings.H"
#include "materialConstants.H"
#include "crackFlowModel.H"
#include "poreChambers.H"

#include <array>
#include <memory>
#include <vector>

namespace fdem
{

//- What the flow did (flow.dat)
struct flowStatistics
{
    //- Cracks carrying water, and cracks opened past the largest aperture
    //  (open water, the fluid's)
    int nWetCracks = 0;
    int nOpenCracks = 0;

    //- Points solved for, and of them wetted (pressure imposed)
    int nPoints = 0;
    int nWetted = 0;

    //- Implicit solves, and the last one's time step [s]
    long nSolves = 0;
    double lastDt = 0;

    //- Water volume [m^3; m^2 in 2D] that entered through the wetted
    //  points since the start, the water of the saturated microcracks
    //  that became cracks, and the water in the rock (sum W)
    double inflow = 0;
    double added = 0;
    double stored = 0;

    //- Flow rate into the rock through the wetted points at the last
    //  solve [m^3/s; m^2/s in 2D]
    double inflowRate = 0;

    //- Largest crack pressure and largest pore pressure [Pa]
    double maxCrackPressure = 0;
    double maxPorePressure = 0;

    //- Wall time [s] in the per-step work (undrained pressures, the
    //  water's forces) and in the implicit solves
    double stepWall = 0;
    double solveWall = 0;
};


class poreFlow
{
    // Private data

        //- The discretisation
        const discretisation& d_;

        //- 2 or 3
        int dim_;

        //- Number of mesh points
        int nPoints_;

        //- The water
        poreFluidSettings fluid_;

        //- Solid steps between solves
        int interval_;

        //- Crack flow law (nullptr: no crack flow)
        std::unique_ptr<crackFlowModel> crackModel_;

        //- The water of the enclosed pores (nullptr: none, or off)
        std::unique_ptr<poreChambers> chambers_;


        // Matrix (drained elements)

            //- Drained elements, and per element: alpha, 1/M, mobility
            //  k/mu, p0 (0 where not drained)
            std::vector<int> drained_;
            std::vector<double> alpha_, invM_, mobility_, p0_;

            //- ln J of the drained elements at the last update
            std::vector<double> lnJ_;

            //- Point -> drained elements CSR
            std::vector<int> pointDrainedStart_, pointDrained_;

            //- Matrix storage per point, and the matrix conductance in
            //  CSR over the points (reference configuration)
            std::vector<double> matrixS_;
            std::vector<int> kStart_, kCol_;
            std::vector<double> kVal_;

            //- Per drained element (drained_ order): grad N of its dim+1
            //  points, V grad N_a . grad N_b and its CSR slots, its
            //  Forchheimer coefficient and its effective mobility
            std::vector<double> elementGrad_;
            std::vector<double> elementGeo_;
            std::vector<int> elementSlot_;
            std::vector<double> forchheimer_;
            std::vector<double> effectiveMobility_;
            bool anyForchheimer_ = false;


        // Cracks

            //- Per joint: 0 dry, 1 wet (in the network), 2 open water
            std::vector<char> wet_;

            //- The wet cracks (joints), in order of wetting
            std::vector<int> wetList_;

            //- Current opening of each pair of the wet cracks (c*dim + p,
            //  c in wetList_ order)
            std::vector<double> pairOpening_;

            //- Share of each wet crack's faces the water pushes on
            //  (wetList_ order): alpha + (1 - alpha) D, alpha the mean
            //  Biot coefficient of its two elements (0 where dry), D its
            //  damage at the last solve. A crack just started is pushed
            //  as the porous rock was (alpha p), a broken one fully
            std::vector<double> pushShare_;

            //- Damage of each wet crack at the last solve (wetList_ order)
            std::vector<double> crackDamage_;

            //- Biot's alpha of every element (0 without pore pressure)
            std::vector<double> biotAlpha_;


        // Points

            //- Whether a point is solved for, and its water, capacity,
            //  storage, pressure (not bounded by cavitation)
            std::vector<char> inSystem_;
            std::vector<double> W_, C_, S_, p_;

            //- Initial pressure of each point (mean p0 of its elements)
            std::vector<double> pInit_;

            //- Wetted faces' pressure sums and counts per point (fluid),
            //  and the points with a fixed pore pressure (boundary groups)
            std::vector<double> wetSum_;
            std::vector<int> wetCount_;
            std::vector<int> fixedPoint_;
            std::vector<double> fixedValue_;

            //- Flow rate from each wetted point into the rock at the last
            //  solve
            std::vector<double> wettedFlux_;

            //- Water that entered the rock at each point of imposed
            //  pressure since clearExchanged(): what the fluid (or a fixed
            //  boundary) gave, point by point [m^3; m^2 in 2D]
            std::vector<double> exchanged_;

            //- Each point's own conductance, the diagonal of K, at the
            //  last solve (its admittance with S)
            std::vector<double> diagK_;

            //- Flow from each wetted point into the rock along it, (K p)_i,
            //  at the last solve (its storage change left out)
            std::vector<double> conductionFlux_;

            //- Pressure of each element (drained: mean of its points, the
            //  cavitation bound applied) [Pa]
            std::vector<double> pElement_;

            //- The points of imposed pressure (wetted or fixed) and the
            //  wet cracks' conductance (points, element matrix) at the
            //  last solve
            std::vector<char> imposed_;
            std::vector<std::array<int, 3>> crackPts_;
            std::vector<std::array<double, 9>> crackK_;

            //- Per point, of the last solve: vapour (held at pMin, its
            //  water short of its capacity)
            std::vector<char> vapour_;

            //- Per imposed point, from linkResponse(dt): the water it takes
            //  over dt held at its pressure, and what it takes more per Pa
            //  that all imposed points rise together
            std::vector<double> linkUptake_;
            std::vector<double> linkAdmittance_;


        // Solve

            //- Time since the last solve, steps since it
            double dtSinceSolve_;
            int stepsSinceSolve_;

            //- The linear solver (pimpl: Eigen) and whether the set of
            //  free points or cracks changed since its pattern was made
            struct linearSolver;
            std::unique_ptr<linearSolver> solver_;
            bool patternChanged_;

            flowStatistics stats_;

            //- The water's energy books [J; J/m in 2D] since the start:
            //  the work of the imposed pressures (the fluid's, fixed
            //  boundaries', the saturated microcracks' water) on the water
            //  that entered, and the flow's dissipation, dt p^T K p
            double energyIn_ = 0;
            double flowDissipation_ = 0;


    // Private member functions

        //- Storage of the crack pairs and capacity from their openings
        //  (also fills pairOpening_)
        template<int Dim>
        void crackCapacity(const std::array<std::vector<double>, 3>& x);

        //- The crack water's push on the wet cracks' faces, added to f
        template<int Dim>
        void crackForces
        (
            const std::array<std::vector<double>, 3>& x,
            std::array<std::vector<double>, 3>& f
        ) const;

        //- The matrix conductance from the elements' effective mobility
        void assembleMatrix();

        //- The elements' effective mobility by Forchheimer's law at the
        //  current pressure gradients
        void forchheimerMobility();

        //- Capacity C at the positions x (and the crack pairs' openings)
        void capacity(const std::array<std::vector<double>, 3>& x);

        //- Pressures at fixed water W from C and S, and the elements'
        void pressures();

        //- Add the cracks newly damaged or broken (damage[j] > 0) that
        //  are connected to water; returns whether any was added
        bool wetNewCracks(const std::vector<double>& damage);

        //- Wetted pressure of a point, or false if it is not wetted
        bool wettedPressure(int i, double& p) const;

        //- The implicit solve over dt
        template<int Dim>
        void solveDim
        (
            const std::array<std::vector<double>, 3>& x,
            double dt,
            const std::vector<double>& damage
        );


public:

    //- Construct for a discretisation: the materials of its elements,
    //  the flow settings, and the points with a fixed pore pressure
    //  (boundary groups with porePressure) and their values
    poreFlow
    (
        const discretisation& d,
        const flowSettings& settings,
        const std::vector<int>& elementMaterial,
        const std::vector<materialConstants>& materials,
        const std::vector<int>& fixedPoints,
        const std::vector<double>& fixedValues
    );

    ~poreFlow();

    poreFlow(const poreFlow&) = delete;
    poreFlow& operator=(const poreFlow&) = delete;


    // Wetted faces (the fluid coupling, every fluid step)

        //- Forget the wetted faces
        void clearWetted();

        //- A wetted face: its owned nodes (n of them) and the water
        //  pressure on it [Pa, gauge, compression positive]
        void addWetted(const int* nodes, int n, double p);


    // Every solid step

        //- The pressures at the current positions x (undrained at fixed
        //  water since the last solve)
        void update(const std::array<std::vector<double>, 3>& x);

        //- alpha p of the drained elements into elementAlphaP (for the
        //  joints' effective stress)
        void setElementAlphaP(std::vector<double>& elementAlphaP) const;

        //- The water's forces on the solid into f (overwritten): Biot
        //  pore force on the drained elements, pressure on the faces of
        //  the wet cracks
        void forces
        (
            const std::array<std::vector<double>, 3>& x,
            std::array<std::vector<double>, 3>& f
        );

        //- Count a solid step of dt; solves when 'interval' steps are
        //  done (damage(): the joints' damage, 0 intact, 1 broken, asked
        //  for then only). Returns whether it solved
        template<class Damage>
        bool step
        (
            const std::array<std::vector<double>, 3>& x,
            const double dt,
            Damage&& damage
        )
        {
            dtSinceSolve_ += dt;
            if (++stepsSinceSolve_ < interval_) return false;
            solve(x, dtSinceSolve_, damage());
            return true;
        }

        //- Solve now over dt, with the joints' damage (0 intact, 1 broken)
        void solve
        (
            const std::array<std::vector<double>, 3>& x,
            double dt,
            const std::vector<double>& damage
        );


    // State (restart, and the strongly coupled sub-iterations that go
    // back to a step's start: fdem::solid::saveState)

        //- The state for restart: one list for writing and reading
        //  (fdem::stateWriter, fdem::stateReader)
        template<class Archive>
        void transferState(Archive& ar)
        {
            ar(wet_);
            ar(wetList_);
            ar(pairOpening_);
            ar(pushShare_);
            ar(crackDamage_);
            ar(inSystem_);
            ar(W_);
            ar(C_);
            ar(S_);
            ar(p_);
            ar(pElement_);
            ar(lnJ_);
            ar(effectiveMobility_);
            ar(kVal_);
            ar(wettedFlux_);
            ar(diagK_);
            ar(conductionFlux_);
            // (a section: a state of the version before them is refused
            // by name, not misread)
            ar.section("exchangeLinks");
            ar(imposed_);
            ar.section("vapour");
            ar(vapour_);
            ar(crackPts_);
            ar(crackK_);
            ar(exchanged_);
            ar(dtSinceSolve_);
            ar(stepsSinceSolve_);
            ar(stats_);
            ar.section("waterEnergy");
            ar(energyIn_);
            ar(flowDissipation_);
            if (chambers_)
            {
                ar.section("poreChambers");
                chambers_->transferState(ar);
            }
            // The network may differ from the factorised one
            patternChanged_ = true;
        }


    // Access

        //- Whether crack flow is on, and any element drained
        bool crackFlow() const { return bool(crackModel_); }

        //- The enclosed pores' water (nullptr: none, or off)
        poreChambers* chambers() { return chambers_.get(); }
        const poreChambers* chambers() const { return chambers_.get(); }

        //- The crack model's largest aperture [m]: wider cracks are open
        //  water, the fluid's (0 without crack flow)
        double maxCrackAperture() const;
        bool matrixFlow() const { return !drained_.empty(); }

        //- Per joint: 1 if its crack carries water (the flow loads its
        //  faces), 2 if open water (the fluid's), 0 dry
        const std::vector<char>& jointWet() const { return wet_; }

        //- Pressure of each element [Pa] (drained elements; p0 elsewhere)
        const std::vector<double>& elementPressure() const
        {
            return pElement_;
        }

        //- Whether element e is drained
        bool drained(int e) const { return mobility_[e] >= 0; }

        //- alpha (p - p0) of a drained element, for its total stress
        double elementAlphaDp(int e) const
        {
            return alpha_[e]*(pElement_[e] - p0_[e]);
        }

        //- Pressure of the water at each point [Pa], the cavitation bound
        //  applied (pMin where not solved for)
        double pointPressure(int i) const
        {
            return inSystem_[i] ? std::max(p_[i], fluid_.pMin) : 0.0;
        }

        //- Largest pressure of a wet crack at each of its points: for
        //  the output, per joint (0 where dry)
        double crackPressure(int j) const;

        //- Stiffness of the water trapped in a closed crack as a joint
        //  penalty [Pa]: K_f h/w_res for a joint of size h (0 without
        //  crack flow), for the stable step
        double crackWaterPenalty(double h) const;

        const flowStatistics& statistics() const { return stats_; }

        //- The water's energy in the rock [J; J/m in 2D]: (W - C)^2/(2S)
        //  at each point (linear below pMin) and the closed pores'; with
        //  the work that came in with the water, the flow's dissipation
        //  and the water's work on the solid (fdem::energies::waterWork)
        //  its books: waterEnergy - waterEnergyIn + flowDissipation +
        //  waterWork stays its initial value where the model keeps
        //  energy, falls where its numerics damp (the implicit flow, a
        //  mouth's reset at a solve, a pore opened to the fluid taking
        //  its energy along) and rises where it makes energy (a crack's
        //  storage and pushed share taken anew at a solve at fixed water;
        //  a mouth undrained between solves: waterJet2D/README.md)
        double waterEnergy() const;
        double waterEnergyIn() const { return energyIn_; }
        double flowDissipation() const { return flowDissipation_; }

        //- Flow rate from wetted point i into the rock at the last solve
        //  [m^3/s; m^2/s in 2D] (0 where not wetted)
        double wettedFlux(int i) const { return wettedFlux_[i]; }

        //- Water volume [m^3; m^2 in 2D] that entered the rock at each
        //  point of imposed pressure (wetted or fixed; negative: left it)
        //  since the last clearExchanged(): its storage change and its
        //  flux; the sum is the inflow over that time
        const std::vector<double>& exchanged() const { return exchanged_; }

        //- Start counting the exchanged water again
        void clearExchanged();

        //- Flow from wetted point i into the rock along it at the last
        //  solve, (K p)_i [m^3/s; m^2/s in 2D]: what it takes at a steady
        //  pressure (0 where not wetted)
        double conductionFlux(int i) const { return conductionFlux_[i]; }

        //- How much water point i takes per Pa of a change of its
        //  pressure over a time dt: its storage and its own conductance,
        //  S_i + dt K_ii [m^3/Pa; m^2/Pa in 2D] (0 where not solved for);
        //  at least what it takes with its neighbours free
        double admittance(int i, double dt) const;

        //- The response of the rock to its imposed points over a time dt
        //  (one backward-Euler step from the present state, the free
        //  points of the last solve free): per imposed point i, the water
        //  it takes held at its pressure, linkUptake(i), and what it takes
        //  more when every imposed point rises by 1 Pa, linkAdmittance(i)
        //  [m^3/Pa; m^2/Pa in 2D], plus the own conductance of the wet
        //  cracks at the point (dt K^crack_ii: the crack's water and the
        //  mouth's are one body; poreFlow.C). Unlike admittance() the
        //  matrix's neighbours answer: over a fluid step the pore
        //  pressure diffuses further than an element (Gildehaus: 1.6 mm
        //  in 0.3 us), and the own conductance overstated the uptake of
        //  a rise several-fold
        void linkResponse(double dt);
        double linkUptake(int i) const { return linkUptake_[i]; }
        double linkAdmittance(int i) const { return linkAdmittance_[i]; }

        //- Number of mesh points
        int nPoints() const { return nPoints_; }
};

} // End namespace fdem

#endif
