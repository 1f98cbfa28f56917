// The function objects built before the time loop (the first
// runTime.run() would build them): a declared fdemSolid that could not be
// built stops the run instead of a warning and a run without the solid
functionObjects::fdemSolid::checkLoaded(runTime);
