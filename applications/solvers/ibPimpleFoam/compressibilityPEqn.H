// Compressible water (createCompressibility.H): psi dp/dt + div(phi) = 0
if (speedOfSound > 0)
{
    pEqn -= fvm::ddt(psiWater, p);
}
