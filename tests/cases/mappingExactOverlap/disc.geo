// Disc of radius 8 mm for the mapping test (unstructured triangles).
// Run: gmsh -2 -format msh22 -setnumber h 3e-4 disc.geo -o disc.msh
If (!Exists(h))
    h = 3e-4;
EndIf
R = 8e-3;

Point(1) = {0, 0, 0, h};
Point(2) = {R, 0, 0, h};
Point(3) = {0, R, 0, h};
Point(4) = {-R, 0, 0, h};
Point(5) = {0, -R, 0, h};
Circle(1) = {2, 1, 3};
Circle(2) = {3, 1, 4};
Circle(3) = {4, 1, 5};
Circle(4) = {5, 1, 2};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Physical Curve("boundary") = {1, 2, 3, 4};
Physical Surface("disc") = {1};
Mesh.Algorithm = 6;
