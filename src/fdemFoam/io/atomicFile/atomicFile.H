/*---------------------------------------------------------------------------*\
  fdemFoam: mesh input and VTK output (plain C++17, no OpenFOAM headers)

Description
    fdem::writeAtomically: write a file through file.tmp and a rename
    (renameOver, also for writers that write file.tmp themselves), so that
    a reader (ParaView polling a series, a crash mid-write) never sees
    half a file. The writer gets the open stream; any failure is an ioError
    naming the file and what is allowed.

Usage
    \code
    fdem::writeAtomically(fileName, [&](std::ostream& os) { os << text; });
    \endcode

\*---------------------------------------------------------------------------*/

#ifndef fdem_atomicFile_H
#define fdem_atomicFile_H

#include "ioError.H"

#include <cstdio>
#include <fstream>
#include <string>

namespace fdem
{

//- Rename the finished tmp over file (the step that makes a write whole)
inline void renameOver(const std::string& tmp, const std::string& file)
{
    if (std::rename(tmp.c_str(), file.c_str()) != 0)
    {
        throw ioError
        (
            ioError::where(file) + "cannot rename " + tmp
          + " to it: allowed a writable target"
        );
    }
}


template<class Writer>
void writeAtomically(const std::string& file, Writer&& write)
{
    const std::string tmp = file + ".tmp";
    {
        std::ofstream os(tmp, std::ios::binary);
        if (!os)
        {
            throw ioError
            (
                ioError::where(file) + "cannot open for writing: allowed a "
                "path in an existing, writable folder"
            );
        }
        write(os);
        os.close();
        if (!os)
        {
            throw ioError
            (
                ioError::where(tmp) + "write failed (disk full?): allowed "
                "a writable file system with space"
            );
        }
    }
    renameOver(tmp, file);
}

} // End namespace fdem

#endif
