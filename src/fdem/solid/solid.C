/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)
\*---------------------------------------------------------------------------*/

#include "solid.H"

#include "discretisation.H"
#include "boundaryConditions.H"
#include "jointKernel.H"
#include "simplexElement.H"
#include "elementKernel.H"
#include "centralDifference.H"
#include "deterministicSum.H"
#include "error.H"
#include "contact.H"
#include "poreFlow.H"
#include "stateArchive.H"

#include <sstream>

#include <Eigen/Dense>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <set>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * //

fdem::solid::solid(const conformingMesh& mesh, const solidSettings& settings)
:
    dim_(mesh.dim),
    disc_(new discretisation(mesh)),
    gravity_(settings.gravity),
    gravityOf_(settings.gravityOf),
    dtCritical_(0),
    safetyFactor_(settings.safetyFactor),
    time_(0),
    nSteps_(0),
    rigidFragmentVolume_(settings.rigidFragmentVolume)
{
    const discretisation& d = *disc_;

    if (!(safetyFactor_ > 0 && safetyFactor_ <= 1))
    {
        throw error(msg("entry 'safetyFactor' = ", safetyFactor_,
            ": allowed 0 < safetyFactor <= 1"));
    }
    for (double g : gravity_)
    {
        if (!std::isfinite(g))
        {
            throw error(msg("entry 'gravity' component = ", g,
                ": allowed finite values"));
        }
    }
    if (!(rigidFragmentVolume_ >= 0) || !std::isfinite(rigidFragmentVolume_))
    {
        throw error(msg("entry 'rigidFragmentVolume' = ", rigidFragmentVolume_,
            ": allowed >= 0 (0: no rigid fragments)"));
    }
    if (dim_ == 2) gravity_[2] = 0;
    updateGravity(0);

    // Materials per cell group, found by name or tag string
    std::map<int, int> tagMaterial;
    std::vector<std::array<double, 3>> initialVelocity;
    std::vector<std::string> materialPhase;
    elementMaterial_.resize(d.nElements_);
    for (int e = 0; e < d.nElements_; ++e)
    {
        const int tag = d.elementGroup_[e];
        auto it = tagMaterial.find(tag);
        if (it == tagMaterial.end())
        {
            const std::string name = d.groupName(dim_, tag);
            auto m = settings.materials.find(name);
            if (m == settings.materials.end())
            {
                m = settings.materials.find(std::to_string(tag));
            }
            if (m == settings.materials.end())
            {
                std::string have;
                for (const auto& mm : settings.materials)
                {
                    have += (have.empty() ? "" : " ") + mm.first;
                }
                throw error(msg("materials: no entry for cell group '", name,
                    "' (tag ", tag, "); materials given: (", have,
                    "); cell groups: ", d.groupList(dim_)));
            }
            materials_.push_back
            (
                materialConstants::from(m->second, settings.flow.fluid, name)
            );
            // Each material's law built (its coefficients checked), one
            // object kept per model: the laws' constants are the
            // materials', so two materials of one model share it
            std::unique_ptr<elementMaterial> own;
            try
            {
                own = elementMaterial::New(m->second.model, m->second.coeffs);
            }
            catch (const error& err)
            {
                throw error(msg("material '", name, "': ",
                    std::string(err.what()).substr(6)));
            }
            int law = 0;
            while
            (
                law < int(stressLaws_.size())
             && stressLaws_[law]->type() != own->type()
            )
            {
                ++law;
            }
            if (law == int(stressLaws_.size()))
            {
                stressLaws_.push_back(std::move(own));
            }
            materials_.back().law = law;
            materialNames_.push_back(name);
            materialPhase.push_back
            (
                m->second.phase.empty() ? name : m->second.phase
            );
            for (const double v : m->second.initialVelocity)
            {
                if (!std::isfinite(v))
                {
                    throw error(msg("material '", name, "' entry "
                        "'initialVelocity' = ", v, ": allowed finite values"));
                }
            }
            initialVelocity.push_back(m->second.initialVelocity);
            it = tagMaterial.insert({tag, int(materials_.size()) - 1}).first;
        }
        elementMaterial_[e] = it->second;
    }

    // The elements of each stress law
    lawElements_.assign(stressLaws_.size(), {});
    if (stressLaws_.size() > 1)
    {
        for (int e = 0; e < d.nElements_; ++e)
        {
            lawElements_[materials_[elementMaterial_[e]].law].push_back(e);
        }
    }

    // Joints: classes, laws, history, in-situ stress (an in-situ stress
    // the joints cannot carry refused: an intact rock holding it does not
    // exist)
    joints_.reset
    (
        new jointSet(d, settings, materialPhase, materials_, elementMaterial_)
    );
    joints_->checkInSituStress(materials_, materialNames_);

    // Pore pressure
    for (const materialConstants& m : materials_)
    {
        poroActive_ = poroActive_ || m.poro.active();
    }
    if (poroActive_) elementAlphaP_.assign(d.nElements_, 0.0);

    bcs_.reset(new boundaryConditions(d, settings.boundaryConditions));

    const int nv = dim_ + 1;
    mass_.resize(d.nNodes_);
    for (int e = 0; e < d.nElements_; ++e)
    {
        const double m = materials_[elementMaterial_[e]].rho*d.V0_[e]/nv;
        for (int k = 0; k < nv; ++k) mass_[e*nv + k] = m;
    }
    for (int c = 0; c < 3; ++c)
    {
        x_[c] = d.X0_[c];
        v_[c].assign(d.nNodes_, 0.0);
        f_[c].assign(d.nNodes_, 0.0);
        fExt_[c].assign(d.nNodes_, 0.0);
        jointForce_[c].assign(size_t(d.nJoints_)*dim_, 0.0);
    }
    for (int e = 0; e < d.nElements_; ++e)
    {
        const auto& v0 = initialVelocity[elementMaterial_[e]];
        for (int k = 0; k < nv; ++k)
        {
            for (int c = 0; c < dim_; ++c) v_[c][e*nv + k] = v0[c];
        }
    }

    // Joints all intact; contact only if a model is selected
    if (settings.contactModel != "none")
    {
        contact_.reset
        (
            new contact(d, settings.contactModel, settings.contactCoeffs)
        );
    }

    // Pore-water flow: a drained material or a crack flow model
    bool anyDrained = false;
    for (const materialConstants& m : materials_)
    {
        anyDrained = anyDrained || m.poro.drained;
    }
    if (anyDrained || settings.flow.crackFlowModel != "none")
    {
        std::vector<int> fixedPoints;
        std::vector<double> fixedValues;
        std::vector<char> seen(d.nodePoint_.empty() ? 0 : 1 +
            *std::max_element(d.nodePoint_.begin(), d.nodePoint_.end()), 0);
        for (const auto& c : bcs_->bc_)
        {
            if (!c.set.hasPorePressure) continue;
            for (const int n : c.nodes)
            {
                const int i = d.nodePoint_[n];
                if (seen[i]) continue;
                seen[i] = 1;
                fixedPoints.push_back(i);
                fixedValues.push_back(c.set.porePressure);
            }
        }
        flow_.reset
        (
            new poreFlow
            (
                d, settings.flow, elementMaterial_, materials_, fixedPoints,
                fixedValues
            )
        );
        for (auto& c : fWater_) c.assign(d.nNodes_, 0.0);
    }
    else
    {
        for (const auto& c : bcs_->bc_)
        {
            if (c.set.hasPorePressure)
            {
                throw error(msg("boundary condition '", c.name, "': entry "
                    "'porePressure' needs pore-water flow (a material with "
                    "poroModel biotDrained, or crackFlow)"));
            }
        }
    }

    // Quasi-static: static states of load levels; the water's flow and
    // rigid fragments have time scales of their own
    relax_ = dynamicRelaxation(settings.quasiStatic);
    if (relax_.on())
    {
        const quasiStaticSettings& q = settings.quasiStatic;
        if (!(q.tolerance > 0 && q.tolerance < 1))
        {
            throw error(msg("quasiStatic entry 'tolerance' = ", q.tolerance,
                ": allowed 0 < tolerance < 1 (out-of-balance force over the"
                " reactions and loads)"));
        }
        if (q.maxIterations < 1)
        {
            throw error(msg("quasiStatic entry 'maxIterations' = ",
                q.maxIterations, ": allowed >= 1"));
        }
        if (flow_ || rigidFragmentVolume_ > 0)
        {
            throw error(msg("quasiStatic: allowed without pore-water flow "
                "(poroModel biotDrained, crackFlow) and without "
                "rigidFragmentVolume: their time is physical, a quasi-static "
                "run's time only orders the load levels"));
        }
        for (auto& c : relax_.previousForce()) c.assign(d.nNodes_, 0.0);
        relax_.reaction().assign(bcs_->constrained_.size(), 0.0);
    }

    estimateCriticalStep();
}


fdem::solid::~solid() = default;


// * * * * * * * * * * * * * * * * Restart  * * * * * * * * * * * * * * * * //

namespace
{
    //- The state format; a change of the list below changes it
    const char* const stateVersion = "fdemSolidState 4";
}


template<class Archive>
void fdem::solid::transferState(Archive& ar)
{
    ar.section("motion");
    ar(x_);
    ar(v_);
    ar(f_);
    // The fluid's force is set again before every advance; the detached
    // fragments' added mass only when they change
    ar(addedMass_);
    ar(jointForce_);
    ar(fWater_);
    ar(time_);
    ar(nSteps_);
    ar(energy_);
    ar(fractureStep_);
    ar(dtCriticalContact_);
    ar.section("joints");
    joints_->transferState(ar);
    ar(elementAlphaP_);
    // The reactions of the boundary conditions (the same list both ways)
    std::vector<std::array<double, 3>> bcForce;
    for (const auto& c : bcs_->bc_) bcForce.push_back(c.force);
    ar(bcForce);
    if (bcForce.size() != bcs_->bc_.size())
    {
        throw error(msg("restart: ", bcForce.size(), " boundary conditions in"
            " the state, ", bcs_->bc_.size(), " in this run"));
    }
    for (size_t i = 0; i < bcForce.size(); ++i) bcs_->bc_[i].force = bcForce[i];
    if (contact_)
    {
        ar.section("contact");
        contact_->transferState(ar);
    }
    if (flow_)
    {
        ar.section("poreWater");
        flow_->transferState(ar);
    }
    if (relax_.on())
    {
        ar.section("quasiStatic");
        relax_.transferState(ar);
    }
    ar.section("end");
}


void fdem::solid::saveState()
{
    // The restart's list, in memory
    std::ostringstream os;
    stateWriter ar(os);
    transferState(ar);
    saved_ = os.str();
}


void fdem::solid::restoreState()
{
    if (saved_.empty())
    {
        throw error("solid::restoreState: no state saved (saveState first)");
    }
    std::istringstream is(saved_);
    stateReader ar(is, "solid::restoreState");
    transferState(ar);
}


void fdem::solid::writeState(std::ostream& os) const
{
    stateWriter ar(os);
    ar.section(stateVersion);
    ar(dim_);
    ar(disc_->nNodes_);
    ar(disc_->nElements_);
    ar(disc_->nJoints_);
    // The list is one for both directions; writing leaves it unchanged
    const_cast<solid&>(*this).transferState(ar);
    if (!ar.good())
    {
        throw error("solid::writeState: the state could not be written");
    }
}


void fdem::solid::readState(std::istream& is, const std::string& what)
{
    stateReader ar(is, what);
    ar.section(stateVersion);
    int dim = 0, nNodes = 0, nElements = 0, nJoints = 0;
    ar(dim);
    ar(nNodes);
    ar(nElements);
    ar(nJoints);
    ar.expect(dim, dim_, "dimension");
    ar.expect(nElements, disc_->nElements_, "elements");
    ar.expect(nNodes, disc_->nNodes_, "nodes");
    ar.expect(nJoints, disc_->nJoints_, "joints");
    transferState(ar);
    ar.expect(x_[0].size(), size_t(nNodes), "node positions");
}


// * * * * * * * * * * * * * * * Time step  * * * * * * * * * * * * * * * * //

void fdem::solid::estimateCriticalStep()
{
    // Dimensionally consistent form of the report's eq. (11),
    // dt < sqrt(V rho / max(E, kn)):
    //     dt0 = h_min/sqrt(dim) sqrt(rho/(M + k)),
    // h_min the smallest altitude instead of V^(1/dim), M = lambda + 2G
    // the P-wave modulus, k = max(kn, kt): element and joint stiffness are
    // added since they act in parallel on a node, and 1/sqrt(dim) because
    // a node is loaded from dim directions. Reduced for viscous damping by
    // sqrt(1 + z^2) - z, z = mu/(M dt0) the damping ratio of the highest
    // mode. Checked against the exact 2/omega_max (stabilityTest): the
    // estimate is 0.7-0.85 of it.
    const discretisation& d = *disc_;
    double kj = 0;
    if (d.nJoints_ > 0) kj = joints_->maxPenalty();
    // The water trapped in a crack stiffens it by K_f h/w_res (as a joint
    // penalty, h the joint's size): per element, its largest joint
    std::vector<double> kWater;
    if (flow_ && flow_->crackFlow())
    {
        kWater.assign(d.nElements_, 0.0);
        const int nv = dim_ + 1;
        for (int j = 0; j < d.nJoints_; ++j)
        {
            const double k = flow_->crackWaterPenalty(d.jointSize_[j]);
            for (int s = 0; s < 2; ++s)
            {
                const int e = d.jointNodes_[size_t(j)*2*dim_ + s]/nv;
                kWater[e] = std::max(kWater[e], k);
            }
        }
    }
    // Contact stiffens only where elements touch: without active contact
    // elements (an intact body) its penalty does not count
    for (int withContact = 0; withContact < 2; ++withContact)
    {
        const double k =
            kj + (withContact && contact_ ? contact_->maxPenalty() : 0);
        double dt = 1e300;
        for (int e = 0; e < d.nElements_; ++e)
        {
            const materialConstants& m = materials_[elementMaterial_[e]];
            const double M = m.pWaveModulus();
            const double kw = kWater.empty() ? 0 : kWater[e];
            const double dt0 =
                d.minAltitude_[e]*std::sqrt(m.rho/(dim_*(M + k + kw)));
            const double z = m.mu/(M*dt0);
            dt = std::min(dt, dt0*(std::sqrt(1 + z*z) - z));
        }
        (withContact ? dtCriticalContact_ : dtCritical_) = dt;
    }
}


bool fdem::solid::contactActive() const
{
    return contact_ && !contact_->activeElements().empty();
}


double fdem::solid::stableTimeStep() const
{
    return safetyFactor_*
    (
        (contactActive() || (contact_ && contactStepAlways_))
      ? dtCriticalContact_ : dtCritical_
    );
}


double fdem::solid::maxWaveSpeed() const
{
    double c = 0;
    for (const materialConstants& m : materials_)
    {
        c = std::max(c, std::sqrt(m.pWaveModulus()/m.rho));
    }
    return c;
}


double fdem::solid::maxNodeSpeed() const
{
    double v2 = 0;
    for (size_t n = 0; n < v_[0].size(); ++n)
    {
        const double s2 =
            v_[0][n]*v_[0][n] + v_[1][n]*v_[1][n] + v_[2][n]*v_[2][n];
        if (!std::isfinite(s2)) return HUGE_VAL;
        v2 = std::max(v2, s2);
    }
    return std::sqrt(v2);
}


void fdem::solid::step(const double dt)
{
    const double dtS = stableTimeStep();
    if (!(dt > 0) || dt > dtS*(1 + 1e-12))
    {
        throw error(msg("time step dt = ", dt, " s: allowed 0 < dt <= the "
            "stable step ", dtS, " s (safetyFactor ", safetyFactor_,
            " x critical estimate ", dtCritical_, " s)"));
    }
    if (dim_ == 2) stepDim<2>(dt); else stepDim<3>(dt);
}


int fdem::solid::advance(const double deltaT, const double maxStep)
{
    if (!(deltaT >= 0) || !std::isfinite(deltaT))
    {
        throw error(msg("advance deltaT = ", deltaT, " s: allowed >= 0"));
    }
    if (maxStep > stableTimeStep())
    {
        // Say why when the contact lowered the step during the run (a
        // user step checked against the intact body at the start)
        const bool byContact = maxStep <= safetyFactor_*dtCritical_;
        throw error(msg("time step ", maxStep, " s is above the stable step ",
            stableTimeStep(), " s: allowed <= the stable step (or none: "
            "automatic)", byContact ? msg("; the contact lowered it from ",
            safetyFactor_*dtCritical_, " s (the intact body's) when the "
            "first joints broke: with contact the step must be <= ",
            stableTimeStep(), " s") : std::string()));
    }
    if (deltaT == 0) return 0;
    if (relax_.on())
    {
        return dim_ == 2
          ? advanceQuasiStatic<2>(deltaT) : advanceQuasiStatic<3>(deltaT);
    }
    const double t0 = time_;

    // Equal steps over what is left; once contact becomes active (the
    // first cracks) the stable step falls: start over with the rest
    long nTotal = 0;
    double done = 0;
    while (done < deltaT)
    {
        const double rest = deltaT - done;
        const double dtS =
            maxStep > 0 ? std::min(maxStep, stableTimeStep()) : stableTimeStep();
        const double nSteps = std::ceil(rest/dtS*(1 - 1e-12));
        if (!(nSteps + double(nTotal) < double(std::numeric_limits<int>::max())))
        {
            throw error(msg("advance deltaT = ", deltaT, " s needs ", nSteps,
                " more steps of ", dtS, " s: allowed at most ",
                std::numeric_limits<int>::max(), " in one advance (a shorter"
                " time step of the case)"));
        }
        long n = std::max(1L, long(nSteps));
        while (rest/n > dtS) ++n;
        const double dt = rest/n;
        const bool activeBefore = contactActive();
        long i = 0;
        while (i < n)
        {
            if (dim_ == 2) stepDim<2>(dt); else stepDim<3>(dt);
            ++i;
            if (contactActive() != activeBefore) break;
        }
        nTotal += i;
        done = (i == n) ? deltaT : done + i*dt;
    }
    time_ = t0 + deltaT;
    return int(nTotal);
}


// * * * * * * * * * * * * * * * Kernels  * * * * * * * * * * * * * * * * * //

template<int Dim>
std::array<double, 3> fdem::solid::computeForces()
{
    const discretisation& d = *disc_;

    // Elements, by stress law: each writes (not adds) its own nodes, so
    // no clearing pass
    using clock = std::chrono::steady_clock;
    const auto tElements = clock::now();
    std::array<double, 2> es{{0, 0}};
    {
        elementKernelData in = elementData();
        in.f = &f_;
        if (poroActive_) in.elementAlphaP = elementAlphaP_.data();
        for (size_t k = 0; k < stressLaws_.size(); ++k)
        {
            elementList elements;
            if (stressLaws_.size() == 1)
            {
                elements.n = d.nElements_;
            }
            else
            {
                elements.index = lawElements_[k].data();
                elements.n = int(lawElements_[k].size());
            }
            const std::array<double, 2> ek =
                stressLaws_[k]->forces(Dim, in, elements);
            es[0] += ek[0];
            es[1] += ek[1];
        }
    }

    const auto tJoints = clock::now();
    times_.elements += std::chrono::duration<double>(tJoints - tElements).count();

    // Joints: pair forces, then gather per node
    double Wj = 0;
    fractureStep_ = 0;
    releasedStep_ = 0;
    if (flow_) flow_->setElementAlphaP(elementAlphaP_);
    if (d.nJoints_ > 0)
    {
        jointKernelData in;
        in.elementAlphaP = poroActive_ ? elementAlphaP_.data() : nullptr;
        if (flow_ && flow_->crackFlow()) in.wet = flow_->jointWet().data();
        const std::array<double, 4> r =
            joints_->forces<Dim>(d, in, x_, jointForce_);
        Wj = r[0];
        fractureStep_ = r[1];
        releasedStep_ = r[3];
        if (r[2] > 0 && joints_->recordBreaking<Dim>(d, x_, time_))
        {
            fragmentsStale_ = true;
        }
        jointGather<Dim>(d, jointForce_, f_);
    }
    times_.joints +=
        std::chrono::duration<double>(clock::now() - tJoints).count();

    return {{es[0], es[1], Wj}};
}


void fdem::solid::updateGravity(const double t)
{
    if (!gravityOf_) return;
    gravity_ = gravityOf_(t);
    if (dim_ == 2) gravity_[2] = 0;
    for (const double g : gravity_)
    {
        if (!std::isfinite(g))
        {
            throw error(msg("entry 'gravity' component = ", g, " at time ",
                t, " s: allowed finite values"));
        }
    }
}


std::array<std::vector<double>, 3> fdem::solid::appliedLoads(const double t)
{
    std::array<std::vector<double>, 3> f;
    for (auto& c : f) c.assign(disc_->nNodes_, 0.0);
    bcs_->addSurfaceLoads(*disc_, t, x_, f);
    updateGravity(t);
    for (int c = 0; c < dim_; ++c)
    {
        for (int n = 0; n < disc_->nNodes_; ++n)
        {
            f[c][n] += mass_[n]*gravity_[c] + fExt_[c][n];
        }
    }
    return f;
}


template<int Dim>
int fdem::solid::advanceQuasiStatic(const double deltaT)
{
    // The constraints move to the level's positions at once; the loads
    // are the level's (evaluated at the new time)
    boundaryConditions& bcs = *bcs_;

    // The loads (surface, gravity, external) at the level's start, and at
    // its end before it moves: their change
    const double tEnd = time_ + deltaT;
    std::array<std::vector<double>, 3> loadStart = appliedLoads(time_);
    std::array<std::vector<double>, 3> loadChange = appliedLoads(tEnd);
    for (int c = 0; c < Dim; ++c)
    {
        for (int n = 0; n < disc_->nNodes_; ++n)
        {
            loadChange[c][n] -= loadStart[c][n];
        }
    }
    // Before the first level there were no loads (as there were no
    // reactions): its loads grow from nothing over it
    const bool first = !(relax_.levelDeltaT() > 0);
    if (first)
    {
        for (auto& c : loadStart) std::fill(c.begin(), c.end(), 0.0);
    }

    // The constraints' motion over the level: the prescribed velocity's
    // integral, by midpoints of 64 parts (a ramp's or a table's kink
    // inside the level costs (deltaT/64)^2)
    constexpr int nParts = 64;
    std::vector<std::array<double, 3>> moved(bcs.bc_.size(), {{0, 0, 0}});
    for (int m = 0; m < nParts; ++m)
    {
        bcs.setVelocityTime(time_ + (m + 0.5)*deltaT/nParts);
        for (size_t i = 0; i < moved.size(); ++i)
        {
            for (int c = 0; c < 3; ++c)
            {
                moved[i][c] += deltaT/nParts*bcs.velocity(int(i), c);
            }
        }
    }
    const size_t nC = bcs.constrained_.size();
    std::vector<double> jump(nC);
    for (size_t q = 0; q < nC; ++q)
    {
        const int k = bcs.constrained_[q];
        jump[q] = moved[bcs.owner_[k]][k%3];
    }

    // The free nodes start from the last level's increment times this
    // level's step projected on the last one's: the constraints' motion
    // where they move, else the loads' change
    std::array<std::vector<double>, 3> xStart = x_;
    std::array<std::vector<double>, 3>& xLevel = relax_.levelPositions();
    std::vector<double>& lastJump = relax_.levelJump();
    std::array<std::vector<double>, 3>& lastChange = relax_.levelLoadChange();
    if (!first)
    {
        double a = 0, b = 0;
        for (size_t q = 0; q < nC; ++q)
        {
            a += jump[q]*lastJump[q];
            b += lastJump[q]*lastJump[q];
        }
        if (!(b > 0))
        {
            for (int c = 0; c < Dim; ++c)
            {
                for (int n = 0; n < disc_->nNodes_; ++n)
                {
                    a += loadChange[c][n]*lastChange[c][n];
                    b += lastChange[c][n]*lastChange[c][n];
                }
            }
        }
        const double s = b > 0 ? a/b : 0.0;
        for (int c = 0; s != 0 && c < Dim; ++c)
        {
            for (int n = 0; n < disc_->nNodes_; ++n)
            {
                if (bcs.owner_[size_t(n)*3 + c] < 0)
                {
                    x_[c][n] += s*(x_[c][n] - xLevel[c][n]);
                }
            }
        }
    }
    for (size_t q = 0; q < nC; ++q)
    {
        const int k = bcs.constrained_[q];
        const int n = k/3, c = k%3;
        x_[c][n] += jump[q];
        v_[c][n] = 0;
    }
    time_ += deltaT;
    relax_.newLevel();
    const std::vector<double> reactionBefore = relax_.reaction();
    const long maxIterations = relax_.settings().maxIterations;
    long it = 0;
    bool isStatic = false;
    while (!isStatic)
    {
        if (it == maxIterations)
        {
            throw error(msg("quasiStatic: the load level of time ", time_,
                " s is not static after maxIterations = ", maxIterations,
                " relaxation steps: out-of-balance force ",
                relax_.residual(), " N against a reference of ",
                relax_.reference(), " N (tolerance ",
                relax_.settings().tolerance, "); allowed: more "
                "maxIterations, smaller load levels (deltaT), or a dynamic "
                "run where the body has no static state (a crack running, "
                "fragments flying)"));
        }
        // The stable step of now: the contact lowers it once joints break
        stepDim<Dim, true>(stableTimeStep());
        ++it;
        isStatic = relax_.update(relaxSums_);
    }

    // The loads' and the constraints' work along the static path: the
    // trapezoid of the forces before and after (exact where the response
    // is linear)
    const std::array<std::vector<double>, 3> loadEnd = appliedLoads(time_);
    for (int c = 0; c < Dim; ++c)
    {
        for (int n = 0; n < disc_->nNodes_; ++n)
        {
            energy_.externalWork += 0.5*(loadStart[c][n] + loadEnd[c][n])
               *(x_[c][n] - xStart[c][n]);
        }
    }
    const std::vector<double>& reactionAfter = relax_.reaction();
    for (size_t q = 0; q < nC; ++q)
    {
        energy_.externalWork +=
            0.5*(reactionBefore[q] + reactionAfter[q])*jump[q];
    }
    xLevel = std::move(xStart);
    relax_.levelDeltaT() = deltaT;
    lastJump = std::move(jump);
    lastChange = std::move(loadChange);
    return int(std::min<long>(it, std::numeric_limits<int>::max()));
}


template<int Dim, bool Relax>
void fdem::solid::stepDim(const double dt)
{
    constexpr int nv = Dim + 1;
    boundaryConditions& bcs = *bcs_;

    // Forces at t_n on x_n (viscous part with the lagged v_{n-1/2}); the
    // water's pressures at x_n first (undrained since the last solve)
    using clock = std::chrono::steady_clock;
    const auto tStep = clock::now();
    if (fragmentsStale_ && (rigidFragmentVolume_ > 0 || flow_))
    {
        updateFragmentModels();
    }
    if (flow_) flow_->update(x_);
    updateGravity(time_);
    const auto tForces = clock::now();
    const std::array<double, 3> w = computeForces<Dim>();
    const auto tWater = clock::now();
    if (flow_)
    {
        flow_->forces(x_, fWater_);
        // A fragment that has left the rock is in the water (its pores
        // drain to it within microseconds): the rock's pore and crack
        // water, whose flow-mesh points it still shares, no longer
        // pushes it; the fluid's pressure on its faces does
        left_.update(x_);
        left_.zero(fWater_);
    }

    // Contact forces (penalty energy, friction power) onto f_
    const auto tContact = clock::now();
    if (flow_)
    {
        times_.water += std::chrono::duration<double>
        (
            (tForces - tStep) + (tContact - tWater)
        ).count();
    }
    std::array<double, 2> wc{{0, 0}};
    if (contact_)
    {
        if (joints_->changed()) contact_->updateTopology(joints_->broken());
        joints_->clearChanged();
        wc = contact_->addForces(x_, v_, mass_, dt, f_);
        times_.contact +=
            std::chrono::duration<double>(clock::now() - tContact).count();
    }
    bcs.addSurfaceLoads(*disc_, time_, x_, f_);

    // Surface-load power, first half (v_{n-1/2}); second half below
    double Pload = 0;
    for (const auto& c : bcs.bc_)
    {
        for (size_t q = 0; q < c.loadNode.size(); ++q)
        {
            for (int k = 0; k < Dim; ++k)
            {
                Pload += 0.5*c.loadForce[k][q]*v_[k][c.loadNode[q]];
            }
        }
    }

    // Constraint reactions: R = m (v+ - v-)/dt - f, the force the
    // constraint exerts; its power with v_n = (v- + v+)/2
    const double tHalf = time_ + 0.5*dt;
    for (auto& c : bcs.bc_)
    {
        if (c.set.type == bcType::fixed || c.set.type == bcType::velocity)
        {
            c.force = {{0, 0, 0}};
        }
    }
    double Preact = 0;
    double reactions2 = 0;
    if (!Relax) bcs.setVelocityTime(tHalf);
    std::vector<double>& relaxReaction = relax_.reaction();
    for (size_t q = 0; q < bcs.constrained_.size(); ++q)
    {
        const int k = bcs.constrained_[q];
        const int n = k/3, c = k%3;
        const int i = bcs.owner_[k];
        // Relaxing, the constraints hold the level's positions
        const double vp = Relax ? 0.0 : bcs.velocity(i, c);
        const double vm = v_[c][n];
        const double fT = f_[c][n] + mass_[n]*gravity_[c] + fExt_[c][n]
          + (flow_ ? fWater_[c][n] : 0.0);
        const double R = mass_[n]*(vp - vm)/dt - fT;
        bcs.bc_[i].force[c] += R;
        Preact += R*0.5*(vp + vm);
        if (Relax)
        {
            reactions2 += R*R;
            relaxReaction[q] = R;
        }
    }

    // The rigid fragments' velocities before the update (energy books)
    const std::vector<int>& rigidNodes = rigid_.nodes();
    for (int c = 0; c < Dim; ++c)
    {
        rigidVm_[c].resize(rigidNodes.size());
        for (size_t i = 0; i < rigidNodes.size(); ++i)
        {
            rigidVm_[c][i] = v_[c][rigidNodes[i]];
        }
    }

    // Leapfrog update of all nodes (parallel, per node); the rigid
    // fragments' nodes are moved by rigid_ below
    // Relaxing, also the sums of fdem::dynamicRelaxation: |f|^2, dx.(-df),
    // dx.M dx of the free components and |applied|^2
    const signed char* owner = bcs.owner_.data();
    const bool water = bool(flow_);
    constexpr int nSums = Relax ? 9 : 5;
    const double vLimit = speedLimit_;
    const double relaxDamping = Relax ? relax_.damping() : 0.0;
    std::array<std::vector<double>, 3>& fPrev = relax_.previousForce();
    const auto ns = chunkedLoop<nSums>
    (
        disc_->nNodes_,
        [&](const int n, std::array<double, nSums>& acc)
        {
            const double mBody = mass_[n];
            const double m = mBody + (addedMass_.empty() ? 0 : addedMass_[n]);
            const double alpha =
                materials_[elementMaterial_[n/nv]].alpha + relaxDamping;
            for (int c = 0; c < Dim; ++c)
            {
                const double fe = mBody*gravity_[c] + fExt_[c][n];
                const double fw = water ? fWater_[c][n] : 0.0;
                const double vm = v_[c][n];
                double vp;
                const int i = owner[size_t(n)*3 + c];
                if (i < 0)
                {
                    const double fT = f_[c][n] + fe + fw;
                    if constexpr (Relax)
                    {
                        const double dx = dt*vm;
                        acc[4] += fT*fT;
                        acc[5] -= dx*(fT - fPrev[c][n]);
                        acc[6] += m*dx*dx;
                        acc[7] += fe*fe;
                        fPrev[c][n] = fT;
                    }
                    vp = centralDifference::velocity(vm, fT, m, alpha, dt);
                    const double vn = 0.5*(vm + vp);
                    acc[2] += alpha*m*vn*vn;
                    acc[0] += 0.5*m*vn*vn;
                    acc[1] += fe*vn;
                    acc[3] += fw*vn;
                }
                else
                {
                    vp = Relax ? 0.0 : bcs.velocity(i, c);
                    const double vn = 0.5*(vm + vp);
                    acc[0] += 0.5*m*vn*vn;
                    acc[1] += fe*vn;
                    acc[3] += fw*vn;
                }
                // Diverging (or not a number): counted, stopped below,
                // before the next forces overflow
                if (!(std::abs(vp) <= vLimit)) acc[nSums - 1] += 1;
                v_[c][n] = vp;
                if (!rigid_.rigid(n)) x_[c][n] += dt*vp;
            }
        }
    );

    // Rigid fragments: their momentum's rigid motion; the books of the
    // loop above taken again with it, the removed vibration dissipated
    std::array<double, 4> rigidBooks{{0, 0, 0, 0}};
    if (!rigidNodes.empty())
    {
        for (int c = 0; c < Dim; ++c)
        {
            rigidVp_[c].resize(rigidNodes.size());
            for (size_t i = 0; i < rigidNodes.size(); ++i)
            {
                rigidVp_[c][i] = v_[c][rigidNodes[i]];
            }
        }
        // The projection cancels the non-rigid part of the forces on the
        // fragments (their elements' frozen strain, contacts): a
        // constraint, without work (booked as dissipation, a pre-stressed
        // fragment's frozen strain created 0.1 J/us in waterJet2D). Their
        // vibration was dissipated when they became rigid
        rigid_.project<Dim>(x_, v_, mass_, addedMass_, dt);
        for (size_t i = 0; i < rigidNodes.size(); ++i)
        {
            const int n = rigidNodes[i];
            const double m = mass_[n] + (addedMass_.empty() ? 0 : addedMass_[n]);
            const double alpha = materials_[elementMaterial_[n/nv]].alpha;
            for (int c = 0; c < Dim; ++c)
            {
                const double fe = mass_[n]*gravity_[c] + fExt_[c][n];
                const double fw = water ? fWater_[c][n] : 0.0;
                const double vnU = 0.5*(rigidVm_[c][i] + rigidVp_[c][i]);
                const double vnP = 0.5*(rigidVm_[c][i] + v_[c][n]);
                rigidBooks[0] += 0.5*m*(vnP*vnP - vnU*vnU);
                rigidBooks[1] += fe*(vnP - vnU);
                rigidBooks[2] += alpha*m*(vnP*vnP - vnU*vnU);
                rigidBooks[3] += fw*(vnP - vnU);
            }
        }
    }

    double loads2 = 0;
    for (const auto& c : bcs.bc_)
    {
        for (size_t q = 0; q < c.loadNode.size(); ++q)
        {
            for (int k = 0; k < Dim; ++k)
            {
                Pload += 0.5*c.loadForce[k][q]*v_[k][c.loadNode[q]];
                if (Relax) loads2 += c.loadForce[k][q]*c.loadForce[k][q];
            }
        }
    }
    if constexpr (Relax)
    {
        relaxSums_.residual2 = ns[4];
        relaxSums_.work = ns[5];
        relaxSums_.inertia = ns[6];
        relaxSums_.reference2 = reactions2 + ns[7] + loads2;
    }

    energy_.kinetic = ns[0] + rigidBooks[0];
    energy_.elasticElements = w[0];
    energy_.elasticJoints = w[2];
    energy_.contact = wc[0];
    energy_.dissipated += fractureStep_ + releasedStep_;
    energy_.fracture += fractureStep_;
    if constexpr (Relax)
    {
        // The relaxation's damping (and the viscous one: no strain rate on
        // a static path) takes out what the level's jump put in beyond
        // the static state: the algorithm's, in no book; the loads' and
        // the constraints' work is booked along the static path
        // (advanceQuasiStatic)
        energy_.dissipated += dt*wc[1];
    }
    else
    {
        energy_.dissipated += dt*(w[1] + ns[2] + rigidBooks[2] + wc[1]);
        energy_.externalWork += dt*(ns[1] + rigidBooks[1] + Pload + Preact);
    }
    energy_.waterWork += dt*(ns[3] + rigidBooks[3]);

    // Relaxing, the time is the load level's
    if (!Relax) time_ += dt;
    ++nSteps_;
    if (ns[nSums - 1] > 0)
    {
        throw divergence(msg("in the solid's step ", nSteps_, " at ", time_,
            " s, ", ns[nSums - 1], " node velocity components above ",
            speedLimit_, " m/s or not a number"));
    }

    // Implicit flow every 'interval' steps, on the new positions
    if (flow_)
    {
        const auto tFlow = clock::now();
        flow_->step(x_, dt, [this]() { return joints_->damages(); });
        times_.water +=
            std::chrono::duration<double>(clock::now() - tFlow).count();
    }
    times_.total += std::chrono::duration<double>(clock::now() - tStep).count();
}


// * * * * * * * * * * * * * * * * Access  * * * * * * * * * * * * * * * * //

double fdem::solid::contactSearchWall() const
{
    return contact_ ? contact_->searchWall() : 0;
}


int fdem::solid::nElements() const { return disc_->nElements_; }
int fdem::solid::nNodes() const { return disc_->nNodes_; }
int fdem::solid::nodePoint(const int node) const
{
    return disc_->nodePoint_[node];
}
int fdem::solid::nJoints() const { return disc_->nJoints_; }
int fdem::solid::nBoundaryFacets() const
{
    return int(disc_->facetNodes_.size());
}
const std::vector<double>& fdem::solid::X0() const { return disc_->X0_[0]; }
const std::vector<double>& fdem::solid::Y0() const { return disc_->X0_[1]; }
const std::vector<double>& fdem::solid::Z0() const { return disc_->X0_[2]; }
const std::vector<double>& fdem::solid::mass() const { return mass_; }


void fdem::solid::setAddedMass(const std::vector<double>& m)
{
    if (!m.empty() && int(m.size()) != disc_->nNodes_)
    {
        throw error(msg("added mass has ", m.size(), " values: allowed ",
            disc_->nNodes_, " (one per node) or none"));
    }
    for (const double v : m)
    {
        if (!(v >= 0))
        {
            throw error(msg("added mass ", v, " kg: allowed >= 0"));
        }
    }
    // The water a fragment drags along moves with it already (the fluid
    // resolves it): counted as the fragment's added mass, its kinetic
    // energy enters the solid's books, as work of the fluid (without it
    // the balance took +0.18 J when the first fragment of waterJet2D came
    // loose). The velocities are kept: a sudden change of the fragment's
    // speed (its momentum kept instead) is an impulse on the incompressible
    // fluid, measured to blow the coupled run up within 0.6 us
    double dKinetic = 0;
    for (int n = 0; n < disc_->nNodes_; ++n)
    {
        const double before = addedMass_.empty() ? 0 : addedMass_[n];
        const double after = m.empty() ? 0 : m[n];
        if (before == after) continue;
        for (int c = 0; c < dim_; ++c)
        {
            dKinetic += 0.5*(after - before)*v_[c][n]*v_[c][n];
        }
    }
    energy_.externalWork += dKinetic;
    energy_.kinetic += dKinetic;
    addedMass_ = m;
}

const std::vector<int>& fdem::solid::elementGroup() const
{
    return disc_->elementGroup_;
}

std::string fdem::solid::elementGroupName(int tag) const
{
    return disc_->groupName(dim_, tag);
}

const std::vector<double>& fdem::solid::elementVolume() const
{
    return disc_->V0_;
}

const std::vector<std::array<int, 3>>&
fdem::solid::boundaryFacetNodes() const
{
    return disc_->facetNodes_;
}

const std::vector<int>& fdem::solid::boundaryFacetGroup() const
{
    return disc_->facetGroup_;
}

std::string fdem::solid::facetGroupName(int tag) const
{
    return disc_->groupName(dim_ - 1, tag);
}

std::array<double, 3> fdem::solid::boundaryFacetAreaVector(int i) const
{
    return disc_->facetAreaVector(i, x_);
}

std::array<int, 6> fdem::solid::jointNodes(int j) const
{
    std::array<int, 6> p{{-1, -1, -1, -1, -1, -1}};
    for (int q = 0; q < 2*dim_; ++q)
    {
        p[q] = disc_->jointNodes_[size_t(j)*2*dim_ + q];
    }
    return p;
}

void fdem::solid::elementPorePressure(std::vector<double>& p) const
{
    const int nE = disc_->nElements_;
    const elementKernelData in = elementData();
    p.resize(nE);
    for (int e = 0; e < nE; ++e)
    {
        if (flow_ && flow_->drained(e))
        {
            p[e] = flow_->elementPressure()[e];
            continue;
        }
        const materialConstants& m = materials_[elementMaterial_[e]];
        if (dim_ == 2)
        {
            double xe[3][2];
            simplexElement<2>::mat DmInv;
            gatherElement<2>(in, e, xe, nullptr, DmInv);
            p[e] = simplexElement<2>::porePressure(xe, DmInv, m);
        }
        else
        {
            double xe[4][3];
            simplexElement<3>::mat DmInv;
            gatherElement<3>(in, e, xe, nullptr, DmInv);
            p[e] = simplexElement<3>::porePressure(xe, DmInv, m);
        }
    }
}


void fdem::solid::clearWetted()
{
    if (flow_) flow_->clearWetted();
}


void fdem::solid::addWetted(const int* nodes, const int n, const double p)
{
    if (flow_) flow_->addWetted(nodes, n, p);
}


bool fdem::solid::crackFlowLoads(const int j) const
{
    return flow_ && flow_->crackFlow() && flow_->jointWet()[j] == 1;
}


void fdem::solid::setJointBroken(const int j, const bool broken)
{
    if (joints_->setBroken(j, broken)) fragmentsStale_ = true;
}


void fdem::solid::updateFragmentModels()
{
    const fragmentInfo f = fragments();
    fragmentsStale_ = false;
    if (flow_) left_.build(f, disc_->V0_, disc_->X0_, dim_);
    if (!(rigidFragmentVolume_ > 0)) return;
    std::vector<char> constrained(disc_->nNodes_, 0);
    for (const int k : bcs_->constrained_) constrained[k/3] = 1;
    rigid_.build(f, rigidFragmentVolume_, dim_ + 1, constrained);

    // Their velocities made rigid now (momentum kept), the vibration's
    // kinetic energy dissipated
    const double removed =
        dim_ == 2
      ? rigid_.project<2>(x_, v_, mass_, addedMass_, 0)
      : rigid_.project<3>(x_, v_, mass_, addedMass_, 0);
    energy_.dissipated += removed;
    energy_.kinetic -= removed;
}


fdem::fragmentInfo fdem::solid::fragments() const
{
    std::vector<char> anchored(disc_->nElements_, 0);
    for (const auto& c : bcs_->bc_)
    {
        if (c.set.type != bcType::fixed) continue;
        for (const int n : c.nodes) anchored[n/(dim_ + 1)] = 1;
    }
    return fragmentFinder(*disc_).find
    (
        joints_->broken(), disc_->V0_, anchored
    );
}


fdem::solid::fragmentMotion fdem::solid::motion(const fragmentInfo& f) const
{
    const int nv = dim_ + 1;
    const int nF = f.nFragments;
    fragmentMotion m;
    m.centroid.assign(nF, {{0, 0, 0}});
    m.displacement.assign(nF, 0.0);
    m.size.assign(nF, 0.0);
    std::vector<std::array<double, 3>> c0(nF, {{0, 0, 0}});
    std::vector<double> V(nF, 0.0);
    const double fact = dim_ == 2 ? 2 : 6;
    for (int e = 0; e < disc_->nElements_; ++e)
    {
        const int i = f.elementFragment[e];
        const double v = disc_->V0_[e];
        V[i] += v;
        for (int k = 0; k < nv; ++k)
        {
            for (int c = 0; c < 3; ++c)
            {
                m.centroid[i][c] += v*x_[c][e*nv + k]/nv;
                c0[i][c] += v*disc_->X0_[c][e*nv + k]/nv;
            }
        }
        m.size[i] = std::max(m.size[i], std::pow(fact*v, 1.0/dim_));
    }
    for (int i = 0; i < nF; ++i)
    {
        double d2 = 0;
        for (int c = 0; c < 3; ++c)
        {
            m.centroid[i][c] /= V[i];
            const double d = m.centroid[i][c] - c0[i][c]/V[i];
            d2 += d*d;
        }
        m.displacement[i] = std::sqrt(d2);
    }
    return m;
}


void fdem::solid::setExternalForces
(
    const std::array<std::vector<double>, 3>& f
)
{
    for (int c = 0; c < dim_; ++c)
    {
        if (int(f[c].size()) != disc_->nNodes_)
        {
            throw error(msg("setExternalForces: ", f[c].size(), " values: "
                "allowed ", disc_->nNodes_, " (one per node)"));
        }
        fExt_[c] = f[c];
    }
}


void fdem::solid::clearExternalForces()
{
    for (auto& f : fExt_) std::fill(f.begin(), f.end(), 0.0);
}


std::vector<fdem::groupLoad> fdem::solid::loads() const
{
    std::vector<groupLoad> out;
    for (const auto& c : bcs_->bc_)
    {
        groupLoad l;
        l.name = c.name;
        l.type = c.set.type;
        for (const int n : c.nodes)
        {
            for (int k = 0; k < 3; ++k)
            {
                l.meanDisplacement[k] += x_[k][n] - disc_->X0_[k][n];
            }
        }
        if (!c.nodes.empty())
        {
            for (auto& u : l.meanDisplacement) u /= double(c.nodes.size());
        }
        if (c.set.type != bcType::monitor) l.force = c.force;
        out.push_back(l);
    }
    return out;
}


template<int Dim>
void fdem::solid::elementStressDim(stressField& s) const
{
    const discretisation& d = *disc_;
    const int nE = d.nElements_;
    for (auto& c : s.sigma) c.resize(nE);
    s.sigma1.resize(nE);
    s.sigma3.resize(nE);

    const elementKernelData in = elementData();

    #pragma omp parallel for schedule(static) if(nE >= minParallelChunks*loopChunk)
    for (int e = 0; e < nE; ++e)
    {
        double sig[6];
        stressLaws_[materials_[elementMaterial_[e]].law]->cauchy
        (
            Dim, in, e,
            flow_ && flow_->drained(e) ? flow_->elementAlphaDp(e) : 0.0,
            sig
        );
        for (int c = 0; c < 6; ++c) s.sigma[c][e] = sig[c];

        Eigen::Matrix3d S;
        S << sig[0], sig[3], sig[5],
             sig[3], sig[1], sig[4],
             sig[5], sig[4], sig[2];
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
        es.computeDirect(S, Eigen::EigenvaluesOnly);
        s.sigma1[e] = es.eigenvalues()(2);
        s.sigma3[e] = es.eigenvalues()(0);
    }
}


fdem::elementKernelData fdem::solid::elementData() const
{
    elementKernelData in;
    in.d = disc_.get();
    in.materials = materials_.data();
    in.elementMaterial = elementMaterial_.data();
    in.x = &x_;
    in.v = &v_;
    return in;
}


void fdem::solid::elementStress(stressField& s) const
{
    if (dim_ == 2) elementStressDim<2>(s); else elementStressDim<3>(s);
}


// ************************************************************************* //
