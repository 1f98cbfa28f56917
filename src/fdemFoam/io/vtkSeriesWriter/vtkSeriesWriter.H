/*---------------------------------------------------------------------------*\
  fdemFoam: mesh input and VTK output (plain C++17, no OpenFOAM headers)

Class
    fdem::vtkSeriesWriter

Description
    Keeps a time series of .vtu files openable in ParaView: a .pvd
    collection file (time -> file) and, optionally, a "<name>.vtu.series"
    JSON file next to it (ParaView >= 5.5). Both are small and rewritten
    whole (to a .tmp file, then renamed) after every file added, so they
    are always complete: a run that stops at any point leaves a series of
    all the files written so far.

    File names in both are relative to the .pvd's folder. Adding the same
    .vtu again (e.g. a rewritten time) replaces its time rather than
    listing it twice. A new vtkSeriesWriter starts an empty series: it
    does not read an existing .pvd.

Usage
    \code
        fdem::vtkSeriesWriter series("VTK/solid.pvd");
        ...
        writer.setTime(t);
        series.write(writer, t, "VTK/solid_" + std::to_string(i) + ".vtu");
    \endcode

SourceFiles
    vtkSeriesWriter.C

\*---------------------------------------------------------------------------*/

#ifndef fdem_vtkSeriesWriter_H
#define fdem_vtkSeriesWriter_H

#include "vtkWriter.H"

#include <string>
#include <utility>
#include <vector>

namespace fdem
{

class vtkSeriesWriter
{
    // Private data

        //- The .pvd file
        std::string pvdFile_;

        //- The .vtu.series file; empty for none
        std::string seriesFile_;

        //- (time, file relative to the .pvd's folder), in order added
        std::vector<std::pair<double, std::string>> entries_;


    // Private member functions

        //- Rewrite the .pvd (and .vtu.series)
        void update() const;


public:

    // Constructors

        //- A series listed in pvdFile (which should end in .pvd); also
        //  "<pvdFile without .pvd>.vtu.series" if writeSeriesJson
        explicit vtkSeriesWriter
        (
            const std::string& pvdFile,
            bool writeSeriesJson = true
        );


    // Member functions

        //- Add an already written .vtu at time t and rewrite the lists
        void add(double t, const std::string& vtuFile);

        //- Write writer's data to vtuFile, then add it at time t
        void write
        (
            const vtkWriter& writer,
            double t,
            const std::string& vtuFile
        );

        const std::string& pvdFile() const { return pvdFile_; }

        const std::string& seriesFile() const { return seriesFile_; }

        //- (time, relative file name) of each file in the series
        const std::vector<std::pair<double, std::string>>& entries() const
        {
            return entries_;
        }
};

} // End namespace fdem

#endif
