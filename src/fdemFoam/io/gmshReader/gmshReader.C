/*---------------------------------------------------------------------------*\
  fdemFoam: mesh input and VTK output (plain C++17, no OpenFOAM headers)

Description
    gmsh .msh reader: a tokenizer over the whole file (which keeps line
    numbers for error messages and also reads binary data), parsers for
    the 2.2 / 4.0 / 4.1 sections into raw node and element lists, and one
    assembly step that turns those into the conformingMesh.

\*---------------------------------------------------------------------------*/

#include "gmshReader.H"

#include <cerrno>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace fdem
{

namespace
{

// * * * * * * * * * * * * * * * Element types  * * * * * * * * * * * * * * //

const char* const allowedTypes =
    "allowed 1 (line), 2 (triangle), 4 (tetrahedron), 15 (point)";

//- Number of nodes of a supported element type, -1 if not supported
int nTypeNodes(long type)
{
    switch (type)
    {
        case 1: return 2;
        case 2: return 3;
        case 4: return 4;
        case 15: return 1;
        default: return -1;
    }
}

//- Dimension of a supported element type
int typeDim(int type)
{
    switch (type)
    {
        case 1: return 1;
        case 2: return 2;
        case 4: return 3;
        default: return 0;
    }
}

//- Shortest text that reads back to the same double
std::string number(double v)
{
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof(buf), v);
    return std::string(buf, r.ptr);
}


//- Name of a gmsh element type, for error messages only
std::string typeName(long type)
{
    static const std::map<long, const char*> names =
    {
        {1, "line"}, {2, "triangle"}, {3, "quadrangle"}, {4, "tetrahedron"},
        {5, "hexahedron"}, {6, "prism"}, {7, "pyramid"},
        {8, "3-node line"}, {9, "6-node triangle"}, {10, "9-node quadrangle"},
        {11, "10-node tetrahedron"}, {12, "27-node hexahedron"},
        {13, "18-node prism"}, {14, "14-node pyramid"}, {15, "point"},
        {16, "8-node quadrangle"}, {17, "20-node hexahedron"}
    };
    const auto it = names.find(type);
    return it == names.end() ? "unknown" : it->second;
}


// * * * * * * * * * * * * * * * Raw file content * * * * * * * * * * * * * //

//- Elements of one type and one set of physical groups
struct elementBlock
{
    int type = 0;

    //- 4.x: the entity, whose physical tags apply (resolved at the end)
    int entityDim = -1;
    long entityTag = 0;

    //- Physical tags (2.2: filled directly)
    std::vector<int> physicals;

    //- Node tags, nTypeNodes(type) per element
    std::vector<long> nodes;

    //- Where each element is in the file, for error messages
    std::vector<long> where;
};

struct rawMesh
{
    std::vector<long> nodeTags;
    std::vector<double> x, y, z;
    std::vector<elementBlock> blocks;
    std::map<std::pair<int, int>, std::string> names;

    //- Physical tags of each entity by (dimension, tag)
    std::map<std::pair<int, long>, std::vector<int>> entityPhysicals;
};


// * * * * * * * * * * * * * * * * Tokenizer  * * * * * * * * * * * * * * * //

class tokenizer
{
    const std::string& fileName_;
    const std::string& buf_;
    std::size_t pos_ = 0;
    long line_ = 1;

    //- Position and line of the last token, for messages
    std::size_t tokPos_ = 0;
    long tokLine_ = 1;

    //- Whether the current section is binary (messages give byte offsets)
    bool inBinary_ = false;

public:

    tokenizer(const std::string& fileName, const std::string& buf)
    :
        fileName_(fileName),
        buf_(buf)
    {}

    //- Message prefix at the last token
    std::string where() const
    {
        return inBinary_
          ? fileName_ + " byte " + std::to_string(tokPos_) + ": "
          : ioError::where(fileName_, tokLine_);
    }

    //- Location code of the last token (line, or -1 - byte offset)
    long location() const
    {
        return inBinary_ ? -1 - long(tokPos_) : tokLine_;
    }

    std::string where(long location) const
    {
        return location < 0
          ? fileName_ + " byte " + std::to_string(-1 - location) + ": "
          : ioError::where(fileName_, location);
    }

    [[noreturn]] void fail(const std::string& message) const
    {
        throw ioError(where() + message);
    }

    void setBinary(bool b) { inBinary_ = b; }

    static bool isSpace(char c)
    {
        return std::isspace(static_cast<unsigned char>(c));
    }

    //- Next whitespace-separated token; empty at end of file
    std::string_view token()
    {
        while (pos_ < buf_.size() && isSpace(buf_[pos_]))
        {
            if (buf_[pos_] == '\n') ++line_;
            ++pos_;
        }
        tokPos_ = pos_;
        tokLine_ = line_;
        const std::size_t start = pos_;
        while (pos_ < buf_.size() && !isSpace(buf_[pos_]))
        {
            ++pos_;
        }
        return std::string_view(buf_).substr(start, pos_ - start);
    }

    //- Token that must be there
    std::string_view needToken(const char* what)
    {
        const std::string_view t = token();
        if (t.empty())
        {
            fail(std::string("unexpected end of file: expected ") + what);
        }
        return t;
    }

    static std::string quote(std::string_view t)
    {
        return "'" + std::string(t.substr(0, 40)) + "'";
    }

    //- Integer token
    long integer(const char* what)
    {
        const std::string_view t = needToken(what);
        long v = 0;
        const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
        if (r.ec != std::errc() || r.ptr != t.data() + t.size())
        {
            fail
            (
                std::string("expected ") + what + " (an integer), found "
              + quote(t)
            );
        }
        return v;
    }

    //- Non-negative integer token (a count)
    long count(const char* what)
    {
        const long v = integer(what);
        // Each entry takes at least two characters: a count beyond that
        // is a corrupt file, caught before allocating for it
        if (v < 0 || std::size_t(v) > (buf_.size() - pos_)/2 + 1)
        {
            fail
            (
                std::string(what) + " " + std::to_string(v)
              + " impossible: allowed 0 to what the rest of the file holds"
            );
        }
        return v;
    }

    //- Floating point token
    double real(const char* what)
    {
        const std::string_view t = needToken(what);
        double v = 0;
        const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
        if (r.ec != std::errc() || r.ptr != t.data() + t.size())
        {
            fail
            (
                std::string("expected ") + what + " (a number), found "
              + quote(t)
            );
        }
        return v;
    }

    //- The given token, else an error naming what was found
    void expect(const std::string& word)
    {
        const std::string_view t = token();
        if (t != word)
        {
            fail
            (
                "expected " + word + ", found "
              + (t.empty() ? std::string("end of file") : quote(t))
              + (word.rfind("$End", 0) == 0
                  ? " (count in the section header wrong?)" : "")
            );
        }
    }

    //- A double-quoted string (may contain blanks), after the whitespace
    std::string quoted(const char* what)
    {
        needToken(what);
        pos_ = tokPos_;
        if (buf_[pos_] != '"')
        {
            fail(std::string("expected ") + what + " in double quotes");
        }
        const std::size_t end = buf_.find_first_of("\"\n", pos_ + 1);
        if (end == std::string::npos || buf_[end] != '"')
        {
            fail(std::string("unterminated ") + what);
        }
        std::string s = buf_.substr(pos_ + 1, end - pos_ - 1);
        pos_ = end + 1;
        return s;
    }

    //- Skip past the single newline that ends a header line (binary data
    //  starts right after it)
    void skipLineEnd()
    {
        while (pos_ < buf_.size() && buf_[pos_] != '\n') ++pos_;
        if (pos_ < buf_.size())
        {
            ++pos_;
            ++line_;
        }
    }

    //- Skip to after the line "$End<name>"
    void skipSection(const std::string& name)
    {
        const std::string end = "$End" + name;
        std::size_t p = pos_;
        for (;;)
        {
            p = buf_.find(end, p);
            if (p == std::string::npos)
            {
                fail("section $" + name + " has no " + end);
            }
            if (p == 0 || buf_[p - 1] == '\n' || buf_[p - 1] == '\r') break;
            ++p;
        }
        line_ += long(std::count(buf_.begin() + pos_, buf_.begin() + p, '\n'));
        pos_ = p + end.size();
    }

    //- Binary value of type T (native byte order, checked at $MeshFormat)
    template<class T>
    T binary(const char* what)
    {
        tokPos_ = pos_;
        if (buf_.size() - pos_ < sizeof(T))
        {
            fail(std::string("unexpected end of file: expected ") + what);
        }
        T v;
        std::memcpy(&v, buf_.data() + pos_, sizeof(T));
        pos_ += sizeof(T);
        return v;
    }

    //- Binary count (size_t) checked against the bytes left, each entry
    //  taking at least bytesEach
    long binaryCount(const char* what, std::size_t bytesEach)
    {
        const std::uint64_t v = binary<std::uint64_t>(what);
        if (v > (buf_.size() - pos_)/bytesEach)
        {
            fail
            (
                std::string(what) + " " + std::to_string(v)
              + " impossible: allowed 0 to what the rest of the file holds"
            );
        }
        return long(v);
    }

    //- Binary int
    long binaryInt(const char* what)
    {
        return binary<std::int32_t>(what);
    }
};


// * * * * * * * * * * * * * * * Section parsers  * * * * * * * * * * * * * //

void readPhysicalNames(tokenizer& tok, rawMesh& raw)
{
    const long n = tok.count("number of physical names");
    for (long i = 0; i < n; ++i)
    {
        const int dim = int(tok.integer("physical dimension"));
        if (dim < 0 || dim > 3)
        {
            tok.fail
            (
                "physical dimension " + std::to_string(dim)
              + " not valid: allowed 0, 1, 2, 3"
            );
        }
        const int tag = int(tok.integer("physical tag"));
        raw.names[{dim, tag}] = tok.quoted("physical name");
    }
    tok.expect("$EndPhysicalNames");
}


void readEntities(tokenizer& tok, rawMesh& raw, int minor, bool binary)
{
    long n[4];
    for (int d = 0; d < 4; ++d)
    {
        n[d] = binary
          ? tok.binaryCount("number of entities", 4)
          : tok.count("number of entities");
    }
    for (int d = 0; d < 4; ++d)
    {
        for (long i = 0; i < n[d]; ++i)
        {
            const long tag =
                binary ? tok.binaryInt("entity tag")
              : tok.integer("entity tag");

            // 4.1 points: x y z; all else a bounding box
            const int nBox = (d == 0 && minor == 1) ? 3 : 6;
            for (int k = 0; k < nBox; ++k)
            {
                binary
                  ? tok.binary<double>("entity coordinate")
                  : tok.real("entity coordinate");
            }

            const long nPhys =
                binary ? tok.binaryCount("number of physical tags", 4)
              : tok.count("number of physical tags");
            std::vector<int>& phys = raw.entityPhysicals[{d, tag}];
            phys.clear();
            for (long k = 0; k < nPhys; ++k)
            {
                phys.push_back
                (
                    int
                    (
                        binary ? tok.binaryInt("physical tag")
                      : tok.integer("physical tag")
                    )
                );
            }

            if (d > 0)
            {
                const long nBound =
                    binary ? tok.binaryCount("number of bounding entities", 4)
                  : tok.count("number of bounding entities");
                for (long k = 0; k < nBound; ++k)
                {
                    binary
                      ? tok.binaryInt("bounding entity tag")
                      : tok.integer("bounding entity tag");
                }
            }
        }
    }
    tok.setBinary(false);
    tok.expect("$EndEntities");
}


//- A node's coordinate k (0, 1, 2: x, y, z): a finite number (a NaN or
//  an infinity reached the elements' geometry as a floating-point trap)
double nodeCoordinate
(
    tokenizer& tok,
    const bool binary,
    const long tag,
    const int k,
    const char* what
)
{
    const double v = binary ? tok.binary<double>(what) : tok.real(what);
    if (!std::isfinite(v))
    {
        tok.fail
        (
            "node " + std::to_string(tag) + " coordinate "
          + std::string(1, "xyz"[k]) + " = "
          + (std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf"))
          + ": allowed finite numbers"
        );
    }
    return v;
}


void readNodes2(tokenizer& tok, rawMesh& raw)
{
    const long n = tok.count("number of nodes");
    raw.nodeTags.reserve(raw.nodeTags.size() + n);
    for (long i = 0; i < n; ++i)
    {
        const long tag = tok.integer("node tag");
        raw.nodeTags.push_back(tag);
        raw.x.push_back(nodeCoordinate(tok, false, tag, 0, "node x"));
        raw.y.push_back(nodeCoordinate(tok, false, tag, 1, "node y"));
        raw.z.push_back(nodeCoordinate(tok, false, tag, 2, "node z"));
    }
    tok.expect("$EndNodes");
}


void readNodes4(tokenizer& tok, rawMesh& raw, int minor, bool binary)
{
    long nBlocks, nNodes;
    if (binary)
    {
        nBlocks = tok.binaryCount("number of node blocks", 4);
        nNodes = tok.binaryCount("number of nodes", 8);
        tok.binary<std::uint64_t>("minimum node tag");
        tok.binary<std::uint64_t>("maximum node tag");
    }
    else
    {
        nBlocks = tok.count("number of node blocks");
        nNodes = tok.count("number of nodes");
        if (minor == 1)
        {
            tok.integer("minimum node tag");
            tok.integer("maximum node tag");
        }
    }
    raw.nodeTags.reserve(raw.nodeTags.size() + nNodes);

    long nRead = 0;
    for (long b = 0; b < nBlocks; ++b)
    {
        long entityDim, parametric, n;
        if (binary)
        {
            entityDim = tok.binaryInt("entity dimension");
            tok.binaryInt("entity tag");
            parametric = tok.binaryInt("parametric flag");
            n = tok.binaryCount("number of nodes in block", 32);
        }
        else if (minor == 1)
        {
            entityDim = tok.integer("entity dimension");
            tok.integer("entity tag");
            parametric = tok.integer("parametric flag");
            n = tok.count("number of nodes in block");
        }
        else
        {
            tok.integer("entity tag");
            entityDim = tok.integer("entity dimension");
            parametric = tok.integer("parametric flag");
            n = tok.count("number of nodes in block");
        }
        if (entityDim < 0 || entityDim > 3)
        {
            tok.fail
            (
                "entity dimension " + std::to_string(entityDim)
              + " not valid: allowed 0, 1, 2, 3"
            );
        }
        // Parametric coordinates follow x y z: one per entity dimension
        const int nParam = parametric ? int(entityDim) : 0;

        if (minor == 1)
        {
            // 4.1: all tags of the block, then all coordinates
            for (long i = 0; i < n; ++i)
            {
                raw.nodeTags.push_back
                (
                    binary
                  ? long(tok.binary<std::uint64_t>("node tag"))
                  : tok.integer("node tag")
                );
            }
        }
        for (long i = 0; i < n; ++i)
        {
            if (minor == 0)
            {
                raw.nodeTags.push_back(tok.integer("node tag"));
            }
            const long tag =
                raw.nodeTags[raw.nodeTags.size() - (minor == 1 ? n - i : 1)];
            double c[3];
            for (int k = 0; k < 3; ++k)
            {
                c[k] = nodeCoordinate(tok, binary, tag, k, "node coordinate");
            }
            for (int k = 0; k < nParam; ++k)
            {
                binary
                  ? tok.binary<double>("parametric coordinate")
                  : tok.real("parametric coordinate");
            }
            raw.x.push_back(c[0]);
            raw.y.push_back(c[1]);
            raw.z.push_back(c[2]);
        }
        nRead += n;
    }
    tok.setBinary(false);
    tok.expect("$EndNodes");
    if (nRead != nNodes)
    {
        tok.fail
        (
            "$Nodes header gives " + std::to_string(nNodes)
          + " nodes but the blocks hold " + std::to_string(nRead)
          + ": the two must agree"
        );
    }
}


//- Check an element type read at the tokenizer's last token
int checkType(tokenizer& tok, long type)
{
    const int nn = nTypeNodes(type);
    if (nn < 0)
    {
        tok.fail
        (
            "element type " + std::to_string(type) + " (" + typeName(type)
          + ") not supported: " + allowedTypes
        );
    }
    return nn;
}


void readElements2(tokenizer& tok, rawMesh& raw)
{
    const long n = tok.count("number of elements");
    for (long i = 0; i < n; ++i)
    {
        tok.integer("element tag");
        const long where = tok.location();
        const long type = tok.integer("element type");
        const int nn = checkType(tok, type);
        const long nTags = tok.count("number of element tags");
        int physical = 0;
        for (long k = 0; k < nTags; ++k)
        {
            const long t = tok.integer("element tag");
            if (k == 0) physical = int(t);
        }

        // Consecutive elements of one type and group share a block
        if
        (
            raw.blocks.empty()
         || raw.blocks.back().type != type
         || raw.blocks.back().physicals != std::vector<int>(1, physical)
        )
        {
            raw.blocks.emplace_back();
            raw.blocks.back().type = int(type);
            if (physical != 0)
            {
                raw.blocks.back().physicals.push_back(physical);
            }
            else
            {
                // Empty physicals mean "no group"; a block of such keeps
                // the same comparison key as {0}
                raw.blocks.back().physicals.push_back(0);
            }
        }
        elementBlock& blk = raw.blocks.back();
        for (int k = 0; k < nn; ++k)
        {
            blk.nodes.push_back(tok.integer("element node tag"));
        }
        blk.where.push_back(where);
    }
    tok.expect("$EndElements");

    // Group 0 means no group: make that an empty list as in 4.x
    for (elementBlock& blk : raw.blocks)
    {
        if (blk.physicals.size() == 1 && blk.physicals[0] == 0)
        {
            blk.physicals.clear();
        }
    }
}


void readElements4(tokenizer& tok, rawMesh& raw, int minor, bool binary)
{
    long nBlocks, nElements;
    if (binary)
    {
        nBlocks = tok.binaryCount("number of element blocks", 4);
        nElements = tok.binaryCount("number of elements", 16);
        tok.binary<std::uint64_t>("minimum element tag");
        tok.binary<std::uint64_t>("maximum element tag");
    }
    else
    {
        nBlocks = tok.count("number of element blocks");
        nElements = tok.count("number of elements");
        if (minor == 1)
        {
            tok.integer("minimum element tag");
            tok.integer("maximum element tag");
        }
    }

    long nRead = 0;
    for (long b = 0; b < nBlocks; ++b)
    {
        elementBlock blk;
        long type, n;
        if (binary)
        {
            blk.entityDim = int(tok.binaryInt("entity dimension"));
            blk.entityTag = tok.binaryInt("entity tag");
            type = tok.binaryInt("element type");
        }
        else if (minor == 1)
        {
            blk.entityDim = int(tok.integer("entity dimension"));
            blk.entityTag = tok.integer("entity tag");
            type = tok.integer("element type");
        }
        else
        {
            blk.entityTag = tok.integer("entity tag");
            blk.entityDim = int(tok.integer("entity dimension"));
            type = tok.integer("element type");
        }
        const int nn = checkType(tok, type);
        blk.type = int(type);
        n = binary
          ? tok.binaryCount("number of elements in block", 8*(1 + nn))
          : tok.count("number of elements in block");

        blk.nodes.reserve(std::size_t(n)*nn);
        blk.where.reserve(n);
        for (long i = 0; i < n; ++i)
        {
            if (binary)
            {
                tok.binary<std::uint64_t>("element tag");
                blk.where.push_back(tok.location());
                for (int k = 0; k < nn; ++k)
                {
                    blk.nodes.push_back
                    (
                        long(tok.binary<std::uint64_t>("element node tag"))
                    );
                }
            }
            else
            {
                tok.integer("element tag");
                blk.where.push_back(tok.location());
                for (int k = 0; k < nn; ++k)
                {
                    blk.nodes.push_back(tok.integer("element node tag"));
                }
            }
        }
        nRead += n;
        raw.blocks.push_back(std::move(blk));
    }
    tok.setBinary(false);
    tok.expect("$EndElements");
    if (nRead != nElements)
    {
        tok.fail
        (
            "$Elements header gives " + std::to_string(nElements)
          + " elements but the blocks hold " + std::to_string(nRead)
          + ": the two must agree"
        );
    }
}


// * * * * * * * * * * * * * * * * Assembly * * * * * * * * * * * * * * * * //

struct arrayHash
{
    template<std::size_t N>
    std::size_t operator()(const std::array<int, N>& a) const
    {
        std::size_t h = 0;
        for (const int v : a)
        {
            h ^= std::hash<int>()(v) + 0x9e3779b97f4a7c15ULL
               + (h << 6) + (h >> 2);
        }
        return h;
    }
};

template<std::size_t N>
std::array<int, N> sorted(std::array<int, N> a)
{
    std::sort(a.begin(), a.end());
    return a;
}


//- The outward-oriented faces of a positive cell
template<std::size_t N>
void cellFaces
(
    const std::array<int, 4>& c,
    std::vector<std::array<int, N>>& faces
);

template<>
void cellFaces<2>
(
    const std::array<int, 4>& c,
    std::vector<std::array<int, 2>>& faces
)
{
    // Counter-clockwise triangle: the interior is left of each edge
    faces = {{c[0], c[1]}, {c[1], c[2]}, {c[2], c[0]}};
}

template<>
void cellFaces<3>
(
    const std::array<int, 4>& c,
    std::vector<std::array<int, 3>>& faces
)
{
    // Positive tetrahedron (a b c d): right-hand normals point outwards
    faces =
    {
        {c[0], c[2], c[1]}, {c[0], c[1], c[3]},
        {c[0], c[3], c[2]}, {c[1], c[2], c[3]}
    };
}


//- Order each boundary facet like the matching outward cell face
template<std::size_t N>
void orientFacets(conformingMesh& mesh)
{
    struct faceInfo { std::array<int, N> oriented; int nCells; };
    std::unordered_map<std::array<int, N>, faceInfo, arrayHash> faceMap;
    faceMap.reserve(mesh.cells.size()*(N + 1));

    std::vector<std::array<int, N>> faces;
    for (const auto& c : mesh.cells)
    {
        cellFaces<N>(c, faces);
        for (const auto& f : faces)
        {
            auto r = faceMap.emplace(sorted(f), faceInfo{f, 0});
            ++r.first->second.nCells;
        }
    }

    for (auto& f : mesh.facets)
    {
        std::array<int, N> key;
        std::copy_n(f.begin(), N, key.begin());
        const auto it = faceMap.find(sorted(key));
        if (it != faceMap.end() && it->second.nCells == 1)
        {
            std::copy_n(it->second.oriented.begin(), N, f.begin());
        }
    }
}


conformingMesh assemble
(
    const tokenizer& tok,
    const std::string& fileName,
    rawMesh& raw
)
{
    conformingMesh mesh;

    // Node tag -> index into raw arrays
    std::unordered_map<long, int> nodeIndex;
    nodeIndex.reserve(raw.nodeTags.size());
    for (std::size_t i = 0; i < raw.nodeTags.size(); ++i)
    {
        if (!nodeIndex.emplace(raw.nodeTags[i], int(i)).second)
        {
            throw ioError
            (
                ioError::where(fileName) + "node tag "
              + std::to_string(raw.nodeTags[i])
              + " appears twice in $Nodes: allowed each tag once"
            );
        }
    }

    // 4.x: physical groups from the entities
    for (elementBlock& blk : raw.blocks)
    {
        if (blk.entityDim >= 0)
        {
            const auto it =
                raw.entityPhysicals.find({blk.entityDim, blk.entityTag});
            if (it != raw.entityPhysicals.end())
            {
                blk.physicals = it->second;
            }
        }
    }

    bool anyTet = false, anyTri = false;
    for (const elementBlock& blk : raw.blocks)
    {
        anyTet = anyTet || (blk.type == 4 && !blk.where.empty());
        anyTri = anyTri || (blk.type == 2 && !blk.where.empty());
    }
    if (!anyTet && !anyTri)
    {
        throw ioError
        (
            ioError::where(fileName)
          + "no triangles or tetrahedra in $Elements: allowed a mesh of "
            "element type 2 (triangle, 2D) or 4 (tetrahedron, 3D)"
        );
    }
    mesh.dim = anyTet ? 3 : 2;
    const int nCv = mesh.dim + 1;
    const int nFv = mesh.dim;

    // Raw node index of each element vertex; unknown tags are errors
    auto vertex = [&](const elementBlock& blk, std::size_t e, int k)
    {
        const long tag = blk.nodes[e*nTypeNodes(blk.type) + k];
        const auto it = nodeIndex.find(tag);
        if (it == nodeIndex.end())
        {
            throw ioError
            (
                tok.where(blk.where[e]) + "element refers to node tag "
              + std::to_string(tag)
              + ": allowed only tags defined in $Nodes"
            );
        }
        return it->second;
    };

    std::vector<long> cellWhere;
    std::unordered_map<std::array<int, 4>, int, arrayHash> cellSeen;
    std::unordered_map<std::array<int, 4>, int, arrayHash> facetSeen;

    for (const elementBlock& blk : raw.blocks)
    {
        const int d = typeDim(blk.type);
        const std::size_t n = blk.where.size();
        if (d == mesh.dim)
        {
            const int group = blk.physicals.empty() ? 0 : blk.physicals[0];
            for (std::size_t e = 0; e < n; ++e)
            {
                std::array<int, 4> c{-1, -1, -1, -1};
                for (int k = 0; k < nCv; ++k) c[k] = vertex(blk, e, k);
                if (cellSeen.emplace(sorted(c), 0).second)
                {
                    mesh.cells.push_back(c);
                    mesh.cellGroup.push_back(group);
                    cellWhere.push_back(blk.where[e]);
                }
            }
        }
        else if (d == 0 && !blk.physicals.empty())
        {
            for (std::size_t e = 0; e < n; ++e)
            {
                for (const int group : blk.physicals)
                {
                    mesh.groupPoints.push_back(vertex(blk, e, 0));
                    mesh.groupPointTags.push_back(group);
                }
            }
        }
        else if (d == mesh.dim - 1 && !blk.physicals.empty())
        {
            for (std::size_t e = 0; e < n; ++e)
            {
                std::array<int, 3> f{-1, -1, -1};
                for (int k = 0; k < nFv; ++k) f[k] = vertex(blk, e, k);
                for (const int group : blk.physicals)
                {
                    std::array<int, 4> key{f[0], f[1], f[2], -1};
                    std::sort(key.begin(), key.begin() + nFv);
                    key[3] = group;
                    if (facetSeen.emplace(key, 0).second)
                    {
                        mesh.facets.push_back(f);
                        mesh.facetGroup.push_back(group);
                    }
                }
            }
        }
    }

    // Keep used points only, in file order
    std::vector<int> newIndex(raw.nodeTags.size(), -1);
    for (const auto& c : mesh.cells)
    {
        for (int k = 0; k < nCv; ++k) newIndex[c[k]] = 0;
    }
    for (const auto& f : mesh.facets)
    {
        for (int k = 0; k < nFv; ++k) newIndex[f[k]] = 0;
    }
    int nUsed = 0;
    for (std::size_t i = 0; i < newIndex.size(); ++i)
    {
        if (newIndex[i] == 0)
        {
            newIndex[i] = nUsed++;
            mesh.x.push_back(raw.x[i]);
            mesh.y.push_back(raw.y[i]);
            mesh.z.push_back(raw.z[i]);
        }
    }
    for (auto& c : mesh.cells)
    {
        for (int k = 0; k < nCv; ++k) c[k] = newIndex[c[k]];
    }
    for (auto& f : mesh.facets)
    {
        for (int k = 0; k < nFv; ++k) f[k] = newIndex[f[k]];
    }
    // A physical point must be a vertex of the mesh's cells
    for (std::size_t i = 0; i < mesh.groupPoints.size(); ++i)
    {
        const int p = newIndex[mesh.groupPoints[i]];
        if (p < 0)
        {
            const auto it = raw.names.find({0, mesh.groupPointTags[i]});
            throw ioError
            (
                ioError::where(fileName) + "physical point group '"
              + (it != raw.names.end()
                  ? it->second : std::to_string(mesh.groupPointTags[i]))
              + "' is on no cell's vertex: allowed only points of the mesh"
                " (embed the point in the surface or volume)"
            );
        }
        mesh.groupPoints[i] = p;
    }

    // Mesh size, for tolerances
    double L = 0;
    {
        const auto ext = [](const std::vector<double>& v)
        {
            const auto mm = std::minmax_element(v.begin(), v.end());
            return *mm.second - *mm.first;
        };
        L = std::max({ext(mesh.x), ext(mesh.y), ext(mesh.z)});
    }

    if (mesh.dim == 2)
    {
        const auto mm = std::minmax_element(mesh.z.begin(), mesh.z.end());
        if (*mm.second - *mm.first > 1e-10*L)
        {
            throw ioError
            (
                ioError::where(fileName)
              + "2D mesh (triangles, no tetrahedra) not in the x-y plane:"
                " z ranges from " + number(*mm.first) + " to "
              + number(*mm.second) + ": allowed only constant z"
            );
        }
        std::fill(mesh.z.begin(), mesh.z.end(), 0.0);
    }

    // Orientation: swap vertices 1 and 2 of negative cells
    const double tiny = 1e-14*std::pow(L, mesh.dim);
    for (std::size_t i = 0; i < mesh.cells.size(); ++i)
    {
        auto& c = mesh.cells[i];
        const auto d = [&](int a, int b, int comp)
        {
            const std::vector<double>& v =
                comp == 0 ? mesh.x : comp == 1 ? mesh.y : mesh.z;
            return v[c[b]] - v[c[a]];
        };
        double measure;
        if (mesh.dim == 2)
        {
            measure = d(0, 1, 0)*d(0, 2, 1) - d(0, 2, 0)*d(0, 1, 1);
        }
        else
        {
            const double ax = d(0, 1, 0), ay = d(0, 1, 1), az = d(0, 1, 2);
            const double bx = d(0, 2, 0), by = d(0, 2, 1), bz = d(0, 2, 2);
            const double cx = d(0, 3, 0), cy = d(0, 3, 1), cz = d(0, 3, 2);
            measure =
                ax*(by*cz - bz*cy) - ay*(bx*cz - bz*cx) + az*(bx*cy - by*cx);
        }
        if (!(std::abs(measure) > tiny))
        {
            throw ioError
            (
                tok.where(cellWhere[i])
              + (
                    mesh.dim == 2
                  ? "triangle of zero area ("
                  : "tetrahedron of zero volume ("
                )
              + number(measure/(mesh.dim == 2 ? 2.0 : 6.0))
              + "): allowed only cells of non-zero size"
            );
        }
        if (measure < 0)
        {
            std::swap(c[1], c[2]);
        }
    }

    if (mesh.dim == 2)
    {
        orientFacets<2>(mesh);
    }
    else
    {
        orientFacets<3>(mesh);
    }

    // Names: all given, plus the tag for each used group without one
    mesh.groupNames = raw.names;
    for (const int g : mesh.cellGroup)
    {
        mesh.groupNames.emplace
        (
            std::make_pair(mesh.dim, g),
            std::to_string(g)
        );
    }
    for (const int g : mesh.facetGroup)
    {
        mesh.groupNames.emplace
        (
            std::make_pair(mesh.dim - 1, g),
            std::to_string(g)
        );
    }
    for (const int g : mesh.groupPointTags)
    {
        mesh.groupNames.emplace(std::make_pair(0, g), std::to_string(g));
    }

    return mesh;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

gmshReader::gmshReader(const std::string& fileName)
:
    fileName_(fileName)
{
    std::string buf;
    {
        std::ifstream is(fileName, std::ios::binary);
        if (!is)
        {
            throw ioError
            (
                ioError::where(fileName)
              + "cannot open file for reading: allowed an existing, "
                "readable gmsh .msh file"
            );
        }
        std::ostringstream ss;
        ss << is.rdbuf();
        buf = ss.str();
    }

    tokenizer tok(fileName, buf);

    // $MeshFormat: version file-type data-size
    {
        const std::string_view first = tok.token();
        if (first != "$MeshFormat")
        {
            tok.fail
            (
                "expected $MeshFormat, found "
              + (first.empty() ? std::string("an empty file")
                  : tokenizer::quote(first))
              + ": allowed gmsh .msh format 2.2, 4.0 or 4.1"
            );
        }
    }
    version_ = std::string(tok.needToken("format version"));
    int major = 0, minor = 0;
    if (version_ == "2.2") { major = 2; minor = 2; }
    else if (version_ == "4" || version_ == "4.0") { major = 4; minor = 0; }
    else if (version_ == "4.1") { major = 4; minor = 1; }
    else
    {
        tok.fail
        (
            "format version " + version_
          + " not supported: allowed 2.2, 4.0, 4.1"
        );
    }
    const long fileType = tok.integer("file type");
    if (fileType != 0 && fileType != 1)
    {
        tok.fail
        (
            "file type " + std::to_string(fileType)
          + " not valid: allowed 0 (ASCII) or 1 (binary)"
        );
    }
    binary_ = fileType == 1;
    const long dataSize = tok.integer("data size");
    if (binary_)
    {
        if (!(major == 4 && minor == 1))
        {
            tok.fail
            (
                "binary format " + version_
              + " not supported: allowed ASCII 2.2, 4.0, 4.1 or binary 4.1"
            );
        }
        if (dataSize != 8)
        {
            tok.fail
            (
                "binary data size " + std::to_string(dataSize)
              + " not supported: allowed 8"
            );
        }
        tok.skipLineEnd();
        tok.setBinary(true);
        const std::int32_t one = std::int32_t(tok.binaryInt("the integer 1"));
        tok.setBinary(false);
        if (one != 1)
        {
            tok.fail
            (
                "binary byte order differs from this machine's: allowed "
                "files written on a machine of the same byte order"
            );
        }
    }
    tok.expect("$EndMeshFormat");

    rawMesh raw;
    bool haveNodes = false, haveElements = false;
    for (;;)
    {
        const std::string_view t = tok.token();
        if (t.empty()) break;
        if (t.size() < 2 || t[0] != '$')
        {
            tok.fail
            (
                "expected a section such as $Nodes, found "
              + tokenizer::quote(t)
            );
        }
        const std::string name(t.substr(1));

        // Binary data starts right after the section's header line
        const auto startData = [&]()
        {
            if (binary_)
            {
                tok.skipLineEnd();
                tok.setBinary(true);
            }
        };

        if (name == "PhysicalNames")
        {
            readPhysicalNames(tok, raw);
        }
        else if (name == "Entities" && major == 4)
        {
            startData();
            readEntities(tok, raw, minor, binary_);
        }
        else if (name == "Nodes")
        {
            if (haveNodes) tok.fail("second $Nodes section: allowed one");
            haveNodes = true;
            startData();
            if (major == 2) readNodes2(tok, raw);
            else readNodes4(tok, raw, minor, binary_);
        }
        else if (name == "Elements")
        {
            if (haveElements)
            {
                tok.fail("second $Elements section: allowed one");
            }
            haveElements = true;
            startData();
            if (major == 2) readElements2(tok, raw);
            else readElements4(tok, raw, minor, binary_);
        }
        else if (name.rfind("End", 0) == 0)
        {
            tok.fail("unexpected " + std::string(t) + " outside its section");
        }
        else
        {
            tok.skipSection(name);
        }
    }
    if (!haveNodes || !haveElements)
    {
        throw ioError
        (
            ioError::where(fileName) + "no "
          + (haveNodes ? "$Elements" : "$Nodes")
          + " section: allowed only a file with $Nodes and $Elements"
        );
    }

    mesh_ = assemble(tok, fileName, raw);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

namespace
{

//- Whether the file is read here (a .msh file) rather than through gmsh
bool isMsh(const std::string& fileName)
{
    const std::size_t dot = fileName.find_last_of('.');
    const std::size_t slash = fileName.find_last_of('/');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
    {
        return false;
    }
    std::string ext = fileName.substr(dot + 1);
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext == "msh";
}


//- The last lines of a log file (for a message)
std::string tail(const std::string& file, const std::size_t nLines)
{
    std::ifstream is(file);
    std::vector<std::string> lines;
    for (std::string l; std::getline(is, l);)
    {
        if (!l.empty()) lines.push_back(l);
    }
    std::string out;
    for
    (
        std::size_t i = lines.size() > nLines ? lines.size() - nLines : 0;
        i < lines.size();
        ++i
    )
    {
        out += (out.empty() ? "" : " | ") + lines[i];
    }
    return out;
}

} // End anonymous namespace


conformingMesh gmshReader::read(const std::string& fileName)
{
    if (isMsh(fileName))
    {
        return gmshReader(fileName).release();
    }

    // Another format gmsh reads (UNV, INRIA .mesh, VTK, MED, ...): gmsh
    // itself converts it to msh 4.1 in a process of its own (its readers
    // crash on some damaged files: bench/meshReaders), then the checks
    // here
    {
        std::ifstream is(fileName);
        if (!is)
        {
            throw ioError
            (
                ioError::where(fileName) + "cannot open the file: allowed "
                "an existing, readable mesh file"
            );
        }
    }
    // A folder of its own for gmsh's output, removed on every path out
    const char* tmpRoot = std::getenv("TMPDIR");
    std::string dirTemplate =
        std::string(tmpRoot && *tmpRoot ? tmpRoot : "/tmp") + "/fdemMeshXXXXXX";
    if (!mkdtemp(dirTemplate.data()))
    {
        throw ioError
        (
            ioError::where(fileName) + "cannot make a folder in "
          + dirTemplate.substr(0, dirTemplate.size() - 15) + " to convert "
            "it: allowed a writable TMPDIR (or /tmp), or the mesh as .msh"
        );
    }
    struct folderGuard
    {
        std::string dir;
        ~folderGuard()
        {
            std::error_code ec;
            std::filesystem::remove_all(dir, ec);
        }
    } guard{dirTemplate};
    const std::string& dir = guard.dir;
    const std::string msh = dir + "/mesh.msh", log = dir + "/gmsh.log";
    // A name gmsh would take for an option
    const std::string input =
        !fileName.empty() && fileName[0] == '-' ? "./" + fileName : fileName;

    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen
    (
        &actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644
    );
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    std::vector<std::string> args
    {
        "gmsh", input, "-save_all", "-save", "-format", "msh41", "-o", msh,
        "-v", "2"
    };
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid;
    const int spawned = posix_spawnp
    (
        &pid, "gmsh", &actions, nullptr, argv.data(), environ
    );
    posix_spawn_file_actions_destroy(&actions);
    if (spawned != 0)
    {
        throw ioError
        (
            ioError::where(fileName) + "not a .msh file, and the gmsh "
            "program that converts other formats was not found ("
          + std::strerror(spawned) + "): allowed a .msh file (gmsh 2.2, "
            "4.0, 4.1), or gmsh on the PATH (Debian package gmsh)"
        );
    }
    int status = 0;
    pid_t waited;
    while ((waited = waitpid(pid, &status, 0)) < 0 && errno == EINTR) {}
    const bool converted =
        waited == pid && WIFEXITED(status) && WEXITSTATUS(status) == 0
     && std::ifstream(msh).good();
    if (!converted)
    {
        const std::string how = WIFSIGNALED(status)
          ? "gmsh crashed (signal " + std::to_string(WTERMSIG(status)) + ")"
          : "gmsh failed (exit status "
          + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1)
          + ")";
        const std::string said = tail(log, 3);
        throw ioError
        (
            ioError::where(fileName) + "not a .msh file, and converting it "
            "with gmsh (gmsh file -save_all -save -format msh41): " + how
          + (said.empty() ? std::string() : "; it said: " + said)
          + ": allowed a mesh file gmsh reads (msh, unv, mesh, vtk, med, "
            "...)"
        );
    }
    try
    {
        return gmshReader(msh).release();
    }
    catch (const ioError& err)
    {
        throw ioError
        (
            ioError::where(fileName) + "converted by gmsh to msh 4.1: "
          + err.what()
        );
    }
}


int gmshReader::groupTag
(
    const conformingMesh& mesh,
    int dimension,
    const std::string& name
)
{
    int tag = 0, nFound = 0;
    std::string available;
    for (const auto& entry : mesh.groupNames)
    {
        if (entry.first.first != dimension) continue;
        if (entry.second == name)
        {
            tag = entry.first.second;
            ++nFound;
        }
        available +=
            (available.empty() ? "'" : ", '") + entry.second + "' (tag "
          + std::to_string(entry.first.second) + ")";
    }
    if (nFound == 1)
    {
        return tag;
    }
    throw ioError
    (
        std::string(nFound ? "more than one" : "no")
      + " physical group of dimension " + std::to_string(dimension)
      + " named '" + name + "': available "
      + (available.empty() ? std::string("none") : available)
    );
}


} // End namespace fdem

// ************************************************************************* //
