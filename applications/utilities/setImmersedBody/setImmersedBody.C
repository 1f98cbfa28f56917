/*---------------------------------------------------------------------------*\
  fdemFoam: the OpenFOAM side

Application
    setImmersedBody

Group
    grpPreProcessingUtilities

Description
    Sets a fixed (or rigidly moving) immersed body for ibPimpleFoam: makes
    a solid of triangles (2D, x-y) or tetrahedra (3D), an analytic circle,
    sphere or box, or a gmsh mesh read with fdem::gmshReader, translates it
    by an offset, gives it a rigid velocity, maps it onto the fluid mesh
    with a Foam::solidToFluidMapping and writes alphaSolid and Usolid to
    the start time. Logs the conservation of the mapping:

        sum(alphaSolid V) vs the solid's volume (2D: area x mesh depth),

    with the volume outside the mesh and the volume clipped at alpha = 1.

    Solids, made in code so that no mesh file is needed:
    - circle: rings of 6k points (k = 1..nRings) on radii k R/nRings,
      6 nRings^2 triangles, an inscribed 6 nRings-gon;
    - box: the cube lattice of nDivisions^3 cubes, 6 tetrahedra each (on
      a 2D mesh a rectangle: nDivisions^2 squares, 2 triangles each);
    - sphere: that lattice on [-1, 1]^3, mapped radially onto the ball
      (x -> R x |x|_inf/|x|_2), a polyhedral ball.

Usage
    \b setImmersedBody [-dict file]

    system/setImmersedBodyDict:
    \verbatim
    solid
    {
        shape       circle;         // circle | sphere | box | gmsh
        centre      (0.2 0.2 0);    // circle, sphere
        radius      0.05;           // circle, sphere
        nRings      24;             // circle
        nDivisions  16;             // sphere, box (per side)
        min         (0 0 0);        // box
        max         (1 1 1);        // box
        file        "solid.msh";    // gmsh (relative to the case)
        scale       1;              // gmsh: multiplies the coordinates
        offset      (0 0 0);        // translation of the solid
        velocity    (0 0 0);        // rigid velocity of the solid
    }
    mapping
    {
        model       sampling;
        samplingCoeffs { subSize 0.25; }
    }
    \endverbatim

    \table
        Property   | Description                        | Required | Default
        shape      | circle, sphere, box or gmsh        | yes      |
        centre     | centre of circle or sphere [m]     | circle, sphere |
        radius     | radius of circle or sphere, > 0 [m]| circle, sphere |
        nRings     | rings of the circle, >= 1          | no       | 24
        nDivisions | lattice cubes a side, >= 1         | no       | 16
        min, max   | corners of the box [m]             | box      |
        file       | gmsh .msh file                     | gmsh     |
        scale      | factor on the gmsh coordinates, > 0| no       | 1
        offset     | translation [m]                    | no       | (0 0 0)
        velocity   | rigid velocity [m/s]               | no       | (0 0 0)
        mapping    | Foam::solidToFluidMapping dictionary | yes    |
    \endtable

    The fluid mesh is 2D (one cell thick in z, empty front and back) for
    circle, 2D box and 2D gmsh meshes, 3D for sphere, box and 3D gmsh.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "zeroGradientFvPatchFields.H"
#include "solidToFluidMapping.H"
#include "gmshReader.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

//- Flat triangles (x0 y0 x1 y1 x2 y2 ...) of a circle: rings of 6k points
std::vector<double> circle(const point& c, const scalar R, const label nR)
{
    std::vector<double> tri;
    auto ringPoint = [&](label k, label j)
    {
        if (k == 0) return vector2D(c.x(), c.y());
        const scalar theta = constant::mathematical::twoPi*j/(6*k);
        const scalar r = R*k/nR;
        return vector2D(c.x() + r*Foam::cos(theta), c.y() + r*Foam::sin(theta));
    };
    auto add = [&](const vector2D& a, const vector2D& b, const vector2D& d)
    {
        for (const vector2D& p : {a, b, d})
        {
            tri.push_back(p.x());
            tri.push_back(p.y());
        }
    };
    for (label k = 1; k <= nR; ++k)
    {
        // Merge the inner ring (6(k-1) points) and the outer (6k) by angle
        const label nIn = (k == 1 ? 1 : 6*(k - 1)), nOut = 6*k;
        label i = 0, o = 0;
        while (o < nOut || (k > 1 && i < nIn))
        {
            const scalar ai = (k == 1 ? GREAT : scalar(i + 1)/nIn);
            const scalar ao = scalar(o + 1)/nOut;
            if (o < nOut && (ao <= ai || i >= nIn))
            {
                add(ringPoint(k - 1, i % nIn), ringPoint(k, o),
                    ringPoint(k, (o + 1) % nOut));
                ++o;
            }
            else
            {
                add(ringPoint(k - 1, i), ringPoint(k, o % nOut),
                    ringPoint(k - 1, (i + 1) % nIn));
                ++i;
            }
        }
    }
    return tri;
}


//- Flat tetrahedra of the cube lattice on [0,1]^3, points mapped by f
template<class Map>
std::vector<double> lattice(const label n, const Map& f)
{
    std::vector<double> tet;
    const label perm[6][3] =
        {{0,1,2},{0,2,1},{1,0,2},{1,2,0},{2,0,1},{2,1,0}};
    for (label a = 0; a < n; ++a)
    for (label b = 0; b < n; ++b)
    for (label c = 0; c < n; ++c)
    for (label k = 0; k < 6; ++k)
    {
        // Kuhn simplex: corner, then one unit step a coordinate at a time
        vector x(a, b, c);
        for (label v = 0; v < 4; ++v)
        {
            if (v > 0) x[perm[k][v - 1]] += 1;
            const point p(f(x/n));
            tet.push_back(p.x());
            tet.push_back(p.y());
            tet.push_back(p.z());
        }
    }
    return tet;
}


//- Flat triangles of the square lattice on [0,1]^2, points mapped by f
template<class Map>
std::vector<double> lattice2D(const label n, const Map& f)
{
    std::vector<double> tri;
    for (label a = 0; a < n; ++a)
    for (label b = 0; b < n; ++b)
    for (label k = 0; k < 2; ++k)
    {
        // Two triangles a square: corner, one step in x then y, or y then x
        vector x(a, b, 0);
        for (label v = 0; v < 3; ++v)
        {
            if (v > 0) x[(v - 1 + k) % 2] += 1;
            const point p(f(x/n));
            tri.push_back(p.x());
            tri.push_back(p.y());
        }
    }
    return tri;
}


int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Map a fixed immersed body (circle, sphere, box or gmsh mesh) onto"
        " the fluid mesh: writes alphaSolid and Usolid for ibPimpleFoam"
    );
    argList::addOption("dict", "file", "Alternative setImmersedBodyDict");

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const word dictName("setImmersedBodyDict");
    #include "setSystemMeshDictionaryIO.H"
    IOdictionary dict(dictIO);

    const dictionary& solidDict = dict.subDict("solid");
    const word shape(solidDict.get<word>("shape"));
    const vector offset(solidDict.getOrDefault<vector>("offset", Zero));
    const vector velocity(solidDict.getOrDefault<vector>("velocity", Zero));

    auto positive = [&](const word& key, scalar value, const word& what)
    {
        if (!(value > 0))
        {
            FatalIOErrorInFunction(solidDict)
                << key << " " << value << " in " << solidDict.name()
                << "; allowed: " << what << exit(FatalIOError);
        }
    };

    label dim = 0;
    std::vector<double> x;
    scalar exactVolume = -1;

    if (shape == "circle")
    {
        const point c(solidDict.get<point>("centre"));
        const scalar R(solidDict.get<scalar>("radius"));
        const label nR(solidDict.getOrDefault<label>("nRings", 24));
        positive("radius", R, "a radius > 0 [m]");
        positive("nRings", nR, "an integer >= 1");
        dim = 2;
        x = circle(c, R, nR);
        exactVolume = constant::mathematical::pi*sqr(R);
    }
    else if (shape == "sphere" || shape == "box")
    {
        const label n(solidDict.getOrDefault<label>("nDivisions", 16));
        positive("nDivisions", n, "an integer >= 1");
        dim = (shape == "box" && mesh.nSolutionD() == 2 ? 2 : 3);
        if (shape == "sphere")
        {
            const point c(solidDict.get<point>("centre"));
            const scalar R(solidDict.get<scalar>("radius"));
            positive("radius", R, "a radius > 0 [m]");
            x = lattice(n, [&](const vector& s)
            {
                const vector q(2*s - vector::one);
                const scalar r2 = mag(q);
                return r2 < VSMALL ? c : point(c + R*q*cmptMax(cmptMag(q))/r2);
            });
            exactVolume = 4.0/3.0*constant::mathematical::pi*pow3(R);
        }
        else
        {
            const point lo(solidDict.get<point>("min"));
            const point hi(solidDict.get<point>("max"));
            const vector span(hi - lo);
            auto f = [&](const vector& s)
            {
                return point(lo + cmptMultiply(s, span));
            };
            if (dim == 2)
            {
                positive("max - min", min(span.x(), span.y()),
                    "max > min in x and y");
                x = lattice2D(n, f);
                exactVolume = span.x()*span.y();
            }
            else
            {
                positive("max - min", cmptMin(span),
                    "max > min in x, y and z");
                x = lattice(n, f);
                exactVolume = span.x()*span.y()*span.z();
            }
        }
    }
    else if (shape == "gmsh")
    {
        const fileName file(solidDict.get<fileName>("file").expand());
        const scalar scale(solidDict.getOrDefault<scalar>("scale", 1));
        positive("scale", scale, "a factor > 0");
        const fileName path(file.isAbsolute() ? file : runTime.path()/file);
        fdem::conformingMesh m;
        try
        {
            m = fdem::gmshReader::read(path);
        }
        catch (const std::exception& err)
        {
            FatalIOErrorInFunction(solidDict)
                << "file " << path << " in " << solidDict.name()
                << ": " << err.what() << exit(FatalIOError);
        }
        dim = m.dim;
        for (const auto& cell : m.cells)
        {
            for (label v = 0; v <= dim; ++v)
            {
                x.push_back(scale*m.x[cell[v]]);
                x.push_back(scale*m.y[cell[v]]);
                if (dim == 3) x.push_back(scale*m.z[cell[v]]);
            }
        }
    }
    else
    {
        FatalIOErrorInFunction(solidDict)
            << "shape " << shape << " in " << solidDict.name()
            << "; allowed: circle, sphere, box, gmsh" << exit(FatalIOError);
    }

    // Translate, and the rigid velocity at every vertex
    std::vector<double> u(x.size());
    for (size_t i = 0; i < x.size(); ++i)
    {
        const label d = i % dim;
        x[i] += offset[d];
        u[i] = velocity[d];
    }

    volScalarField alphaSolid
    (
        IOobject
        (
            "alphaSolid",
            runTime.timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedScalar(dimless, Zero),
        zeroGradientFvPatchScalarField::typeName
    );
    volVectorField Usolid
    (
        IOobject
        (
            "Usolid",
            runTime.timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedVector(dimVelocity, Zero),
        zeroGradientFvPatchVectorField::typeName
    );

    autoPtr<solidToFluidMapping> mapping
    (
        solidToFluidMapping::New(mesh, dict.subDict("mapping"))
    );

    const scalar t0 = runTime.elapsedCpuTime();
    const solidToFluidMapping::mappingStatistics s =
        mapping->map(dim, x, u, alphaSolid, Usolid);
    const scalar t1 = runTime.elapsedCpuTime();

    label nSolidCells = 0;
    for (const scalar a : alphaSolid.primitiveField())
    {
        if (a > 0) ++nSolidCells;
    }

    Info<< nl << "Solid " << shape << ": " << s.nElements << " elements, "
        << s.nSamples << " samples, mapped in " << t1 - t0 << " s" << nl
        << "solid volume = " << s.solidVolume
        << " (2D: area x depth " << mapping->depth() << ")";
    if (exactVolume > 0)
    {
        Info<< ", analytic shape " << exactVolume*mapping->depth();
    }
    Info<< nl
        << "mapped volume sum(alphaSolid V) = " << s.mappedVolume << nl
        << "outside the mesh = " << s.outsideVolume
        << ", clipped at alpha 1 = " << s.clippedVolume << nl
        << "conservation: relative error = " << s.relativeError() << nl
        << "cells with solid = " << returnReduce(nSolidCells, sumOp<label>())
        << nl << endl;

    alphaSolid.write();
    Usolid.write();

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
