/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)

Class
    fdem::contact

Description
    Contact between the elements of an FDEM discretisation: which elements
    take part, the broad phase (contactSearch), the pair interactions (a
    run-time selected contactModel) and the race-free assembly.

    Who takes part (the topology, set by updateTopology() from the joint
    states, or directly by setTopology()):
      - a face of an element is free when it has no joint, or its joint is
        broken; only free faces are contactor surfaces;
      - an element is active when it has a free face; only active elements
        are searched, so an intact body pays only for its outer surface,
        and with no active element addForces() returns at once;
      - a pair is excluded when the two elements are connected through
        intact joints around a mesh point they share (their vertex star):
        this covers elements joined by an intact joint and elements of one
        intact body touching at a vertex or an edge, which overlap only by
        the joints' elastic play. Once the joints around the point break,
        the pair may touch. The two elements of a broken joint are never
        excluded: contact takes over from a joint that breaks closed (in
        shear under compression) as its faces close; excluded until the
        crack had grown round their points, they would pass through each
        other and then meet deep in overlap (the energy blow-up of
        crushed samples).
      - a pair that enters already overlapping is not a spring
        released: the two elements of a joint that breaks closed, and
        two elements of one body around a point whose joints have just
        broken, overlap by the joints' elastic play, a penalty's model
        error whose energy the joints held (released when they broke,
        fdem::jointKernel). Such a pair enters with its penalty energy
        W_0 as its reference W_r (then the least W since it entered) and
        the potential g(W) = (W - W_r)^2/(W + W_r): zero at W_r with zero
        slope, so the force -g'(W) grad W grows from nothing as the pair
        closes further (a full force at once pumps energy every step the
        pair chatters about W_r), and approaches the full one, W - 3 W_r
        + ..., beyond. Released at once, these overlaps made two
        fragments shattering at 100 m/s gain 14 % of their impact energy
        (tests/cases/extremes), and more the stiffer the contact.

    Assembly without atomics: every candidate pair writes its node forces
    into its own slot of a pair buffer (parallel over pairs), then every
    active element adds the slots of its pairs to its own nodes in a fixed
    order (parallel over elements; an element owns its nodes). Energies are
    summed in fixed chunks (chunkedLoop). Results are bitwise identical
    for any number of threads.

Usage
    \code
    fdem::contact c(disc, "penalty", coeffs);
    c.updateTopology(jointBroken);     // whenever joints break
    const auto w = c.addForces(x, v, mass, dt, f);   // {energy, friction power}
    \endcode

SourceFiles
    contact.C

\*---------------------------------------------------------------------------*/

#ifndef fdem_contact_H
#define fdem_contact_H

#include "contactModel.H"
#include "contactSearch.H"
#include "discretisation.H"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace fdem
{

class contact
{
    //- The discretisation (element-owned nodes, joints)
    const discretisation& disc_;

    //- 2 or 3
    int dim_;

    //- Pair interaction
    std::unique_ptr<contactModel> model_;

    //- Broad phase
    contactSearch search_;

    //- Active element flag and the active elements, ascending
    std::vector<char> active_;
    std::vector<int> activeList_;

    //- Free flag of face f of element e: freeFace_[e*(dim+1) + f]
    std::vector<char> freeFace_;

    //- Excluded partners of each element (CSR, sorted)
    std::vector<int> excludedStart_;
    std::vector<int> excluded_;

    //- Contact pairs: the candidates less the excluded ones (a < b)
    std::vector<std::array<int, 2>> pairs_;

    //- Element -> pair-slot CSR over the pairs (slot = 2*pair + side)
    std::vector<int> elementSlotStart_;
    std::vector<int> elementSlot_;

    //- Pair force buffer: component c of node k of side s of pair p at
    //  buf_[c][(2*p + s)*(dim+1) + k]
    std::array<std::vector<double>, 3> buf_;

    //- Per-pair model history (24 doubles a pair), carried over
    //  re-detections for the pairs that stay
    std::vector<double> history_;

    //- Per-pair reference energy W_r of a pair that entered overlapping
    //  (0: none; NaN: a new pair, set at its first evaluation), carried
    //  over re-detections for the pairs that stay
    std::vector<double> entryEnergy_;

    //- Pairs touching at the last evaluation
    int nTouching_;

    //- Wall time in the search (and the pair lists it rebuilds) [s]
    double searchWall_ = 0;

    //- Detection count at which pairs_ was built
    long pairsDetection_;

    //- Rebuild pairs_ and the element-slot lists after a detection
    void buildPairs();

public:

    //- Construct for a discretisation with a model type and its
    //  coefficients; throws fdem::error on an unknown type. All joints
    //  intact until updateTopology() says otherwise.
    contact
    (
        const discretisation& d,
        const std::string& type,
        const modelCoeffs& coeffs
    );

    ~contact();

    contact(const contact&) = delete;
    contact& operator=(const contact&) = delete;


    // Topology

        //- From the joint states (jointBroken[j] != 0: broken): free
        //  faces, active elements, exclusions (vertex stars)
        void updateTopology(const std::vector<char>& jointBroken);

        //- Set directly: active flag per element, free flag per element
        //  face (e*(dim+1) + f, face opposite vertex f), and the excluded
        //  partners of each element as CSR (excludedStart has nElements+1
        //  entries; lists need not be sorted)
        void setTopology
        (
            const std::vector<char>& active,
            const std::vector<char>& freeFace,
            const std::vector<int>& excludedStart,
            const std::vector<int>& excluded
        );

        //- Whether the pair (a, b) is excluded
        bool excluded(int a, int b) const;


    // Forces

        //- Add the contact forces on the positions x (velocities v at the
        //  last mid-step, for friction) to f; re-detects when needed.
        //  Returns {penalty energy [J], friction power [W]}
        std::array<double, 2> addForces
        (
            const std::array<std::vector<double>, 3>& x,
            const std::array<std::vector<double>, 3>& v,
            const std::vector<double>& mass,
            double dt,
            std::array<std::vector<double>, 3>& f
        );


    // State (restart, and the strongly coupled sub-iterations that go
    // back to a step's start: fdem::solid::saveState)

        //- The state for restart: one list for writing and reading
        //  (fdem::stateWriter, fdem::stateReader)
        template<class Archive>
        void transferState(Archive& ar)
        {
            search_.transferState(ar);
            ar(active_);
            ar(activeList_);
            ar(freeFace_);
            ar(excludedStart_);
            ar(excluded_);
            ar(pairs_);
            ar(elementSlotStart_);
            ar(elementSlot_);
            ar(history_);
            ar(entryEnergy_);
            ar(nTouching_);
            ar(pairsDetection_);
            for (auto& b : buf_) b.resize(size_t(pairs_.size())*2*(dim_ + 1));
        }


    // Access

        const contactModel& model() const { return *model_; }
        const contactSearch& search() const { return search_; }
        const std::vector<char>& active() const { return active_; }
        const std::vector<int>& activeElements() const { return activeList_; }
        const std::vector<char>& freeFaces() const { return freeFace_; }

        //- Contact pairs (candidates not excluded) of the last detection
        const std::vector<std::array<int, 2>>& pairs() const { return pairs_; }

        //- Pairs that touched at the last addForces()
        int nTouching() const { return nTouching_; }

        //- Wall time in the search since the start of this run [s]
        double searchWall() const { return searchWall_; }

        //- Equivalent penalty for the stable time step [Pa]
        double maxPenalty() const { return model_->maxPenalty(dim_); }
};

} // End namespace fdem

#endif
