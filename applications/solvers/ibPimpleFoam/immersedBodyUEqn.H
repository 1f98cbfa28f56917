// The penalty of eq. (4), implicit in U:
//     ddt(U) + ... = -grad(p) + ... + sigma alphaSolid (Usolid - U),
//     sigma = sigma_hat/rho_f = penaltyFactor/deltaT
// It enters the diagonal, so in the solid (alphaSolid = 1) rAU is about
// deltaT and HbyA about Usolid: the pressure equation below then gives a
// flux phi that is divergence-free and equal to the solid's inside it.
if (immersedBodyActive)
{
    const volScalarField sigmaAlpha
    (
        "sigmaAlpha",
        alphaSolid*penaltyFactor/runTime.deltaT()
    );

    UEqn += fvm::Sp(sigmaAlpha, U) - sigmaAlpha*Usolid;
}
// The water the rock takes leaves with its momentum: div(phi, U) counts
// the U div(phi) = -U sink of it, and this undoes it (water that comes out
// of the rock enters at rest: nothing to add)
if (immersedBodyInflow)
{
    UEqn += fvm::Sp
    (
        max
        (
            solidInflowCoeff()*p() + solidInflow(),
            dimensionedScalar(dimless, Zero)
        )/runTime.deltaT(),
        U
    );
}
