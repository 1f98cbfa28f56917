/*---------------------------------------------------------------------------*\
  fdemFoam: the OpenFOAM side

Namespace
    Foam::solidToFluidMappings

Description
    The solid -> fluid mapping models (one folder each).

Class
    Foam::solidToFluidMapping

Group
    grpFdemFoam

Description
    Run-time selectable base class of the solid -> fluid mapping of the
    immersed body (report section 3.1): from the FDEM solid, given as plain
    element data (element-owned nodes), to the two fields the fluid solver
    ibPimpleFoam reads on the fluid mesh,
        alphaSolid  solid volume fraction of each cell, 0..1 [-]
        Usolid      volume-averaged solid velocity in each cell [m/s]

    Element data, flat std::vector<double>, nVertices*dim values an element:
      - 2D (dim 2): triangles in the x-y plane, (x0 y0 x1 y1 x2 y2) each;
        the fluid mesh is one cell thick (empty front and back) and the
        solid is per metre of depth: its volume in the mesh is
        area*depth, depth = the z-span of the mesh, so that
        alphaSolid = area in the cell / (cell volume / depth);
      - 3D (dim 3): tetrahedra, (x0 y0 z0 ... x3 y3 z3) each.
    The vertex velocities come in the same layout.

    Every model must be conservative: sum(alphaSolid V) equals the solid
    volume inside the fluid mesh. Volume above alphaSolid = 1 in a cell is
    passed on to face neighbours with room (nRedistributionSweeps sweeps),
    and only what is left then is clipped; both the volume outside the mesh and the clipped volume are
    returned (mappingStatistics) so that the caller can report them.

Usage
    Dictionary (e.g. a sub-dictionary "mapping" of the caller's):
    \verbatim
    mapping
    {
        model           sampling;
        samplingCoeffs
        {
            subSize         0.25;
        }
    }
    \endverbatim

    Where the entries comprise:
    \table
        Property     | Description                        | Required | Default
        model        | mapping model: sampling            | yes      |
        nRedistributionSweeps | sweeps passing volume above alpha 1 to neighbours, >= 0 | no | 50
        \<model\>Coeffs | the model's coefficients        | no       | defaults
    \endtable

SourceFiles
    solidToFluidMapping.C
    solidToFluidMappingNew.C

\*---------------------------------------------------------------------------*/

#ifndef solidToFluidMapping_H
#define solidToFluidMapping_H

#include "dictionary.H"
#include "volFields.H"
#include "runTimeSelectionTables.H"
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class fvMesh;

/*---------------------------------------------------------------------------*\
                    Class solidToFluidMapping Declaration
\*---------------------------------------------------------------------------*/

class solidToFluidMapping
{
public:

    //- What a mapping did, for the caller to report [m3]
    struct mappingStatistics
    {
        //- Volume of the solid elements (2D: area*depth)
        scalar solidVolume = 0;

        //- Volume deposited on the fluid mesh: sum(alphaSolid V)
        scalar mappedVolume = 0;

        //- Volume of the parts that lie outside the fluid mesh
        scalar outsideVolume = 0;

        //- Volume removed by clipping alphaSolid at 1
        scalar clippedVolume = 0;

        //- Number of elements mapped
        label nElements = 0;

        //- Number of sample points (sub-elements) located
        label nSamples = 0;

        //- Relative conservation error (mapped - solid)/solid
        scalar relativeError() const
        {
            return
                solidVolume > VSMALL
              ? (mappedVolume - solidVolume)/solidVolume
              : 0;
        }
    };


private:

    // Private Member Functions

        //- No copy construct
        solidToFluidMapping(const solidToFluidMapping&) = delete;

        //- No copy assignment
        void operator=(const solidToFluidMapping&) = delete;


protected:

    // Protected data

        //- The fluid mesh
        const fvMesh& mesh_;

        //- The model's coefficients (<model>Coeffs, may be empty)
        const dictionary coeffs_;

        //- Depth of a 2D mesh (z-span), 1 in 3D [m]
        scalar depth_;

        //- z of the mid-plane of a 2D mesh, where 2D points are located
        scalar zMid_;

        //- Sweeps passing volume above alphaSolid = 1 to neighbours
        label nRedistributionSweeps_;


    // Protected Member Functions

        //- Check the element data: sizes a multiple of the element's
        //  values, dim 2 or 3 and matching the mesh; FatalError otherwise
        void checkInput
        (
            const label dim,
            const std::vector<double>& points,
            const std::vector<double>& velocities
        ) const;

        //- Pass volume above alphaSolid = 1 on to face neighbours with
        //  room, clip what is left (statistics: the volume removed), sum
        //  up the statistics and correct the boundary conditions
        void finish
        (
            volScalarField& alphaSolid,
            volVectorField& Usolid,
            mappingStatistics& stats
        ) const;


public:

    //- Runtime type information
    TypeName("solidToFluidMapping");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            solidToFluidMapping,
            dictionary,
            (
                const fvMesh& mesh,
                const dictionary& dict
            ),
            (mesh, dict)
        );


    // Selectors

        //- Return the model named by the entry "model" of dict
        static autoPtr<solidToFluidMapping> New
        (
            const fvMesh& mesh,
            const dictionary& dict
        );


    // Constructors

        //- Construct from the fluid mesh and the dictionary
        solidToFluidMapping
        (
            const word& modelType,
            const fvMesh& mesh,
            const dictionary& dict
        );


    //- Destructor
    virtual ~solidToFluidMapping() = default;


    // Member Functions

        //- Depth of a 2D mesh (z-span), 1 in 3D [m]
        scalar depth() const
        {
            return depth_;
        }

        //- Map the elements: overwrite alphaSolid and Usolid (zero where
        //  no solid); dim 2 (triangles, x-y) or 3 (tetrahedra)
        virtual mappingStatistics map
        (
            const label dim,
            const std::vector<double>& points,
            const std::vector<double>& velocities,
            volScalarField& alphaSolid,
            volVectorField& Usolid
        ) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
