/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)

Class
    fdem::contactSearch

Description
    Broad phase of the contact, linear in the number of elements: binning
    in the spirit of Munjiza & Andrews' NBS (No Binary Search, 1998) with a
    buffer (Verlet-list style).

    Detection: every listed element gets its axis-aligned bounding box; the
    cell size is the largest box extent plus the buffer, so two boxes less
    than a buffer apart have their centres in the same or neighbouring
    cells. Elements are binned by the cell of their box centre into a hash
    table of ~2n buckets (counting sort: O(n), no sorting, memory O(n)
    however far fragments fly), and each element scans the 3^dim cells
    around its own. A pair (a, b), a < b, is a candidate when the boxes are
    less than one buffer apart in every axis (gap <= buffer).

    The candidate list is kept between detections: it is redone only when
    some node of the listed elements has moved more than buffer/2 since the
    last detection (then no two boxes can have closed a gap of a buffer),
    or when the list of elements changes (invalidate()).

    Deterministic: counts, then fills in element order, each element's
    partners sorted; identical for any number of threads.

Usage
    \code
    fdem::contactSearch s(2, 1e-4);
    s.update(x, elements);           // elements: ascending ids, nodes e*(dim+1)+k
    for (const auto& p : s.pairs()) { ... p[0] < p[1] ... }
    \endcode

SourceFiles
    contactSearch.C

\*---------------------------------------------------------------------------*/

#ifndef fdem_contactSearch_H
#define fdem_contactSearch_H

#include <array>
#include <vector>

namespace fdem
{

class contactSearch
{
    //- 2 or 3
    int dim_;

    //- Buffer [m]
    double buffer_;

    //- Cell size of the last detection [m]
    double cellSize_;

    //- Candidate pairs (element ids, a < b), sorted
    std::vector<std::array<int, 2>> pairs_;

    //- Positions of the elements' nodes at the last detection, per
    //  listed element and vertex (SoA)
    std::array<std::vector<double>, 3> xDetect_;

    //- Elements listed at the last detection
    std::vector<int> elements_;

    //- Force a detection at the next update
    bool invalid_;

    long nDetections_;

public:

    //- Construct for dim 2 or 3 with a buffer [m] > 0
    contactSearch(int dim, double buffer);

    //- Re-detect if needed (motion > buffer/2, or invalidated); elements
    //  ascending; returns true if it detected
    bool update
    (
        const std::array<std::vector<double>, 3>& x,
        const std::vector<int>& elements
    );

    //- Detect now
    void detect
    (
        const std::array<std::vector<double>, 3>& x,
        const std::vector<int>& elements
    );

    //- Largest node displacement [m] since the last detection
    double maxDisplacement(const std::array<std::vector<double>, 3>& x) const;

    //- Force a detection at the next update
    void invalidate() { invalid_ = true; }

    const std::vector<std::array<int, 2>>& pairs() const { return pairs_; }
    long nDetections() const { return nDetections_; }
    double buffer() const { return buffer_; }
    double cellSize() const { return cellSize_; }

    //- The state for restart: one list for writing and reading
    //  (fdem::stateWriter, fdem::stateReader)
    template<class Archive>
    void transferState(Archive& ar)
    {
        ar(cellSize_);
        ar(pairs_);
        ar(xDetect_);
        ar(elements_);
        ar(invalid_);
        ar(nDetections_);
    }
};

} // End namespace fdem

#endif
