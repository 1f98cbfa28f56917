// The immersed body (report section 3.1, eqs. 3-5): the solid volume
// fraction and velocity on the fluid mesh, registered under these names so
// that the coupling (the fdemSolid function object, or setImmersedBody for
// a fixed body) can update them through the registry:
//     mesh.lookupObjectRef<volScalarField>("alphaSolid")
// Absent files mean no solid: then ibPimpleFoam is pimpleFoam.

Info<< "Reading field alphaSolid if present\n" << endl;
volScalarField alphaSolid
(
    IOobject
    (
        "alphaSolid",
        runTime.timeName(),
        mesh,
        IOobject::READ_IF_PRESENT,
        IOobject::AUTO_WRITE
    ),
    mesh,
    dimensionedScalar(dimless, Zero),
    zeroGradientFvPatchScalarField::typeName
);

Info<< "Reading field Usolid if present\n" << endl;
volVectorField Usolid
(
    IOobject
    (
        "Usolid",
        runTime.timeName(),
        mesh,
        IOobject::READ_IF_PRESENT,
        IOobject::AUTO_WRITE
    ),
    mesh,
    dimensionedVector(dimVelocity, Zero),
    zeroGradientFvPatchVectorField::typeName
);

// The water the solid's pores and cracks take from the fluid over this
// step, per cell volume, linear in the cell's pressure p (fdemSolid's
// poreWater with fluidMassExchange sets both at the end of each step):
//     solidInflowCoeff*p + solidInflow,
// a sink in the continuity equation, implicit in p (Foam::fluidCoupling)
volScalarField solidInflow
(
    IOobject
    (
        "solidInflow",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::NO_WRITE
    ),
    mesh,
    dimensionedScalar(dimless, Zero),
    zeroGradientFvPatchScalarField::typeName
);
volScalarField solidInflowCoeff
(
    IOobject
    (
        "solidInflowCoeff",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::NO_WRITE
    ),
    mesh,
    dimensionedScalar(sqr(dimTime)/sqr(dimLength), Zero),
    zeroGradientFvPatchScalarField::typeName
);

// Write them only once there is a solid
// The unresolved fragments' drag on the fluid (set by fdemSolid's
// coupling at the end of each step, Foam::fluidCoupling): the fluid is
// relaxed towards the fragments' velocity, fvm::Sp(fragmentDrag, U) -
// fragmentDragSource, fragmentDragSource = fragmentDrag Ufragment - the
// pressure-gradient force's reaction per unit fluid mass
volScalarField fragmentDrag
(
    IOobject
    (
        "fragmentDrag",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::NO_WRITE
    ),
    mesh,
    dimensionedScalar(inv(dimTime), Zero),
    zeroGradientFvPatchScalarField::typeName
);
volVectorField fragmentDragSource
(
    IOobject
    (
        "fragmentDragSource",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::NO_WRITE
    ),
    mesh,
    dimensionedVector(dimAcceleration, Zero),
    zeroGradientFvPatchVectorField::typeName
);

if (!alphaSolid.headerOk())
{
    alphaSolid.writeOpt() = IOobject::NO_WRITE;
    Usolid.writeOpt() = IOobject::NO_WRITE;
}

Info<< "Reading immersedBodyProperties if present\n" << endl;
IOdictionary immersedBodyProperties
(
    IOobject
    (
        "immersedBodyProperties",
        runTime.constant(),
        mesh,
        IOobject::READ_IF_PRESENT,
        IOobject::NO_WRITE
    )
);

// Every entry is one that is read (rhoRef refused below with its reason)
fdemProperties::checkEntries
(
    immersedBodyProperties,
    {"penaltyFactor", "log", "rhoRef", "cavitation", "speedOfSound"}
);

// sigma_hat deltaT: 1 is the report's sigma_hat = rho_f/deltaT
const scalar penaltyFactor
(
    immersedBodyProperties.getOrDefault<scalar>("penaltyFactor", 1)
);
if (!(penaltyFactor > 0))
{
    FatalIOErrorInFunction(immersedBodyProperties)
        << "penaltyFactor " << penaltyFactor << " in "
        << immersedBodyProperties.objectPath()
        << "; allowed: a number > 0 (sigma_hat deltaT, 1 by default)"
        << exit(FatalIOError);
}

// Fluid density, only to report forces in N (p and the penalty are
// kinematic): the one value of constant/transportProperties, which the
// coupled solid uses too
if (immersedBodyProperties.found("rhoRef"))
{
    FatalIOErrorInFunction(immersedBodyProperties)
        << "entry 'rhoRef' in " << immersedBodyProperties.objectPath()
        << " is no longer read: the fluid density is entry 'rho' of"
        << " constant/transportProperties (one value for the solver's force"
        << " and the solid's coupling); allowed: remove rhoRef, set rho there"
        << exit(FatalIOError);
}
const scalar rhoRef(immersedBodyForce::density(mesh));

// Report the force on the body and the continuity of u_hat every step
const bool immersedBodyLog
(
    immersedBodyProperties.getOrDefault<bool>("log", true)
);

const immersedBodyForce ibForce(alphaSolid, Usolid, rhoRef, penaltyFactor);

// Whether there is any solid this time step, and whether it takes water
// from the fluid (updateImmersedBody.H)
bool immersedBodyActive = false;
bool immersedBodyInflow = false;
bool immersedFragments = false;
