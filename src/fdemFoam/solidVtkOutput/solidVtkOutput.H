/*---------------------------------------------------------------------------*\
  fdemFoam: the OpenFOAM side

Class
    Foam::solidVtkOutput

Description
    Writes the FDEM solid as VTK XML unstructured grids, one .vtu per write
    time in <case>/VTK/<name>/, listed in <case>/VTK/<name>.pvd and
    <name>.vtu.series (ParaView opens either). Each file has, on the current
    (deformed) positions of the element-owned nodes:
      point data: displacement [m], velocity [m/s];
      cell data:  stress (Cauchy, tension positive) [Pa], sigma1, sigma3,
                  differentialStress = sigma1 - sigma3 [Pa], group (cell
                  physical group tag: material / grain), damage (largest
                  damage D of the element's joints: 0 intact, 0 < D < 1 a
                  crack started, past the strength, 1 broken), fragment (the
                  element's fragment; 0 is the largest), porePressure [Pa,
                  compression positive] where a material has pore pressure;
                  with crack flow crackPressure (the largest water pressure
                  of the element's wet cracks [Pa]) and wetCrack (1 a wet
                  crack, 2 one opened into open water, 0 none).
    The broken joints are a dataset of their own, VTK/<name>Cracks/ and
    VTK/<name>Cracks.pvd: one line (2D) or triangle (3D) per broken joint,
    on its first side's current nodes, with cell data mode (1 tensile,
    2 shear, 3 mixed), time [s] of breaking, interGrain (0 or 1) and,
    where there are joint classes, jointClass (0 'joints', then the
    classes in the order fdemSolid prints them).
    In parallel every processor holds the whole solid: the master writes
    it, into the case's VTK/ (caseDir: the global case).

SourceFiles
    solidVtkOutput.C

\*---------------------------------------------------------------------------*/

#ifndef solidVtkOutput_H
#define solidVtkOutput_H

#include "fileName.H"
#include "label.H"
#include "scalar.H"
#include "vtkSeriesWriter.H"
#include "solid.H"

#include <memory>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class solidVtkOutput Declaration
\*---------------------------------------------------------------------------*/

class solidVtkOutput
{
    // Private data

        //- Folder of the .vtu files
        fileName dir_;

        //- Base name of the files
        word name_;

        //- ASCII (else appended binary)
        bool ascii_;

        //- The series (pvd, vtu.series) of the solid and of its cracks
        std::unique_ptr<fdem::vtkSeriesWriter> series_;
        std::unique_ptr<fdem::vtkSeriesWriter> crackSeries_;

        //- Number of files written
        label nWritten_;

        //- Time of each file written (the series so far, for a restart)
        std::vector<double> frameTimes_;


public:

    // Constructors

        //- Files go to caseDir/VTK/name/ and caseDir/VTK/name.pvd
        solidVtkOutput(const fileName& caseDir, const word& name, bool ascii);


    // Member Functions

        //- Write the solid at its current state; returns the file written
        fileName write(const fdem::solid& solid, const scalar time);

        //- Write the broken joints as frame number frame; returns the
        //  file written
        fileName writeCracks
        (
            const fdem::solid& solid,
            const scalar time,
            const label frame
        );

        //- Times of the files written so far
        const std::vector<double>& frameTimes() const { return frameTimes_; }

        //- Continue the series of a restarted run: its files 0 ..
        //  times.size() - 1 are listed again and the next one follows
        void restart(const std::vector<double>& times);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
