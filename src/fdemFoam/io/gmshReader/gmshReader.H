/*---------------------------------------------------------------------------*\
  fdemFoam: mesh input and VTK output (plain C++17, no OpenFOAM headers)

Class
    fdem::gmshReader

Description
    Reads a gmsh mesh file (.msh) into an fdem::conformingMesh.

    Formats: ASCII 2.2, 4.0 and 4.1; binary 4.1 (written on a machine of
    the same byte order, data-size 8). Binary 2.2 and 4.0, other versions
    and any element type but
        1 (2-node line), 2 (3-node triangle), 4 (4-node tetrahedron),
        15 (1-node point)
    give an fdem::ioError naming the file, the line (or byte offset in
    binary data), the value found and what is allowed. Sections other than
    $MeshFormat, $PhysicalNames, $Entities, $Nodes and $Elements (e.g.
    $Periodic, $NodeData, $PartitionedEntities) are skipped; the sections
    may come in any order after $MeshFormat.

    A file that is not .msh (any format gmsh reads: UNV, INRIA .mesh, VTK,
    MED, ...) is converted by the gmsh program (gmsh file -save -format
    msh41 -save_all, Debian package gmsh) in a process of its own (in
    TMPDIR or /tmp, removed after), and the result
    read and checked as above; gmsh failing or crashing on it is an
    ioError naming the file and quoting gmsh. Not in this process through
    gmsh's API: its readers crash (SIGSEGV) on 9 of 40 damaged msh 4.1
    binary files (bench/meshReaders), which this reader refuses.

    What goes where:
    - dim is 3 if the file has any tetrahedra, else 2 if it has triangles;
      neither is an error. A 2D mesh must lie in a plane z = constant
      (within 1e-10 of its x-y extent); that plane is moved to z = 0.
    - cells are the elements of dimension dim. An element written more
      than once (gmsh 2.2 repeats an element once per physical group it
      is in) is kept once, with the first group.
    - cellGroup is the element's physical group: in 2.2 the first element
      tag (0 if the element has no tags); in 4.x the first physical tag of
      the element's entity in $Entities, or 0 where that entity has no
      physical tag (or is missing from $Entities).
    - facets are the elements of dimension dim - 1 that carry a physical
      group; a facet in k groups is stored k times, once per group.
      Elements of lower dimension and facets without group are ignored.
    - groupNames holds every $PhysicalNames entry by (dimension, tag), plus
      the tag as a string for each group used by a cell or facet that has
      no name (including "0" for cells without a group).
    - points: only those used by a cell or facet are kept (the geometry's
      corner points and other unused nodes are dropped), in the order of
      the file, numbered from 0.

    Orientation:
    - triangles are counter-clockwise seen from +z (positive area) and
      tetrahedra have positive volume: where needed vertices 1 and 2 are
      swapped. A cell of zero area/volume (relative to the mesh size) is
      an error.
    - a facet that is a face of exactly one cell (a boundary facet) is
      ordered so its normal points out of that cell: in 2D the cell lies
      to the left walking from vertex 0 to 1, outward normal (dy, -dx);
      in 3D the facet is counter-clockwise seen from outside. A facet
      shared by two cells (an internal interface) or by none keeps the
      file's order.

Usage
    \code
        fdem::conformingMesh mesh = fdem::gmshReader::read("case/mesh.msh");

        const int fixed =
            fdem::gmshReader::groupTag(mesh, mesh.dim - 1, "bottom");
    \endcode

SourceFiles
    gmshReader.C

\*---------------------------------------------------------------------------*/

#ifndef fdem_gmshReader_H
#define fdem_gmshReader_H

#include "conformingMesh.H"
#include "ioError.H"

#include <string>
#include <utility>

namespace fdem
{

class gmshReader
{
    // Private data

        //- The file read
        std::string fileName_;

        //- Format version as in $MeshFormat, e.g. "4.1"
        std::string version_;

        //- Whether the file is binary
        bool binary_ = false;

        //- The mesh read
        conformingMesh mesh_;


public:

    // Constructors

        //- Read the file; throws ioError on any problem
        explicit gmshReader(const std::string& fileName);


    // Member functions

        //- Read the file and return the mesh
        static conformingMesh read(const std::string& fileName);

        //- The tag of the physical group of the given dimension with the
        //  given name (or the tag written as a string where the group has
        //  no name). Throws ioError listing the available names if there
        //  is no such group, or if the name is ambiguous.
        static int groupTag
        (
            const conformingMesh& mesh,
            int dimension,
            const std::string& name
        );

        //- The file read
        const std::string& fileName() const { return fileName_; }

        //- Format version as written in the file, e.g. "2.2", "4.1"
        const std::string& version() const { return version_; }

        //- Whether the file was binary
        bool binary() const { return binary_; }

        //- The mesh
        const conformingMesh& mesh() const { return mesh_; }

        //- Move the mesh out (the reader's copy is left empty)
        conformingMesh release() { return std::move(mesh_); }
};

} // End namespace fdem

#endif
