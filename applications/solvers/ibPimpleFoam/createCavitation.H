// Cavitation of the water (constant/immersedBodyProperties cavitation,
// default no): where the fluid's pressure falls below the water's vapour
// pressure, vapour takes the volume the incompressible water cannot give,
// and condenses again where the pressure rises above it (cavitationPEqn.H).
// Why: a crack or crater opening under a jet encloses water that no flow
// can fill in a step; without vapour the incompressible pressure there
// fell to -6e10 Pa and blew up the coupling (waterJet2D, 250 us). The
// vapour pressure is the coupled fdemSolid's cavitation floor, minPressure
// (one value for the rock's load and for the water).
const bool cavitation
(
    immersedBodyProperties.getOrDefault<bool>("cavitation", false)
);
scalar pVapour = 0;
if (cavitation)
{
    UPtrList<functionObjects::fdemSolid> solids
    (
        functionObjects::fdemSolid::loaded(runTime)
    );
    bool found = false;
    forAll(solids, i)
    {
        if (solids[i].coupled())
        {
            pVapour = solids[i].kinematicVapourPressure();
            found = true;
            break;
        }
    }
    if (!found)
    {
        FatalIOErrorInFunction(immersedBodyProperties)
            << "entry 'cavitation' = yes in "
            << immersedBodyProperties.objectPath() << " without a coupled"
            << " fdemSolid function object, whose minPressure is the"
            << " water's vapour pressure; allowed: cavitation no, or an"
            << " fdemSolid in system/controlDict" << exit(FatalIOError);
    }
    Info<< "Cavitation: vapour below " << pVapour*rhoRef
        << " Pa (the fdemSolid's minPressure, gauge against its"
        << " backPressure)" << nl << endl;
}

// Vapour volume fraction of each cell, at the step's start, and the
// cavitation coefficient C of the pressure equation [s/m^2]: the
// vapour's volume grows at C (pVapour - p) per unit volume
volScalarField alphaVapour
(
    IOobject
    (
        "alphaVapour",
        runTime.timeName(),
        mesh,
        cavitation ? IOobject::READ_IF_PRESENT : IOobject::NO_READ,
        cavitation ? IOobject::AUTO_WRITE : IOobject::NO_WRITE
    ),
    mesh,
    dimensionedScalar(dimless, Zero),
    zeroGradientFvPatchScalarField::typeName
);
volScalarField::Internal alphaVapour0("alphaVapour0", alphaVapour());
volScalarField::Internal cavitationCoeff
(
    IOobject("cavitationCoeff", runTime.timeName(), mesh),
    mesh,
    dimensionedScalar(dimTime/sqr(dimLength), Zero)
);

// The pressure stays within D h^2/(lambda rAU) of the vapour pressure for
// a volume deficit D [1/s] (rAU ~ the step): 1e4 holds a crack opening at
// D = 1e8 1/s within ~4 MPa of it in 0.2 mm cells
constexpr scalar cavitationStiffness = 1e4;
