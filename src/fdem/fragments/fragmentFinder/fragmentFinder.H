/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)

Class
    fdem::fragmentFinder

Description
    Fragments: the connected components of the elements over the intact
    joints (union-find, serial, O(n alpha(n)); it runs only when asked,
    e.g. at output or when joints break). Fragments are numbered in the
    order of their lowest element, so the numbering is deterministic.

    Volumes are reference volumes (areas in 2D, per metre thickness), i.e.
    proportional to mass. The detached volume is what left the main body:
      - if some elements are anchored (touch a fixed boundary), the total
        minus the volume of all fragments holding an anchored element;
      - otherwise the total minus the largest fragment (the lowest-
        numbered one on a tie).

Usage
    \code
    fdem::fragmentFinder ff(disc);             // or (nElements, jointElements)
    fdem::fragmentInfo fi = ff.find(jointBroken, disc.V0_, anchored);
    fi.nFragments; fi.volume[i]; fi.detachedVolume;
    \endcode

SourceFiles
    fragmentFinder.C

\*---------------------------------------------------------------------------*/

#ifndef fdem_fragmentFinder_H
#define fdem_fragmentFinder_H

#include <array>
#include <vector>

namespace fdem
{

class discretisation;

//- Fragments of a solid (for fragments.dat: time, nFragments,
//  detachedVolume)
struct fragmentInfo
{
    //- Number of fragments
    int nFragments = 0;

    //- Fragment of each element
    std::vector<int> elementFragment;

    //- Reference volume [m^3] (area [m^2] in 2D) of each fragment
    std::vector<double> volume;

    //- Whether each fragment holds an anchored element
    std::vector<char> anchored;

    //- Whether each fragment is detached: not anchored when any is,
    //  otherwise not the largest (the one rule of detachedVolume, for
    //  every user of the fragments)
    std::vector<char> detached;

    //- The largest fragment
    int largest = -1;

    //- Total volume, and the detached volume (see fragmentFinder)
    double totalVolume = 0;
    double detachedVolume = 0;
};


class fragmentFinder
{
    int nElements_;

    //- The two elements of each joint
    std::vector<std::array<int, 2>> jointElements_;

public:

    //- From the element pair of every joint
    fragmentFinder
    (
        int nElements,
        const std::vector<std::array<int, 2>>& jointElements
    );

    //- From a discretisation (joint j ties the elements of its nodes)
    explicit fragmentFinder(const discretisation& d);

    //- Fragments over the joints not broken (jointBroken empty: all
    //  intact); anchored per element (empty: none)
    fragmentInfo find
    (
        const std::vector<char>& jointBroken,
        const std::vector<double>& elementVolume,
        const std::vector<char>& anchored = std::vector<char>()
    ) const;
};

} // End namespace fdem

#endif
