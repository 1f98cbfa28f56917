// Without an fdemSolid function object the time loop would do nothing:
// refuse the case with the place to add one
{
    const dictionary& functions =
        runTime.controlDict().subOrEmptyDict("functions");

    label nSolids = 0;
    for (const entry& e : functions)
    {
        if (e.isDict() && e.dict().getOrDefault<word>("type", "") == "fdemSolid")
        {
            ++nSolids;
        }
    }

    if (nSolids == 0)
    {
        FatalIOErrorInFunction(runTime.controlDict())
            << "no function object of type fdemSolid in 'functions' of "
            << runTime.controlDict().name() << nl
            << "    fdemSolidFoam needs one, e.g." << nl
            << "    functions { fdemSolid { type fdemSolid; libs (fdemFoam);"
            << " writeControl writeTime; } }" << exit(FatalIOError);
    }
}

// Built now: one that could not be built stops the run (OpenFOAM would
// turn its error into a warning and run the time loop without it)
functionObjects::fdemSolid::checkLoaded(runTime);
