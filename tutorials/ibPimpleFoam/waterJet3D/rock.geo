// Rock of the 3D water-jet scene, a quarter: the report's slice (50 mm
// diameter, 20 mm thick), x >= 0, y >= 0, bottom z = 0 fixed, top z = 20 mm
// hit by the jet on the axis x = y = 0; the planes x = 0 and y = 0 are
// symmetry planes (rollers).
// Run: gmsh -3 -format msh22 -setnumber h 2.5e-3 -setnumber hJet 5e-4 rock.geo -o constant/rock.msh
// h: element size away from the jet [m]; hJet: in the box x, y < 5 mm,
// z > 15 mm under the jet (where it cracks), graded to h over ~5 mm.
SetFactory("OpenCASCADE");
If (!Exists(h))
    h = 2.5e-3;
EndIf
If (!Exists(hJet))
    hJet = 5e-4;
EndIf
R = 25e-3;      // radius
T = 20e-3;      // thickness
e = 1e-6;       // bounding-box slack for picking the faces

Cylinder(1) = {0, 0, 0, 0, 0, T, R, Pi/2};

Field[1] = Box;
Field[1].VIn = hJet;
Field[1].VOut = h;
Field[1].XMin = -1e-3;
Field[1].XMax = 5e-3;
Field[1].YMin = -1e-3;
Field[1].YMax = 5e-3;
Field[1].ZMin = T - 5e-3;
Field[1].ZMax = T + 1e-3;
Field[1].Thickness = 5e-3;
Background Field = 1;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;

b() = Surface In BoundingBox{-e, -e, -e, R + e, R + e, e};
t() = Surface In BoundingBox{-e, -e, T - e, R + e, R + e, T + e};
sx() = Surface In BoundingBox{-e, -e, -e, e, R + e, T + e};
sy() = Surface In BoundingBox{-e, -e, -e, R + e, e, T + e};
side() = Surface In BoundingBox{-e, -e, -e, R + e, R + e, T + e};
side() -= {b(), t(), sx(), sy()};
Physical Volume("rock") = {1};
Physical Surface("bottom") = {b()};
Physical Surface("top") = {t()};
Physical Surface("symX") = {sx()};
Physical Surface("symY") = {sy()};
Physical Surface("side") = {side()};
