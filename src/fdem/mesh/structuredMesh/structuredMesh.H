/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)

Description
    Small structured-mesh generators returning a conformingMesh with named
    groups, for tests and benchmarks (no gmsh needed):

      rectangleMesh: [x0, x0+Lx] x [y0, y0+Ly], nx x ny squares of 2
          triangles (diagonals alternating in a chequer pattern, so the
          mesh has no preferred direction) or, cross = true, of 4 triangles
          around a centre point. Facet groups left, right, bottom, top;
          cell group "solid".
      boxMesh: [0,Lx] x [0,Ly] x [0,Lz], nx x ny x nz hexahedra of 6
          tetrahedra (Kuhn subdivision, conforming). Facet groups xmin,
          xmax, ymin, ymax, zmin, zmax; cell group "solid".
      discMesh: disc of radius R at the origin, nRings rings of 6i points
          (near-equilateral triangles). Facet groups top, bottom (rim arcs
          within loadHalfAngle of +y and -y) and rim (the rest); cell
          group "solid".

SourceFiles
    structuredMesh.C

\*---------------------------------------------------------------------------*/

#ifndef fdem_structuredMesh_H
#define fdem_structuredMesh_H

#include "conformingMesh.H"

namespace fdem
{

conformingMesh rectangleMesh
(
    double Lx, double Ly, int nx, int ny,
    double x0 = 0, double y0 = 0, bool cross = false
);

conformingMesh boxMesh(double Lx, double Ly, double Lz, int nx, int ny, int nz);

conformingMesh discMesh(double R, int nRings, double loadHalfAngle);

} // End namespace fdem

#endif
