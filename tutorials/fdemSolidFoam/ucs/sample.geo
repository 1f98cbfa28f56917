// UCS sample, 2D: 4 mm wide, 8 mm high (the report's 4.2.2.3, cut from the
// Brazilian disc model); platens on the top and bottom faces.
// Run: gmsh -2 -format msh22 -setnumber h 2e-4 sample.geo -o constant/sample.msh
If (!Exists(h))
    h = 2e-4;
EndIf
W = 4e-3;
H = 8e-3;

Point(1) = {-W/2, 0, 0, h};
Point(2) = { W/2, 0, 0, h};
Point(3) = { W/2, H, 0, h};
Point(4) = {-W/2, H, 0, h};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};

Physical Curve("bottom") = {1};
Physical Curve("top") = {3};
Physical Curve("sides") = {2, 4};
Physical Surface("rock") = {1};
Mesh.Algorithm = 6;
