/*---------------------------------------------------------------------------*\
  fdemFoam: the OpenFOAM side
\*---------------------------------------------------------------------------*/

#include "sampling.H"
#include "fvMesh.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace solidToFluidMappings
{
    defineTypeNameAndDebug(sampling, 0);
    addToRunTimeSelectionTable(solidToFluidMapping, sampling, dictionary);
}
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

Foam::solidToFluidMappings::sampling::sampling
(
    const fvMesh& mesh,
    const dictionary& dict
)
:
    solidToFluidMapping(typeName, mesh, dict),
    subSize_(coeffs_.getOrDefault<scalar>("subSize", 0.25)),
    maxSubdivisions_(coeffs_.getOrDefault<label>("maxSubdivisions", 64))
{
    if (!(subSize_ > 0 && subSize_ <= 1))
    {
        FatalIOErrorInFunction(coeffs_)
            << "subSize " << subSize_ << " in " << coeffs_.name()
            << "; allowed: 0 < subSize <= 1 (sub-simplex edge relative to"
            << " the local fluid cell size)" << exit(FatalIOError);
    }
    if (maxSubdivisions_ < 1)
    {
        FatalIOErrorInFunction(coeffs_)
            << "maxSubdivisions " << maxSubdivisions_ << " in "
            << coeffs_.name() << "; allowed: an integer >= 1"
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

Foam::label Foam::solidToFluidMappings::sampling::locate
(
    const point& p,
    label& hint
) const
{
    // Walk from the hint across the face the point is most beyond: one or
    // two steps between neighbouring samples. Exact for convex cells; the
    // octree where the walk leaves the mesh or does not settle.
    if (hint >= 0)
    {
        const cellList& cells = mesh_.cells();
        const vectorField& Cf = mesh_.faceCentres();
        const vectorField& Sf = mesh_.faceAreas();
        const labelList& own = mesh_.faceOwner();
        const labelList& nei = mesh_.faceNeighbour();
        const label nInternal = mesh_.nInternalFaces();

        label celli = hint;
        for (label step = 0; step < 32; ++step)
        {
            label best = -1;
            scalar bestDist = 0;
            for (const label facei : cells[celli])
            {
                const scalar magSf = mag(Sf[facei]);
                scalar d = ((p - Cf[facei]) & Sf[facei])/magSf;
                if (own[facei] != celli) d = -d;
                // Relative tolerance: points on a face stay in celli
                if (d > bestDist + 1e-12*Foam::sqrt(magSf))
                {
                    best = facei;
                    bestDist = d;
                }
            }
            if (best < 0)
            {
                hint = celli;
                return celli;
            }
            if (best >= nInternal)
            {
                break;
            }
            celli = (own[best] == celli ? nei[best] : own[best]);
        }
    }

    const label celli = mesh_.findCell(p, polyMesh::CELL_TETS);
    if (celli >= 0)
    {
        hint = celli;
    }
    return celli;
}


Foam::scalar Foam::solidToFluidMappings::sampling::cellSize
(
    const point& p,
    label& hint
) const
{
    const label celli = locate(p, hint);
    if (celli < 0)
    {
        return -1;
    }
    const scalar v = mesh_.V()[celli]/depth_;
    return mesh_.nSolutionD() == 2 ? Foam::sqrt(v) : Foam::cbrt(v);
}


Foam::solidToFluidMapping::mappingStatistics
Foam::solidToFluidMappings::sampling::map
(
    const label dim,
    const std::vector<double>& points,
    const std::vector<double>& velocities,
    volScalarField& alphaSolid,
    volVectorField& Usolid
) const
{
    checkInput(dim, points, velocities);

    mappingStatistics stats;

    // Deposit volume into alpha and volume*velocity into Usolid; divide
    // at the end
    scalarField& alpha = alphaSolid.primitiveFieldRef();
    vectorField& Us = Usolid.primitiveFieldRef();
    alpha = 0;
    Us = Zero;

    const label nVert = dim + 1;
    const label nPerElement = nVert*dim;
    const label nElements = label(points.size())/nPerElement;

    // Smallest cell size of the mesh: the fallback where an element's
    // centroid is outside the mesh (parts of it may be inside)
    scalar hMin = GREAT;
    forAll(mesh_.V(), celli)
    {
        const scalar v = mesh_.V()[celli]/depth_;
        hMin = min(hMin, dim == 2 ? Foam::sqrt(v) : Foam::cbrt(v));
    }
    hMin = returnReduce(hMin, minOp<scalar>());

    // Offsets of the sub-simplex centroids in a lattice cube, one per
    // ordering of the coordinates (Kuhn simplices of the cube): the
    // coordinate stepped first gets dim/(dim+1), the next (dim-1)/(dim+1)
    List<FixedList<scalar, 3>> offsets;
    {
        const scalar r = 1.0/(dim + 1);
        if (dim == 2)
        {
            offsets.resize(2);
            offsets[0] = FixedList<scalar, 3>({2*r, r, 0});
            offsets[1] = FixedList<scalar, 3>({r, 2*r, 0});
        }
        else
        {
            const label perm[6][3] =
                {{0,1,2},{0,2,1},{1,0,2},{1,2,0},{2,0,1},{2,1,0}};
            offsets.resize(6);
            for (label k = 0; k < 6; ++k)
            {
                for (label j = 0; j < 3; ++j)
                {
                    offsets[k][perm[k][j]] = (3 - j)*r;
                }
            }
        }
    }

    label hint = -1;
    scalar deposited = 0;
    label nSamples = 0;

    for (label e = 0; e < nElements; ++e)
    {
        const double* xp = &points[e*nPerElement];
        const double* up = &velocities[e*nPerElement];

        FixedList<point, 4> x(Zero);
        FixedList<vector, 4> u(Zero);
        for (label v = 0; v < nVert; ++v)
        {
            for (label d = 0; d < dim; ++d)
            {
                x[v][d] = xp[v*dim + d];
                u[v][d] = up[v*dim + d];
            }
            if (dim == 2)
            {
                x[v].z() = zMid_;
            }
        }

        // Element volume (2D: area*depth)
        scalar Ve;
        if (dim == 2)
        {
            Ve = 0.5*mag(((x[1] - x[0]) ^ (x[2] - x[0])).z())*depth_;
        }
        else
        {
            Ve = mag((x[1] - x[0]) & ((x[2] - x[0]) ^ (x[3] - x[0])))/6.0;
        }
        stats.solidVolume += Ve;
        if (Ve <= 0)
        {
            continue;
        }

        // Number of subdivisions from the longest edge and the cell size
        // at the centroid
        point xc(Zero);
        scalar Lmax = 0;
        for (label i = 0; i < nVert; ++i)
        {
            xc += x[i]/nVert;
            for (label j = i + 1; j < nVert; ++j)
            {
                Lmax = max(Lmax, mag(x[j] - x[i]));
            }
        }
        scalar h = cellSize(xc, hint);
        if (h <= 0)
        {
            h = hMin;
        }
        const label n = min
        (
            maxSubdivisions_,
            max(label(1), label(std::ceil(Lmax/(subSize_*h) - SMALL)))
        );
        const scalar Vsub = Ve/pow(scalar(n), dim);

        // Lattice coordinates a >= b (>= c) of the Kuhn simplex; the
        // element is x = x0 + X(x1 - x0) + Y(x2 - x1) [+ Z(x3 - x2)]
        const label cMax = (dim == 3 ? n : 1);
        for (label a = 0; a < n; ++a)
        {
            for (label b = 0; b <= a; ++b)
            {
                for (label c = 0; c < (dim == 3 ? b + 1 : cMax); ++c)
                {
                    forAll(offsets, k)
                    {
                        const FixedList<scalar, 3>& o = offsets[k];

                        // On the diagonal planes only the orderings that
                        // stay inside the Kuhn simplex
                        if (a == b && o[0] < o[1]) continue;
                        if (dim == 3 && b == c && o[1] < o[2]) continue;

                        const scalar X = (a + o[0])/n;
                        const scalar Y = (b + o[1])/n;
                        const scalar Z = (dim == 3 ? (c + o[2])/n : 0);

                        // Barycentric weights of the affine map
                        const scalar w0 = 1 - X;
                        const scalar w1 = X - Y;
                        const scalar w2 = Y - Z;
                        const scalar w3 = Z;

                        point p = w0*x[0] + w1*x[1] + w2*x[2];
                        vector up = w0*u[0] + w1*u[1] + w2*u[2];
                        if (dim == 3)
                        {
                            p += w3*x[3];
                            up += w3*u[3];
                        }

                        ++nSamples;
                        const label celli = locate(p, hint);
                        if (celli >= 0)
                        {
                            alpha[celli] += Vsub;
                            Us[celli] += Vsub*up;
                            deposited += Vsub;
                        }
                    }
                }
            }
        }
    }

    // Volumes -> fractions, volume-weighted velocities -> velocities
    const scalarField& V = mesh_.V();
    forAll(alpha, celli)
    {
        if (alpha[celli] > 0)
        {
            Us[celli] /= alpha[celli];
            alpha[celli] /= V[celli];
        }
    }

    // Every processor maps all elements; what none of them holds is
    // outside the mesh
    stats.nElements = nElements;
    stats.nSamples = nSamples;
    stats.outsideVolume =
        stats.solidVolume - returnReduce(deposited, sumOp<scalar>());

    finish(alphaSolid, Usolid, stats);

    return stats;
}


// ************************************************************************* //
