/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)

Class
    fdem::leftFragments

Description
    The detached fragments that have left the rock: their centroid moved
    more than their size (the edge of their largest element) from where it
    was, the eroded fragments of fdemSolid's fragments.dat. Found each step
    from a list of the detached fragments' elements, made again only when
    joints break, so a step costs a pass over the detached elements alone.

    Why: the pore and crack water's flow mesh is the rock's conforming
    mesh, whose points a fragment shares with the rock it came from after
    it has left; without this a fragment 0.9 mm above the surface kept the
    pressure of the rock's closing cracks at those points (0.05 to 1.4 GPa
    in 0.05 us) and was thrown at 400 m/s (waterJet2D at 272.9 us). A piece
    that has left is in the water: its pores drain to the water around it
    within microseconds (k K_f/mu ~ 1 m^2/s for Gildehaus, over a
    millimetre), and the fluid's pressure on its faces is its load.

Usage
    \code
    fdem::leftFragments l;
    l.build(fragments, V0, X0, nodesPerElement, dim);   // when joints break
    l.update(x);          // each step
    l.zero(fWater);       // no water force on the fragments that left
    \endcode

SourceFiles
    leftFragments.C

\*---------------------------------------------------------------------------*/

#ifndef fdem_leftFragments_H
#define fdem_leftFragments_H

#include <array>
#include <vector>

namespace fdem
{

struct fragmentInfo;

class leftFragments
{
    int nv_ = 0;
    int dim_ = 0;

    //- Elements of detached fragment b: elements_[start_[b] .. start_[b+1])
    std::vector<int> start_;
    std::vector<int> elements_;

    //- Reference volume of each listed element
    std::vector<double> weight_;

    //- Its volume, reference centroid and size
    std::vector<double> volume_, size_;
    std::vector<std::array<double, 3>> centroid0_;

    //- Whether each has left, and how many have
    std::vector<char> hasLeft_;
    int nLeft_ = 0;

public:

    //- The detached fragments (fragmentInfo's definition); V0, X0: the
    //  elements' reference volumes and the nodes' reference coordinates
    void build
    (
        const fragmentInfo& f,
        const std::vector<double>& V0,
        const std::array<std::vector<double>, 3>& X0,
        int dim
    );

    //- Which have left, at the positions x
    void update(const std::array<std::vector<double>, 3>& x);

    //- Number of fragments that have left
    int nLeft() const { return nLeft_; }

    //- Set the nodal forces f of the fragments that have left to zero
    //  (a pass over their nodes alone)
    void zero(std::array<std::vector<double>, 3>& f) const;
};

} // End namespace fdem

#endif
