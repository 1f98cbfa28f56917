// A plate spanning the column's width, resting on its bottom: thrown up,
// it leaves a gap below that no water can reach
h = 5e-4;
Point(1) = {-0.005, 0, 0, h};
Point(2) = { 0.005, 0, 0, h};
Point(3) = { 0.005, 0.002, 0, h};
Point(4) = {-0.005, 0.002, 0, h};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Physical Curve("bottom") = {1};
Physical Surface("plate") = {1};
