/*---------------------------------------------------------------------------*\
  fdemFoam: mesh input and VTK output (plain C++17, no OpenFOAM headers)

\*---------------------------------------------------------------------------*/

#include "vtkWriter.H"
#include "atomicFile.H"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkTypeInt32Array.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <algorithm>
#include <cstdio>

namespace fdem
{

namespace
{

//- A VTK array of the values of one data array
vtkSmartPointer<vtkDataArray> vtkArray
(
    const std::string& name,
    const int nComponents,
    const bool isInt,
    const std::vector<double>& real,
    const std::vector<std::int32_t>& integer
)
{
    vtkSmartPointer<vtkDataArray> a;
    if (isInt)
    {
        auto ia = vtkSmartPointer<vtkTypeInt32Array>::New();
        ia->SetNumberOfComponents(nComponents);
        ia->SetNumberOfTuples(vtkIdType(integer.size()/nComponents));
        std::copy(integer.begin(), integer.end(), ia->GetPointer(0));
        a = ia;
    }
    else
    {
        auto da = vtkSmartPointer<vtkDoubleArray>::New();
        da->SetNumberOfComponents(nComponents);
        da->SetNumberOfTuples(vtkIdType(real.size()/nComponents));
        std::copy(real.begin(), real.end(), da->GetPointer(0));
        a = da;
    }
    a->SetName(name.c_str());
    return a;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

vtkWriter::vtkWriter(format fmt)
:
    format_(fmt)
{}


// * * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * //

void vtkWriter::add(bool onPoints, dataArray&& a, std::size_t nTuplesGiven)
{
    const std::size_t nTuples = onPoints ? nPoints() : nCells();
    const char* where = onPoints ? "point" : "cell";
    if (nTuplesGiven != nTuples)
    {
        throw ioError
        (
            "vtkWriter: " + std::string(where) + " data '" + a.name
          + "' has " + std::to_string(nTuplesGiven) + " values: allowed "
          + std::to_string(nTuples) + " (one per " + where + ")"
        );
    }
    std::vector<dataArray>& target = onPoints ? pointData_ : cellData_;
    for (const dataArray& b : target)
    {
        if (b.name == a.name)
        {
            throw ioError
            (
                "vtkWriter: " + std::string(where) + " data '" + a.name
              + "' given twice: allowed each name once"
            );
        }
    }
    target.push_back(std::move(a));
}


std::vector<double> vtkWriter::interleave
(
    const std::string& name,
    const std::vector<const std::vector<double>*>& components
)
{
    const std::size_t nc = components.size();
    const std::size_t n = components[0]->size();
    for (std::size_t c = 1; c < nc; ++c)
    {
        if (components[c]->size() != n)
        {
            throw ioError
            (
                "vtkWriter: data '" + name + "' component " + std::to_string(c)
              + " has " + std::to_string(components[c]->size())
              + " values: allowed " + std::to_string(n)
              + " (as component 0)"
            );
        }
    }
    std::vector<double> v(n*nc);
    for (std::size_t i = 0; i < n; ++i)
    {
        for (std::size_t c = 0; c < nc; ++c)
        {
            v[i*nc + c] = (*components[c])[i];
        }
    }
    return v;
}


std::vector<const std::vector<double>*> vtkWriter::symmComponents
(
    const std::vector<double>& xx,
    const std::vector<double>& yy,
    const std::vector<double>& zz,
    const std::vector<double>& xy,
    const std::vector<double>& yz,
    const std::vector<double>& xz
) const
{
    if (symmTensor6_)
    {
        return {&xx, &yy, &zz, &xy, &yz, &xz};
    }
    return {&xx, &xy, &xz, &xy, &yy, &yz, &xz, &yz, &zz};
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void vtkWriter::setPoints
(
    const std::vector<double>& x,
    const std::vector<double>& y,
    const std::vector<double>& z
)
{
    if (y.size() != x.size() || z.size() != x.size())
    {
        throw ioError
        (
            "vtkWriter: points have " + std::to_string(x.size()) + " x, "
          + std::to_string(y.size()) + " y and " + std::to_string(z.size())
          + " z: allowed the same number of each"
        );
    }
    points_ = interleave("Points", {&x, &y, &z});
    pointData_.clear();
}


void vtkWriter::setCells
(
    const std::vector<int>& connectivity,
    const std::vector<int>& offsets,
    const std::vector<std::uint8_t>& types
)
{
    if (offsets.size() != types.size())
    {
        throw ioError
        (
            "vtkWriter: " + std::to_string(offsets.size()) + " offsets for "
          + std::to_string(types.size()) + " cell types: allowed one "
            "offset per cell"
        );
    }
    long prev = 0;
    for (std::size_t i = 0; i < offsets.size(); ++i)
    {
        if (offsets[i] < prev || std::size_t(offsets[i]) > connectivity.size())
        {
            throw ioError
            (
                "vtkWriter: cell " + std::to_string(i) + " offset "
              + std::to_string(offsets[i]) + " not valid: allowed "
              + std::to_string(prev) + " to "
              + std::to_string(connectivity.size())
              + " (non-decreasing, within the connectivity)"
            );
        }
        prev = offsets[i];
    }
    if (!offsets.empty() && std::size_t(offsets.back()) != connectivity.size())
    {
        throw ioError
        (
            "vtkWriter: last offset " + std::to_string(offsets.back())
          + " not valid: allowed " + std::to_string(connectivity.size())
          + " (the connectivity's size)"
        );
    }
    const int np = nPoints();
    for (std::size_t i = 0; i < connectivity.size(); ++i)
    {
        if (connectivity[i] < 0 || connectivity[i] >= np)
        {
            throw ioError
            (
                "vtkWriter: connectivity[" + std::to_string(i) + "] = "
              + std::to_string(connectivity[i]) + " not valid: allowed 0 to "
              + std::to_string(np - 1) + " (the points; set them first)"
            );
        }
    }
    connectivity_.assign(connectivity.begin(), connectivity.end());
    offsets_.assign(offsets.begin(), offsets.end());
    types_ = types;
    cellData_.clear();
}


void vtkWriter::setCells
(
    const std::vector<int>& connectivity,
    int nVertices,
    cellType type
)
{
    if (nVertices <= 0 || connectivity.size() % nVertices != 0)
    {
        throw ioError
        (
            "vtkWriter: connectivity of size "
          + std::to_string(connectivity.size()) + " not valid for "
          + std::to_string(nVertices)
          + " vertices per cell: allowed a multiple of it"
        );
    }
    const std::size_t n = connectivity.size()/nVertices;
    std::vector<int> offsets(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        offsets[i] = int((i + 1)*nVertices);
    }
    setCells(connectivity, offsets, std::vector<std::uint8_t>(n, type));
}


void vtkWriter::setTime(double t)
{
    haveTime_ = true;
    time_ = t;
}


void vtkWriter::addPointData
(
    const std::string& name,
    const std::vector<double>& s
)
{
    dataArray a{name, 1, false, s, {}};
    add(true, std::move(a), s.size());
}

void vtkWriter::addCellData
(
    const std::string& name,
    const std::vector<double>& s
)
{
    dataArray a{name, 1, false, s, {}};
    add(false, std::move(a), s.size());
}

void vtkWriter::addPointData
(
    const std::string& name,
    const std::vector<int>& s
)
{
    dataArray a{name, 1, true, {}, {s.begin(), s.end()}};
    add(true, std::move(a), s.size());
}

void vtkWriter::addCellData
(
    const std::string& name,
    const std::vector<int>& s
)
{
    dataArray a{name, 1, true, {}, {s.begin(), s.end()}};
    add(false, std::move(a), s.size());
}

void vtkWriter::addPointData
(
    const std::string& name,
    const std::vector<double>& vx,
    const std::vector<double>& vy,
    const std::vector<double>& vz
)
{
    dataArray a{name, 3, false, interleave(name, {&vx, &vy, &vz}), {}};
    add(true, std::move(a), vx.size());
}

void vtkWriter::addCellData
(
    const std::string& name,
    const std::vector<double>& vx,
    const std::vector<double>& vy,
    const std::vector<double>& vz
)
{
    dataArray a{name, 3, false, interleave(name, {&vx, &vy, &vz}), {}};
    add(false, std::move(a), vx.size());
}

void vtkWriter::addPointData
(
    const std::string& name,
    const std::vector<double>& xx,
    const std::vector<double>& yy,
    const std::vector<double>& zz,
    const std::vector<double>& xy,
    const std::vector<double>& yz,
    const std::vector<double>& xz
)
{
    const auto comps = symmComponents(xx, yy, zz, xy, yz, xz);
    dataArray a{name, int(comps.size()), false, interleave(name, comps), {}};
    add(true, std::move(a), xx.size());
}

void vtkWriter::addCellData
(
    const std::string& name,
    const std::vector<double>& xx,
    const std::vector<double>& yy,
    const std::vector<double>& zz,
    const std::vector<double>& xy,
    const std::vector<double>& yz,
    const std::vector<double>& xz
)
{
    const auto comps = symmComponents(xx, yy, zz, xy, yz, xz);
    dataArray a{name, int(comps.size()), false, interleave(name, comps), {}};
    add(false, std::move(a), xx.size());
}

void vtkWriter::addPointDataInterleaved
(
    const std::string& name,
    const std::vector<double>& values,
    int nComponents
)
{
    if (nComponents <= 0 || values.size() % nComponents != 0)
    {
        throw ioError
        (
            "vtkWriter: point data '" + name + "' of size "
          + std::to_string(values.size()) + " with "
          + std::to_string(nComponents)
          + " components: allowed a positive number of components dividing"
            " the size"
        );
    }
    dataArray a{name, nComponents, false, values, {}};
    add(true, std::move(a), values.size()/nComponents);
}

void vtkWriter::addCellDataInterleaved
(
    const std::string& name,
    const std::vector<double>& values,
    int nComponents
)
{
    if (nComponents <= 0 || values.size() % nComponents != 0)
    {
        throw ioError
        (
            "vtkWriter: cell data '" + name + "' of size "
          + std::to_string(values.size()) + " with "
          + std::to_string(nComponents)
          + " components: allowed a positive number of components dividing"
            " the size"
        );
    }
    dataArray a{name, nComponents, false, values, {}};
    add(false, std::move(a), values.size()/nComponents);
}


void vtkWriter::clearData()
{
    pointData_.clear();
    cellData_.clear();
    haveTime_ = false;
}


void vtkWriter::write(const std::string& fileName) const
{
    // The grid as VTK's objects; VTK's XML writer encodes it
    auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
    {
        auto xyz = vtkSmartPointer<vtkDoubleArray>::New();
        xyz->SetNumberOfComponents(3);
        xyz->SetNumberOfTuples(nPoints());
        std::copy(points_.begin(), points_.end(), xyz->GetPointer(0));
        auto points = vtkSmartPointer<vtkPoints>::New();
        points->SetData(xyz);
        grid->SetPoints(points);
    }
    {
        // 32-bit connectivity and offsets (VTK's own: a leading 0)
        auto offsets = vtkSmartPointer<vtkTypeInt32Array>::New();
        offsets->SetNumberOfValues(nCells() + 1);
        offsets->SetValue(0, 0);
        for (int c = 0; c < nCells(); ++c) offsets->SetValue(c + 1, offsets_[c]);
        auto connectivity = vtkSmartPointer<vtkTypeInt32Array>::New();
        connectivity->SetNumberOfValues(vtkIdType(connectivity_.size()));
        std::copy
        (
            connectivity_.begin(), connectivity_.end(),
            connectivity->GetPointer(0)
        );
        auto cells = vtkSmartPointer<vtkCellArray>::New();
        cells->SetData(offsets, connectivity);
        auto types = vtkSmartPointer<vtkUnsignedCharArray>::New();
        types->SetNumberOfValues(nCells());
        std::copy(types_.begin(), types_.end(), types->GetPointer(0));
        grid->SetCells(types, cells);
    }
    for (const dataArray& a : pointData_)
    {
        grid->GetPointData()->AddArray
        (
            vtkArray(a.name, a.nComponents, a.isInt, a.real, a.integer)
        );
    }
    for (const dataArray& a : cellData_)
    {
        grid->GetCellData()->AddArray
        (
            vtkArray(a.name, a.nComponents, a.isInt, a.real, a.integer)
        );
    }
    if (haveTime_)
    {
        auto t = vtkSmartPointer<vtkDoubleArray>::New();
        t->SetName("TimeValue");
        t->SetNumberOfValues(1);
        t->SetValue(0, time_);
        grid->GetFieldData()->AddArray(t);
    }

    auto writer = vtkSmartPointer<vtkXMLUnstructuredGridWriter>::New();
    writer->SetInputData(grid);
    writer->SetCompressorTypeToNone();
    writer->SetHeaderTypeToUInt64();
    switch (format_)
    {
        case format::ascii: writer->SetDataModeToAscii(); break;
        case format::base64: writer->SetDataModeToBinary(); break;
        case format::appended:
            writer->SetDataModeToAppended();
            writer->EncodeAppendedDataOff();
            break;
    }
    // Straight to file.tmp, then renamed (a reader never sees half a
    // file; a string in memory first cost twice the time)
    const std::string tmp = fileName + ".tmp";
    writer->SetFileName(tmp.c_str());
    if (writer->Write() != 1)
    {
        std::remove(tmp.c_str());
        throw ioError
        (
            ioError::where(fileName) + "cannot write (VTK's XML writer's "
            "error code " + std::to_string(writer->GetErrorCode()) + "): "
            "allowed a path in an existing, writable folder on a file "
            "system with space"
        );
    }
    renameOver(tmp, fileName);
}

} // End namespace fdem

// ************************************************************************* //
