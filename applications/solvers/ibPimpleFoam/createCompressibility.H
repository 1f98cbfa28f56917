// Compressible water (constant/immersedBodyProperties speedOfSound [m/s],
// default 0: incompressible): continuity psi dp/dt + div(U) = 0, psi =
// 1/c^2 on the kinematic pressure (compressibilityPEqn.H), the acoustic
// (barotropic, linear) water of bulk modulus K_f = rho c^2. Why: water
// enclosed by moving rock pieces (a crack or crater pocket) answers their
// motion with K_f dV/V, and a piece moving at v into water with rho c v
// (Joukowsky's water hammer); the incompressible fluid's pressure in such
// pockets swung between -420 and +320 MPa from one step to the next
// (waterJet2D, 323 us). Implicit Euler damps the sound waves shorter than
// a few c deltaT (1 mm at the default mesh): the bound, not the acoustics
const scalar speedOfSound
(
    immersedBodyProperties.getOrDefault<scalar>("speedOfSound", 0)
);
if (!(speedOfSound >= 0) || !std::isfinite(speedOfSound))
{
    FatalIOErrorInFunction(immersedBodyProperties)
        << "entry 'speedOfSound' = " << speedOfSound << " in "
        << immersedBodyProperties.objectPath() << ": allowed a speed of"
        << " sound [m/s] > 0 (compressible water, 1482 at 20 C), or 0"
        << " (incompressible, the default)" << exit(FatalIOError);
}
const dimensionedScalar psiWater
(
    "psiWater",
    sqr(dimTime/dimLength),
    speedOfSound > 0 ? 1/sqr(speedOfSound) : 0
);
if (speedOfSound > 0)
{
    Info<< "Compressible water: speed of sound " << speedOfSound
        << " m/s, bulk modulus rho c^2 = "
        << rhoRef*sqr(speedOfSound) << " Pa\n" << endl;
}
