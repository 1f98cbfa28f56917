/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)

Class
    fdem::conformingMesh

Description
    A conforming simplex mesh as a mesh generator writes it: shared points,
    triangles (2D, in the x-y plane) or tetrahedra (3D), boundary facets
    (edges in 2D, triangles in 3D), each with the physical group it belongs
    to. This is the hand-over between mesh input (gmsh) and the FDEM
    discretisation, which gives every element its own nodes.

    Struct of arrays; point and cell indices are 0-based.

\*---------------------------------------------------------------------------*/

#ifndef fdem_conformingMesh_H
#define fdem_conformingMesh_H

#include <array>
#include <map>
#include <string>
#include <vector>

namespace fdem
{

struct conformingMesh
{
    //- 2: triangles in x-y (plane strain), 3: tetrahedra
    int dim = 2;

    //- Point coordinates [m]; z is 0 for a 2D mesh
    std::vector<double> x, y, z;

    //- Cell vertices: 3 used for a triangle, 4 for a tetrahedron
    std::vector<std::array<int, 4>> cells;

    //- Physical group tag of each cell (material / grain)
    std::vector<int> cellGroup;

    //- Boundary facets: 2 vertices used for an edge, 3 for a triangle
    std::vector<std::array<int, 3>> facets;

    //- Physical group tag of each facet (boundary condition)
    std::vector<int> facetGroup;

    //- Physical points (gmsh Physical Point): the mesh point of each and
    //  its group tag (a monitor, a pinned point)
    std::vector<int> groupPoints;
    std::vector<int> groupPointTags;

    //- Physical group names by (dimension, tag); a group without a name is
    //  referred to by its tag as a string
    std::map<std::pair<int, int>, std::string> groupNames;

    int nPoints() const { return static_cast<int>(x.size()); }
    int nCells() const { return static_cast<int>(cells.size()); }
    int nFacets() const { return static_cast<int>(facets.size()); }
    int nCellVertices() const { return dim + 1; }
    int nFacetVertices() const { return dim; }
};

} // End namespace fdem

#endif
