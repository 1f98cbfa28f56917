/*---------------------------------------------------------------------------*\
  fdemFoam: mesh input and VTK output (plain C++17, no OpenFOAM headers)

\*---------------------------------------------------------------------------*/

#include "vtkSeriesWriter.H"
#include "atomicFile.H"
#include "xmlText.H"

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace fdem
{

namespace
{

using xmlText::number;

std::string jsonEscape(const std::string& s)
{
    std::string r;
    for (const char c : s)
    {
        if (c == '"' || c == '\\') r += '\\';
        r += c;
    }
    return r;
}

//- Write text to file via file.tmp and a rename: never half a file
void writeWhole(const std::string& file, const std::string& text)
{
    writeAtomically(file, [&](std::ostream& os) { os << text; });
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

vtkSeriesWriter::vtkSeriesWriter
(
    const std::string& pvdFile,
    bool writeSeriesJson
)
:
    pvdFile_(pvdFile)
{
    if (writeSeriesJson)
    {
        std::string base = pvdFile;
        if (base.size() > 4 && base.compare(base.size() - 4, 4, ".pvd") == 0)
        {
            base.resize(base.size() - 4);
        }
        seriesFile_ = base + ".vtu.series";
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void vtkSeriesWriter::add(double t, const std::string& vtuFile)
{
    namespace fs = std::filesystem;

    // Relative to the .pvd's folder, so the series can be moved as a whole
    const fs::path dir = fs::absolute(fs::path(pvdFile_)).parent_path();
    const fs::path vtu = fs::absolute(fs::path(vtuFile)).lexically_normal();
    std::string rel = vtu.lexically_relative(dir.lexically_normal())
        .generic_string();
    if (rel.empty())
    {
        rel = vtu.generic_string();
    }

    bool found = false;
    for (auto& e : entries_)
    {
        if (e.second == rel)
        {
            e.first = t;
            found = true;
        }
    }
    if (!found)
    {
        entries_.emplace_back(t, rel);
    }
    update();
}


void vtkSeriesWriter::write
(
    const vtkWriter& writer,
    double t,
    const std::string& vtuFile
)
{
    writer.write(vtuFile);
    add(t, vtuFile);
}


void vtkSeriesWriter::update() const
{
    std::string pvd =
        "<?xml version=\"1.0\"?>\n"
        "<VTKFile type=\"Collection\" version=\"0.1\">\n"
        "  <Collection>\n";
    for (const auto& e : entries_)
    {
        pvd += "    <DataSet timestep=\"" + number(e.first)
            + "\" group=\"\" part=\"0\" file=\"" + xmlText::escape(e.second)
            + "\"/>\n";
    }
    pvd += "  </Collection>\n</VTKFile>\n";
    writeWhole(pvdFile_, pvd);

    if (!seriesFile_.empty())
    {
        std::string json =
            "{\n  \"file-series-version\" : \"1.0\",\n  \"files\" : [\n";
        for (std::size_t i = 0; i < entries_.size(); ++i)
        {
            json += "    { \"name\" : \"" + jsonEscape(entries_[i].second)
                + "\", \"time\" : " + number(entries_[i].first) + " }"
                + (i + 1 < entries_.size() ? ",\n" : "\n");
        }
        json += "  ]\n}\n";
        writeWhole(seriesFile_, json);
    }
}

} // End namespace fdem

// ************************************************************************* //
