// Confinement test: 3D box 10 mm x 10 mm x 10 mm, unstructured tetrahedra
SetFactory("OpenCASCADE");
If (!Exists(h))
    h = 2.5e-3;
EndIf
L = 10e-3;
Box(1) = {0, 0, 0, L, L, L};
// OpenCASCADE box faces: 1 x=0, 2 x=L, 3 y=0, 4 y=L, 5 z=0, 6 z=L
Physical Surface("xFaces") = {1, 2};
Physical Surface("yFaces") = {3, 4};
Physical Surface("zFaces") = {5, 6};
Physical Volume("rock") = {1};
Mesh.CharacteristicLengthMax = h;
Mesh.CharacteristicLengthMin = h;
