// gmsh_helix.geo: source of gmsh_helix.msh (gmsh 4.8.4: gmsh -1 gmsh_helix.geo -format msh41 -o gmsh_helix.msh)
// small helix: 1 dead + 2 active + 1 dead coils, 6 points per coil
d = 1.6e-3; R = 6e-3; p = 4.4e-3; n = 6;
k = 0;
For c In {0:3}
  For j In {0:n-1}
    t = 2*Pi*(c*n + j)/n;
    If (c == 0)
      z = d/2 + d*j/n;
    ElseIf (c < 3)
      z = d/2 + d + p*((c-1)*n + j)/n;
    Else
      z = d/2 + d + 2*p + d*j/n;
    EndIf
    k++;
    Point(k) = {R*Cos(t), R*Sin(t), z};
  EndFor
EndFor
k++;
Point(k) = {R, 0, d/2 + 2*d + 2*p};
For i In {1:k-1}
  Line(i) = {i, i+1};
EndFor
Physical Curve("adjusting_end") = {1:n};
Physical Curve("wire") = {n+1:3*n};
Physical Curve("striking_end") = {3*n+1:4*n};
Physical Point("ends") = {1, k};
Mesh.MeshSizeMin = 2.0e-3;
Mesh.MeshSizeMax = 2.0e-3;
Mesh.SaveParametric = 1;
