// The continuity errors of continuityErrs.H, with the solid's sink: the
// error is div(phi) + (solidInflowCoeff p + solidInflow)/deltaT
{
    volScalarField contErr(fvc::div(phi));
    if (immersedBodyInflow)
    {
        contErr.primitiveFieldRef() +=
            (
                solidInflowCoeff.primitiveField()*p.primitiveField()
              + solidInflow.primitiveField()
            )/runTime.deltaTValue();
    }

    scalar sumLocalContErr = runTime.deltaTValue()*
        mag(contErr)().weightedAverage(mesh.V()).value();

    scalar globalContErr = runTime.deltaTValue()*
        contErr.weightedAverage(mesh.V()).value();
    cumulativeContErr += globalContErr;

    Info<< "time step continuity errors : sum local = " << sumLocalContErr
        << ", global = " << globalContErr
        << ", cumulative = " << cumulativeContErr
        << endl;
}
