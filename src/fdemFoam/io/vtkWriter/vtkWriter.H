/*---------------------------------------------------------------------------*\
  fdemFoam: mesh input and VTK output (plain C++17, no OpenFOAM headers)

Class
    fdem::vtkWriter

Description
    Writes one VTK XML UnstructuredGrid file (.vtu) from plain arrays:
    points (x, y, z as separate arrays), cells in VTK's layout
    (connectivity, end offsets, cell types), and any number of point and
    cell data arrays of Float64 or Int32.

    The file is VTK's own: the arrays are handed to VTK (libvtk9) as a
    vtkUnstructuredGrid and written by its vtkXMLUnstructuredGridWriter
    (uncompressed, UInt64 headers, 32-bit connectivity), so that it stays
    what ParaView reads. Formats:
    - appended (default): raw binary in an <AppendedData encoding="raw">
      block, each array preceded by its byte count; the smallest and
      fastest.
    - base64: format="binary" inline, base64-encoded.
    - ascii: plain text, for tests and debugging (doubles to 17 digits:
      they read back to the same value).

    Data arrays: scalars (1 component), vectors (3), symmetric tensors
    given as xx yy zz xy yz xz. A symmetric tensor is written with 9
    components (xx xy xz, xy yy yz, xz yz zz) by default, which every
    VTK reader takes as a tensor; writeSymmTensor6(true) writes the 6
    components in the order given, which ParaView >= 5.8 shows as a
    symmetric tensor but older readers see as a plain 6-vector. Arrays
    with any other number of components can be given interleaved.

    If setTime() was called the file carries FieldData "TimeValue", which
    ParaView uses as the time when the file is opened on its own.

    The file is written to "<name>.tmp" and renamed, so a reader never
    sees half a file. All size and index errors are fdem::ioError.

Usage
    \code
        fdem::vtkWriter w;                       // appended raw binary
        w.setPoints(x, y, z);
        w.setCells(connectivity, 3, fdem::vtkWriter::triangle);
        w.addPointData("displacement", ux, uy, uz);
        w.addCellData("stress", sxx, syy, szz, sxy, syz, sxz);
        w.addCellData("material", materialIndex);
        w.setTime(0.25);
        w.write("VTK/solid_0001.vtu");
    \endcode

SourceFiles
    vtkWriter.C

\*---------------------------------------------------------------------------*/

#ifndef fdem_vtkWriter_H
#define fdem_vtkWriter_H

#include "ioError.H"

#include <cstdint>
#include <string>
#include <vector>

namespace fdem
{

class vtkWriter
{
public:

    //- How the arrays are encoded
    enum class format { ascii, base64, appended };

    //- VTK cell types used by fdem
    enum cellType : std::uint8_t
    {
        vertex = 1,
        line = 3,
        triangle = 5,
        tetra = 10
    };


private:

    //- One named data array, interleaved by tuple
    struct dataArray
    {
        std::string name;
        int nComponents = 1;
        bool isInt = false;
        std::vector<double> real;
        std::vector<std::int32_t> integer;
    };

    // Private data

        format format_;

        //- Write symmetric tensors with 6 rather than 9 components
        bool symmTensor6_ = false;

        //- Points, interleaved x y z
        std::vector<double> points_;

        std::vector<std::int32_t> connectivity_;
        std::vector<std::int32_t> offsets_;
        std::vector<std::uint8_t> types_;

        std::vector<dataArray> pointData_;
        std::vector<dataArray> cellData_;

        bool haveTime_ = false;
        double time_ = 0;


    // Private member functions

        //- Check a name is new and sizes fit, then append the array
        void add
        (
            bool onPoints,
            dataArray&& a,
            std::size_t nTuplesGiven
        );

        //- Interleave component arrays, all of size n
        static std::vector<double> interleave
        (
            const std::string& name,
            const std::vector<const std::vector<double>*>& components
        );

        //- The 6 symmetric components as the 6 or 9 written
        std::vector<const std::vector<double>*> symmComponents
        (
            const std::vector<double>& xx,
            const std::vector<double>& yy,
            const std::vector<double>& zz,
            const std::vector<double>& xy,
            const std::vector<double>& yz,
            const std::vector<double>& xz
        ) const;


public:

    // Constructors

        explicit vtkWriter(format fmt = format::appended);


    // Member functions

        // Settings

            void setFormat(format fmt) { format_ = fmt; }

            format getFormat() const { return format_; }

            //- Write symmetric tensors as 6 (true) or 9 (false, default)
            void writeSymmTensor6(bool six) { symmTensor6_ = six; }


        // Geometry

            //- Points; the three arrays must have one size. Removes the
            //  point data (which belongs to the old points)
            void setPoints
            (
                const std::vector<double>& x,
                const std::vector<double>& y,
                const std::vector<double>& z
            );

            //- Cells in VTK's layout: the vertices of all cells in a row,
            //  the end of each cell's vertices in that row, each cell's
            //  type. Checked against the points: set those first.
            //  Removes the cell data.
            void setCells
            (
                const std::vector<int>& connectivity,
                const std::vector<int>& offsets,
                const std::vector<std::uint8_t>& types
            );

            //- Cells all of one type with nVertices vertices each
            void setCells
            (
                const std::vector<int>& connectivity,
                int nVertices,
                cellType type
            );

            //- Time written as FieldData "TimeValue"
            void setTime(double t);

            int nPoints() const { return int(points_.size()/3); }

            int nCells() const { return int(types_.size()); }


        // Data: one value (tuple) per point or per cell; names unique
        // among the point (cell) arrays

            //- Scalar
            void addPointData
            (
                const std::string& name,
                const std::vector<double>& s
            );
            void addCellData
            (
                const std::string& name,
                const std::vector<double>& s
            );

            //- Int32 scalar
            void addPointData
            (
                const std::string& name,
                const std::vector<int>& s
            );
            void addCellData
            (
                const std::string& name,
                const std::vector<int>& s
            );

            //- Vector from its components
            void addPointData
            (
                const std::string& name,
                const std::vector<double>& vx,
                const std::vector<double>& vy,
                const std::vector<double>& vz
            );
            void addCellData
            (
                const std::string& name,
                const std::vector<double>& vx,
                const std::vector<double>& vy,
                const std::vector<double>& vz
            );

            //- Symmetric tensor from xx yy zz xy yz xz
            void addPointData
            (
                const std::string& name,
                const std::vector<double>& xx,
                const std::vector<double>& yy,
                const std::vector<double>& zz,
                const std::vector<double>& xy,
                const std::vector<double>& yz,
                const std::vector<double>& xz
            );
            void addCellData
            (
                const std::string& name,
                const std::vector<double>& xx,
                const std::vector<double>& yy,
                const std::vector<double>& zz,
                const std::vector<double>& xy,
                const std::vector<double>& yz,
                const std::vector<double>& xz
            );

            //- Any number of components, interleaved by tuple
            void addPointDataInterleaved
            (
                const std::string& name,
                const std::vector<double>& values,
                int nComponents
            );
            void addCellDataInterleaved
            (
                const std::string& name,
                const std::vector<double>& values,
                int nComponents
            );

            //- Remove all data arrays (and the time), keep the geometry
            void clearData();


        // Output

            //- Write the file (its folder must exist)
            void write(const std::string& fileName) const;
};

} // End namespace fdem

#endif
