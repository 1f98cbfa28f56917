// Rock slab of the 2D water-jet scene: the report's slice (50 mm diameter,
// 20 mm thick) cut through its axis: 50 mm wide x 20 mm high, bottom fixed,
// sides free, top hit by the jet at x = 0.
// Run: gmsh -2 -format msh22 -setnumber h 5e-4 -setnumber hJet 2.5e-4 slab.geo -o constant/slab.msh
// h: element size away from the jet [m]; hJet: in the box |x| < 6 mm,
// y > 14 mm under the jet (where it cracks), graded to h over ~5 mm.
If (!Exists(h))
    h = 5e-4;
EndIf
If (!Exists(hJet))
    hJet = 2.5e-4;
EndIf
W = 25e-3;      // half width
T = 20e-3;      // thickness

Point(1) = {-W, 0, 0, h};
Point(2) = { W, 0, 0, h};
Point(3) = { W, T, 0, h};
Point(4) = {-W, T, 0, h};
Line(1) = {1, 2};           // bottom
Line(2) = {2, 3};           // right side
Line(3) = {3, 4};           // top
Line(4) = {4, 1};           // left side
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};

Field[1] = Box;
Field[1].VIn = hJet;
Field[1].VOut = h;
Field[1].XMin = -6e-3;
Field[1].XMax = 6e-3;
Field[1].YMin = T - 6e-3;
Field[1].YMax = T + 1e-3;
Field[1].Thickness = 5e-3;
Background Field = 1;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;

Physical Surface("rock") = {1};
Physical Curve("bottom") = {1};
Physical Curve("sides") = {2, 4};
Physical Curve("top") = {3};
Mesh.Algorithm = 6;
