/*---------------------------------------------------------------------------*\
  fdemFoam: mesh input and VTK output (plain C++17, no OpenFOAM headers)

Class
    fdem::ioError

Description
    The exception thrown by mesh input and result output on bad input or
    a failed file operation. The message is complete on its own: it names
    the file, the line where one applies, the offending value and what is
    allowed, so a caller only has to print what().

Usage
    \code
        throw fdem::ioError
        (
            fdem::ioError::where(fileName, lineNo)
          + "element type 5 (hexahedron) not supported: allowed ..."
        );
    \endcode

\*---------------------------------------------------------------------------*/

#ifndef fdem_ioError_H
#define fdem_ioError_H

#include <stdexcept>
#include <string>

namespace fdem
{

class ioError
:
    public std::runtime_error
{
public:

    //- Construct from the complete message
    explicit ioError(const std::string& message)
    :
        std::runtime_error(message)
    {}

    //- The message prefix "file line N: " ("file: " for line <= 0)
    static std::string where(const std::string& fileName, long line = 0)
    {
        return line > 0
          ? fileName + " line " + std::to_string(line) + ": "
          : fileName + ": ";
    }
};

} // End namespace fdem

#endif
