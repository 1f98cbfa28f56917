/*---------------------------------------------------------------------------*\
  fdemFoam: the OpenFOAM side
\*---------------------------------------------------------------------------*/

#include "exactOverlap.H"
#include "fvMesh.H"
#include "treeDataCell.H"
#include "indexedOctree.H"
#include "treeBoundBox.H"
#include "boundBox.H"
#include "cpuTime.H"
#include "processorPolyPatch.H"
#include "addToRunTimeSelectionTable.H"
#include "simplexClip.H"
#include "fdemProperties.H"

#include <algorithm>
#include <chrono>
#include <limits>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace solidToFluidMappings
{
    defineTypeNameAndDebug(exactOverlap, 0);
    addToRunTimeSelectionTable(solidToFluidMapping, exactOverlap, dictionary);
}
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

using fdem::simplexClip::simplexList;
using fdem::simplexClip::vertex;

//- Measure of a piece and the integrals of the element's barycentric
//  coordinates over it
struct pieceIntegral
{
    double vol = 0;
    double lam[4] = {0, 0, 0, 0};
};


//- Add the measures and barycentric integrals of the simplices of L
template<int K>
inline void integrate(const simplexList<K>& L, pieceIntegral& a)
{
    for (int i = 0; i < L.n; ++i)
    {
        const double m = fdem::simplexClip::measure<K>(L.s[i]);
        a.vol += m;
        const double w = m/(K + 1);
        for (int v = 0; v <= K; ++v)
        {
            for (int k = 0; k <= K; ++k)
            {
                a.lam[k] += w*L.s[i][v].lc[k];
            }
        }
    }
}


template<int K>
void clipIntegrate
(
    const simplexList<K>& L,
    const double* const* c,
    const int nc,
    pieceIntegral& a
);


//- As clipIntegrate, for a list too long to clip at once: in chunks
//  whose clip fits a simplexList (its own stack frame)
template<int K>
__attribute__((noinline)) void clipIntegrateChunked
(
    const simplexList<K>& L,
    const double* const* c,
    const int nc,
    pieceIntegral& a
)
{
    constexpr int chunk = simplexList<K>::capacity/(K == 3 ? 3 : 2);
    simplexList<K> part;
    for (int i0 = 0; i0 < L.n; i0 += chunk)
    {
        part.n = std::min(chunk, L.n - i0);
        for (int s = 0; s < part.n; ++s)
        {
            for (int k = 0; k <= K; ++k)
            {
                part.s[s][k] = L.s[i0 + s][k];
            }
        }
        clipIntegrate<K>(part, c, nc, a);
    }
}


//- Clip the simplices of L by the half-spaces c[0..nc) (g = c.lt >= 0)
//  and integrate what is left. A clip makes at most 3 (K = 3) or 2
//  (K = 2) simplices of one, so a list is clipped whole only while that
//  fits simplexList's capacity, in chunks otherwise: any number of planes
//  works (depth-first), with no overflow.
template<int K>
void clipIntegrate
(
    const simplexList<K>& L,
    const double* const* c,
    const int nc,
    pieceIntegral& a
)
{
    if (nc == 0)
    {
        integrate<K>(L, a);
        return;
    }
    constexpr int chunk = simplexList<K>::capacity/(K == 3 ? 3 : 2);
    if (L.n > chunk)
    {
        clipIntegrateChunked<K>(L, c, nc, a);
        return;
    }
    simplexList<K> out;
    fdem::simplexClip::clip<K>(L, c[0], out);
    if (out.n > 0)
    {
        clipIntegrate<K>(out, c + 1, nc - 1, a);
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

Foam::solidToFluidMappings::exactOverlap::exactOverlap
(
    const fvMesh& mesh,
    const dictionary& dict
)
:
    solidToFluidMapping(typeName, mesh, dict),
    walk_(true),
    planeStart_(),
    planes_(),
    localBb_(),
    occupied_(),
    nBins_{1, 1, 1},
    binSize_{1, 1, 1},
    remapDisplacement_
    (
        fdemProperties::getAboveOrDefault
        (
            coeffs_, "remapDisplacement", 0, 0, false
        )
    ),
    elementPieces_(),
    clippedPoints_(),
    clippedMeasure_(),
    seedCell_(),
    geometryTimeIndex_(-1),
    firstMap_(true)
{
    const word search(coeffs_.getOrDefault<word>("cellSearch", "walk"));
    if (search == "walk")
    {
        walk_ = true;
    }
    else if (search == "octree")
    {
        walk_ = false;
    }
    else
    {
        FatalIOErrorInFunction(coeffs_)
            << "cellSearch " << search << " in " << coeffs_.name()
            << "; allowed: walk, octree" << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

bool Foam::solidToFluidMappings::exactOverlap::touchesCells
(
    const double bbMin[3],
    const double bbMax[3],
    const int dim
) const
{
    label lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
    for (int d = 0; d < dim; ++d)
    {
        const scalar a = (bbMin[d] - localBb_.min()[d])/binSize_[d];
        const scalar b = (bbMax[d] - localBb_.min()[d])/binSize_[d];
        if (b < 0 || a > nBins_[d])
        {
            return false;
        }
        lo[d] = max(label(0), label(a));
        hi[d] = min(nBins_[d] - 1, label(b));
    }
    for (label k = lo[2]; k <= hi[2]; ++k)
    {
        for (label j = lo[1]; j <= hi[1]; ++j)
        {
            for (label i = lo[0]; i <= hi[0]; ++i)
            {
                if (occupied_[(k*nBins_[1] + j)*nBins_[0] + i]) return true;
            }
        }
    }
    return false;
}


void Foam::solidToFluidMappings::exactOverlap::updateGeometry() const
{
    if
    (
        !planeStart_.empty()
     && (!mesh_.changing() || geometryTimeIndex_ == mesh_.time().timeIndex())
    )
    {
        return;
    }

    cpuTime timer;

    const bool twoD = (mesh_.nSolutionD() == 2);
    const label nCells = mesh_.nCells();
    const vectorField& Sf = mesh_.faceAreas();
    const vectorField& Cf = mesh_.faceCentres();
    const labelList& own = mesh_.faceOwner();
    const labelList& nei = mesh_.faceNeighbour();
    const label nInternal = mesh_.nInternalFaces();
    const cellList& cells = mesh_.cells();

    // Boundary faces to another processor's part of the mesh
    boolList onProcessor(mesh_.nFaces() - nInternal, false);
    for (const polyPatch& pp : mesh_.boundaryMesh())
    {
        if (isA<processorPolyPatch>(pp))
        {
            for (label i = 0; i < pp.size(); ++i)
            {
                onProcessor[pp.start() + i - nInternal] = true;
            }
        }
    }

    planeStart_.assign(nCells + 1, 0);
    planes_.clear();
    planes_.reserve(size_t(twoD ? 4 : 6)*nCells);

    forAll(cells, celli)
    {
        planeStart_[celli] = label(planes_.size());
        for (const label facei : cells[celli])
        {
            vector n(Sf[facei]);
            if (twoD)
            {
                // Front and back: not part of the cross-section
                if (mag(n.z()) > 0.5*mag(n)) continue;
                n.z() = 0;
            }
            const scalar magN = mag(n);
            if (magN < VSMALL) continue;
            n /= magN;
            const point& cf = Cf[facei];
            const double d =
                n.x()*cf.x() + n.y()*cf.y() + (twoD ? 0 : n.z()*cf.z());

            // Inside (Cf - x).n >= 0 for the owner, the exact negation for
            // the neighbour
            cellPlane p;
            const double s = (own[facei] == celli ? -1 : 1);
            p.c[0] = s*n.x();
            p.c[1] = s*n.y();
            p.c[2] = s*n.z();
            p.c[3] = -s*d;
            p.nbr =
                facei < nInternal
              ? (own[facei] == celli ? nei[facei] : own[facei])
              : (onProcessor[facei - nInternal] ? -2 : -1);
            planes_.push_back(p);
        }
    }
    planeStart_[nCells] = label(planes_.size());

    // Cell labels of another mesh are no seeds, nor stored pieces
    seedCell_.clear();
    elementPieces_.clear();

    // This processor's part of the mesh, and where in it the cells are:
    // some four bins a cell
    localBb_ = boundBox(mesh_.points(), false);
    {
        const int K = twoD ? 2 : 3;
        const vector span = localBb_.span();
        scalar measure = 1;
        for (int d = 0; d < K; ++d) measure *= max(span[d], VSMALL);
        const scalar nTarget = min(4.0*max(nCells, label(1)), 4e6);
        const scalar side = Foam::pow(measure/nTarget, 1.0/K);
        label nAll = 1;
        for (int d = 0; d < 3; ++d)
        {
            nBins_[d] =
                d < K ? max(label(1), min(label(4096), label(span[d]/side + 0.5))) : 1;
            binSize_[d] = max(span[d], VSMALL)/nBins_[d];
            nAll *= nBins_[d];
        }
        occupied_.assign(nAll, 0);
        const pointField& pts = mesh_.points();
        const labelListList& cp = mesh_.cellPoints();
        forAll(cells, celli)
        {
            label lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
            for (int d = 0; d < K; ++d)
            {
                scalar a = GREAT, b = -GREAT;
                for (const label pointi : cp[celli])
                {
                    a = min(a, pts[pointi][d]);
                    b = max(b, pts[pointi][d]);
                }
                lo[d] = max(label(0), label((a - localBb_.min()[d])/binSize_[d]) - 1);
                hi[d] = min(nBins_[d] - 1, label((b - localBb_.min()[d])/binSize_[d]) + 1);
            }
            for (label k = lo[2]; k <= hi[2]; ++k)
            {
                for (label j = lo[1]; j <= hi[1]; ++j)
                {
                    for (label i = lo[0]; i <= hi[0]; ++i)
                    {
                        occupied_[(k*nBins_[1] + j)*nBins_[0] + i] = 1;
                    }
                }
            }
        }
    }

    // Convex with planar faces: every point of a cell inside all of its
    // planes (relative to the cell size)
    const pointField& pts = mesh_.points();
    const labelListList& cellPoints = mesh_.cellPoints();
    const scalarField& V = mesh_.V();
    label nApprox = 0;
    scalar worst = 0;
    forAll(cells, celli)
    {
        const scalar h =
            twoD ? Foam::sqrt(V[celli]/depth_) : Foam::cbrt(V[celli]);
        scalar gMin = 0;
        for (label k = planeStart_[celli]; k < planeStart_[celli + 1]; ++k)
        {
            const double* c = planes_[k].c;
            for (const label pointi : cellPoints[celli])
            {
                const point& x = pts[pointi];
                gMin = min
                (
                    gMin,
                    c[0]*x.x() + c[1]*x.y() + c[2]*x.z() + c[3]
                );
            }
        }
        if (gMin < -1e-8*h)
        {
            ++nApprox;
            worst = max(worst, -gMin/h);
        }
    }
    reduce(nApprox, sumOp<label>());
    reduce(worst, maxOp<scalar>());

    geometryTimeIndex_ = mesh_.time().timeIndex();

    if (debug || firstMap_)
    {
        Info<< "exactOverlap: planes of "
            << returnReduce(nCells, sumOp<label>()) << " cells made in "
            << timer.elapsedCpuTime() << " s" << endl;
    }
    if (nApprox > 0)
    {
        WarningInFunction
            << nApprox << " cells are not convex or have non-planar faces"
            << " (points up to " << worst << " of the cell size outside the"
            << " cell's face planes); the mapping is approximate there"
            << endl;
    }
}


template<int K>
Foam::solidToFluidMapping::mappingStatistics
Foam::solidToFluidMappings::exactOverlap::mapElements
(
    const std::vector<double>& points,
    const std::vector<double>& velocities,
    volScalarField& alphaSolid,
    volVectorField& Usolid
) const
{
    using fdem::simplexClip::simplexList;
    using fdem::simplexClip::vertex;

    updateGeometry();

    const auto start = std::chrono::steady_clock::now();

    constexpr int nVert = K + 1;
    constexpr int nPerElement = nVert*K;
    const label nElements = label(points.size())/nPerElement;

    mappingStatistics stats;

    // Deposit volume into alpha and the velocity integral into Usolid;
    // divide at the end
    scalarField& alpha = alphaSolid.primitiveFieldRef();
    vectorField& Us = Usolid.primitiveFieldRef();
    alpha = 0;
    Us = Zero;

    const scalarField& V = mesh_.V();
    const vectorField& C = mesh_.C();
    const pointField& pts = mesh_.points();
    const labelListList& cellPoints = mesh_.cellPoints();

    // The mesh octree where needed (built on first use: timed)
    const indexedOctree<treeDataCell>* treePtr = nullptr;
    auto tree = [&]() -> const indexedOctree<treeDataCell>&
    {
        if (!treePtr)
        {
            cpuTime timer;
            treePtr = &mesh_.cellTree();
            if (debug || firstMap_)
            {
                Info<< "exactOverlap: mesh octree in "
                    << timer.elapsedCpuTime() << " s" << endl;
            }
        }
        return *treePtr;
    };

    // 2D: measures are areas, the mesh's volumes area x depth
    const scalar depthFactor = (K == 2 ? depth_ : 1);

    label maxPlanes = 0;
    for (size_t i = 0; i + 1 < planeStart_.size(); ++i)
    {
        maxPlanes = max(maxPlanes, planeStart_[i + 1] - planeStart_[i]);
    }
    std::vector<const double*> active(maxPlanes + 1);
    std::vector<label> activeNbr(maxPlanes + 1);

    std::vector<label> stamp(mesh_.nCells(), -1);
    std::vector<label> queue;
    queue.reserve(64);

    if (label(seedCell_.size()) != nElements)
    {
        seedCell_.assign(nElements, -1);
    }
    const bool reuse = (remapDisplacement_ > 0);
    if (reuse && label(elementPieces_.size()) != nElements)
    {
        // -1: never clipped
        elementPieces_.assign(nElements, std::vector<storedPiece>());
        clippedPoints_.assign(points.size(), 0);
        clippedMeasure_.assign(nElements, -1);
    }
    label nClipped = 0;

    label hint = -1;
    scalar deposited = 0;
    label nPieces = 0;

    for (label e = 0; e < nElements; ++e)
    {
        const double* xp = &points[size_t(e)*nPerElement];
        const double* up = &velocities[size_t(e)*nPerElement];

        // Clip vertices: x, lt = (x, 1) for the planes, lc = barycentric
        simplexList<K> E;
        E.n = 1;
        vertex* ev = E.s[0];
        vector u[nVert];
        double bbMin[3] = {0, 0, 0}, bbMax[3] = {0, 0, 0};
        for (int v = 0; v < nVert; ++v)
        {
            for (int d = 0; d < 3; ++d)
            {
                ev[v].x[d] = (d < K ? xp[v*K + d] : 0);
                ev[v].lt[d] = ev[v].x[d];
                u[v][d] = (d < K ? up[v*K + d] : 0);
                bbMin[d] = (v == 0 ? ev[v].x[d] : min(bbMin[d], ev[v].x[d]));
                bbMax[d] = (v == 0 ? ev[v].x[d] : max(bbMax[d], ev[v].x[d]));
            }
            ev[v].lt[3] = 1;
            for (int k = 0; k < 4; ++k)
            {
                ev[v].lc[k] = (k == v ? 1 : 0);
            }
        }

        const double Ve = fdem::simplexClip::measure<K>(ev);
        stats.solidVolume += Ve*depthFactor;
        if (!(Ve > 0))
        {
            continue;
        }

        // Moved little since its last clipping: its stored pieces
        if (reuse && clippedMeasure_[e] > 0)
        {
            const double* xr = &clippedPoints_[size_t(e)*nPerElement];
            const double tol2 =
                sqr(remapDisplacement_)
               *std::pow(clippedMeasure_[e], 2.0/K);
            bool still = true;
            for (int v = 0; v < nVert && still; ++v)
            {
                double d2 = 0;
                for (int d = 0; d < K; ++d)
                {
                    d2 += sqr(xp[v*K + d] - xr[v*K + d]);
                }
                still = (d2 <= tol2);
            }
            if (still)
            {
                const double scale = Ve/clippedMeasure_[e];
                for (const storedPiece& sp : elementPieces_[e])
                {
                    const double vol = scale*sp.vol;
                    alpha[sp.cell] += vol*depthFactor;
                    vector Ui(Zero);
                    for (int k = 0; k <= K; ++k) Ui += sp.lam[k]*u[k];
                    Us[sp.cell] += (depthFactor*scale)*Ui;
                    deposited += vol*depthFactor;
                    ++nPieces;
                }
                continue;
            }
        }
        ++nClipped;
        std::vector<storedPiece>* record = nullptr;
        if (reuse)
        {
            record = &elementPieces_[e];
            record->clear();
            std::copy
            (
                xp, xp + nPerElement,
                clippedPoints_.begin() + size_t(e)*nPerElement
            );
            clippedMeasure_[e] = Ve;
        }

        // Not on this processor's mesh (its bounding box): nothing to do
        bool outside = false;
        for (int d = 0; d < K; ++d)
        {
            if (bbMax[d] < localBb_.min()[d] || bbMin[d] > localBb_.max()[d])
            {
                outside = true;
            }
        }
        if (outside || !touchesCells(bbMin, bbMax, K))
        {
            continue;
        }

        // Barycentric coordinates lambda_k = a_k.(x - x0), k = 1..K, for
        // the whole-cell test
        double a[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
        {
            double m[3][3];
            for (int k = 0; k < K; ++k)
            {
                for (int d = 0; d < K; ++d)
                {
                    m[d][k] = ev[k + 1].x[d] - ev[0].x[d];
                }
            }
            if (K == 2)
            {
                const double det = m[0][0]*m[1][1] - m[0][1]*m[1][0];
                a[0][0] = m[1][1]/det;  a[0][1] = -m[0][1]/det;
                a[1][0] = -m[1][0]/det; a[1][1] = m[0][0]/det;
            }
            else
            {
                const double det =
                    m[0][0]*(m[1][1]*m[2][2] - m[1][2]*m[2][1])
                  - m[0][1]*(m[1][0]*m[2][2] - m[1][2]*m[2][0])
                  + m[0][2]*(m[1][0]*m[2][1] - m[1][1]*m[2][0]);
                for (int i = 0; i < 3; ++i)
                {
                    for (int j = 0; j < 3; ++j)
                    {
                        // Inverse = adjugate/det: a[i][j] = cof(j, i)/det
                        const int r0 = (j + 1) % 3, r1 = (j + 2) % 3;
                        const int c0 = (i + 1) % 3, c1 = (i + 2) % 3;
                        a[i][j] =
                            (m[r0][c0]*m[r1][c1] - m[r0][c1]*m[r1][c0])/det;
                    }
                }
            }
        }
        auto barycentric = [&](const point& x, double lam[4])
        {
            double s = 0;
            for (int k = 0; k < K; ++k)
            {
                double l = 0;
                for (int d = 0; d < K; ++d)
                {
                    l += a[k][d]*(x[d] - ev[0].x[d]);
                }
                lam[k + 1] = l;
                s += l;
            }
            lam[0] = 1 - s;
        };

        // The overlap with one cell, deposited; pushes the neighbours
        // across the cutting planes when flood is set. True if positive.
        scalar collected = 0;
        auto process = [&](const label celli, const bool flood) -> bool
        {
            const label p0 = planeStart_[celli], p1 = planeStart_[celli + 1];
            int nA = 0;
            for (label p = p0; p < p1; ++p)
            {
                const double* c = planes_[p].c;
                double gMin = std::numeric_limits<double>::max();
                double gMax = -gMin;
                for (int v = 0; v < nVert; ++v)
                {
                    const double g =
                        c[0]*ev[v].x[0] + c[1]*ev[v].x[1]
                      + c[2]*ev[v].x[2] + c[3];
                    gMin = std::min(gMin, g);
                    gMax = std::max(gMax, g);
                }
                if (gMax <= 0)
                {
                    return false;
                }
                if (gMin < 0)
                {
                    activeNbr[nA] = planes_[p].nbr;
                    active[nA++] = c;
                }
            }

            pieceIntegral I;
            bool wholeCell = false;
            if (nA == p1 - p0)
            {
                // Every plane cuts the element: the cell may lie in it
                wholeCell = true;
                double lam[4] = {0, 0, 0, 0};
                for (const label pointi : cellPoints[celli])
                {
                    barycentric(pts[pointi], lam);
                    if (lam[0] < 0 || lam[1] < 0 || lam[2] < 0 || lam[3] < 0)
                    {
                        wholeCell = false;
                        break;
                    }
                }
                if (wholeCell)
                {
                    I.vol = V[celli]/depthFactor;
                    barycentric(C[celli], lam);
                    for (int k = 0; k <= K; ++k) I.lam[k] = I.vol*lam[k];
                }
            }
            if (!wholeCell)
            {
                if (nA == 0)
                {
                    I.vol = Ve;
                    for (int k = 0; k <= K; ++k) I.lam[k] = Ve/nVert;
                }
                else
                {
                    clipIntegrate<K>(E, active.data(), nA, I);
                }
            }
            if (!(I.vol > 0))
            {
                return false;
            }

            ++nPieces;
            collected += I.vol;
            if (record)
            {
                storedPiece sp{celli, I.vol, {0, 0, 0, 0}};
                for (int k = 0; k <= K; ++k) sp.lam[k] = I.lam[k];
                record->push_back(sp);
            }
            alpha[celli] += I.vol*depthFactor;
            vector Ui(Zero);
            for (int k = 0; k <= K; ++k) Ui += I.lam[k]*u[k];
            Us[celli] += depthFactor*Ui;

            if (flood)
            {
                for (int k = 0; k < nA; ++k)
                {
                    const label nbr = activeNbr[k];
                    if (nbr >= 0 && stamp[nbr] != e)
                    {
                        stamp[nbr] = e;
                        queue.push_back(nbr);
                    }
                }
            }
            return true;
        };

        bool complete = false;
        if (walk_)
        {
            // The cell of the centroid: walk from the hint across the
            // plane the point is most beyond, the octree where that leaves
            // the mesh or does not settle
            point xc(Zero);
            for (int v = 0; v < nVert; ++v)
            {
                for (int d = 0; d < K; ++d) xc[d] += ev[v].x[d]/nVert;
            }
            if (K == 2) xc.z() = zMid_;

            // From the element's last cell, else the previous element's,
            // else cell 0. The walk is bounded by the mesh size only: a
            // step costs a cell's planes, the octree's findInside (tet
            // decomposition) hundreds of them
            label seed = -1;
            // The walk left through another processor's face: the last
            // cell here (the element is that processor's, or partly)
            label exitCell = -1;
            const label maxSteps = mesh_.nCells();
            label start = seedCell_[e] >= 0 ? seedCell_[e] : hint;
            if (start < 0 && mesh_.nCells() > 0)
            {
                start = 0;
            }
            if (start >= 0)
            {
                label celli = start;
                for (label step = 0; step < maxSteps; ++step)
                {
                    label best = -1;
                    double gBest = 0;
                    for
                    (
                        label p = planeStart_[celli];
                        p < planeStart_[celli + 1];
                        ++p
                    )
                    {
                        const double* c = planes_[p].c;
                        const double g =
                            c[0]*xc.x() + c[1]*xc.y()
                          + (K == 3 ? c[2]*xc.z() : 0) + c[3];
                        if (g < gBest)
                        {
                            gBest = g;
                            best = p;
                        }
                    }
                    if (best < 0)
                    {
                        seed = celli;
                        break;
                    }
                    if (planes_[best].nbr == -2)
                    {
                        exitCell = celli;
                    }
                    celli = planes_[best].nbr;
                    if (celli < 0) break;
                }
            }
            // The walk left through another processor's face: the
            // centroid is not here, so not the octree's search for it; the
            // box search below finds the element's pieces here (an element
            // across the processors' staircase may have several), and
            // the next walk starts where this one left
            if (seed < 0 && exitCell >= 0)
            {
                seedCell_[e] = exitCell;
            }
            else if (seed < 0)
            {
                seed = tree().findInside(xc);
            }

            if (seed >= 0)
            {
                hint = seed;
                seedCell_[e] = seed;
                stamp[seed] = e;
                queue.clear();
                queue.push_back(seed);
                for (size_t q = 0; q < queue.size(); ++q)
                {
                    process(queue[q], true);
                }
                complete = (collected >= Ve*(1 - 1e-11));
            }
        }

        if (!complete)
        {
            // Candidates of the bounding box; 2D: the mid-plane
            if (K == 2)
            {
                bbMin[2] = bbMax[2] = zMid_;
            }
            const treeBoundBox bb
            (
                point(bbMin[0], bbMin[1], bbMin[2]),
                point(bbMax[0], bbMax[1], bbMax[2])
            );
            for (const label celli : tree().findBox(bb))
            {
                if (stamp[celli] == e) continue;
                stamp[celli] = e;
                process(celli, false);
            }
        }

        deposited += collected*depthFactor;
    }

    if (debug || firstMap_)
    {
        const double t = std::chrono::duration<double>
        (
            std::chrono::steady_clock::now() - start
        ).count();
        Info<< "exactOverlap: " << nElements << " elements ("
            << nClipped << " clipped), " << nPieces
            << " element-cell pieces in " << t << " s wall ("
            << (t > 0 ? nElements/t : 0) << " elements/s)" << endl;
    }

    // Volumes -> fractions, velocity integrals -> mean velocities
    forAll(alpha, celli)
    {
        if (alpha[celli] > 0)
        {
            Us[celli] /= alpha[celli];
            alpha[celli] /= V[celli];
        }
    }

    if (debug || firstMap_)
    {
        Info<< "exactOverlap: max alphaSolid before redistribution = "
            << gMax(alpha) << endl;
    }

    // Every processor maps all elements; what none of them holds is
    // outside the mesh
    stats.nElements = nElements;
    stats.nSamples = nPieces;
    stats.outsideVolume =
        stats.solidVolume - returnReduce(deposited, sumOp<scalar>());

    finish(alphaSolid, Usolid, stats);

    firstMap_ = false;

    return stats;
}


Foam::solidToFluidMapping::mappingStatistics
Foam::solidToFluidMappings::exactOverlap::map
(
    const label dim,
    const std::vector<double>& points,
    const std::vector<double>& velocities,
    volScalarField& alphaSolid,
    volVectorField& Usolid
) const
{
    checkInput(dim, points, velocities);

    return
        dim == 2
      ? mapElements<2>(points, velocities, alphaSolid, Usolid)
      : mapElements<3>(points, velocities, alphaSolid, Usolid);
}


// ************************************************************************* //
