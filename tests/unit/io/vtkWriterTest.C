/*---------------------------------------------------------------------------*\
  fdemFoam: unit tests of the FDEM mesh input and VTK output

Description
    Tests of fdem::vtkWriter and fdem::vtkSeriesWriter: the written XML
    read back here (all three encodings, values bit-exact), real VTK
    reading the files (python3-vtk, skipped if missing), the .pvd and
    .vtu.series after several writes, and errors.

\*---------------------------------------------------------------------------*/

#include "vtkSeriesWriter.H"
#include "vtkWriter.H"
#include "testTools.H"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <sstream>

using fdem::ioError;
using fdem::vtkSeriesWriter;
using fdem::vtkWriter;
using fdemTest::dataArray;
using fdemTest::readFile;
using fdemTest::tempDir;
using fdemTest::xmlTags;

namespace
{

//- A small mixed grid: two tetrahedra, a triangle, a line and a vertex,
//  with point data T (scalar), u (vector), id (Int32) and cell data
//  stress (symmetric tensor), material (Int32); time 0.25
struct sample
{
    std::vector<double> x{0, 1, 0, 0, 1}, y{0, 0, 1, 0, 1}, z{0, 0, 0, 1, 1};
    std::vector<int> conn{0, 1, 2, 3, 1, 2, 3, 4, 0, 1, 2, 0, 4, 4};
    std::vector<int> offsets{4, 8, 11, 13, 14};
    std::vector<std::uint8_t> types
    {
        vtkWriter::tetra, vtkWriter::tetra, vtkWriter::triangle,
        vtkWriter::line, vtkWriter::vertex
    };
    std::vector<double> T, ux, uy, uz;
    std::vector<int> id, material;
    std::vector<double> sxx, syy, szz, sxy, syz, sxz;

    sample()
    {
        for (int i = 0; i < 5; ++i)
        {
            T.push_back(i*0.1 + 1.0/3.0);
            ux.push_back(i);
            uy.push_back(2*i);
            uz.push_back(0.5 - i);
            id.push_back(7*i - 3);
            material.push_back(100 + i);
            sxx.push_back(1 + i); syy.push_back(2 + i); szz.push_back(3 + i);
            sxy.push_back(4 + i); syz.push_back(5 + i); sxz.push_back(6 + i);
        }
    }

    void fill(vtkWriter& w) const
    {
        w.setPoints(x, y, z);
        w.setCells(conn, offsets, types);
        w.addPointData("T", T);
        w.addPointData("u", ux, uy, uz);
        w.addPointData("id", id);
        w.addCellData("stress", sxx, syy, szz, sxy, syz, sxz);
        w.addCellData("material", material);
        w.setTime(0.25);
    }
};


//- Values of a DataArray as written, whatever the encoding
template<class T>
std::vector<T> values(const std::string& file, const std::string& name)
{
    const std::string text = readFile(file);
    const auto tags = xmlTags(text);
    const fdemTest::xmlTag a = dataArray(tags, name);
    std::vector<T> v;
    const std::string fmt = a.attr.at("format");
    if (fmt == "ascii")
    {
        std::istringstream is(a.text);
        double d;
        while (is >> d) v.push_back(T(d));
        return v;
    }
    std::string bytes;
    if (fmt == "binary")
    {
        bytes = fdemTest::base64Decode(a.text);
    }
    else
    {
        EXPECT_EQ(fmt, "appended");
        const std::size_t start =
            text.find('_', text.find("<AppendedData encoding=\"raw\">")) + 1;
        bytes = text.substr(start + std::stoul(a.attr.at("offset")));
    }
    std::uint64_t nBytes;
    std::memcpy(&nBytes, bytes.data(), 8);
    EXPECT_LE(nBytes + 8, bytes.size());
    v.resize(nBytes/sizeof(T));
    std::memcpy(v.data(), bytes.data() + 8, v.size()*sizeof(T));
    return v;
}


bool havePythonVtk()
{
    if (!fdemTest::isExecutable("/usr/bin/python3")) return false;
    std::string out;
    return fdemTest::run
    (
        "/usr/bin/python3 -c 'import vtkmodules.vtkIOXML'",
        out
    ) == 0;
}

//- What real VTK reads from a .vtu: counts, and chosen values
std::string vtkRead(const std::string& file)
{
    const std::string script =
        "import sys\n"
        "from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader\n"
        "r = vtkXMLUnstructuredGridReader()\n"
        "r.SetFileName(sys.argv[1])\n"
        "r.Update()\n"
        "g = r.GetOutput()\n"
        "pd, cd, fd = g.GetPointData(), g.GetCellData(), g.GetFieldData()\n"
        "print('cells', g.GetNumberOfCells())\n"
        "print('points', g.GetNumberOfPoints())\n"
        "print('point3', *g.GetPoint(3))\n"
        "print('type2', g.GetCellType(2))\n"
        "print('cell1', *[g.GetCell(1).GetPointId(k) for k in range(4)])\n"
        "print('T3', repr(pd.GetArray('T').GetValue(3)))\n"
        "print('u4', *pd.GetArray('u').GetTuple3(4))\n"
        "a = pd.GetArray('id')\n"
        "print('id2', a.GetValue(2), a.GetDataTypeAsString())\n"
        "s = cd.GetArray('stress')\n"
        "print('stress1', s.GetNumberOfComponents(), *s.GetTuple(1))\n"
        "print('material4', cd.GetArray('material').GetValue(4))\n"
        "print('time', fd.GetArray('TimeValue').GetValue(0))\n";
    tempDir dir;
    fdemTest::writeFile(dir/"read.py", script);
    std::string out;
    const int rc = fdemTest::run
    (
        "/usr/bin/python3 '" + (dir/"read.py") + "' '" + file + "'",
        out
    );
    EXPECT_EQ(rc, 0) << out;
    return out;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * XML read back * * * * * * * * * * * * * * //

// Each encoding: the piece's counts, the arrays' names, types and
// components, and the values bit-exact (ASCII: shortest round-trip text)
TEST(vtkWriter, xmlReadBackAllFormats)
{
    const sample s;
    tempDir dir;
    for (const auto fmt :
        {vtkWriter::format::ascii, vtkWriter::format::base64,
         vtkWriter::format::appended})
    {
        vtkWriter w(fmt);
        s.fill(w);
        const std::string file = dir/"sample.vtu";
        w.write(file);
        SCOPED_TRACE(int(fmt));

        const auto tags = xmlTags(readFile(file));
        ASSERT_GE(tags.size(), 3u);
        EXPECT_EQ(tags[0].name, "VTKFile");
        EXPECT_EQ(tags[0].attr.at("type"), "UnstructuredGrid");
        bool foundPiece = false;
        for (const auto& t : tags)
        {
            if (t.name != "Piece") continue;
            foundPiece = true;
            EXPECT_EQ(t.attr.at("NumberOfPoints"), "5");
            EXPECT_EQ(t.attr.at("NumberOfCells"), "5");
        }
        EXPECT_TRUE(foundPiece);
        EXPECT_EQ(dataArray(tags, "u").attr.at("NumberOfComponents"), "3");
        EXPECT_EQ(dataArray(tags, "stress").attr.at("NumberOfComponents"), "9");
        EXPECT_EQ(dataArray(tags, "id").attr.at("type"), "Int32");
        EXPECT_EQ(dataArray(tags, "T").attr.at("type"), "Float64");
        EXPECT_EQ(dataArray(tags, "types").attr.at("type"), "UInt8");

        EXPECT_EQ(values<double>(file, "T"), s.T);
        EXPECT_EQ(values<std::int32_t>(file, "id"), s.id);
        EXPECT_EQ(values<std::int32_t>(file, "connectivity"), s.conn);
        EXPECT_EQ(values<std::int32_t>(file, "offsets"), s.offsets);
        EXPECT_EQ(values<double>(file, "TimeValue"), std::vector<double>{0.25});
        const auto pts = values<double>(file, "Points");
        ASSERT_EQ(pts.size(), 15u);
        EXPECT_EQ(pts[3*4 + 0], 1.0);
        EXPECT_EQ(pts[3*3 + 2], 1.0);

        // Full tensor of cell 2, row by row
        const auto st = values<double>(file, "stress");
        ASSERT_EQ(st.size(), 45u);
        const std::vector<double> cell2(st.begin() + 18, st.begin() + 27);
        EXPECT_EQ(cell2, (std::vector<double>{3, 6, 8, 6, 4, 7, 8, 7, 5}));

        EXPECT_FALSE(std::filesystem::exists(file + ".tmp"));
    }
}


// * * * * * * * * * * * * * * * * Real VTK  * * * * * * * * * * * * * * * //

// VTK's own XML reader (python3-vtk) reads each encoding: cell and point
// counts, a point, cell type and vertices, and one value of each array
TEST(vtkWriter, realVtkReadsAllFormats)
{
    if (!havePythonVtk())
    {
        GTEST_SKIP() << "/usr/bin/python3 with the vtk module not found";
    }
    const sample s;
    tempDir dir;
    for (const auto fmt :
        {vtkWriter::format::ascii, vtkWriter::format::base64,
         vtkWriter::format::appended})
    {
        SCOPED_TRACE(int(fmt));
        vtkWriter w(fmt);
        s.fill(w);
        const std::string file = dir/"sample.vtu";
        w.write(file);
        const std::string out = vtkRead(file);
        EXPECT_NE(out.find("cells 5\n"), std::string::npos) << out;
        EXPECT_NE(out.find("points 5\n"), std::string::npos) << out;
        EXPECT_NE(out.find("point3 0.0 0.0 1.0\n"), std::string::npos) << out;
        EXPECT_NE(out.find("type2 5\n"), std::string::npos) << out;
        EXPECT_NE(out.find("cell1 1 2 3 4\n"), std::string::npos) << out;
        // Python's repr of 3*0.1 + 1/3: the same double as written
        EXPECT_NE(out.find("T3 0.6333333333333333\n"), std::string::npos)
            << out;
        EXPECT_NE(out.find("u4 4.0 8.0 -3.5\n"), std::string::npos) << out;
        EXPECT_NE(out.find("id2 11 int\n"), std::string::npos) << out;
        EXPECT_NE
        (
            out.find("stress1 9 2.0 5.0 7.0 5.0 3.0 6.0 7.0 6.0 4.0\n"),
            std::string::npos
        ) << out;
        EXPECT_NE(out.find("material4 104\n"), std::string::npos) << out;
        EXPECT_NE(out.find("time 0.25\n"), std::string::npos) << out;
        EXPECT_EQ(out.find("rror"), std::string::npos) << out;
    }
}

// The 6-component symmetric tensor option: VTK reads 6 components in the
// given order xx yy zz xy yz xz
TEST(vtkWriter, realVtkReadsSymmTensor6)
{
    if (!havePythonVtk())
    {
        GTEST_SKIP() << "/usr/bin/python3 with the vtk module not found";
    }
    const sample s;
    tempDir dir;
    vtkWriter w;
    w.writeSymmTensor6(true);
    s.fill(w);
    const std::string file = dir/"six.vtu";
    w.write(file);
    const std::string out = vtkRead(file);
    EXPECT_NE
    (
        out.find("stress1 6 2.0 3.0 4.0 5.0 6.0 7.0\n"),
        std::string::npos
    ) << out;
}


// * * * * * * * * * * * * * * * * Series  * * * * * * * * * * * * * * * * //

// After each of 3 writes the .pvd lists exactly the files written so far
// with their times, relative to its folder; the .vtu.series the same
TEST(vtkSeriesWriter, pvdListsFilesAndTimesAfterEachWrite)
{
    const sample s;
    tempDir dir;
    std::filesystem::create_directory(dir/"VTK");
    vtkSeriesWriter series(dir/"solid.pvd");
    EXPECT_EQ(series.seriesFile(), dir/"solid.vtu.series");

    vtkWriter w;
    s.fill(w);
    const double times[3] = {0, 0.1, 0.30000000000000004};
    const char* timeText[3] = {"0", "0.1", "0.30000000000000004"};
    for (int i = 0; i < 3; ++i)
    {
        w.setTime(times[i]);
        const std::string vtu = "VTK/solid_" + std::to_string(i) + ".vtu";
        series.write(w, times[i], dir/vtu);

        const auto tags = xmlTags(readFile(dir/"solid.pvd"));
        std::vector<std::string> files, steps;
        for (const auto& t : tags)
        {
            if (t.name == "DataSet")
            {
                files.push_back(t.attr.at("file"));
                steps.push_back(t.attr.at("timestep"));
            }
        }
        ASSERT_EQ(int(files.size()), i + 1);
        for (int k = 0; k <= i; ++k)
        {
            EXPECT_EQ(files[k], "VTK/solid_" + std::to_string(k) + ".vtu");
            EXPECT_EQ(steps[k], timeText[k]);
            EXPECT_TRUE(std::filesystem::exists(dir/files[k]));
        }
        EXPECT_EQ(tags[0].attr.at("type"), "Collection");
    }
    const std::string json = readFile(dir/"solid.vtu.series");
    EXPECT_NE
    (
        json.find
        (
            "{ \"name\" : \"VTK/solid_2.vtu\", "
            "\"time\" : 0.30000000000000004 }"
        ),
        std::string::npos
    ) << json;
    EXPECT_NE
    (
        json.find("\"file-series-version\" : \"1.0\""),
        std::string::npos
    ) << json;

    // The same file again: its time replaced, not listed twice
    series.add(0.5, dir/"VTK/solid_1.vtu");
    ASSERT_EQ(series.entries().size(), 3u);
    EXPECT_EQ(series.entries()[1].first, 0.5);
    EXPECT_FALSE(std::filesystem::exists(dir/"solid.pvd.tmp"));
}

// Real VTK reads every file the series lists (time from the field data)
TEST(vtkSeriesWriter, realVtkReadsSeriesFiles)
{
    if (!havePythonVtk())
    {
        GTEST_SKIP() << "/usr/bin/python3 with the vtk module not found";
    }
    const sample s;
    tempDir dir;
    vtkSeriesWriter series(dir/"run.pvd", false);
    EXPECT_TRUE(series.seriesFile().empty());
    vtkWriter w;
    s.fill(w);
    w.setTime(2.5);
    series.write(w, 2.5, dir/"run_7.vtu");
    const auto tags = xmlTags(readFile(dir/"run.pvd"));
    std::string file;
    for (const auto& t : tags)
    {
        if (t.name == "DataSet") file = t.attr.at("file");
    }
    EXPECT_EQ(file, "run_7.vtu");
    EXPECT_FALSE(std::filesystem::exists(dir/"run.vtu.series"));
    const std::string out = vtkRead(dir/file);
    EXPECT_NE(out.find("cells 5\n"), std::string::npos) << out;
    EXPECT_NE(out.find("time 2.5\n"), std::string::npos) << out;
}


// * * * * * * * * * * * * * * * * Errors  * * * * * * * * * * * * * * * * //

// Sizes and indices are checked; an unwritable path names the file
TEST(vtkWriter, errors)
{
    const sample s;
    vtkWriter w;
    w.setPoints(s.x, s.y, s.z);
    EXPECT_THROW(w.setPoints(s.x, s.y, {0.0}), ioError);
    EXPECT_THROW(w.setCells({0, 1, 5}, 3, vtkWriter::triangle), ioError);
    EXPECT_THROW(w.setCells({0, 1, 2, 3}, 3, vtkWriter::triangle), ioError);
    EXPECT_THROW(w.setCells({0, 1, 2}, {2}, {vtkWriter::triangle}), ioError);
    w.setCells({0, 1, 2, 1, 2, 3}, 3, vtkWriter::triangle);
    EXPECT_EQ(w.nCells(), 2);
    try
    {
        w.addCellData("p", std::vector<double>{1, 2, 3});
        FAIL() << "no error for cell data of the wrong size";
    }
    catch (const ioError& e)
    {
        EXPECT_NE
        (
            std::string(e.what()).find("cell data 'p' has 3 values: allowed 2"),
            std::string::npos
        ) << e.what();
    }
    w.addCellData("p", std::vector<double>{1, 2});
    EXPECT_THROW(w.addCellData("p", std::vector<double>{1, 2}), ioError);
    EXPECT_THROW(w.addPointData("v", s.ux, s.uy, {1.0}), ioError);
    EXPECT_THROW(w.addPointDataInterleaved("q", {1, 2, 3}, 2), ioError);

    try
    {
        w.write("/nonexistent/dir/out.vtu");
        FAIL() << "no error for an unwritable path";
    }
    catch (const ioError& e)
    {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/out.vtu"),
            std::string::npos) << e.what();
    }
}
