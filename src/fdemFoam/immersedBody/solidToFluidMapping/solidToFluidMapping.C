/*---------------------------------------------------------------------------*\
  fdemFoam: the OpenFOAM side
\*---------------------------------------------------------------------------*/

#include "solidToFluidMapping.H"
#include "fvMesh.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(solidToFluidMapping, 0);
    defineRunTimeSelectionTable(solidToFluidMapping, dictionary);
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

Foam::solidToFluidMapping::solidToFluidMapping
(
    const word& modelType,
    const fvMesh& mesh,
    const dictionary& dict
)
:
    mesh_(mesh),
    coeffs_(dict.subOrEmptyDict(modelType + "Coeffs")),
    depth_(1),
    zMid_(0),
    nRedistributionSweeps_
    (
        dict.getOrDefault<label>("nRedistributionSweeps", 50)
    )
{
    if (nRedistributionSweeps_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "nRedistributionSweeps " << nRedistributionSweeps_ << " in "
            << dict.name() << "; allowed: an integer >= 0"
            << exit(FatalIOError);
    }
    if (mesh_.nSolutionD() == 2)
    {
        // Only x-y meshes: the solid's 2D elements are triangles in x-y
        if (mesh_.geometricD()[vector::Z] != -1)
        {
            FatalIOErrorInFunction(dict)
                << "2D fluid mesh " << mesh_.time().path()
                << " is not empty in z (geometricD = "
                << mesh_.geometricD() << "); the 2D immersed body needs a"
                << " mesh in the x-y plane, one cell thick in z"
                << exit(FatalIOError);
        }
        const boundBox& bb = mesh_.bounds();
        depth_ = bb.max().z() - bb.min().z();
        zMid_ = 0.5*(bb.max().z() + bb.min().z());
    }
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

void Foam::solidToFluidMapping::checkInput
(
    const label dim,
    const std::vector<double>& points,
    const std::vector<double>& velocities
) const
{
    if (dim != 2 && dim != 3)
    {
        FatalErrorInFunction
            << "solid elements of dimension " << dim
            << "; allowed: 2 (triangles) or 3 (tetrahedra)"
            << exit(FatalError);
    }
    if (dim != mesh_.nSolutionD())
    {
        FatalErrorInFunction
            << "solid of dimension " << dim << " on a fluid mesh of "
            << mesh_.nSolutionD() << " solution directions; they must agree"
            << exit(FatalError);
    }
    const size_t nPerElement = (dim + 1)*dim;
    if (points.size() % nPerElement != 0 || velocities.size() != points.size())
    {
        FatalErrorInFunction
            << points.size() << " vertex coordinates and "
            << velocities.size() << " vertex velocities; both must be the"
            << " same multiple of " << label(nPerElement)
            << " (vertices x components of an element)"
            << exit(FatalError);
    }
}


void Foam::solidToFluidMapping::finish
(
    volScalarField& alphaSolid,
    volVectorField& Usolid,
    mappingStatistics& stats
) const
{
    scalarField& alpha = alphaSolid.primitiveFieldRef();
    vectorField& Us = Usolid.primitiveFieldRef();
    const scalarField& V = mesh_.V();
    const labelListList& cellCells = mesh_.cellCells();

    // Pass the volume above alpha = 1 on to the face neighbours in
    // proportion to their room, with its velocity; sweeps carry it from a
    // full cell to the nearest with room. What is left is clipped.
    for (label sweep = 0; sweep < nRedistributionSweeps_; ++sweep)
    {
        label nOver = 0;
        forAll(alpha, celli)
        {
            if (alpha[celli] <= 1) continue;
            ++nOver;

            const labelList& nbrs = cellCells[celli];
            scalar room = 0;
            for (const label nbr : nbrs)
            {
                room += max(1 - alpha[nbr], scalar(0))*V[nbr];
            }

            // Into the room of the neighbours; where they are all full,
            // to all of them by volume, to go on from there next sweep
            const scalar excess = (alpha[celli] - 1)*V[celli];
            const scalar moved = (room > 0 ? min(excess, room) : excess);
            scalar total = room;
            if (room <= 0)
            {
                for (const label nbr : nbrs) total += V[nbr];
            }
            for (const label nbr : nbrs)
            {
                const scalar w =
                    room > 0 ? max(1 - alpha[nbr], scalar(0))*V[nbr] : V[nbr];
                const scalar dV = moved*w/total;
                if (dV <= 0) continue;
                const scalar Vnbr = alpha[nbr]*V[nbr];
                Us[nbr] = (Vnbr*Us[nbr] + dV*Us[celli])/(Vnbr + dV);
                alpha[nbr] += dV/V[nbr];
            }
            alpha[celli] -= moved/V[celli];
        }
        if (nOver == 0) break;
    }

    scalar clipped = 0, mapped = 0;
    forAll(alpha, celli)
    {
        if (alpha[celli] > 1)
        {
            clipped += (alpha[celli] - 1)*V[celli];
            alpha[celli] = 1;
        }
        mapped += alpha[celli]*V[celli];
    }

    stats.clippedVolume = returnReduce(clipped, sumOp<scalar>());
    stats.mappedVolume = returnReduce(mapped, sumOp<scalar>());

    alphaSolid.correctBoundaryConditions();
    Usolid.correctBoundaryConditions();
}


// ************************************************************************* //
