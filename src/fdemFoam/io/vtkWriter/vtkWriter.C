/*---------------------------------------------------------------------------*\
  fdemFoam: mesh input and VTK output (plain C++17, no OpenFOAM headers)

\*---------------------------------------------------------------------------*/

#include "vtkWriter.H"
#include "atomicFile.H"
#include "xmlText.H"

#include <charconv>
#include <cstdio>
#include <cstring>
#include <fstream>

namespace fdem
{

namespace
{

bool littleEndian()
{
    const std::uint16_t one = 1;
    unsigned char c;
    std::memcpy(&c, &one, 1);
    return c == 1;
}


using xmlText::appendNumber;


//- Base64 of a byte range, padded
void appendBase64(std::string& out, const unsigned char* p, std::size_t n)
{
    static const char* table =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::size_t i = 0;
    for (; i + 3 <= n; i += 3)
    {
        const unsigned v = (p[i] << 16) | (p[i + 1] << 8) | p[i + 2];
        out += table[(v >> 18) & 63];
        out += table[(v >> 12) & 63];
        out += table[(v >> 6) & 63];
        out += table[v & 63];
    }
    if (n - i == 1)
    {
        const unsigned v = p[i] << 16;
        out += table[(v >> 18) & 63];
        out += table[(v >> 12) & 63];
        out += "==";
    }
    else if (n - i == 2)
    {
        const unsigned v = (p[i] << 16) | (p[i + 1] << 8);
        out += table[(v >> 18) & 63];
        out += table[(v >> 12) & 63];
        out += table[(v >> 6) & 63];
        out += '=';
    }
}


//- A typed view of one array to write
struct arrayView
{
    const char* vtkType;
    std::string name;
    int nComponents;
    const void* data;
    std::size_t n;          // number of values
    std::size_t valueSize;  // bytes per value
    int kind;               // 0 double, 1 int32, 2 uint8

    std::size_t nBytes() const { return n*valueSize; }
};


//- The values of an array as ASCII, a few per line
void appendAscii(std::string& out, const arrayView& a)
{
    for (std::size_t i = 0; i < a.n; ++i)
    {
        out += (i % 9 == 0) ? "\n          " : " ";
        switch (a.kind)
        {
            case 0:
                appendNumber(out, static_cast<const double*>(a.data)[i]);
                break;
            case 1:
                appendNumber
                (
                    out,
                    long(static_cast<const std::int32_t*>(a.data)[i])
                );
                break;
            default:
                appendNumber
                (
                    out,
                    long(static_cast<const std::uint8_t*>(a.data)[i])
                );
        }
    }
    out += "\n        ";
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
    const auto view = [](const dataArray& a)
    {
        return a.isInt
          ? arrayView
            {
                "Int32", a.name, a.nComponents, a.integer.data(),
                a.integer.size(), 4, 1
            }
          : arrayView
            {
                "Float64", a.name, a.nComponents, a.real.data(),
                a.real.size(), 8, 0
            };
    };

    // All arrays in the order they are written
    std::vector<arrayView> fieldArrays, pointArrays, cellArrays, geomArrays;
    if (haveTime_)
    {
        fieldArrays.push_back
        (
            {"Float64", "TimeValue", 1, &time_, 1, 8, 0}
        );
    }
    for (const dataArray& a : pointData_) pointArrays.push_back(view(a));
    for (const dataArray& a : cellData_) cellArrays.push_back(view(a));
    geomArrays.push_back
    (
        {"Float64", "Points", 3, points_.data(), points_.size(), 8, 0}
    );
    geomArrays.push_back
    (
        {
            "Int32", "connectivity", 1, connectivity_.data(),
            connectivity_.size(), 4, 1
        }
    );
    geomArrays.push_back
    (
        {"Int32", "offsets", 1, offsets_.data(), offsets_.size(), 4, 1}
    );
    geomArrays.push_back
    (
        {"UInt8", "types", 1, types_.data(), types_.size(), 1, 2}
    );

    std::string xml;
    std::vector<const arrayView*> appended;
    std::uint64_t offset = 0;

    const auto dataArrayXml = [&](const arrayView& a, const char* indent)
    {
        xml += indent;
        xml += "<DataArray type=\"";
        xml += a.vtkType;
        xml += "\" Name=\"" + xmlText::escape(a.name) + "\"";
        if (a.nComponents != 1)
        {
            xml += " NumberOfComponents=\"" + std::to_string(a.nComponents)
                + "\"";
        }
        if (haveTime_ && &a == &fieldArrays.front())
        {
            xml += " NumberOfTuples=\"1\"";
        }
        switch (format_)
        {
            case format::appended:
            {
                xml += " format=\"appended\" offset=\"" + std::to_string(offset)
                    + "\"/>\n";
                offset += sizeof(std::uint64_t) + a.nBytes();
                appended.push_back(&a);
                break;
            }
            case format::base64:
            {
                xml += " format=\"binary\">\n";
                xml += indent;
                xml += "  ";
                const std::uint64_t nb = a.nBytes();
                appendBase64
                (
                    xml, reinterpret_cast<const unsigned char*>(&nb), 8
                );
                appendBase64
                (
                    xml,
                    static_cast<const unsigned char*>(a.data),
                    a.nBytes()
                );
                xml += "\n";
                xml += indent;
                xml += "</DataArray>\n";
                break;
            }
            case format::ascii:
            {
                xml += " format=\"ascii\">";
                appendAscii(xml, a);
                xml += "</DataArray>\n";
                break;
            }
        }
    };

    xml +=
        "<?xml version=\"1.0\"?>\n"
        "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"";
    xml += littleEndian() ? "LittleEndian" : "BigEndian";
    xml += "\" header_type=\"UInt64\">\n  <UnstructuredGrid>\n";
    if (!fieldArrays.empty())
    {
        xml += "    <FieldData>\n";
        for (const arrayView& a : fieldArrays) dataArrayXml(a, "      ");
        xml += "    </FieldData>\n";
    }
    xml += "    <Piece NumberOfPoints=\"" + std::to_string(nPoints())
        + "\" NumberOfCells=\"" + std::to_string(nCells()) + "\">\n";
    xml += "      <PointData>\n";
    for (const arrayView& a : pointArrays) dataArrayXml(a, "        ");
    xml += "      </PointData>\n      <CellData>\n";
    for (const arrayView& a : cellArrays) dataArrayXml(a, "        ");
    xml += "      </CellData>\n      <Points>\n";
    dataArrayXml(geomArrays[0], "        ");
    xml += "      </Points>\n      <Cells>\n";
    for (std::size_t i = 1; i < geomArrays.size(); ++i)
    {
        dataArrayXml(geomArrays[i], "        ");
    }
    xml += "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n";

    writeAtomically
    (
        fileName,
        [&](std::ostream& os)
        {
            os.write(xml.data(), xml.size());
            if (format_ == format::appended)
            {
                os << "  <AppendedData encoding=\"raw\">\n   _";
                for (const arrayView* a : appended)
                {
                    const std::uint64_t nb = a->nBytes();
                    os.write(reinterpret_cast<const char*>(&nb), sizeof(nb));
                    os.write(static_cast<const char*>(a->data), nb);
                }
                os << "\n  </AppendedData>\n";
            }
            os << "</VTKFile>\n";
        }
    );
}

} // End namespace fdem

// ************************************************************************* //
