//VTK::System::Dec
//FV::Defines
// FlowVolumes, Exact mode: the optical depth of a ray is
//   D = sum_i tau_i (t_exit,i - t_enter,i) = sum_faces (tau_front - tau_back) t_face
// (each tet adds +tau t where the ray leaves it, -tau t where it enters), so
// only faces where tau jumps contribute: the flow volume's boundary when
// tau is uniform, more with compressible smoke or puffs. Three vertices per
// face, in order (wound outward from tet0): face = gl_VertexID / 3. A face
// without a jump is culled here; the fragment shader signs the rest.
in vec3 vertexMC;
uniform mat4 MCDC;
uniform samplerBuffer faceTets;   // per face: tet0, and (tet1 + 1) (0: outside;
                                  // negative: tet1 on tet0's side, a fold), as exact floats
out vec3 posMC;
flat out float tau0; // tau of tet0, whose outward winding the face has
flat out float tau1; // tau of tet1, negated when tet1 is on tet0's side (a fold)

//FV::Tau

void main()
{
  int face = gl_VertexID / 3;
  vec2 ft = floor(texelFetch(faceTets, face).rg + 0.5);
  int tet0 = int(ft.x);
  int tet1 = int(abs(ft.y)) - 1;
  bool folded = ft.y < 0.0;
  // Which way the ray crosses is left to the rasterizer (gl_FrontFacing in
  // the fragment shader): a sign from the plane here would be wrong on faces
  // seen edge-on, and a wrong sign costs 2 tau t.
  tau0 = fvTauOf(tet0);
  tau1 = (folded ? -1.0 : 1.0) * fvTauOf(tet1);
  float never = tau0 - tau1; // the jump's size when the ray leaves tet0
  posMC = vertexMC;
  // No jump, nothing to add: culled.
  gl_Position = never == 0.0 ? vec4(2.0, 2.0, 2.0, 1.0) : MCDC * vec4(vertexMC, 1.0);
}
