/*---------------------------------------------------------------------------*\
  fdemFoam: the OpenFOAM side
\*---------------------------------------------------------------------------*/

#include "fluidCoupling.H"
#include "fvcGrad.H"
#include "fdemProperties.H"
#include "immersedBodyForce.H"
#include "poreFlow.H"
#include "regionSplit.H"
#include "syncTools.H"

#include <algorithm>
#include <cmath>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fluidCoupling::fluidCoupling(const fvMesh& mesh, const dictionary& dict)
:
    mesh_(mesh),
    rhoFluid_(immersedBodyForce::density(mesh)),
    backPressure_(dict.getOrDefault<scalar>("backPressure", 0)),
    minPressure_(dict.getOrDefault<scalar>("minPressure", -1e5)),
    addedMassCoeff_
    (
        fdemProperties::getAboveOrDefault(dict, "addedMassCoeff", 1, 0, false)
    ),
    fluidForces_(dict.getOrDefault<Switch>("fluidForces", true)),
    pName_(dict.getOrDefault<word>("p", "p")),
    UName_(dict.getOrDefault<word>("U", "U")),
    mapping_(),
    lastMap_(),
    mapInterval_(dict.getOrDefault<label>("mapInterval", 1)),
    callsSinceMap_(0),
    nCracksAtMap_(0),
    nWetted_(0),
    fluidForce_(Zero),
    fluidForceUncavitated_(Zero),
    massExchange_(dict.getOrDefault<Switch>("fluidMassExchange", true)),
    waterToRock_(0),
    waterTaken_(0),
    unresolvedCells_
    (
        fdemProperties::getAboveOrDefault(dict, "unresolvedCells", 3, 0, false)
    ),
    fragments_(),
    nCracksAtFragments_(-1),
    nUnresolved_(0),
    nUnresolvedAtMap_(0),
    unresolvedVolume_(0),
    unresolvedForce_(Zero)
{
    localBounds_ = boundBox(mesh_.points(), false);

    // The water's pressure on the rock: a back pressure that is a number,
    // and a cavitation floor below it (a floor above it would push on the
    // rock with more than the water around it ever does)
    if (!std::isfinite(backPressure_))
    {
        FatalIOErrorInFunction(dict)
            << "entry 'backPressure' = " << backPressure_ << " in "
            << dict.name() << ": allowed a finite pressure [Pa]"
            << exit(FatalIOError);
    }
    if (!std::isfinite(minPressure_) || minPressure_ > backPressure_)
    {
        FatalIOErrorInFunction(dict)
            << "entry 'minPressure' = " << minPressure_ << " in "
            << dict.name() << ": allowed a finite pressure [Pa, gauge] at or"
            << " below backPressure (" << backPressure_ << "): the lowest"
            << " pressure the water can pull with before it cavitates"
            << exit(FatalIOError);
    }
    if (dict.found("rhoFluid"))
    {
        FatalIOErrorInFunction(dict)
            << "entry 'rhoFluid' in " << dict.name() << " is no longer read:"
            << " the fluid density is entry 'rho' of"
            << " constant/transportProperties (one value for the solver's"
            << " force and the solid's coupling); allowed: remove rhoFluid,"
            << " set rho there" << exit(FatalIOError);
    }

    dictionary mappingDict;
    mappingDict.add("model", word("exactOverlap"));
    if (dict.found("mapping"))
    {
        mappingDict = dict.subDict("mapping");
    }
    mapping_ = solidToFluidMapping::New(mesh_, mappingDict);

    if (mapInterval_ < 1)
    {
        FatalIOErrorInFunction(dict)
            << "entry 'mapInterval' = " << mapInterval_ << " in "
            << dict.name() << ": allowed an integer >= 1"
            << exit(FatalIOError);
    }

    // The mesh's search structures, made now on every processor: their
    // first use builds them with a parallel exchange (the tet base
    // points), which one processor searching alone would wait on forever
    (void)mesh_.tetBasePtIs();
    (void)mesh_.cellTree();

    wordList fields({word("alphaSolid"), word("Usolid")});
    if (unresolvedCells_ > 0)
    {
        fields.append(word("fragmentDrag"));
        fields.append(word("fragmentDragSource"));
    }
    if (massExchange_)
    {
        fields.append(word("solidInflow"));
        fields.append(word("solidInflowCoeff"));
    }
    for (const word& name : fields)
    {
        if (!mesh_.foundObject<regIOobject>(name))
        {
            FatalIOErrorInFunction(dict)
                << "the fluid mesh has no field '" << name << "' for "
                << dict.name() << ": allowed only in a solver with an"
                << " immersed body (ibPimpleFoam)" << exit(FatalIOError);
        }
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::label Foam::fluidCoupling::findCell
(
    const point& p,
    const label cached
) const
{
    if (cached >= 0)
    {
        if (mesh_.pointInCell(p, cached, polyMesh::FACE_PLANES))
        {
            return cached;
        }
        for (const label nbr : mesh_.cellCells()[cached])
        {
            if (mesh_.pointInCell(p, nbr, polyMesh::FACE_PLANES))
            {
                return nbr;
            }
        }
    }
    // Elsewhere: the mesh octree (CELL_TETS), not FACE_PLANES' linear
    // search over all cells, which the dry faces (on symmetry planes, out
    // of the fluid mesh) paid every recheck
    if (!localBounds_.contains(p))
    {
        return -1;
    }
    return mesh_.findCell(p, polyMesh::CELL_TETS);
}


Foam::scalar Foam::fluidCoupling::cellSize(const label c, const int dim) const
{
    return
        dim == 2
      ? Foam::sqrt(mesh_.V()[c]/mesh_.bounds().span().z())
      : Foam::cbrt(mesh_.V()[c]);
}


Foam::boolList Foam::fluidCoupling::openWater
(
    const volScalarField& alpha
) const
{
    constexpr scalar solidAlpha = 0.5;
    const scalarField& a = alpha.primitiveField();
    const labelUList& own = mesh_.faceOwner();
    const labelUList& nei = mesh_.faceNeighbour();
    const label nInternal = mesh_.nInternalFaces();

    // Solid cells part the water into bodies
    boolList blocked(mesh_.nFaces(), false);
    for (label f = 0; f < nInternal; ++f)
    {
        blocked[f] = a[own[f]] >= solidAlpha || a[nei[f]] >= solidAlpha;
    }
    scalarField nbrA;
    syncTools::swapBoundaryCellList(mesh_, a, nbrA);
    for (label f = nInternal; f < mesh_.nFaces(); ++f)
    {
        blocked[f] =
            a[own[f]] >= solidAlpha || nbrA[f - nInternal] >= solidAlpha;
    }
    const regionSplit bodies(mesh_, blocked);

    // A body is open where it reaches an inlet or outlet; the largest is
    // too (a closed box of water)
    boolList open(bodies.nRegions(), false);
    scalarList volume(bodies.nRegions(), Zero);
    forAll(a, c)
    {
        if (a[c] < solidAlpha)
        {
            volume[bodies[c]] += mesh_.V()[c];
        }
    }
    for (const polyPatch& pp : mesh_.boundaryMesh())
    {
        if (pp.type() != polyPatch::typeName)
        {
            continue;
        }
        for (label i = 0; i < pp.size(); ++i)
        {
            const label c = own[pp.start() + i];
            if (a[c] < solidAlpha)
            {
                open[bodies[c]] = true;
            }
        }
    }
    if (Pstream::parRun())
    {
        Pstream::listCombineGather(open, orEqOp<bool>());
        Pstream::listCombineScatter(open);
        Pstream::listCombineGather(volume, plusEqOp<scalar>());
        Pstream::listCombineScatter(volume);
    }
    label largest = -1;
    forAll(volume, r)
    {
        if (volume[r] > 0 && (largest < 0 || volume[r] > volume[largest]))
        {
            largest = r;
        }
    }
    if (largest >= 0)
    {
        open[largest] = true;
    }

    boolList cellOpen(a.size(), false);
    forAll(a, c)
    {
        cellOpen[c] = a[c] < solidAlpha && open[bodies[c]];
    }
    return cellOpen;
}


Foam::scalar Foam::fluidCoupling::midPlane() const
{
    return 0.5*(mesh_.bounds().min().z() + mesh_.bounds().max().z());
}


void Foam::fluidCoupling::sumOverProcessors(std::vector<scalar>& v)
{
    if (!Pstream::parRun())
    {
        return;
    }
    scalarList l(label(v.size()));
    std::copy(v.begin(), v.end(), l.begin());
    Pstream::listCombineGather(l, plusEqOp<scalar>());
    Pstream::listCombineScatter(l);
    std::copy(l.begin(), l.end(), v.begin());
}


void Foam::fluidCoupling::loadFaces
(
    fdem::solid& solid,
    const std::vector<fluidFace>& faces,
    const volScalarField& p,
    const volTensorField& gradU,
    const volScalarField& alpha,
    const scalar nu
)
{
    // Outside the fluid mesh last time: look again only now and then
    constexpr label recheckInterval = 20;
    const int dim = solid.dim();
    const label nFaces = label(faces.size());

    // The faces' centres and normals; the faces searched this step
    std::vector<point> centre(nFaces, Zero);
    std::vector<vector> normal(nFaces, Zero);
    std::vector<char> searched(nFaces, 0);
    for (label f = 0; f < nFaces; ++f)
    {
        const fluidFace& face = faces[f];
        label& skip = skip_[face.index];
        if (skip > 0)
        {
            --skip;
            continue;
        }
        const scalar A = mag(face.S);
        if (A < VSMALL)
        {
            continue;
        }
        searched[f] = 1;
        normal[f] = face.S/A;
        point& c = centre[f];
        for (int k = 0; k < dim; ++k)
        {
            const int n = face.nodes[k];
            c += point(solid.x()[n], solid.y()[n], solid.z()[n]);
        }
        c /= dim;
        // The solid's z is 0 in 2D: sample on the fluid mesh's mid-plane
        if (dim == 2)
        {
            c.z() = midPlane();
        }
    }

    // 1. The size of the fluid cell holding each face's centre: how far
    //    out the fluid side of the interface is
    std::vector<scalar> size(2*nFaces, 0);
    for (label f = 0; f < nFaces; ++f)
    {
        if (!searched[f]) continue;
        label& cell = sampleCell_[faces[f].index];
        cell = findCell(centre[f], cell);
        if (cell >= 0)
        {
            size[2*f] = 1;
            size[2*f + 1] = cellSize(cell, dim);
        }
    }
    sumOverProcessors(size);

    // 2. The fluid half a cell outside the face (count, alphaSolid, p and
    //    the viscous traction), and whether there is solid again a cell
    //    further out (count, alphaSolid)
    //    (and whether the sample is open water: 1, or a pocket: 0)
    constexpr int nSampled = 9;
    std::vector<scalar> sample(nSampled*nFaces, 0);
    // A pocket of water closed off by solid (a cell of an opening crack
    // under an overhanging fragment) is not the jet's water: an
    // incompressible fluid there takes whatever pressure the walls'
    // motion demands (measured: -16 to +250 MPa in one step in a cell of
    // alphaSolid 0.48 under one of 0.79, 0.3 mm deep, waterJet2D coarse
    // at 98 us; the crack flow, its mouth held there, then drove the
    // fragments apart). It loads its faces (a gap's vapour holds a piece
    // back: tests/cases/cavitation) but is no crack's mouth. (Only a rock
    // with water in it has mouths: a scene without pays no regionSplit)
    const boolList open
    (
        solid.flowPtr() ? openWater(alpha) : boolList(alpha.size(), true)
    );
    std::vector<label> sampleCell(nFaces, -1);
    for (label f = 0; f < nFaces; ++f)
    {
        if (!searched[f] || !(size[2*f] > 0)) continue;
        const scalar h = size[2*f + 1]/size[2*f];
        const vector& n = normal[f];
        const label s = findCell(centre[f] + 0.5*h*n, sampleCell_[faces[f].index]);
        scalar* out = &sample[nSampled*f];
        if (s >= 0)
        {
            sampleCell[f] = s;
            const tensor& G = gradU[s];
            const vector viscous = rhoFluid_*nu*((G + G.T()) & n);
            out[0] = 1;
            out[1] = alpha[s];
            out[8] = open[s];
            out[2] = p[s];
            out[3] = viscous.x();
            out[4] = viscous.y();
            out[5] = viscous.z();
        }
        // (in parallel the point beyond may be on this processor when the
        // sample is not)
        if (Pstream::parRun() || (s >= 0 && alpha[s] < 0.5))
        {
            const label b = findCell(centre[f] + 1.5*h*n, s);
            if (b >= 0)
            {
                out[6] = 1;
                out[7] = alpha[b];
            }
        }
    }
    sumOverProcessors(sample);

    // 3. An enclosed pore's walls are its own water's (fdem::poreChambers,
    //    resolved in the solid's sub-steps), not the fluid's, until its
    //    wall is broken through into the open water: then the fluid's
    fdem::poreChambers* chambers =
        solid.flowPtr() ? solid.flowPtr()->chambers() : nullptr;
    const label nOuter = label(solid.boundaryFacetNodes().size());
    auto closedPore = [&](const fluidFace& face)
    {
        return chambers && face.index < nOuter
            ? chambers->closedChamberOfFacet(face.index) : -1;
    };
    if (chambers)
    {
        std::vector<int> opened;
        for (label f = 0; f < nFaces; ++f)
        {
            const int c = searched[f] ? closedPore(faces[f]) : -1;
            const scalar* in = &sample[nSampled*f];
            if (c < 0 || !(size[2*f] > 0) || !(in[0] > 0)) continue;
            const scalar nS = in[0];
            const bool resolved =
                in[1]/nS < 0.5 && !(in[6] > 0 && in[7]/in[6] >= 0.5);
            if (resolved && in[8]/nS >= 0.5) opened.push_back(c);
        }
        for (const int c : opened) chambers->open(c);
    }

    // 4. The loads, the same on every processor
    for (label f = 0; f < nFaces; ++f)
    {
        if (!searched[f]) continue;
        const fluidFace& face = faces[f];
        if (closedPore(face) >= 0) continue;
        const scalar* in = &sample[nSampled*f];
        if (!(size[2*f] > 0) || !(in[0] > 0))
        {
            skip_[face.index] = recheckInterval;
            continue;
        }
        // (a point on a face between two processors' cells: their mean)
        const scalar nS = in[0];
        if (in[1]/nS >= 0.5)
        {
            continue;
        }
        // A gap the fluid does not resolve (solid again within two cells
        // of the face: a crack opening between fragments) is not the
        // fluid's: its pressure there is the incompressible constraint of
        // the fragments' motion (measured: 0.3-1.3 GPa in a cell of
        // alphaSolid 0.48, 1 mm deep, the fragmentation phase of
        // waterJet2D), not water the jet brings; the crack's water is the
        // crack flow's
        if (in[6] > 0 && in[7]/in[6] >= 0.5)
        {
            continue;
        }
        const scalar pSample = in[2]/nS;
        const scalar pAbs = max(rhoFluid_*pSample + backPressure_, minPressure_);

        // The water pressure of the face: the boundary condition of the
        // flow in the rock's pores and cracks, whose water comes from this
        // cell (-1: another processor's)
        const bool pocket = in[8]/nS < 0.5;
        if (!pocket)
        {
            solid.addWetted(face.nodes, dim, pAbs);
        }
        if (!pocket && massExchange_ && solid.flowPtr())
        {
            wettedCell_.push_back(sampleCell[f]);
            for (int k = 0; k < dim; ++k)
            {
                wettedPoints_.push_back(solid.nodePoint(face.nodes[k]));
            }
        }
        if (!face.load)
        {
            continue;
        }

        // The fluid's stress at the face: pressure and viscous stress (the
        // momentum flux through the sample surface is left out: along a
        // wall jet it is balanced by the flux along the thin layer below
        // it, which the sample does not see)
        const vector& n = normal[f];
        vector t = -pAbs*n + vector(in[3], in[4], in[5])/nS;
        if (dim == 2)
        {
            t.z() = 0;
        }
        const scalar A = mag(face.S);
        const vector F = t*A;
        fluidForce_ += F;
        ++nWetted_;
        // The same with the suction the floor clipped given back
        fluidForceUncavitated_ +=
            F + (pAbs - rhoFluid_*pSample - backPressure_)*A*n;

        for (int k = 0; k < dim; ++k)
        {
            solid.externalForceX()[face.nodes[k]] += F.x()/dim;
            solid.externalForceY()[face.nodes[k]] += F.y()/dim;
            solid.externalForceZ()[face.nodes[k]] += F.z()/dim;
        }
    }
}


void Foam::fluidCoupling::addDragCell(const label c)
{
    if (dragCellSet_.insert(c))
    {
        dragCells_.push_back(c);
    }
}


void Foam::fluidCoupling::carryUnresolvedFragments
(
    fdem::solid& solid,
    const volScalarField& p,
    const volVectorField& U,
    const scalar nu
)
{
    nUnresolved_ = 0;
    unresolvedVolume_ = 0;
    unresolvedForce_ = Zero;
    if (unresolvedCells_ <= 0)
    {
        return;
    }
    volScalarField& K = mesh_.lookupObjectRef<volScalarField>("fragmentDrag");
    volVectorField& S =
        mesh_.lookupObjectRef<volVectorField>("fragmentDragSource");
    for (const label c : dragCells_)
    {
        K[c] = 0;
        S[c] = Zero;
    }
    dragCells_.clear();
    dragCellSet_.clear();

    // The fragments change only when joints break
    const label nCracks = label(solid.joints().cracks().size());
    if (nCracks != nCracksAtFragments_)
    {
        fragments_ = solid.fragments();
        nCracksAtFragments_ = nCracks;
    }
    const fdem::fragmentInfo& f = fragments_;
    if (f.nFragments < 2)
    {
        return;
    }

    const int dim = solid.dim();
    const int nv = dim + 1;
    const int nE = solid.nElements();
    const scalar depth = dim == 2 ? mesh_.bounds().span().z() : 1;
    const scalar pi = constant::mathematical::pi;
    const scalar dt = mesh_.time().deltaTValue();
    const fdem::solid::fragmentMotion motion = solid.motion(f);

    // The fragments that have left the rock, and at each one's centroid
    // the fluid cell's size and velocity (count, h, U; in parallel from
    // the processor holding the centroid)
    const scalar zMid = midPlane();
    auto centroidOf = [&](const int i)
    {
        return point
        (
            motion.centroid[i][0], motion.centroid[i][1],
            dim == 2 ? zMid : motion.centroid[i][2]
        );
    };
    constexpr int nAtCentroid = 5;
    std::vector<label> cellOf(f.nFragments, -1);
    std::vector<scalar> atCentroid(nAtCentroid*f.nFragments, 0);
    for (int i = 0; i < f.nFragments; ++i)
    {
        if (!motion.hasLeft(f, i))
        {
            continue;
        }
        const label cell = findCell(centroidOf(i), -1);
        if (cell < 0)
        {
            continue;
        }
        cellOf[i] = cell;
        scalar* out = &atCentroid[nAtCentroid*i];
        out[0] = 1;
        out[1] = cellSize(cell, dim);
        out[2] = U[cell].x();
        out[3] = U[cell].y();
        out[4] = U[cell].z();
    }
    sumOverProcessors(atCentroid);

    // Those small for the mesh
    std::vector<char> carried(f.nFragments, 0);
    std::vector<scalar> diameter(f.nFragments, 0), hFluid(f.nFragments, 0);
    std::vector<vector> Uc(f.nFragments, Zero);
    for (int i = 0; i < f.nFragments; ++i)
    {
        const scalar* in = &atCentroid[nAtCentroid*i];
        if (!(in[0] > 0))
        {
            continue;
        }
        const scalar h = in[1]/in[0];
        const scalar d =
            dim == 2
          ? Foam::sqrt(4*f.volume[i]/pi)
          : Foam::cbrt(6*f.volume[i]/pi);
        if (d < unresolvedCells_*h)
        {
            carried[i] = 1;
            diameter[i] = d;
            hFluid[i] = h;
            Uc[i] = vector(in[2], in[3], in[4])/in[0];
            ++nUnresolved_;
            unresolvedVolume_ += f.volume[i];
        }
    }
    unresolvedElement_.assign(nE, 0);
    if (nUnresolved_ == 0)
    {
        return;
    }

    // Mass (with the added mass the detached fragments carry, as the
    // solid's velocity update takes it) and momentum of each
    const std::vector<double>& mass = solid.mass();
    const std::vector<double>& addedMass = solid.addedMass();
    auto massOf = [&](const int n)
    {
        return mass[n] + (addedMass.empty() ? 0 : addedMass[n]);
    };
    std::vector<scalar> m(f.nFragments, 0);
    std::vector<vector> mv(f.nFragments, Zero);
    for (int e = 0; e < nE; ++e)
    {
        const int i = f.elementFragment[e];
        if (!carried[i]) continue;
        unresolvedElement_[e] = 1;
        for (int k = 0; k < nv; ++k)
        {
            const int n = e*nv + k;
            m[i] += massOf(n);
            mv[i] +=
                mass[n]*vector(solid.vx()[n], solid.vy()[n], solid.vz()[n]);
        }
    }

    const volVectorField gradp(fvc::grad(p));
    const volScalarField& alpha =
        mesh_.lookupObject<volScalarField>("alphaSolid");

    // The fluid it meets: sampled four cells upstream of it, where the
    // water comes from relative to it. The water of its own cell is the
    // water its drag drags along: sampled there, a piece thrown through
    // still water felt 0.24 of a body's drag, sampled four cells upstream
    // 0.42 (tests/cases/carriedFragment: the momentum its drag gives the
    // water spreads ahead of it). Per fragment: upstream (count,
    // alphaSolid, U, grad p), and grad p at the centroid (count, grad p)
    constexpr int nUpstream = 12;
    std::vector<scalar> upstream(nUpstream*f.nFragments, 0);
    std::vector<vector> velocity(f.nFragments, Zero);
    for (int i = 0; i < f.nFragments; ++i)
    {
        if (!carried[i]) continue;
        vector v = mv[i]/m[i];
        vector w = Uc[i] - v;
        if (dim == 2)
        {
            v.z() = 0;
            w.z() = 0;
        }
        velocity[i] = v;
        scalar* out = &upstream[nUpstream*i];
        const label c = cellOf[i];
        if (c >= 0)
        {
            out[8] = 1;
            out[9] = gradp[c].x();
            out[10] = gradp[c].y();
            out[11] = gradp[c].z();
        }
        if (mag(w) > VSMALL)
        {
            const point x = centroidOf(i) - 4*hFluid[i]*w/mag(w);
            const label up = findCell(x, c);
            if (up >= 0)
            {
                out[0] = 1;
                out[1] = alpha[up];
                out[2] = U[up].x();
                out[3] = U[up].y();
                out[4] = U[up].z();
                out[5] = gradp[up].x();
                out[6] = gradp[up].y();
                out[7] = gradp[up].z();
            }
        }
    }
    sumOverProcessors(upstream);

    std::vector<vector> accel(f.nFragments, Zero);
    for (int i = 0; i < f.nFragments; ++i)
    {
        if (!carried[i]) continue;
        const scalar* in = &upstream[nUpstream*i];
        const vector& v = velocity[i];
        // Upstream where that is in the water, else the centroid's cell
        vector Uup = Uc[i];
        vector gradpUp = vector(in[9], in[10], in[11])/in[8];
        if (in[0] > 0 && in[1]/in[0] < 0.5)
        {
            Uup = vector(in[2], in[3], in[4])/in[0];
            gradpUp = vector(in[5], in[6], in[7])/in[0];
        }
        vector w = Uup - v;
        if (dim == 2)
        {
            w.z() = 0;
        }
        const scalar d = diameter[i];
        const scalar speed = mag(w);
        const scalar Re = nu > 0 ? speed*d/nu : GREAT;
        scalar beta = 0;
        if (dim == 2)
        {
            const scalar Cd = 1 + 10/Foam::cbrt(sqr(max(Re, SMALL)));
            beta = 0.5*rhoFluid_*Cd*d*speed;
        }
        else if (Re < 1000)
        {
            // Schiller and Naumann, times |w|: Stokes' 3 pi mu d at Re -> 0
            beta =
                3*pi*rhoFluid_*nu*d*(1 + 0.15*Foam::pow(Re, 0.687));
        }
        else
        {
            beta = 0.5*rhoFluid_*0.44*0.25*pi*sqr(d)*speed;
        }
        const scalar betaEff =
            beta*dt > SMALL*m[i]
          ? m[i]/dt*(1 - Foam::exp(-beta*dt/m[i]))
          : beta;
        vector Fp = -rhoFluid_*f.volume[i]*gradpUp;
        if (dim == 2)
        {
            Fp.z() = 0;
        }
        const vector F = Fp + betaEff*w;
        accel[i] = F/m[i];
        unresolvedForce_ += F;
        fluidForce_ += F;
        fluidForceUncavitated_ += F;

        // The fluid's reaction, on the processor holding the centroid
        const label c = cellOf[i];
        if (c < 0)
        {
            continue;
        }

        // The fluid's share of the drag, in the centroid's cell: relaxed
        // towards v at betaEff per its mass (spread over two rings of
        // neighbours, and the velocity sampled there, the drag in still
        // water was 0.26 of a body's: the mean took in the piece's wake)
        const scalar perMass = depth/(rhoFluid_*mesh_.V()[c]);
        addDragCell(c);
        K[c] += betaEff*perMass;
        // (implicit about the cell's own velocity: the fluid loses the
        // fragment's drag, betaEff (U_up - v), to the cell's change of
        // velocity over the step)
        S[c] += betaEff*perMass*(v + Uup - Uc[i]);

        // The reaction of the pressure-gradient force, V_f grad(p) per
        // fluid volume, over the cell and rings of neighbours holding
        // four times the fragment's volume: given to one cell smaller
        // than the fragment it would push that cell's water up the
        // pressure gradient (a fluid fraction 1 - V_f/V_c below zero).
        // (In parallel the rings end at the processor's boundary: the
        // same force over fewer cells)
        std::vector<label> kernel(1, c);
        scalar Vk = mesh_.V()[c];
        for (label from = 0; Vk < 4*f.volume[i]*depth && from < label(kernel.size());)
        {
            const label to = label(kernel.size());
            for (label j = from; j < to; ++j)
            {
                for (const label nbr : mesh_.cellCells()[kernel[j]])
                {
                    if (std::find(kernel.begin(), kernel.end(), nbr) == kernel.end())
                    {
                        kernel.push_back(nbr);
                        Vk += mesh_.V()[nbr];
                    }
                }
            }
            from = to;
        }
        for (const label j : kernel)
        {
            addDragCell(j);
            S[j] -= depth/(rhoFluid_*Vk)*Fp;
        }
    }

    // Each node gets its share by its mass: the fragment accelerates as
    // one (the drag's torque, of a piece this small, is left out)
    for (int e = 0; e < nE; ++e)
    {
        if (!unresolvedElement_[e]) continue;
        const int i = f.elementFragment[e];
        for (int k = 0; k < nv; ++k)
        {
            const int n = e*nv + k;
            const vector Fn = massOf(n)*accel[i];
            solid.externalForceX()[n] += Fn.x();
            solid.externalForceY()[n] += Fn.y();
            solid.externalForceZ()[n] += Fn.z();
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::fluidCoupling::updateAddedMass
(
    fdem::solid& solid,
    const fdem::fragmentInfo& frag
) const
{
    const int nv = solid.dim() + 1;
    const int nE = solid.nElements();
    std::vector<double> added;
    for (int e = 0; e < nE; ++e)
    {
        if (!frag.detached[frag.elementFragment[e]] || addedMassCoeff_ <= 0)
        {
            continue;
        }
        if (added.empty()) added.assign(solid.nNodes(), 0);
        const double m = addedMassCoeff_*rhoFluid_*solid.elementVolume()[e]/nv;
        for (int k = 0; k < nv; ++k) added[e*nv + k] = m;
    }
    solid.setAddedMass(added);
}


void Foam::fluidCoupling::applyFluidForces
(
    fdem::solid& solid,
    const label nCracks
)
{
    solid.clearExternalForces();
    solid.clearWetted();
    wettedCell_.clear();
    wettedPoints_.clear();
    nWetted_ = 0;
    fluidForce_ = Zero;
    fluidForceUncavitated_ = Zero;
    if (!fluidForces_)
    {
        return;
    }

    const volScalarField& p = mesh_.lookupObject<volScalarField>(pName_);
    const volVectorField& U = mesh_.lookupObject<volVectorField>(UName_);
    const volScalarField& alpha = mesh_.lookupObject<volScalarField>("alphaSolid");
    const volTensorField gradU(fvc::grad(U));

    // Laminar viscosity: the viscous traction is a small part of the load
    // of a jet, the pressure the main one
    scalar nu = 0;
    if (mesh_.foundObject<IOdictionary>("transportProperties"))
    {
        const IOdictionary& tp =
            mesh_.lookupObject<IOdictionary>("transportProperties");
        if (tp.found("nu"))
        {
            nu = dimensionedScalar("nu", dimViscosity, tp).value();
        }
    }

    carryUnresolvedFragments(solid, p, U, nu);
    auto carried = [&](const int node)
    {
        return nUnresolved_ > 0 && unresolvedElement_[node/(solid.dim() + 1)];
    };

    const int dim = solid.dim();
    const std::vector<std::array<int, 3>>& facets = solid.boundaryFacetNodes();
    const size_t nFaces = facets.size() + 2*solid.joints().cracks().size();
    if (sampleCell_.size() != nFaces)
    {
        sampleCell_.resize(nFaces, -1);
        skip_.resize(nFaces, 0);
    }

    // Outer surface
    std::vector<fluidFace> faces;
    faces.reserve(nFaces);
    for (int i = 0; i < int(facets.size()); ++i)
    {
        if (carried(facets[i][0])) continue;
        const std::array<double, 3> S = solid.boundaryFacetAreaVector(i);
        fluidFace f;
        std::copy(facets[i].begin(), facets[i].end(), f.nodes);
        f.S = vector(S[0], S[1], S[2]);
        f.load = true;
        f.index = i;
        faces.push_back(f);
    }

    // Both faces of every broken joint: a crack the fluid may enter. The
    // faces of a crack whose water the crack flow carries are its load:
    // their water pressure is the flow's boundary condition only
    const int nv = dim + 1;
    label face = label(facets.size());
    const label nLoaded =
        nCracks < 0 ? label(solid.joints().cracks().size())
      : min(nCracks, label(solid.joints().cracks().size()));
    for (label ic = 0; ic < nLoaded; ++ic)
    {
        const fdem::crack& cr = solid.joints().cracks()[ic];
        const bool load = !solid.crackFlowLoads(cr.joint);
        const std::array<int, 6> jn = solid.jointNodes(cr.joint);
        for (int side = 0; side < 2; ++side)
        {
            int nodes[3] = {-1, -1, -1};
            for (int k = 0; k < dim; ++k) nodes[k] = jn[2*k + side];
            if (carried(nodes[0]))
            {
                ++face;
                continue;
            }

            // Outward normal of this side's element: away from its
            // opposite vertex
            const int e = nodes[0]/nv;
            int opposite = -1;
            for (int k = 0; k < nv; ++k)
            {
                const int node = e*nv + k;
                bool onFace = false;
                for (int m = 0; m < dim; ++m) onFace |= (nodes[m] == node);
                if (!onFace) opposite = node;
            }
            auto X = [&](int node)
            {
                return vector(solid.x()[node], solid.y()[node], solid.z()[node]);
            };
            vector S;
            if (dim == 2)
            {
                const vector d = X(nodes[1]) - X(nodes[0]);
                S = vector(d.y(), -d.x(), 0);
            }
            else
            {
                S = 0.5*((X(nodes[1]) - X(nodes[0])) ^ (X(nodes[2]) - X(nodes[0])));
            }
            vector c(Zero);
            for (int k = 0; k < dim; ++k) c += X(nodes[k]);
            c /= dim;
            if ((S & (c - X(opposite))) < 0)
            {
                S = -S;
            }
            fluidFace f;
            std::copy(nodes, nodes + 3, f.nodes);
            f.S = S;
            f.load = load;
            f.index = face;
            faces.push_back(f);
            ++face;
        }
    }

    loadFaces(solid, faces, p, gradU, alpha, nu);
}


void Foam::fluidCoupling::checkGeometry(const fileName& meshName) const
{
    // A solid partly outside the fluid mesh gets no fluid load and gives
    // no alphaSolid there: a misplaced rock runs with only a mapping
    // error number to show for it
    const solidToFluidMapping::mappingStatistics& m = lastMap_;
    constexpr scalar outsideAllowed = 0.01;
    if (m.solidVolume > 0 && m.mappedVolume < (1 - outsideAllowed)*m.solidVolume)
    {
        FatalErrorInFunction
            << "the solid of " << meshName << " lies partly outside the"
            << " fluid mesh: of its volume " << m.solidVolume << " m^3 "
            << m.mappedVolume << " maps onto fluid cells ("
            << 100*(1 - m.mappedVolume/m.solidVolume) << " % outside); the"
            << " fluid mesh spans " << mesh_.bounds() << "; allowed: a solid"
            << " within the fluid mesh (at most "
            << 100*outsideAllowed << " % of it outside): move the rock or"
            << " enlarge the fluid mesh" << exit(FatalError);
    }

    // A solid in the cells an inflow enters by blocks it (a rock through
    // the nozzle's exit plane): the jet would be forced to the solid's
    // velocity at its own inlet
    const surfaceScalarField* phiPtr =
        mesh_.findObject<surfaceScalarField>("phi");
    if (!phiPtr)
    {
        return;
    }
    const volScalarField& alpha =
        mesh_.lookupObject<volScalarField>("alphaSolid");
    const volVectorField& U = mesh_.lookupObject<volVectorField>(UName_);
    forAll(mesh_.boundary(), patchi)
    {
        // Inlets: a fixed velocity that brings fluid in (an open boundary
        // the water may enter by, inletOutlet and the like, is not one:
        // it fixes a value but is assignable, and a restart's water may
        // flow in there beside the rock: waterJetMicro's sides at 22.5 us)
        const fvPatch& pp = mesh_.boundary()[patchi];
        const fvPatchVectorField& Up = U.boundaryField()[patchi];
        if (pp.coupled() || !Up.fixesValue() || Up.assignable())
        {
            continue;
        }
        const scalarField& pf = phiPtr->boundaryField()[patchi];
        const labelUList& cells = pp.faceCells();
        label nInflow = 0, nCovered = 0;
        scalar alphaMax = 0;
        forAll(pf, facei)
        {
            if (!(pf[facei] < 0))
            {
                continue;
            }
            ++nInflow;
            const scalar a = alpha[cells[facei]];
            if (a > 1e-3)
            {
                ++nCovered;
                alphaMax = max(alphaMax, a);
            }
        }
        reduce(nInflow, sumOp<label>());
        reduce(nCovered, sumOp<label>());
        reduce(alphaMax, maxOp<scalar>());
        if (nCovered > 0)
        {
            FatalErrorInFunction
                << "the solid of " << meshName << " covers the inflow of"
                << " patch '" << pp.name() << "': " << nCovered << " of its "
                << nInflow << " inflow faces have solid in their cell"
                << " (alphaSolid up to " << alphaMax << "); allowed: a solid"
                << " clear of every inlet (fixed velocity, alphaSolid below"
                << " 1e-3 next to each inflow face): move the rock away from"
                << " the inlet" << exit(FatalError);
        }
    }
}


bool Foam::fluidCoupling::mapSolid(const fdem::solid& solid, const bool force)
{
    // Cracks change what is solid at once: map then, whatever the interval
    const label nCracks = label(solid.joints().cracks().size());
    if
    (
        !force && ++callsSinceMap_ < mapInterval_ && nCracks == nCracksAtMap_
     && nUnresolved_ == nUnresolvedAtMap_
    )
    {
        return false;
    }
    callsSinceMap_ = 0;
    nCracksAtMap_ = nCracks;
    nUnresolvedAtMap_ = nUnresolved_;

    const int dim = solid.dim();
    const int nv = dim + 1;
    const int nE = solid.nElements();

    // The fragments carried as particles are not the immersed body's
    int nMapped = nE;
    if (nUnresolved_ > 0)
    {
        nMapped = 0;
        for (int e = 0; e < nE; ++e) nMapped += !unresolvedElement_[e];
    }
    std::vector<double> points(size_t(nMapped)*nv*dim), velocities(points.size());
    for (int e = 0, m = 0; e < nE; ++e)
    {
        if (nUnresolved_ > 0 && unresolvedElement_[e]) continue;
        const size_t me = size_t(m++);
        for (int k = 0; k < nv; ++k)
        {
            const int node = e*nv + k;
            const size_t o = (me*nv + k)*dim;
            points[o] = solid.x()[node];
            points[o + 1] = solid.y()[node];
            velocities[o] = solid.vx()[node];
            velocities[o + 1] = solid.vy()[node];
            if (dim == 3)
            {
                points[o + 2] = solid.z()[node];
                velocities[o + 2] = solid.vz()[node];
            }
        }
    }

    volScalarField& alpha = mesh_.lookupObjectRef<volScalarField>("alphaSolid");
    volVectorField& Us = mesh_.lookupObjectRef<volVectorField>("Usolid");
    lastMap_ = mapping_->map(dim, points, velocities, alpha, Us);
    return true;
}


void Foam::fluidCoupling::solidAdvanced()
{
    advancedCell_ = wettedCell_;
    advancedPoints_ = wettedPoints_;
}


void Foam::fluidCoupling::mapInflow(fdem::solid& solid)
{
    fdem::poreFlow* flow = solid.flowPtr();
    if (!massExchange_ || !flow)
    {
        return;
    }
    const volScalarField& p = mesh_.lookupObject<volScalarField>(pName_);
    volScalarField& inflow =
        mesh_.lookupObjectRef<volScalarField>("solidInflow");
    volScalarField& coeff =
        mesh_.lookupObjectRef<volScalarField>("solidInflowCoeff");
    scalarField& s0 = inflow.primitiveFieldRef();
    scalarField& s1 = coeff.primitiveFieldRef();
    const int dim = solid.dim();
    // 2D: the solid's volumes are per metre, the fluid's cells one mesh
    // depth deep
    const scalar depth = dim == 2 ? mesh_.bounds().span().z() : 1;
    const scalarField& V = mesh_.V();

    // What the links took in the step the fluid has just solved, with its
    // pressure now: no longer owed
    for (size_t q = 0; q < linkCell_.size(); ++q)
    {
        const label c = linkCell_[q];
        const scalar v = linkCoeff_[q]*rhoFluid_*p[c] + linkConst_[q];
        owed_[c] -= v*depth/V[c];
        waterTaken_ += v;
    }

    // What the rock took through the wetted faces of its advance is owed
    const std::vector<double>& exchanged = flow->exchanged();
    std::vector<int> nFaces(exchanged.size(), 0);
    for (const int i : advancedPoints_)
    {
        ++nFaces[i];
    }
    for (size_t f = 0; f < advancedCell_.size(); ++f)
    {
        scalar volume = 0;
        for (int k = 0; k < dim; ++k)
        {
            const int i = advancedPoints_[f*dim + k];
            volume += exchanged[i]/nFaces[i];
        }
        // (the cell of another processor: it owes it there)
        const label c = advancedCell_[f];
        if (c >= 0)
        {
            owed_[c] += volume*depth/V[c];
        }
        waterToRock_ += volume;
    }
    flow->clearExchanged();

    // The links of the next step, from the faces the rock has just used
    for (const label c : sinkCells_)
    {
        s0[c] = 0;
        s1[c] = 0;
    }
    sinkCells_.clear();
    linkCell_.clear();
    linkCoeff_.clear();
    linkConst_.clear();
    const scalar dt = mesh_.time().deltaTValue();
    // The most water an explicit source may give a cell in a step, per
    // cell volume: a tenth of its water
    const scalarField& alpha =
        mesh_.lookupObject<volScalarField>("alphaSolid").primitiveField();
    auto mostPerStep = [&](const label c)
    {
        return 0.1*max(1 - alpha[c], scalar(0));
    };
    // The rock's answer over the next step, its free points answering too
    flow->linkResponse(dt);
    for (size_t f = 0; f < advancedCell_.size(); ++f)
    {
        const label c = advancedCell_[f];
        if (c < 0)
        {
            continue;
        }
        for (int k = 0; k < dim; ++k)
        {
            const int i = advancedPoints_[f*dim + k];
            const scalar A = flow->linkAdmittance(i)/nFaces[i];
            if (!(A > 0))
            {
                continue;
            }
            const scalar pRock = flow->pointPressure(i);
            const scalar steady = flow->linkUptake(i)/nFaces[i];
            // Linear in the cell's pressure, except where the water
            // cavitates: the rock is held at the floor there (its mouth
            // pressure is clipped), so the link takes that, explicitly;
            // water the rock gives to such a cell at most a tenth of the
            // cell's water a step (the rest owed: explicit and unbounded,
            // a crack's water at 40 MPa poured 136 cell volumes into one
            // cell in a step and the fluid's pressure went to 1.6e11 Pa,
            // waterJet2D at 233 us)
            const bool cavitating =
                rhoFluid_*p[c] + backPressure_ < minPressure_;
            const scalar coeffA = cavitating ? 0 : A;
            scalar constV =
                steady
              + (cavitating ? A*(minPressure_ - pRock) : A*(backPressure_ - pRock));
            if (cavitating)
            {
                constV = max(constV, -mostPerStep(c)*V[c]/depth/dim);
            }
            linkCell_.push_back(c);
            linkCoeff_.push_back(coeffA);
            linkConst_.push_back(constV);
            s1[c] += rhoFluid_*coeffA*depth/V[c];
            s0[c] += constV*depth/V[c];
            sinkCells_.push_back(c);
        }
    }

    // A quarter of each debt paid in the next step, but no more than
    // mostPerStep: an explicit source the incompressible fluid must push
    // out of the cell at once (a pocket of open water in the rock given
    // three cell volumes in a step went to 1e11 Pa: waterJet2D at 233.8
    // us); debts paid to round-off forgotten
    for (auto it = owed_.begin(); it != owed_.end(); )
    {
        const label c = it->first;
        const scalar most = mostPerStep(c);
        const scalar pay = max(min(0.25*it->second, most), -most);
        s0[c] += pay;
        sinkCells_.push_back(c);
        it->second -= pay;
        waterTaken_ += pay*V[c]/depth;
        if (mag(it->second) < 1e-15)
        {
            it = owed_.erase(it);
        }
        else
        {
            ++it;
        }
    }
    inflow.correctBoundaryConditions();
    coeff.correctBoundaryConditions();
}


// * * * * * * * * * * * * * * * * * Restart  * * * * * * * * * * * * * * * //

template<class Archive>
void Foam::fluidCoupling::transferState(Archive& ar)
{
    ar(linkCell_);
    ar(linkCoeff_);
    ar(linkConst_);
    std::vector<label> owedCell;
    std::vector<scalar> owedVolume;
    for (const auto& o : owed_)
    {
        owedCell.push_back(o.first);
        owedVolume.push_back(o.second);
    }
    ar(owedCell);
    ar(owedVolume);
    if (owedVolume.size() != owedCell.size())
    {
        throw fdem::error("the fluid coupling's state: debts and their "
            "cells differ in number (a state cut short or of another "
            "version)");
    }
    owed_.clear();
    for (size_t q = 0; q < owedCell.size(); ++q)
    {
        owed_.emplace(owedCell[q], owedVolume[q]);
    }
    ar(sinkCells_);
    ar(waterToRock_);
    ar(waterTaken_);
    ar(sampleCell_);
    ar(skip_);
    ar(callsSinceMap_);
    ar(nCracksAtMap_);

    // The fragments carried as particles and the fluid's reaction to
    // them, which the next fluid step takes (without them a restart
    // mapped the carried pieces back into alphaSolid: the fluid met a
    // body at 157 m/s where there was none and went to 1e6 m/s)
    ar.section("carriedFragments");
    ar(unresolvedElement_);
    ar(nUnresolved_);
    ar(nUnresolvedAtMap_);
    ar(unresolvedVolume_);
    const vector& F = unresolvedForce_;
    std::array<double, 3> force{{F.x(), F.y(), F.z()}};
    ar(force);
    unresolvedForce_ = vector(force[0], force[1], force[2]);
    const bool dragFields =
        mesh_.foundObject<volScalarField>("fragmentDrag")
     && mesh_.foundObject<volVectorField>("fragmentDragSource");
    std::vector<scalar> drag;
    std::vector<std::array<double, 3>> dragSource;
    if (dragFields)
    {
        const volScalarField& K =
            mesh_.lookupObject<volScalarField>("fragmentDrag");
        const volVectorField& S =
            mesh_.lookupObject<volVectorField>("fragmentDragSource");
        for (const label c : dragCells_)
        {
            drag.push_back(K[c]);
            dragSource.push_back({{S[c].x(), S[c].y(), S[c].z()}});
        }
    }
    ar(dragCells_);
    ar(drag);
    ar(dragSource);
    if (drag.size() != dragCells_.size() || dragSource.size() != drag.size())
    {
        throw fdem::error("the fluid coupling's state: the carried"
            " fragments' drag and its cells differ in number (a state cut"
            " short or of another version)");
    }
    dragCellSet_.clear();
    dragCellSet_.insert(dragCells_.begin(), dragCells_.end());
    if (dragFields)
    {
        volScalarField& K =
            mesh_.lookupObjectRef<volScalarField>("fragmentDrag");
        volVectorField& S =
            mesh_.lookupObjectRef<volVectorField>("fragmentDragSource");
        for (size_t j = 0; j < dragCells_.size(); ++j)
        {
            K[dragCells_[j]] = drag[j];
            const std::array<double, 3>& Sj = dragSource[j];
            S[dragCells_[j]] = vector(Sj[0], Sj[1], Sj[2]);
        }
    }

    // The cell labels are this processor's: the same mesh and
    // decomposition only (the count and the sum of the cell centres tell
    // another decomposition of as many cells)
    label nProcs = Pstream::nProcs();
    label proc = Pstream::myProcNo();
    label nCells = mesh_.nCells();
    const vector sumC = sum(mesh_.C().primitiveField());
    std::array<double, 3> centres{{sumC.x(), sumC.y(), sumC.z()}};
    const label here[3] = {nProcs, proc, nCells};
    const std::array<double, 3> hereCentres(centres);
    ar.section("fluidMesh");
    ar(nProcs);
    ar(proc);
    ar(nCells);
    ar(centres);
    const scalar tol = 1e-9*max(nCells, label(1))*mag(mesh_.bounds().span());
    bool sameCells = true;
    for (int d = 0; d < 3; ++d)
    {
        sameCells = sameCells && mag(centres[d] - hereCentres[d]) <= tol;
    }
    if
    (
        nProcs != here[0] || proc != here[1] || nCells != here[2]
     || !sameCells
    )
    {
        throw fdem::error
        (
            fdem::msg("the fluid coupling's state was written by processor ",
                proc, " of ", nProcs, " with ", nCells, " fluid cells",
                sameCells ? "" : " (other cells: their centres differ)",
                "; this is processor ", here[1], " of ", here[0], " with ",
                here[2], ": restart with the mesh and decomposition it was"
                " written with")
        );
    }
}


void Foam::fluidCoupling::writeState(fdem::stateWriter& ar) const
{
    const_cast<fluidCoupling&>(*this).transferState(ar);
    // The sinks the fluid's next step takes, at the cells that have them
    std::vector<scalar> inflow, coeff;
    if (massExchange_ && mesh_.foundObject<volScalarField>("solidInflow"))
    {
        const auto& s0 = mesh_.lookupObject<volScalarField>("solidInflow");
        const auto& s1 = mesh_.lookupObject<volScalarField>("solidInflowCoeff");
        for (const label c : sinkCells_)
        {
            inflow.push_back(s0[c]);
            coeff.push_back(s1[c]);
        }
    }
    ar(inflow);
    ar(coeff);
    // The carried fragments' drag of the fluid's next step
    std::vector<label> dragCells(dragCells_);
    std::vector<scalar> drag, dragSource;
    if (unresolvedCells_ > 0)
    {
        const auto& K = mesh_.lookupObject<volScalarField>("fragmentDrag");
        const auto& S =
            mesh_.lookupObject<volVectorField>("fragmentDragSource");
        for (const label c : dragCells_)
        {
            drag.push_back(K[c]);
            for (direction d = 0; d < 3; ++d) dragSource.push_back(S[c][d]);
        }
    }
    else
    {
        dragCells.clear();
    }
    ar(dragCells);
    ar(drag);
    ar(dragSource);
}


void Foam::fluidCoupling::readState(fdem::stateReader& ar)
{
    transferState(ar);
    std::vector<scalar> inflow, coeff;
    ar(inflow);
    ar(coeff);
    std::vector<scalar> drag, dragSource;
    ar(dragCells_);
    ar(drag);
    ar(dragSource);
    dragCellSet_.clear();
    for (const label c : dragCells_) dragCellSet_.insert(c);
    ar.expect(drag.size(), dragCells_.size(), "fragment drag cells");
    ar.expect(dragSource.size(), 3*dragCells_.size(), "fragment drag cells");
    const label nCells = mesh_.nCells();
    const auto outside = [nCells](const std::vector<label>& cells)
    {
        for (const label c : cells)
        {
            if (c < 0 || c >= nCells) return true;
        }
        return false;
    };
    std::vector<label> owedCell;
    for (const auto& o : owed_) owedCell.push_back(o.first);
    // (-1: a face's sample outside the fluid mesh)
    std::vector<label> sampled;
    for (const label c : sampleCell_) if (c != -1) sampled.push_back(c);
    if
    (
        outside(linkCell_) || outside(sinkCells_) || outside(owedCell)
     || outside(sampled) || outside(dragCells_)
    )
    {
        throw fdem::error
        (
            fdem::msg("the fluid coupling's state names cells beyond this "
                "fluid mesh's ", nCells, ": written for another mesh (or "
                "decomposition)")
        );
    }
    if (!dragCells_.empty())
    {
        if (unresolvedCells_ <= 0)
        {
            throw fdem::error
            (
                "the state holds the drag of fragments carried as particles,"
                " and this run carries none (unresolvedCells 0): restart"
                " with the settings it was written with"
            );
        }
        auto& K = mesh_.lookupObjectRef<volScalarField>("fragmentDrag");
        auto& S = mesh_.lookupObjectRef<volVectorField>("fragmentDragSource");
        for (size_t q = 0; q < dragCells_.size(); ++q)
        {
            K.primitiveFieldRef()[dragCells_[q]] = drag[q];
            for (direction d = 0; d < 3; ++d)
            {
                S.primitiveFieldRef()[dragCells_[q]][d] = dragSource[3*q + d];
            }
        }
    }
    if (inflow.empty())
    {
        return;
    }
    ar.expect(inflow.size(), sinkCells_.size(), "sink cells");
    ar.expect(coeff.size(), sinkCells_.size(), "sink cells");
    if (!massExchange_ || !mesh_.foundObject<volScalarField>("solidInflow"))
    {
        throw fdem::error
        (
            "the state holds the sinks of the fluid mass exchange, and this "
            "run has none (fluidMassExchange no, or a solver without "
            "solidInflow): restart with the settings it was written with"
        );
    }
    auto& s0 = mesh_.lookupObjectRef<volScalarField>("solidInflow");
    auto& s1 = mesh_.lookupObjectRef<volScalarField>("solidInflowCoeff");
    for (size_t q = 0; q < sinkCells_.size(); ++q)
    {
        s0.primitiveFieldRef()[sinkCells_[q]] = inflow[q];
        s1.primitiveFieldRef()[sinkCells_[q]] = coeff[q];
    }
    s0.correctBoundaryConditions();
    s1.correctBoundaryConditions();
}


// ************************************************************************* //
