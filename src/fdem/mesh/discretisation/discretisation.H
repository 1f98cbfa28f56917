/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)

Class
    fdem::discretisation

Description
    The FDEM discretisation of a conformingMesh: every element owns its
    dim+1 nodes (node = element*(dim+1) + k), every interior facet shared by
    two elements becomes a joint (4-node in 2D, 6-node in 3D) storing its
    matched node pairs, and every boundary facet keeps its facet group and
    belongs to exactly one element.

    Elements with negative reference volume are reoriented (vertices 1 and
    2 swapped) so that all reference volumes are positive.

    Joint j has dim pairs (a, b): a on element A, b on element B, ordered so
    that the right-hand facet normal of the pair midpoints points from A to
    B. Joint size h = h_A + h_B, the sum of the two elements' altitudes
    onto the shared facet (= Y-Geo's 2h for equal elements of size h).

SourceFiles
    discretisation.C

\*---------------------------------------------------------------------------*/

#ifndef fdem_discretisation_H
#define fdem_discretisation_H

#include "conformingMesh.H"

#include <array>
#include <string>
#include <vector>

namespace fdem
{

class discretisation
{
public:

    //- 2 or 3
    int dim_;

    //- Number of elements and owned nodes
    int nElements_;
    int nNodes_;

    //- Reference coordinates of the owned nodes (z = 0 in 2D)
    std::array<std::vector<double>, 3> X0_;

    //- Mesh point of each owned node
    std::vector<int> nodePoint_;

    //- Cell group tag of each element
    std::vector<int> elementGroup_;

    //- Reference volume (area in 2D) of each element
    std::vector<double> V0_;

    //- Inverse reference edge matrix Dm^-1, row-major Dim x Dim, SoA
    //  (component r*dim + c); Dm columns are X_k - X_0, k = 1..dim
    std::array<std::vector<double>, 9> DmInv_;

    //- Minimum altitude of each element [m]
    std::vector<double> minAltitude_;

    //- Number of joints
    int nJoints_;

    //- Joint node pairs: jointNodes_[(j*dim + p)*2 + {0,1}] = {a, b}
    std::vector<int> jointNodes_;

    //- Reference facet area (length in 2D) of each joint
    std::vector<double> jointArea_;

    //- Joint size h = h_A + h_B [m]
    std::vector<double> jointSize_;

    //- Node -> joint-pair CSR: for node n, entries
    //  nodePairStart_[n] .. nodePairStart_[n+1]-1 of nodePair_, each
    //  2*(j*dim + p) + side (side 0: node is a, 1: node is b)
    std::vector<int> nodePairStart_;
    std::vector<int> nodePair_;

    //- Boundary facets: owned nodes, facet group tag, owning element
    std::vector<std::array<int, 3>> facetNodes_;
    std::vector<int> facetGroup_;
    std::vector<int> facetElement_;

    //- Owned node of the facet's element opposite the facet
    std::vector<int> facetOpposite_;

    //- Physical points: the owned nodes of each (all elements' copies of
    //  its mesh point), and its tag
    std::vector<std::vector<int>> groupPointNodes_;
    std::vector<int> groupPointTags_;

    //- The owned nodes of point group tag (empty: none)
    std::vector<int> pointGroupNodes(int tag) const;

    //- Group names by (dimension, tag)
    std::map<std::pair<int, int>, std::string> groupNames_;


    //- Construct from a mesh; throws fdem::error on degenerate cells,
    //  non-manifold facets or boundary facets matching no cell
    explicit discretisation(const conformingMesh& mesh);

    //- Outward area vector (normal times area; length in 2D) of boundary
    //  facet f on the coordinates x (reference X0_ or current)
    std::array<double, 3> facetAreaVector
    (
        int f,
        const std::array<std::vector<double>, 3>& x
    ) const;

    //- Name of a group (its tag as a string if unnamed)
    std::string groupName(int groupDim, int tag) const;

    //- Tag of a group given by name or tag string, or -1 if none
    int findGroup(int groupDim, const std::string& nameOrTag) const;

    //- Tags of all groups of a dimension that occur, as names
    std::string groupList(int groupDim) const;
};

} // End namespace fdem

#endif
