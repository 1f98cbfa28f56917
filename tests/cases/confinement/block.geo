// Confinement test: 2D block 10 mm x 10 mm, unstructured triangles
If (!Exists(h))
    h = 1e-3;
EndIf
L = 10e-3;
Point(1) = {0, 0, 0, h};
Point(2) = {L, 0, 0, h};
Point(3) = {L, L, 0, h};
Point(4) = {0, L, 0, h};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Physical Curve("xFaces") = {2, 4};
Physical Curve("yFaces") = {1, 3};
Physical Surface("rock") = {1};
Mesh.Algorithm = 6;
