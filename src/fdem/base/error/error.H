/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)

Class
    fdem::error

Description
    The one exception of the FDEM core: invalid input (a settings entry, a
    mesh, a time step). The message names the entry, the value and what is
    allowed; the OpenFOAM side turns it into a FatalIOError.

\*---------------------------------------------------------------------------*/

#ifndef fdem_error_H
#define fdem_error_H

#include <sstream>
#include <stdexcept>
#include <string>

namespace fdem
{

class error
:
    public std::runtime_error
{
public:

    //- Construct from the complete message
    explicit error(const std::string& message)
    :
        std::runtime_error("fdem: " + message)
    {}
};


//- The solution diverged (a node faster than the solid's speed limit):
//  the caller stops the run as its own divergence guard does
class divergence
:
    public error
{
public:

    using error::error;
};


//- Build a message from streamable parts, e.g.
//  throw error(msg("entry 'E' = ", E, " in material '", name, "': must be > 0"))
template<class... Args>
inline std::string msg(const Args&... args)
{
    std::ostringstream os;
    os.precision(10);
    (os << ... << args);
    return os.str();
}

} // End namespace fdem

#endif
