// Extremes suite: a rectangular block Lx x Ly of triangles of size h
// (gmsh -2 -format msh22 -setnumber h ... block.geo -o constant/block.msh).
//   hMin > 0: the element size falls to hMin at the corner (0, 0) (a mesh
//             with a size spread h/hMin);
//   two = 1:  a second block "rockB" of the same size at x = Lx + gap,
//             with no joint to the first (two fragments).
// Facet groups: left, right, top, bottom (block A); B's faces in "faceB".
If (!Exists(Lx))
    Lx = 5e-3;
EndIf
If (!Exists(Ly))
    Ly = 2e-3;
EndIf
If (!Exists(h))
    h = 2.5e-4;
EndIf
If (!Exists(hMin))
    hMin = -1;
EndIf
If (!Exists(two))
    two = 0;
EndIf
If (!Exists(gap))
    gap = 2e-5;
EndIf
h0 = (hMin > 0) ? hMin : h;

Point(1) = {0, 0, 0, h0};
Point(2) = {Lx, 0, 0, h};
Point(3) = {Lx, Ly, 0, h};
Point(4) = {0, Ly, 0, h};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Physical Curve("bottom") = {1};
Physical Curve("right") = {2};
Physical Curve("top") = {3};
Physical Curve("left") = {4};
Physical Surface("rock") = {1};

If (two > 0)
    x0 = Lx + gap;
    Point(11) = {x0, 0, 0, h};
    Point(12) = {x0 + Lx, 0, 0, h};
    Point(13) = {x0 + Lx, Ly, 0, h};
    Point(14) = {x0, Ly, 0, h};
    Line(11) = {11, 12};
    Line(12) = {12, 13};
    Line(13) = {13, 14};
    Line(14) = {14, 11};
    Curve Loop(11) = {11, 12, 13, 14};
    Plane Surface(11) = {11};
    Physical Curve("faceB") = {11, 12, 13, 14};
    Physical Surface("rockB") = {11};
EndIf
