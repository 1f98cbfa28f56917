// The immersed plate of tests/cases/jetStagnation as an FDEM solid:
// 80 mm x 10 mm, bottom fixed
h = 2e-3;
Point(1) = {-0.04, 0, 0, h};
Point(2) = { 0.04, 0, 0, h};
Point(3) = { 0.04, 0.01, 0, h};
Point(4) = {-0.04, 0.01, 0, h};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Physical Curve("bottom") = {1};
Physical Curve("top") = {3};
Physical Curve("sides") = {2, 4};
Physical Surface("plate") = {1};
