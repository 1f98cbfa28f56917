// The vapour of this step (cavitationPEqn.H): from the step's start, by
// the source of the last pressure solution (each corrector and pass of
// the step starts again from alphaVapour0)
if (cavitation && pimple.finalNonOrthogonalIter())
{
    const scalar dt = runTime.deltaTValue();
    scalarField& a = alphaVapour.primitiveFieldRef();
    forAll(a, i)
    {
        a[i] = max(alphaVapour0[i] + dt*cavitationCoeff[i]*(pVapour - p[i]), 0);
    }
    alphaVapour.correctBoundaryConditions();
}
