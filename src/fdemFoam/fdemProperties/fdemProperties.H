/*---------------------------------------------------------------------------*\
  fdemFoam: the OpenFOAM side

Class
    Foam::fdemProperties

Description
    Reads constant/fdemProperties, the solid's description in OpenFOAM
    dictionary syntax, into the FDEM core's settings (fdem::solidSettings)
    and the mesh (fdem::conformingMesh from gmsh). Every entry is checked
    here: an invalid one is a FatalIOError that names the file, the entry,
    the value and what is allowed.

    Sign convention: stress tension positive; pressures positive in
    compression (see README.md).

Usage
    \verbatim
    mesh            "constant/disc.msh";   // gmsh 2.2 or 4.1, relative to case

    materials                              // one per cell physical group
    {
        rock                               // group name (or tag)
        {
            E               19.5e9;        // Young's modulus [Pa]
            nu              0.265;         // Poisson's ratio
            rho             2000;          // density [kg/m^3]
            damping         0;             // viscous damping mu [Pa s]
            massDamping     0;             // mass damping alpha [1/s]
            initialStress   (0 0 0 0 0 0); // in-situ xx yy zz xy yz xz [Pa]
        }
    }

    joints
    {
        kn              1.95e12;           // normal penalty [Pa]
        kt              1.95e12;           // tangential penalty [Pa]
    }

    boundaryConditions                     // one per facet physical group
    {
        bottom  { type fixed; }
        top     { type velocity; value (0 -0.1 0); components (y); rampTime 1e-5; }
        side    { type pressure; value 5e6; }
        face    { type traction; value (0 1e6 0); }
        probe   { type monitor; }
    }

    gravity         (0 0 0);               // [m/s^2]
    safetyFactor    0.5;                   // on the critical time step
    vtkFormat       binary;                // binary | ascii
    \endverbatim

    Where the entries comprise:
    \table
        Property        | Description                          | Required | Default
        mesh            | gmsh file, relative to the case      | yes      |
        materials       | dictionary of cell groups            | yes      |
        E               | Young's modulus [Pa], > 0            | yes      |
        nu              | Poisson's ratio, in (-1, 0.5)        | yes      |
        rho             | density [kg/m^3], > 0                | yes      |
        damping         | viscous damping mu [Pa s], >= 0      | no       | 0
        massDamping     | mass-proportional damping [1/s], >= 0 | no      | 0
        initialStress   | in-situ stress (xx yy zz xy yz xz) [Pa] | no    | 0
        joints          | joint penalties                      | yes      |
        kn              | normal penalty [Pa], > 0             | yes      |
        kt              | tangential penalty [Pa], > 0         | no       | kn
        boundaryConditions | dictionary of facet groups        | no       | none
        type            | fixed, velocity, traction, pressure, monitor | yes |
        value           | vector [m/s or Pa]; scalar [Pa] for pressure | for velocity, traction, pressure |
        components      | list of x, y, z acted on (fixed, velocity) | no | (x y z)
        rampTime        | linear ramp of the value [s], >= 0   | no       | 0
        gravity         | gravity vector [m/s^2]               | no       | (0 0 0)
        safetyFactor    | time-step safety factor, in (0, 1]   | no       | 0.5
        vtkFormat       | binary or ascii                      | no       | binary
    \endtable

SourceFiles
    fdemProperties.C

\*---------------------------------------------------------------------------*/

#ifndef fdemProperties_H
#define fdemProperties_H

#include "IOdictionary.H"
#include "Time.H"

#include "solidSettings.H"
#include "conformingMesh.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class fdemProperties Declaration
\*---------------------------------------------------------------------------*/

class fdemProperties
:
    public IOdictionary
{
    // Private data

        //- The mesh file, absolute
        fileName meshFile_;

        //- The settings of the FDEM core
        fdem::solidSettings settings_;

        //- Write VTK in ASCII (else appended binary)
        bool vtkAscii_;


    // Private Member Functions

        //- Read one material sub-dictionary
        static fdem::materialSettings readMaterial(const dictionary& dict);

        //- Read one boundary-condition sub-dictionary
        static fdem::boundaryConditionSettings readBoundaryCondition
        (
            const dictionary& dict
        );

        //- Read all entries
        void readSettings();


public:

    //- Runtime type information
    TypeName("fdemProperties");


    // Constructors

        //- Read constant/<dictName>
        fdemProperties(const Time& runTime, const word& dictName);


    // Member Functions

        //- The mesh file
        const fileName& meshFile() const { return meshFile_; }

        //- The settings of the FDEM core
        const fdem::solidSettings& settings() const { return settings_; }

        //- Read the mesh; FatalIOError on a mesh that cannot be read
        fdem::conformingMesh readMesh() const;

        //- VTK in ASCII?
        bool vtkAscii() const { return vtkAscii_; }


    // Checked reading (used by the other dictionaries of fdemFoam too)

        //- Scalar entry > lower (strict) or >= lower
        static scalar getAbove
        (
            const dictionary& dict,
            const word& key,
            const scalar lower,
            const bool strict = true
        );

        //- As getAbove, with a default when the entry is missing
        static scalar getAboveOrDefault
        (
            const dictionary& dict,
            const word& key,
            const scalar deflt,
            const scalar lower,
            const bool strict = true
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
