/*---------------------------------------------------------------------------*\
  fdemFoam: unit tests of the FDEM mesh input and VTK output

Description
    Tests of fdem::gmshReader: hand-written 2.2 and 4.1 files of one mesh
    (known answer), gmsh-generated meshes in every supported format
    (geometric checks), and bad input (clear ioError, never a crash).

\*---------------------------------------------------------------------------*/

#include "gmshReader.H"
#include "testTools.H"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>

using fdem::conformingMesh;
using fdem::gmshReader;
using fdem::ioError;
using fdemTest::tempDir;
using fdemTest::writeFile;

namespace
{

// One mesh, the unit square (z = 0.5) cut into four triangles about its
// centre, in both formats. Node tags 1 2 9 3 4 5 (2.2) and
// 10 20 90 30 40 50 (4.1): node 9/90 is unused. Triangle A (1 2 5) is in
// groups 10 and 12 (2.2 writes it twice), C is written clockwise, the
// bottom edge is written against the boundary direction, the top edge is
// in groups 2 and 3, the left edge and a point element have no group.

const char* const square22 =
R"($MeshFormat
2.2 0 8
$EndMeshFormat
$PhysicalNames
5
1 1 "bottom"
1 2 "top"
2 10 "matA"
2 12 "coated"
3 99 "unused volume"
$EndPhysicalNames
$Nodes
6
1 0 0 0.5
2 1 0 0.5
9 5 5 0.5
3 1 1 0.5
4 0 1 0.5
5 0.5 0.5 0.5
$EndNodes
$Elements
10
1 15 2 0 1 1
2 1 2 1 1 2 1
3 1 2 2 3 3 4
4 1 2 3 3 3 4
5 1 0 4 1
6 2 2 10 1 1 2 5
7 2 2 12 1 1 2 5
8 2 2 10 2 2 3 5
9 2 2 11 3 3 5 4
10 2 2 11 3 4 1 5
$EndElements
)";

const char* const square41 =
R"($MeshFormat
4.1 0 8
$EndMeshFormat
$PhysicalNames
5
1 1 "bottom"
1 2 "top"
2 10 "matA"
2 12 "coated"
3 99 "unused volume"
$EndPhysicalNames
$Entities
1 3 3 0
1 0 0 0.5 0
1 0 0 0.5 1 0 0.5 1 1 2 1 -2
3 0 1 0.5 1 1 0.5 2 2 3 0
4 0 0 0.5 0 1 0.5 0 0
1 0 0 0.5 1 1 0.5 2 10 12 0
2 0 0 0.5 1 1 0.5 1 10 0
3 0 0 0.5 1 1 0.5 1 11 0
$EndEntities
$Nodes
2 6 10 90
2 1 0 3
10
20
90
0 0 0.5
1 0 0.5
5 5 0.5
2 2 0 3
30
40
50
1 1 0.5
0 1 0.5
0.5 0.5 0.5
$EndNodes
$Elements
7 8 1 10
0 1 15 1
1 10
1 1 1 1
2 20 10
1 3 1 1
3 30 40
1 4 1 1
5 40 10
2 1 2 1
6 10 20 50
2 2 2 1
8 20 30 50
2 3 2 2
9 30 50 40
10 40 10 50
$EndElements
)";


//- The mesh both files must give
conformingMesh expectedSquare()
{
    conformingMesh m;
    m.dim = 2;
    m.x = {0, 1, 1, 0, 0.5};
    m.y = {0, 0, 1, 1, 0.5};
    m.z = {0, 0, 0, 0, 0};
    m.cells = {{0, 1, 4, -1}, {1, 2, 4, -1}, {2, 3, 4, -1}, {3, 0, 4, -1}};
    m.cellGroup = {10, 10, 11, 11};
    m.facets = {{0, 1, -1}, {2, 3, -1}, {2, 3, -1}};
    m.facetGroup = {1, 2, 3};
    m.groupNames =
    {
        {{1, 1}, "bottom"}, {{1, 2}, "top"}, {{1, 3}, "3"},
        {{2, 10}, "matA"}, {{2, 11}, "11"}, {{2, 12}, "coated"},
        {{3, 99}, "unused volume"}
    };
    return m;
}


//- Equality of two meshes, with a readable failure: exact, except that
//  coordinates may differ by tol (gmsh's ASCII formats print 16 digits,
//  binary keeps all 17)
void expectSame
(
    const conformingMesh& a,
    const conformingMesh& b,
    double tol = 0
)
{
    EXPECT_EQ(a.dim, b.dim);
    if (tol == 0)
    {
        EXPECT_EQ(a.x, b.x);
        EXPECT_EQ(a.y, b.y);
        EXPECT_EQ(a.z, b.z);
    }
    else
    {
        ASSERT_EQ(a.nPoints(), b.nPoints());
        ASSERT_EQ(a.z.size(), b.z.size());
        double maxDiff = 0;
        for (int i = 0; i < a.nPoints(); ++i)
        {
            maxDiff = std::max
            (
                {maxDiff, std::abs(a.x[i] - b.x[i]),
                 std::abs(a.y[i] - b.y[i]), std::abs(a.z[i] - b.z[i])}
            );
        }
        EXPECT_LE(maxDiff, tol);
    }
    EXPECT_EQ(a.cells, b.cells);
    EXPECT_EQ(a.cellGroup, b.cellGroup);
    EXPECT_EQ(a.facets, b.facets);
    EXPECT_EQ(a.facetGroup, b.facetGroup);
    EXPECT_EQ(a.groupNames, b.groupNames);
}


//- Message of the ioError that reading fileName throws ("" if none)
std::string readError(const std::string& fileName)
{
    try
    {
        gmshReader::read(fileName);
    }
    catch (const ioError& e)
    {
        return e.what();
    }
    return "";
}


//- Message of the ioError that reading base, with its first 'from'
//  replaced by 'to', written to fileName, throws ("" if none)
std::string editedReadError
(
    const std::string& fileName,
    std::string base,
    const std::string& from,
    const std::string& to
)
{
    const std::size_t at = base.find(from);
    EXPECT_NE(at, std::string::npos) << "'" << from << "' not in the file";
    if (at != std::string::npos) base.replace(at, from.size(), to);
    writeFile(fileName, base);
    return readError(fileName);
}


double cross2(const conformingMesh& m, int a, int b, int c)
{
    return (m.x[b] - m.x[a])*(m.y[c] - m.y[a])
         - (m.x[c] - m.x[a])*(m.y[b] - m.y[a]);
}

std::array<double, 3> sub(const conformingMesh& m, int a, int b)
{
    return {m.x[b] - m.x[a], m.y[b] - m.y[a], m.z[b] - m.z[a]};
}

std::array<double, 3> cross(std::array<double, 3> u, std::array<double, 3> v)
{
    return
    {
        u[1]*v[2] - u[2]*v[1],
        u[2]*v[0] - u[0]*v[2],
        u[0]*v[1] - u[1]*v[0]
    };
}

double dot(std::array<double, 3> u, std::array<double, 3> v)
{
    return u[0]*v[0] + u[1]*v[1] + u[2]*v[2];
}

//- Six times the signed volume of a tetrahedron
double volume6(const conformingMesh& m, const std::array<int, 4>& c)
{
    return dot
    (
        sub(m, c[0], c[1]),
        cross(sub(m, c[0], c[2]), sub(m, c[0], c[3]))
    );
}

bool haveGmsh()
{
    return fdemTest::isExecutable("/usr/bin/gmsh");
}

//- Mesh geo with gmsh into the given format; the output file's name
std::string runGmsh
(
    const tempDir& dir,
    const std::string& geo,
    int dim,
    const std::string& fmt,
    bool binary = false
)
{
    const std::string out =
        dir/("mesh_" + fmt + (binary ? "_bin" : "") + ".msh");
    std::string log;
    const int rc = fdemTest::run
    (
        "/usr/bin/gmsh -" + std::to_string(dim) + " -format " + fmt
      + (binary ? " -bin" : "") + " '" + geo + "' -o '" + out + "'",
        log
    );
    EXPECT_EQ(rc, 0) << log;
    return out;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * Hand-written files  * * * * * * * * * * * * * //

// 2.2: known answer for groups (first tag, 0 for none, an element in two
// groups kept once), orientation (clockwise triangle swapped, boundary
// edge turned outward), dropped unused node, z plane moved to 0, names.
TEST(gmshReader, handWritten22GivesKnownMesh)
{
    tempDir dir;
    writeFile(dir/"square22.msh", square22);
    gmshReader reader(dir/"square22.msh");
    EXPECT_EQ(reader.version(), "2.2");
    EXPECT_FALSE(reader.binary());
    expectSame(reader.mesh(), expectedSquare());
}

// 4.1: same mesh from entities' physical tags and non-contiguous node
// tags (10 20 90 30 40 50) in two node blocks
TEST(gmshReader, handWritten41GivesSameMeshAs22)
{
    tempDir dir;
    writeFile(dir/"square22.msh", square22);
    writeFile(dir/"square41.msh", square41);
    const conformingMesh m22 = gmshReader::read(dir/"square22.msh");
    const conformingMesh m41 = gmshReader::read(dir/"square41.msh");
    expectSame(m41, expectedSquare());
    expectSame(m41, m22);
}

// Windows line ends and extra blank space read the same
TEST(gmshReader, crlfLineEndsReadTheSame)
{
    std::string crlf;
    for (const char c : std::string(square41))
    {
        if (c == '\n') crlf += "  \r\n";
        else crlf += c;
    }
    tempDir dir;
    writeFile(dir/"crlf.msh", crlf);
    expectSame(gmshReader::read(dir/"crlf.msh"), expectedSquare());
}

// Group look-up by name: found, unnamed group by its tag, and a clear
// error that lists the names of that dimension
TEST(gmshReader, groupTagByName)
{
    const conformingMesh m = expectedSquare();
    EXPECT_EQ(gmshReader::groupTag(m, 1, "bottom"), 1);
    EXPECT_EQ(gmshReader::groupTag(m, 1, "top"), 2);
    EXPECT_EQ(gmshReader::groupTag(m, 2, "11"), 11);
    EXPECT_EQ(gmshReader::groupTag(m, 2, "coated"), 12);
    try
    {
        gmshReader::groupTag(m, 1, "left");
        FAIL() << "no error for a missing group";
    }
    catch (const ioError& e)
    {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("'left'"), std::string::npos) << msg;
        EXPECT_NE(msg.find("'bottom' (tag 1)"), std::string::npos) << msg;
        EXPECT_NE(msg.find("'top' (tag 2)"), std::string::npos) << msg;
        EXPECT_EQ(msg.find("matA"), std::string::npos) << msg;
    }
}

// A single clockwise tetrahedron with a labelled face, in 4.1: volume
// made positive by swapping, the face turned to point outwards
TEST(gmshReader, tetrahedronOrientedPositiveFacetOutward)
{
    const char* text =
R"($MeshFormat
4.1 0 8
$EndMeshFormat
$Entities
0 0 1 1
1 0 0 0 1 1 0 1 7 0
1 0 0 0 1 1 1 1 5 0
$EndEntities
$Nodes
1 4 1 4
3 1 0 4
1
2
3
4
0 0 0
0 1 0
1 0 0
0 0 1
$EndNodes
$Elements
2 2 1 2
2 1 2 1
1 1 2 3
3 1 4 1
2 1 2 3 4
$EndElements
)";
    tempDir dir;
    writeFile(dir/"tet.msh", text);
    const conformingMesh m = gmshReader::read(dir/"tet.msh");
    ASSERT_EQ(m.dim, 3);
    ASSERT_EQ(m.nCells(), 1);
    ASSERT_EQ(m.nFacets(), 1);
    EXPECT_EQ(m.cellGroup[0], 5);
    EXPECT_EQ(m.facetGroup[0], 7);
    const auto& c = m.cells[0];
    EXPECT_NEAR(volume6(m, c), 1.0, 1e-15);
    // The face z = 0 must point down (-z)
    const auto& f = m.facets[0];
    const auto n = cross(sub(m, f[0], f[1]), sub(m, f[0], f[2]));
    EXPECT_LT(n[2], 0);
    EXPECT_EQ(m.groupNames.at({3, 5}), "5");
    EXPECT_EQ(m.groupNames.at({2, 7}), "7");
}


// * * * * * * * * * * * * * * gmsh-generated files * * * * * * * * * * * * //

// Unit square meshed by gmsh, read from 2.2, 4.0, 4.1 and binary 4.1: all
// four identical; total area 1, every triangle counter-clockwise, each
// named side's edges sum to length 1 and point outwards
TEST(gmshReader, gmshUnitSquareAllFormats)
{
    if (!haveGmsh()) GTEST_SKIP() << "/usr/bin/gmsh not found";
    tempDir dir;
    const std::string geo = dir/"square.geo";
    writeFile
    (
        geo,
        "Point(1) = {0, 0, 0, 0.1}; Point(2) = {1, 0, 0, 0.1};\n"
        "Point(3) = {1, 1, 0, 0.1}; Point(4) = {0, 1, 0, 0.1};\n"
        "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4};\n"
        "Line(4) = {4, 1};\n"
        "Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};\n"
        "Physical Curve(\"bottom\") = {1};\n"
        "Physical Curve(\"right\") = {2};\n"
        "Physical Curve(\"top\") = {3};\n"
        "Physical Curve(\"left\") = {4};\n"
        "Physical Surface(\"solid\") = {1};\n"
    );

    const conformingMesh m =
        gmshReader::read(runGmsh(dir, geo, 2, "msh22"));
    expectSame(gmshReader::read(runGmsh(dir, geo, 2, "msh40")), m);
    expectSame(gmshReader::read(runGmsh(dir, geo, 2, "msh41")), m);
    {
        gmshReader bin(runGmsh(dir, geo, 2, "msh41", true));
        EXPECT_TRUE(bin.binary());
        expectSame(bin.mesh(), m, 1e-15);
    }

    ASSERT_EQ(m.dim, 2);
    ASSERT_GT(m.nCells(), 100);
    const int solid = gmshReader::groupTag(m, 2, "solid");
    double area = 0;
    int nNonPositive = 0;
    for (int i = 0; i < m.nCells(); ++i)
    {
        const auto& c = m.cells[i];
        const double a2 = cross2(m, c[0], c[1], c[2]);
        area += 0.5*a2;
        nNonPositive += (a2 <= 0);
        EXPECT_EQ(m.cellGroup[i], solid);
    }
    EXPECT_NEAR(area, 1.0, 1e-12);
    EXPECT_EQ(nNonPositive, 0);

    for (const char* side : {"bottom", "right", "top", "left"})
    {
        const int g = gmshReader::groupTag(m, 1, side);
        double length = 0;
        int nInward = 0;
        for (int i = 0; i < m.nFacets(); ++i)
        {
            if (m.facetGroup[i] != g) continue;
            const auto& f = m.facets[i];
            const double dx = m.x[f[1]] - m.x[f[0]];
            const double dy = m.y[f[1]] - m.y[f[0]];
            length += std::hypot(dx, dy);
            // Outward normal (dy, -dx) points away from the centre
            const double mx = 0.5*(m.x[f[0]] + m.x[f[1]]) - 0.5;
            const double my = 0.5*(m.y[f[0]] + m.y[f[1]]) - 0.5;
            nInward += (dy*mx - dx*my <= 0);
        }
        EXPECT_NEAR(length, 1.0, 1e-12) << side;
        EXPECT_EQ(nInward, 0) << side;
    }
}

// Unit cube meshed by gmsh (OpenCASCADE box), read from 2.2 and 4.1 (and
// binary 4.1): identical; total tet volume 1, all positive; each named face's
// triangles sum to area 1, lie on that face and point outwards
TEST(gmshReader, gmshUnitCube)
{
    if (!haveGmsh()) GTEST_SKIP() << "/usr/bin/gmsh not found";
    tempDir dir;
    const std::string geo = dir/"cube.geo";
    writeFile
    (
        geo,
        "SetFactory(\"OpenCASCADE\");\n"
        "Box(1) = {0, 0, 0, 1, 1, 1};\n"
        "Physical Surface(\"xmin\") = {1}; Physical Surface(\"xmax\") = {2};\n"
        "Physical Surface(\"ymin\") = {3}; Physical Surface(\"ymax\") = {4};\n"
        "Physical Surface(\"zmin\") = {5}; Physical Surface(\"zmax\") = {6};\n"
        "Physical Volume(\"solid\") = {1};\n"
        "Mesh.MeshSizeMax = 0.25;\n"
    );
    const conformingMesh m =
        gmshReader::read(runGmsh(dir, geo, 3, "msh41"));
    expectSame(gmshReader::read(runGmsh(dir, geo, 3, "msh22")), m);
    expectSame(gmshReader::read(runGmsh(dir, geo, 3, "msh41", true)), m, 1e-15);

    ASSERT_EQ(m.dim, 3);
    ASSERT_GT(m.nCells(), 100);
    double volume = 0;
    int nNonPositive = 0;
    for (const auto& c : m.cells)
    {
        const double v6 = volume6(m, c);
        volume += v6/6;
        nNonPositive += (v6 <= 0);
    }
    EXPECT_NEAR(volume, 1.0, 1e-12);
    EXPECT_EQ(nNonPositive, 0);

    const char* faces[6] = {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"};
    for (int k = 0; k < 6; ++k)
    {
        const int g = gmshReader::groupTag(m, 2, faces[k]);
        const int axis = k/2;
        const double side = k % 2;
        const double outward = (k % 2) ? 1 : -1;
        const std::vector<double>* coord[3] = {&m.x, &m.y, &m.z};
        double area = 0;
        int nOff = 0, nInward = 0, n = 0;
        for (int i = 0; i < m.nFacets(); ++i)
        {
            if (m.facetGroup[i] != g) continue;
            ++n;
            const auto& f = m.facets[i];
            const auto nrm = cross(sub(m, f[0], f[1]), sub(m, f[0], f[2]));
            area += 0.5*std::sqrt(dot(nrm, nrm));
            nInward += (nrm[axis]*outward <= 0);
            for (int j = 0; j < 3; ++j)
            {
                nOff += std::abs((*coord[axis])[f[j]] - side) > 1e-12;
            }
        }
        EXPECT_GT(n, 0) << faces[k];
        EXPECT_NEAR(area, 1.0, 1e-12) << faces[k];
        EXPECT_EQ(nOff, 0) << faces[k];
        EXPECT_EQ(nInward, 0) << faces[k];
    }
}

// Every prefix of a gmsh binary file either reads (only the whole file
// does) or throws ioError: truncated binary data never crashes
TEST(gmshReader, truncatedBinaryNeverCrashes)
{
    if (!haveGmsh()) GTEST_SKIP() << "/usr/bin/gmsh not found";
    tempDir dir;
    const std::string geo = dir/"square.geo";
    writeFile
    (
        geo,
        "Point(1) = {0, 0, 0, 0.5}; Point(2) = {1, 0, 0, 0.5};\n"
        "Point(3) = {0, 1, 0, 0.5};\n"
        "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 1};\n"
        "Curve Loop(1) = {1, 2, 3}; Plane Surface(1) = {1};\n"
        "Physical Curve(\"bottom\") = {1};\n"
        "Physical Surface(\"solid\") = {1};\n"
    );
    const std::string full =
        fdemTest::readFile(runGmsh(dir, geo, 2, "msh41", true));
    ASSERT_GT(full.size(), 200u);
    const std::string cut = dir/"cut.msh";
    int nRead = 0, nError = 0;
    for (std::size_t n = 0; n < full.size(); ++n)
    {
        writeFile(cut, full.substr(0, n));
        try
        {
            gmshReader::read(cut);
            ++nRead;
        }
        catch (const ioError& e)
        {
            ++nError;
            EXPECT_NE(std::string(e.what()).find(cut), std::string::npos);
        }
    }
    // Only prefixes that end within the final "$EndElements\n" whitespace
    EXPECT_LE(nRead, 1);
    EXPECT_GE(nError, int(full.size()) - 1);
}

// Every single byte of a gmsh binary file inverted in turn: the reader
// reads it (a changed coordinate) or throws ioError, nothing else
TEST(gmshReader, corruptedBinaryNeverCrashes)
{
    if (!haveGmsh()) GTEST_SKIP() << "/usr/bin/gmsh not found";
    tempDir dir;
    const std::string geo = dir/"square.geo";
    writeFile
    (
        geo,
        "Point(1) = {0, 0, 0, 0.5}; Point(2) = {1, 0, 0, 0.5};\n"
        "Point(3) = {0, 1, 0, 0.5};\n"
        "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 1};\n"
        "Curve Loop(1) = {1, 2, 3}; Plane Surface(1) = {1};\n"
        "Physical Curve(\"bottom\") = {1};\n"
        "Physical Surface(\"solid\") = {1};\n"
    );
    const std::string full =
        fdemTest::readFile(runGmsh(dir, geo, 2, "msh41", true));
    const std::string bad = dir/"bad.msh";
    int nError = 0;
    for (std::size_t n = 0; n < full.size(); ++n)
    {
        std::string text = full;
        text[n] = char(~text[n]);
        writeFile(bad, text);
        try
        {
            gmshReader::read(bad);
        }
        catch (const ioError&)
        {
            ++nError;
        }
    }
    EXPECT_GT(nError, 0);
}


// * * * * * * * * * * * * * * * * Bad input  * * * * * * * * * * * * * * * //

// A coordinate that is not a finite number (NaN, inf): names the file,
// the line, the node and the coordinate (it crashed the solver with a
// floating-point trap in the elements' geometry), in both formats
TEST(gmshReader, nonFiniteCoordinateError)
{
    tempDir dir;
    const std::string file = dir/"nan.msh";
    const std::string msg =
        editedReadError(file, square22, "\n3 1 1 0.5", "\n3 1 nan 0.5");
    EXPECT_NE
    (
        msg.find(file + " line 17: node 3 coordinate y = nan: allowed finite"
            " numbers"),
        std::string::npos
    ) << msg;

    const std::string msg2 =
        editedReadError(file, square41, "\n0 1 0.5", "\n0 1 -inf");
    EXPECT_NE
    (
        msg2.find("node 40 coordinate z = -inf: allowed finite numbers"),
        std::string::npos
    ) << msg2;
}


// Missing file: names the file and what is allowed
TEST(gmshReader, missingFileError)
{
    const std::string msg = readError("/nonexistent/dir/mesh.msh");
    EXPECT_NE(msg.find("/nonexistent/dir/mesh.msh"), std::string::npos) << msg;
    EXPECT_NE(msg.find("allowed an existing, readable"), std::string::npos)
        << msg;
}

// $Nodes cut off in the middle of a node: names the file, the line and
// what was expected
TEST(gmshReader, truncatedNodesError)
{
    tempDir dir;
    const std::string text(square22);
    const std::string file = dir/"truncated.msh";
    writeFile(file, text.substr(0, text.find("5 0.5 0.5") + 5));
    const std::string msg = readError(file);
    EXPECT_NE
    (
        msg.find(file + " line 19: unexpected end of file: expected node y"),
        std::string::npos
    ) << msg;
}

// $Nodes with a count larger than the entries: the $EndNodes is found
// where a node tag was expected
TEST(gmshReader, wrongNodeCountError)
{
    tempDir dir;
    std::string text(square22);
    text.replace(text.find("$Nodes\n6"), 8, "$Nodes\n7");
    const std::string file = dir/"count.msh";
    writeFile(file, text);
    const std::string msg = readError(file);
    EXPECT_NE
    (
        msg.find
        (
            file + " line 20: expected node tag (an integer), found "
            "'$EndNodes'"
        ),
        std::string::npos
    ) << msg;

    // ... and a smaller one: $EndNodes expected where a node is
    text = square22;
    text.replace(text.find("$Nodes\n6"), 8, "$Nodes\n5");
    writeFile(file, text);
    const std::string msg2 = readError(file);
    EXPECT_NE(msg2.find(file + " line 19: expected $EndNodes, found '5'"),
        std::string::npos) << msg2;
}

// A hexahedron (type 5): names file, line, type and the allowed types
TEST(gmshReader, unsupportedElementTypeError)
{
    tempDir dir;
    std::string text(square22);
    text.replace(text.find("5 1 0 4 1"), 9, "5 5 0 1 2 3 4 1 2 3 4");
    const std::string file = dir/"hex.msh";
    writeFile(file, text);
    const std::string msg = readError(file);
    EXPECT_NE
    (
        msg.find
        (
            file + " line 27: element type 5 (hexahedron) not supported: "
            "allowed 1 (line), 2 (triangle), 4 (tetrahedron), 15 (point)"
        ),
        std::string::npos
    ) << msg;

    // Same in 4.1, a second-order triangle block
    text = square41;
    text.replace(text.find("2 3 2 2\n"), 8, "2 3 9 2\n");
    writeFile(file, text);
    const std::string msg2 = readError(file);
    EXPECT_NE(msg2.find(file + " line "), std::string::npos) << msg2;
    EXPECT_NE
    (
        msg2.find
        (
            "element type 9 (6-node triangle) not supported: "
            "allowed 1 (line)"
        ),
        std::string::npos
    ) << msg2;
}

// Unknown version, binary 2.2, not a mesh file at all
TEST(gmshReader, unknownVersionAndFormatErrors)
{
    tempDir dir;
    const std::string file = dir/"version.msh";
    std::string msg = editedReadError(file, square22, "2.2 0 8", "3.0 0 8");
    EXPECT_NE(msg.find(file + " line 2: format version 3.0 not supported: "
        "allowed 2.2, 4.0, 4.1"), std::string::npos) << msg;

    msg = editedReadError(file, square22, "2.2 0 8", "2.2 1 8");
    EXPECT_NE(msg.find(file + " line 2: binary format 2.2 not supported: "
        "allowed ASCII 2.2, 4.0, 4.1 or binary 4.1"), std::string::npos) << msg;

    writeFile(file, "solid cube\nfacet normal 0 0 1\n");
    msg = readError(file);
    EXPECT_NE(msg.find(file + " line 1: expected $MeshFormat, found 'solid': "
        "allowed gmsh .msh format 2.2, 4.0 or 4.1"), std::string::npos) << msg;

    writeFile(file, "");
    msg = readError(file);
    EXPECT_NE(msg.find("an empty file"), std::string::npos) << msg;
}

// Inconsistent content: an undefined node, a 2D mesh off the x-y plane, a
// degenerate triangle, a 4.1 $Nodes header disagreeing with its blocks
TEST(gmshReader, inconsistentContentErrors)
{
    tempDir dir;
    const std::string file = dir/"bad.msh";
    std::string msg = editedReadError
    (
        file, square22, "8 2 2 10 2 2 3 5", "8 2 2 10 2 2 3 7"
    );
    EXPECT_NE(msg.find(file + " line 30: element refers to node tag 7: "
        "allowed only tags defined in $Nodes"), std::string::npos) << msg;

    msg = editedReadError(file, square22, "5 0.5 0.5 0.5", "5 0.5 0.5 0.7");
    EXPECT_NE(msg.find("not in the x-y plane: z ranges from 0.5 to 0.7: "
        "allowed only constant z"), std::string::npos) << msg;

    msg = editedReadError(file, square22, "5 0.5 0.5 0.5", "5 0.5 0 0.5");
    EXPECT_NE(msg.find(file + " line 28: triangle of zero area"),
        std::string::npos) << msg;

    msg = editedReadError(file, square41, "2 6 10 90", "2 7 10 90");
    EXPECT_NE(msg.find("$Nodes header gives 7 nodes but the blocks hold 6"),
        std::string::npos) << msg;
}

// Every prefix of the hand-written 4.1 and 2.2 files reads or throws
// ioError naming the file (no crash, no other exception)
TEST(gmshReader, truncatedAsciiNeverCrashes)
{
    tempDir dir;
    const std::string cut = dir/"cut.msh";
    for (const char* text : {square41, square22})
    {
        const std::string full(text);
        int nRead = 0;
        for (std::size_t n = 0; n < full.size(); ++n)
        {
            writeFile(cut, full.substr(0, n));
            try
            {
                gmshReader::read(cut);
                ++nRead;
            }
            catch (const ioError& e)
            {
                EXPECT_NE(std::string(e.what()).find(cut), std::string::npos);
            }
        }
        // Only the prefix that stops right after "$EndElements"
        EXPECT_EQ(nRead, 1);
    }
}


// A Physical Point: kept as its mesh point and group (the square's
// centre, node tag 5, mesh point 4 after the unused node 9 is dropped);
// one on a node no cell uses is an error that names it
TEST(gmshReader, physicalPointKeptAndCheckedOnTheMesh)
{
    tempDir dir;
    const std::string file = dir/"point.msh";
    std::string text(square22);
    text.replace(text.find("$PhysicalNames\n5\n"), 17,
        "$PhysicalNames\n6\n0 7 \"probe\"\n");
    text.replace(text.find("1 15 2 0 1 1"), 12, "1 15 2 7 1 5");
    writeFile(file, text);
    const conformingMesh m = gmshReader::read(file);
    ASSERT_EQ(m.groupPoints.size(), 1u);
    EXPECT_EQ(m.groupPointTags[0], 7);
    const int p = m.groupPoints[0];
    EXPECT_DOUBLE_EQ(m.x[p], 0.5);
    EXPECT_DOUBLE_EQ(m.y[p], 0.5);
    EXPECT_EQ(m.groupNames.at({0, 7}), "probe");

    text.replace(text.find("1 15 2 7 1 5"), 12, "1 15 2 7 1 9");
    writeFile(file, text);
    const std::string msg = readError(file);
    EXPECT_NE(msg.find("physical point group 'probe' is on no cell's vertex"),
        std::string::npos) << msg;
}


// A file that is not .msh goes through the gmsh program (in its own
// process) and then the checks here: the unit square written by gmsh as
// UNV and as INRIA .mesh reads as the msh 4.1 mesh does (the same cells,
// area 1 to 1e-12; UNV keeps the groups and their names, .mesh neither:
// gmsh reads its references as elementary entities, so no facet carries
// a group);
// a UNV file cut in half is an ioError naming it and quoting gmsh, and a
// missing one says so
TEST(gmshReader, otherFormatsThroughGmsh)
{
    if (!haveGmsh()) GTEST_SKIP() << "/usr/bin/gmsh not found";
    tempDir dir;
    const std::string geo = dir/"square.geo";
    writeFile
    (
        geo,
        "Point(1) = {0, 0, 0, 0.1}; Point(2) = {1, 0, 0, 0.1};\n"
        "Point(3) = {1, 1, 0, 0.1}; Point(4) = {0, 1, 0, 0.1};\n"
        "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4};\n"
        "Line(4) = {4, 1};\n"
        "Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};\n"
        "Physical Curve(\"bottom\") = {1};\n"
        "Physical Surface(\"solid\") = {1};\n"
    );
    const conformingMesh ref = gmshReader::read(runGmsh(dir, geo, 2, "msh41"));
    const auto area = [](const conformingMesh& m)
    {
        double a = 0;
        for (const auto& c : m.cells) a += 0.5*cross2(m, c[0], c[1], c[2]);
        return a;
    };
    for (const std::string fmt : {"unv", "mesh"})
    {
        SCOPED_TRACE(fmt);
        const std::string file = dir/("square." + fmt);
        std::string log;
        ASSERT_EQ(fdemTest::run("/usr/bin/gmsh -2 -format " + fmt + " '" + geo
            + "' -o '" + file + "'", log), 0) << log;
        const conformingMesh m = gmshReader::read(file);
        EXPECT_EQ(m.dim, 2);
        EXPECT_EQ(m.nCells(), ref.nCells());
        EXPECT_NEAR(area(m), 1, 1e-12);
        if (fmt == "unv")
        {
            EXPECT_EQ(m.facets.size(), ref.facets.size());
            EXPECT_NO_THROW(gmshReader::groupTag(m, 2, "solid"));
            EXPECT_NO_THROW(gmshReader::groupTag(m, 1, "bottom"));
        }

        if (fmt == "unv")
        {
            const std::string text = fdemTest::readFile(file);
            const std::string cut = dir/"cut.unv";
            writeFile(cut, text.substr(0, text.size()/2));
            const std::string msg = readError(cut);
            EXPECT_NE(msg.find(cut), std::string::npos) << msg;
            EXPECT_NE(msg.find("gmsh"), std::string::npos) << msg;
            const std::string none = readError(dir/"none.unv");
            EXPECT_NE(none.find("cannot open the file"), std::string::npos) << none;
        }
    }
}
