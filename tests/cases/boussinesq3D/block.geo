// A quarter of a cylinder (radius 10 a, height 10 a, a = 1 mm) loaded by a
// uniform pressure on the quarter disc r < a of its top: Boussinesq's
// problem for the tetrahedral FDEM (tests/cases/boussinesq3D).
// h: element size at the load; hFar: away from it.
SetFactory("OpenCASCADE");
If (!Exists(h))
    h = 2.5e-4;
EndIf
If (!Exists(hFar))
    hFar = 2e-3;
EndIf
a = 1e-3;
R = 10*a;
T = 10*a;
e = 1e-5;

Cylinder(1) = {0, 0, 0, 0, 0, T, R, Pi/2};
Cylinder(2) = {0, 0, 0, 0, 0, T, a, Pi/2};
BooleanFragments{Volume{1}; Delete;}{Volume{2}; Delete;}

// h within 2 a of the load, graded to hFar over 4 a
Field[1] = Box;
Field[1].VIn = h;
Field[1].VOut = hFar;
Field[1].XMin = -a;
Field[1].XMax = 2*a;
Field[1].YMin = -a;
Field[1].YMax = 2*a;
Field[1].ZMin = T - 2*a;
Field[1].ZMax = T + a;
Field[1].Thickness = 4*a;
Background Field = 1;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;

load() = Surface In BoundingBox{-e, -e, T - e, a + e, a + e, T + e};
top() = Surface In BoundingBox{-e, -e, T - e, R + e, R + e, T + e};
top() -= {load()};
b() = Surface In BoundingBox{-e, -e, -e, R + e, R + e, e};
sx() = Surface In BoundingBox{-e, -e, -e, e, R + e, T + e};
sy() = Surface In BoundingBox{-e, -e, -e, R + e, e, T + e};
side() = Surface In BoundingBox{-e, -e, -e, R + e, R + e, T + e};
side() -= {load(), top(), b(), sx(), sy()};
core() = Surface In BoundingBox{-e, -e, -e, a + e, a + e, T + e};
side() -= {core()};
Physical Volume("rock") = Volume{:};
Physical Surface("load") = {load()};
Physical Surface("top") = {top()};
Physical Surface("bottom") = {b()};
Physical Surface("symX") = {sx()};
Physical Surface("symY") = {sy()};
Physical Surface("side") = {side()};
