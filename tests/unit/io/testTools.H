/*---------------------------------------------------------------------------*\
  fdemFoam: unit tests of the FDEM mesh input and VTK output

Description
    Helpers shared by the io tests: a temporary folder removed at the
    end, whole-file read/write, running a command, and a minimal XML tag
    scanner (enough to read back what vtkWriter writes).

\*---------------------------------------------------------------------------*/

#ifndef fdem_ioTestTools_H
#define fdem_ioTestTools_H

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace fdemTest
{

//- A fresh folder under /tmp, removed with its contents on destruction
class tempDir
{
    std::filesystem::path path_;

public:

    tempDir()
    {
        std::string tmpl =
            (std::filesystem::temp_directory_path()/"fdemIOTests-XXXXXX")
            .string();
        if (!mkdtemp(tmpl.data()))
        {
            throw std::runtime_error("cannot create " + tmpl);
        }
        path_ = tmpl;
    }

    ~tempDir()
    {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }

    tempDir(const tempDir&) = delete;
    tempDir& operator=(const tempDir&) = delete;

    std::string operator/(const std::string& name) const
    {
        return (path_/name).string();
    }

    std::string str() const { return path_.string(); }
};


inline std::string readFile(const std::string& file)
{
    std::ifstream is(file, std::ios::binary);
    std::ostringstream ss;
    ss << is.rdbuf();
    return ss.str();
}

inline void writeFile(const std::string& file, const std::string& text)
{
    std::ofstream os(file, std::ios::binary);
    os << text;
}

inline bool isExecutable(const std::string& file)
{
    namespace fs = std::filesystem;
    std::error_code ec;
    return fs::is_regular_file(file, ec)
        && (fs::status(file, ec).permissions() & fs::perms::owner_exec)
           != fs::perms::none;
}

//- Run a shell command; return its exit status and output (both streams)
inline int run(const std::string& command, std::string& output)
{
    output.clear();
    FILE* p = popen((command + " 2>&1").c_str(), "r");
    if (!p) return -1;
    char buf[4096];
    std::size_t n;
    while ((n = fread(buf, 1, sizeof(buf), p)) > 0)
    {
        output.append(buf, n);
    }
    const int status = pclose(p);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}


//- One XML start tag: its name, attributes, and the text after it up to
//  the next '<' (the inline content of a DataArray)
struct xmlTag
{
    std::string name;
    std::map<std::string, std::string> attr;
    std::string text;
};

//- All start tags of an XML text, in order, up to <AppendedData> (whose
//  raw content is not XML). Attribute values are taken as written.
inline std::vector<xmlTag> xmlTags(const std::string& xml)
{
    std::vector<xmlTag> tags;
    std::size_t p = 0;
    while ((p = xml.find('<', p)) != std::string::npos)
    {
        ++p;
        if (p >= xml.size() || xml[p] == '/' || xml[p] == '?') continue;
        const std::size_t end = xml.find('>', p);
        if (end == std::string::npos) break;
        std::string body = xml.substr(p, end - p);
        if (!body.empty() && body.back() == '/') body.pop_back();

        xmlTag t;
        std::size_t q = body.find_first_of(" \t\n");
        t.name = body.substr(0, q);
        while (q != std::string::npos)
        {
            const std::size_t eq = body.find('=', q);
            if (eq == std::string::npos) break;
            const std::size_t k0 = body.find_first_not_of(" \t\n", q);
            const std::string key = body.substr(k0, eq - k0);
            const std::size_t v0 = body.find('"', eq) + 1;
            const std::size_t v1 = body.find('"', v0);
            t.attr[key] = body.substr(v0, v1 - v0);
            q = v1 + 1;
        }
        const std::size_t next = xml.find('<', end);
        t.text = xml.substr(end + 1, next - end - 1);
        tags.push_back(t);
        if (t.name == "AppendedData") break;
        p = end;
    }
    return tags;
}

//- The DataArray tag with the given Name (throws if absent)
inline xmlTag dataArray
(
    const std::vector<xmlTag>& tags,
    const std::string& name
)
{
    for (const xmlTag& t : tags)
    {
        if (t.name == "DataArray" && t.attr.count("Name")
         && t.attr.at("Name") == name)
        {
            return t;
        }
    }
    throw std::runtime_error("no DataArray named " + name);
}

//- Decode base64 (no whitespace inside a run; '=' padding ends a run)
inline std::string base64Decode(const std::string& s)
{
    std::string out;
    unsigned v = 0;
    int bits = 0;
    for (const char c : s)
    {
        int d;
        if (c >= 'A' && c <= 'Z') d = c - 'A';
        else if (c >= 'a' && c <= 'z') d = c - 'a' + 26;
        else if (c >= '0' && c <= '9') d = c - '0' + 52;
        else if (c == '+') d = 62;
        else if (c == '/') d = 63;
        else if (c == '=') { v = 0; bits = 0; continue; }
        else continue;
        v = (v << 6) | unsigned(d);
        bits += 6;
        if (bits >= 8)
        {
            bits -= 8;
            out += char((v >> bits) & 0xff);
        }
    }
    return out;
}

} // End namespace fdemTest

#endif
