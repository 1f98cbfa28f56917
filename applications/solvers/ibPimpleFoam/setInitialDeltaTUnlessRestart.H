// A restart from a write time goes on with the time step written there
// (uniform/time), as the run that wrote it would have: OpenFOAM's
// setInitialDeltaT would reset it from the Courant number, and the
// restarted run would then differ from the run that did not stop
if (!isFile(runTime.timePath()/"uniform"/"time"))
{
    #include "setInitialDeltaT.H"
}
