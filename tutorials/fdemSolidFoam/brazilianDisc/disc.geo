// Brazilian disc, 2D: diameter D = 10 mm (the report's Table 3), loading
// arcs of +-alpha (default 5) degrees at the top and the bottom where the
// rigid curved jaws act (ISRM: contact arc 2 alpha ~ 10 degrees).
// Run: gmsh -2 -format msh22 disc.geo -o constant/disc.msh
// Element size h (m), arc half-angle alpha (deg):
//     gmsh -setnumber h 2.5e-4 -setnumber alpha 5 ...
If (!Exists(h))
    h = 2.5e-4;
EndIf
R = 5e-3;
If (!Exists(alpha))
    alpha = 5;
EndIf
a = alpha*Pi/180;              // half-angle of the loading arcs

Point(1) = {0, 0, 0, h};
Point(2) = {R*Sin(a),  R*Cos(a), 0, h};
Point(3) = {-R*Sin(a), R*Cos(a), 0, h};
Point(4) = {-R*Sin(a), -R*Cos(a), 0, h};
Point(5) = {R*Sin(a),  -R*Cos(a), 0, h};

Circle(1) = {2, 1, 3};      // top loading arc
Circle(2) = {3, 1, 4};      // left free arc
Circle(3) = {4, 1, 5};      // bottom loading arc
Circle(4) = {5, 1, 2};      // right free arc
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};

Physical Curve("top") = {1};
Physical Curve("bottom") = {3};
Physical Curve("free") = {2, 4};
Physical Surface("rock") = {1};
Mesh.Algorithm = 6;
