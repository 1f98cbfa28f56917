/*---------------------------------------------------------------------------*\
  fdemFoam: the OpenFOAM side

Class
    Foam::solidToFluidMappings::exactOverlap

Group
    grpFdemFoam

Description
    Exact solid -> fluid mapping: for each solid element e and each fluid
    cell c it overlaps, the exact measure of e n c and the exact integral
    of the element's linear velocity over it are deposited,

        alphaSolid_c = sum_e |e n c| / V_c,
        Usolid_c     = sum_e int_(e n c) u / sum_e |e n c|,

    so that sum_c alphaSolid_c V_c is the solid volume inside the mesh to
    round-off, alphaSolid <= 1 up to round-off wherever the solid
    elements do not overlap each other (a conforming solid), and a rigid
    (any linear) velocity field is reproduced exactly.

    Geometry: a convex cell is the intersection of the half-spaces of its
    faces. Each face f gives one plane, through its centre Cf with the
    unit normal of its area vector Sf (OpenFOAM's face centre and area,
    from the face's triangle decomposition about its centre); the owner
    keeps (Cf - x).n >= 0 and the neighbour exactly the negated plane, so
    the two sides of every internal face cut an element consistently and
    the pieces of an element add up to the element to round-off.
      - 3D: the tetrahedron is clipped by the planes of the cell's faces;
      - 2D (x-y mesh one cell thick, empty front and back): the cell's
        cross-section is the convex polygon cut out by the side faces
        (those whose normal lies in the x-y plane; the front and back
        faces, |n_z| > 0.5, are left out); the triangle is clipped by the
        half-planes of its edges, area x depth is deposited.
    The clipping and the integrals are fdem::simplexClip's (each vertex
    carries lt = (x, y, z, 1), so a plane is g = c.lt, and lc = the
    element's barycentric coordinates, whose integrals over the pieces
    give the integral of the linear velocity exactly).

    Exact for meshes of convex cells with planar faces (blockMesh hexes,
    prisms, tets, convex polyhedra). For a non-planar face the plane of
    its area vector through its centre stands in for the face; for a
    non-convex cell the half-space intersection is smaller than the cell.
    Both are found at the first mapping (cell points more than 1e-8 of
    the cell size outside their own cell's planes) and reported as a
    warning with the number of such cells: there the mapping is only
    approximate (and conservation holds only to the size of the
    mismatch).

    Work per element-cell pair: the signed distances of the element's
    vertices to the cell's planes; a plane with all vertices inside is
    skipped, one with all outside rejects the cell; no plane left: the
    whole element; all planes cutting and the cell's points all inside
    the element: the whole cell; otherwise clipping by the cutting planes
    only.

    Candidate cells (cellSearch):
      - walk (default): the cell holding the element's centroid, found by
        a walk across faces from the element's own centroid cell of the
        last mapping (the first time from the previous element's, the
        first element from cell 0; the mesh octree where the walk leaves
        the mesh), then a flood fill over face
        neighbours, across only the faces whose plane cuts the element,
        from cells with a positive overlap. The pieces of a convex
        element tile it and are connected through faces, so this finds
        all of them; where they do not add up to the element (the
        element leaves the mesh, or the centroid is outside it) the mesh
        octree (findBox) gives the remaining candidates.
      - octree: the cells of mesh.cellTree().findBox of the element's
        bounding box.
    Elements whose bounding box misses this processor's mesh are skipped
    (in parallel every processor sees all elements). The walk is the default: it is 5-80x faster than the octree, whose
    findBox allocates a hash set of nCells/100 per call (test
    mappingExactOverlap: 40k triangles on 71k cells of 0.15 mm, 0.04 s
    walk, 3.7 s octree, 0.2 s sampling without its octree build).

    Reuse (remapDisplacement > 0): an element whose nodes have all moved
    less than remapDisplacement x its size (|e|^(1/dim)) since it was last
    clipped keeps its pieces (cells, measures, barycentric integrals): the
    measures are scaled by its current |e| over the clipped one, so the
    volume stays conserved to round-off, and the velocity integrals are
    taken with the current nodal velocities (exact for the stored
    pieces). What moves to another cell is at most ~dim x
    remapDisplacement of the element's volume (the tolerance against the
    exact overlap; tests/cases/waterJet3D measures it: 2.9e-4). A rock
    under a jet moves microns a step against fluid cells of 0.1-0.5 mm:
    with 0.01 almost no element is clipped again. 0 (default): every
    element is clipped at every mapping.

    The base class passes volume above alphaSolid = 1 (round-off, or
    overlapping solid elements) on to face neighbours as a safety net.
    mappingStatistics::nSamples counts the element-cell pieces. The first
    mapping logs the one-off costs (cell planes, octree where built), the
    mapping's wall time (elements/s) and the largest alphaSolid before
    the redistribution; with debug set, every mapping does.

Usage
    \verbatim
    mapping
    {
        model           exactOverlap;
        exactOverlapCoeffs
        {
            cellSearch      walk;      // walk | octree
            remapDisplacement 0;       // >= 0; e.g. 0.01: reuse pieces
        }
    }
    \endverbatim

    Where the entries comprise:
    \table
        Property   | Description                          | Required | Default
        cellSearch | candidate cells: walk or octree      | no       | walk
        remapDisplacement | node motion (of the element size) below which an element's pieces are reused, >= 0 | no | 0
    \endtable

SourceFiles
    exactOverlap.C

\*---------------------------------------------------------------------------*/

#ifndef solidToFluidMappings_exactOverlap_H
#define solidToFluidMappings_exactOverlap_H

#include "solidToFluidMapping.H"
#include "boundBox.H"
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace solidToFluidMappings
{

/*---------------------------------------------------------------------------*\
                        Class exactOverlap Declaration
\*---------------------------------------------------------------------------*/

class exactOverlap
:
    public solidToFluidMapping
{
public:

    //- A cell's half-space c0 x + c1 y + c2 z + c3 >= 0 and the cell
    //  across its face (-1: boundary, -2: another processor's cell)
    struct cellPlane
    {
        double c[4];
        label nbr;
    };


private:

    // Private data

        //- Candidate search: true walk + flood fill, false octree
        bool walk_;

        //- Planes of cell i: planes_[planeStart_[i] .. planeStart_[i+1])
        mutable std::vector<label> planeStart_;
        mutable std::vector<cellPlane> planes_;

        //- Bounding box of this processor's mesh points
        mutable boundBox localBb_;

        //- Where this processor's cells are: a grid of bins over localBb_
        //  (x, y in 2D), a bin set where a cell's bounding box touches it.
        //  In parallel the bounding boxes of the processors' parts
        //  overlap: an element in another's part would be searched for in
        //  vain, the costly search (measured: the mapping's time doubled
        //  on 2 processors, waterJet2D)
        mutable std::vector<char> occupied_;
        mutable label nBins_[3];
        mutable scalar binSize_[3];

        //- Whether a box (2D: x, y) touches a bin with a cell
        bool touchesCells(const double bbMin[3], const double bbMax[3], int dim) const;

        //- Reuse an element's pieces while its nodes moved less than this
        //  fraction of its size (0: clip every element every mapping)
        scalar remapDisplacement_;

        //- One stored piece of an element: its cell, measure, and the
        //  integrals of the element's barycentric coordinates over it
        struct storedPiece
        {
            label cell;
            double vol;
            double lam[4];
        };

        //- Each element's pieces at its last clipping, the node
        //  coordinates and the measure it had then (remapDisplacement > 0)
        mutable std::vector<std::vector<storedPiece>> elementPieces_;
        mutable std::vector<double> clippedPoints_;
        mutable std::vector<double> clippedMeasure_;

        //- Each element's centroid cell of the last mapping (-1: none):
        //  the start of its walk, as an element moves little in a step
        mutable std::vector<label> seedCell_;

        //- Time index of the mesh the planes were made for
        mutable label geometryTimeIndex_;

        //- Before the first mapping (logs the one-off costs)
        mutable bool firstMap_;


    // Private Member Functions

        //- (Re)make the cell planes where needed; checks convexity
        void updateGeometry() const;

        //- The mapping for K-simplices (K = dim)
        template<int K>
        mappingStatistics mapElements
        (
            const std::vector<double>& points,
            const std::vector<double>& velocities,
            volScalarField& alphaSolid,
            volVectorField& Usolid
        ) const;


public:

    //- Runtime type information
    TypeName("exactOverlap");


    // Constructors

        //- Construct from the fluid mesh and the dictionary
        exactOverlap(const fvMesh& mesh, const dictionary& dict);


    //- Destructor
    virtual ~exactOverlap() = default;


    // Member Functions

        //- Map the elements (see solidToFluidMapping::map)
        virtual mappingStatistics map
        (
            const label dim,
            const std::vector<double>& points,
            const std::vector<double>& velocities,
            volScalarField& alphaSolid,
            volVectorField& Usolid
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace solidToFluidMappings
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
