/*---------------------------------------------------------------------------*\
  fdemFoam: mesh input and VTK output (plain C++17, no OpenFOAM headers)

Description
    Text helpers of the VTK XML writers: XML-escaped strings and the
    shortest text of a number that reads back to the same value.

\*---------------------------------------------------------------------------*/

#ifndef fdem_xmlText_H
#define fdem_xmlText_H

#include <charconv>
#include <string>

namespace fdem
{
namespace xmlText
{

//- s with & < > " escaped
inline std::string escape(const std::string& s)
{
    std::string r;
    for (const char c : s)
    {
        switch (c)
        {
            case '&': r += "&amp;"; break;
            case '<': r += "&lt;"; break;
            case '>': r += "&gt;"; break;
            case '"': r += "&quot;"; break;
            default: r += c;
        }
    }
    return r;
}

//- Append the shortest text that reads back to the same number
template<class Number>
inline void appendNumber(std::string& out, const Number v)
{
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof(buf), v);
    out.append(buf, r.ptr);
}

//- The shortest text that reads back to the same number
template<class Number>
inline std::string number(const Number v)
{
    std::string s;
    appendNumber(s, v);
    return s;
}

} // End namespace xmlText
} // End namespace fdem

#endif
