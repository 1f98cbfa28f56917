/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)

Class
    fdem::rigidFragments

Description
    Small detached fragments moved as rigid bodies. After the explicit
    velocity update the nodes of each such fragment get the rigid motion
    with the same linear and angular momentum (a projection in the mass
    norm, with the added mass of the water the fragment drags along:
    (m + C_a rho_f V) a = F), and their positions are rotated exactly, so
    the fragment keeps its shape and its elements cannot be crushed or
    turned inside out by the fluid's pressure. The part of the motion the
    projection removes (the fragment's own vibration) is its kinetic
    energy in the mass norm, booked as dissipated by fdem::solid when the
    fragment becomes rigid (its velocities projected then, dt = 0);
    afterwards the projection of each step cancels the
    non-rigid part of the forces on it (a frozen pre-strain, contacts),
    which the constraint does without work.

    Why: a loosened piece of a few elements under the jet's water is
    resolved by few fluid cells; its elements' vibration at the fluid's
    pressure peaks is what the coupled run showed crushing elements (J <=
    0) within microseconds of the first fragment (waterJet2D README, "The
    fragmentation phase, taken apart"). A rigid fragment has no internal
    modes to excite and a divergence-free velocity field to map.

    The elements' forces are still computed (they sum to no force and no
    moment, so they do not change the rigid motion).

Usage
    \code
    fdem::rigidFragments r;
    r.build(fragments, maxVolume, nodesPerElement, constrainedNode);
    // after the velocity update (v+ from the forces), positions at x_n:
    const double removed = r.project<Dim>(x, v, m, dt);
    \endcode

SourceFiles
    rigidFragments.C

\*---------------------------------------------------------------------------*/

#ifndef fdem_rigidFragments_H
#define fdem_rigidFragments_H

#include <array>
#include <cstddef>
#include <vector>

namespace fdem
{

struct fragmentInfo;

class rigidFragments
{
    //- Nodes of body b: nodes_[start_[b] .. start_[b+1])
    std::vector<int> start_;
    std::vector<int> nodes_;

    //- Body of each node (-1: deformable); empty when there is none
    std::vector<int> nodeBody_;

public:

    //- Bodies: the detached fragments (of fragmentInfo's detached
    //  definition) of reference volume <= maxVolume with no constrained
    //  node (constrained: per node, != 0 where a velocity is prescribed).
    //  Element e's nodes are e*nodesPerElement + k. maxVolume <= 0: none
    void build
    (
        const fragmentInfo& f,
        double maxVolume,
        int nodesPerElement,
        const std::vector<char>& constrained
    );

    //- Number of rigid bodies
    int nBodies() const { return start_.empty() ? 0 : int(start_.size()) - 1; }

    //- Whether node n moves rigidly
    bool rigid(const int n) const
    {
        return !nodeBody_.empty() && nodeBody_[std::size_t(n)] >= 0;
    }

    //- The nodes that move rigidly, body by body
    const std::vector<int>& nodes() const { return nodes_; }

    //- Replace the velocities v (v_{n+1/2} of the unconstrained update)
    //  of every body's nodes by its rigid motion, and move them from x_n
    //  (x, not yet advanced) by dt exactly: x_{n+1} = c + dt V + R(dt w)
    //  (x_n - c); dt = 0: the velocities only. The mass of node n:
    //  mass[n] + addedMass[n] (addedMass empty: none). Returns the kinetic
    //  energy removed, 1/2 sum m |v - v_rigid|^2 >= 0
    template<int Dim>
    double project
    (
        std::array<std::vector<double>, 3>& x,
        std::array<std::vector<double>, 3>& v,
        const std::vector<double>& mass,
        const std::vector<double>& addedMass,
        double dt
    ) const;
};

} // End namespace fdem

#endif
