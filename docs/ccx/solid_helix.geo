// solid_helix.geo: a solid helical wire (the independent 3D truth of docs/helix.md 8): an O-grid circular
// section normal to the wire, swept along the helix by screw motions; 20-node hexahedra.  Lengths in mm.
// gmsh -3 solid_helix.geo -setnumber D 12 -setnumber p 4.8 -setnumber ncoil 1 -format inp -o mesh.inp
// (nq: elements per quarter of the section outline, nl: layers per quarter turn)
DefineConstant[ d = 1.6, D = 12, p = 4.8, ncoil = 1, nq = 4, nl = 24 ];
R = D/2; r = d/2; al = Atan(p/(Pi*D));
sa = Sin(al); ca = Cos(al);
s = 0.45*r; c = r/Sqrt(2);
// section at (R,0,0) in the plane of e_x and b = (0,-sin a, cos a)
Point(1) = {R, 0, 0};
Point(2) = {R + s, -s*sa, s*ca};  Point(3) = {R - s, -s*sa, s*ca};
Point(4) = {R - s, s*sa, -s*ca};  Point(5) = {R + s, s*sa, -s*ca};
Point(6) = {R + c, -c*sa, c*ca};  Point(7) = {R - c, -c*sa, c*ca};
Point(8) = {R - c, c*sa, -c*ca};  Point(9) = {R + c, c*sa, -c*ca};
Line(1) = {2,3}; Line(2) = {3,4}; Line(3) = {4,5}; Line(4) = {5,2};
Circle(5) = {6,1,7}; Circle(6) = {7,1,8}; Circle(7) = {8,1,9}; Circle(8) = {9,1,6};
Line(9) = {2,6}; Line(10) = {3,7}; Line(11) = {4,8}; Line(12) = {5,9};
Transfinite Curve{1:8} = nq+1;
Transfinite Curve{9:12} = Ceil(nq/2)+1;
Curve Loop(1) = {1,2,3,4}; Plane Surface(1) = {1};
Curve Loop(2) = {9,5,-10,-1}; Plane Surface(2) = {2};
Curve Loop(3) = {10,6,-11,-2}; Plane Surface(3) = {3};
Curve Loop(4) = {11,7,-12,-3}; Plane Surface(4) = {4};
Curve Loop(5) = {12,8,-9,-4}; Plane Surface(5) = {5};
Transfinite Surface{1:5}; Recombine Surface{1:5};
front[] = {1:5}; vols[] = {};
For k In {1:4*ncoil}
  For j In {0:4}
    ex[] = Extrude {{0,0,p/4}, {0,0,1}, {0,0,0}, Pi/2} { Surface{front[j]}; Layers{nl}; Recombine; };
    front[j] = ex[0]; vols[] += ex[1];
  EndFor
EndFor
Physical Surface("START") = {1:5};
Physical Surface("END") = {front[]};
Physical Volume("WIRE") = {vols[]};
Mesh.ElementOrder = 2; Mesh.SecondOrderIncomplete = 1;
Mesh.SaveGroupsOfNodes = 1;
