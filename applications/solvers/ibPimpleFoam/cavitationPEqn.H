// Cavitation (createCavitation.H): below the vapour pressure, and where
// vapour is, continuity takes a volume source C (pVapour - p): vapour
// forms where p < pVapour and condenses where p > pVapour, at most the
// vapour the cell holds. The vapour is not carried by the flow: right
// where it stays put (a gap, crack or crater of the rock, the rock's own
// opening inside the immersed body); in a free jet's vortices it stays
// where it formed, and where it condenses takes the jet's water
// (waterJet2D/README.md, "Cavitation")
if (cavitation)
{
    const scalar dt = runTime.deltaTValue();
    const scalar depth =
        mesh.nSolutionD() == 2 ? mesh.bounds().span().z() : 1;
    const scalarField& V = mesh.V();
    forAll(cavitationCoeff, i)
    {
        cavitationCoeff[i] = 0;
        const scalar below = pVapour - p[i];
        if (below > 0 || alphaVapour0[i] > 0)
        {
            const scalar h2 =
                mesh.nSolutionD() == 2
              ? V[i]/depth
              : Foam::pow(V[i], 2.0/3.0);
            scalar c = cavitationStiffness*rAtU()[i]/h2;
            if (below < 0)
            {
                c = min(c, alphaVapour0[i]/(dt*(-below)));
            }
            cavitationCoeff[i] = c;
        }
    }
    pEqn -= fvm::Sp(cavitationCoeff, p);
    pEqn += cavitationCoeff*dimensionedScalar("pVapour", sqr(dimVelocity), pVapour);
}
