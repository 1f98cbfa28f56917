/*---------------------------------------------------------------------------*\
  fdemFoam: the OpenFOAM side

Class
    Foam::solidToFluidMappings::sampling

Group
    grpFdemFoam

Description
    Conservative solid -> fluid mapping by regular refinement: each solid
    element is cut into n^dim congruent sub-simplices (Freudenthal-Kuhn
    subdivision: the element is the affine image of the Kuhn simplex
    0 <= x_dim <= ... <= x_1 <= 1, whose n^dim sub-simplices of the
    n-cube lattice all have the volume V_e/n^dim), and each sub-simplex
    deposits its volume, and its volume times the velocity interpolated
    linearly at its centroid, into the fluid cell that holds its centroid:

        alphaSolid_c = sum_(k in c) V_k / V_c,
        Usolid_c     = sum_(k in c) V_k u(x_k) / sum_(k in c) V_k.

    The deposited volume is exactly the element's (conservative by
    construction); what is lost is the volume of sub-simplices whose
    centroid is outside the fluid mesh and what clipping alphaSolid at 1
    removes, both returned. n is chosen for each element so that a
    sub-simplex edge is at most subSize times the local fluid cell size
    h = (V_c/depth)^(1/dim) at the element's centroid, so the
    sampling error of alphaSolid in a cut cell is O(subSize).

    The centroids are located by a walk from the last cell found, across
    the face the point is most beyond (one or two steps between
    neighbouring sub-simplices; exact for convex cells), and with the
    mesh's octree (polyMesh::findCell, cell-tet decomposition) where the
    walk reaches the boundary.

    Sampling puts up to O(subSize) too much or too little volume in a
    cell; where that exceeds the cell's volume the excess is passed on to
    face neighbours with room (solidToFluidMapping::finish), so that
    conservation holds also where alphaSolid would pass 1.

Usage
    \verbatim
    mapping
    {
        model           sampling;
        samplingCoeffs
        {
            subSize         0.25;
            maxSubdivisions 64;
        }
    }
    \endverbatim

    Where the entries comprise:
    \table
        Property        | Description                       | Required | Default
        subSize         | sub-simplex edge / local cell size, (0, 1] | no | 0.25
        maxSubdivisions | upper bound on n per element edge, >= 1 | no | 64
    \endtable

SourceFiles
    sampling.C

\*---------------------------------------------------------------------------*/

#ifndef solidToFluidMappings_sampling_H
#define solidToFluidMappings_sampling_H

#include "solidToFluidMapping.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace solidToFluidMappings
{

/*---------------------------------------------------------------------------*\
                          Class sampling Declaration
\*---------------------------------------------------------------------------*/

class sampling
:
    public solidToFluidMapping
{
    // Private data

        //- Sub-simplex edge relative to the local fluid cell size
        scalar subSize_;

        //- Upper bound on the subdivisions of an element edge
        label maxSubdivisions_;


    // Private Member Functions

        //- Cell holding p, trying the hint first; -1 if outside the mesh
        label locate(const point& p, label& hint) const;

        //- Local cell size at p (hint: as locate); -1 if outside
        scalar cellSize(const point& p, label& hint) const;


public:

    //- Runtime type information
    TypeName("sampling");


    // Constructors

        //- Construct from the fluid mesh and the dictionary
        sampling(const fvMesh& mesh, const dictionary& dict);


    //- Destructor
    virtual ~sampling() = default;


    // Member Functions

        //- Map the elements (see solidToFluidMapping::map)
        virtual mappingStatistics map
        (
            const label dim,
            const std::vector<double>& points,
            const std::vector<double>& velocities,
            volScalarField& alphaSolid,
            volVectorField& Usolid
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace solidToFluidMappings
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
