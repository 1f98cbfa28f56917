// Is there a solid this time step? alphaSolid may have been changed by a
// function object at the end of the last step. Without one the equations
// are exactly pimpleFoam's.
immersedBodyActive = (gMax(alphaSolid.primitiveField()) > 0);

if (immersedBodyActive)
{
    alphaSolid.writeOpt() = IOobject::AUTO_WRITE;
    Usolid.writeOpt() = IOobject::AUTO_WRITE;
}

// Does the solid take water this step? (solidInflow, set by its function
// object at the end of the last step.) Without it continuity is
// pimpleFoam's.
immersedBodyInflow =
(
    gMax(solidInflowCoeff.primitiveField()) > 0
 || gMax(mag(solidInflow.primitiveField())) > 0
);

// Are there fragments too small for the fluid mesh to resolve, carried as
// particles (fragmentDrag, set by fdemSolid at the end of the last step)?
// Without them the momentum equation is the one above.
immersedFragments = (gMax(fragmentDrag.primitiveField()) > 0);

// The vapour at the step's start (createCavitation.H)
if (cavitation)
{
    alphaVapour0 = alphaVapour();
}
