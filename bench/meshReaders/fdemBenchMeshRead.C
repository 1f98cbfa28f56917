/*---------------------------------------------------------------------------*\
  fdemFoam: benchmark helper

Description
    fdemBenchMeshRead file.msh: reads the mesh with fdem::gmshReader (what
    fdemSolid reads) and exits 0 with its counts printed, or 2 with the
    reader's message (bench/meshReaders/run feeds it damaged files beside
    gmsh's own API).

\*---------------------------------------------------------------------------*/

#include "gmshReader.H"

#include <cstdio>

int main(int argc, char** argv)
{
    if (argc != 2)
    {
        std::fprintf(stderr, "usage: fdemBenchMeshRead file.msh\n");
        return 1;
    }
    try
    {
        const fdem::conformingMesh m = fdem::gmshReader::read(argv[1]);
        std::printf("%d cells, %d facets\n", m.nCells(), int(m.facets.size()));
        return 0;
    }
    catch (const std::exception& e)
    {
        std::printf("%s\n", e.what());
        return 2;
    }
}


// ************************************************************************* //
