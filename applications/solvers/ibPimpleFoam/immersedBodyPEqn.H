// The water the solid takes is a sink of the continuity equation, linear
// in p (Foam::fluidCoupling),
//     div(U) = -(solidInflowCoeff p + solidInflow)/deltaT,
// implicit in p: a sink that grows with p adds to the diagonal, so the
// stiff exchange of the incompressible water with the rock's storage
// steadies itself (taken explicitly it blows up within a few steps)
if (immersedBodyInflow)
{
    pEqn -= fvm::Sp(solidInflowCoeff/runTime.deltaT(), p);
    pEqn -= solidInflow()/runTime.deltaT();
}
