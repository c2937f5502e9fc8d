//VTK::System::Dec
//FV::Defines
// FlowVolumes, Exact mode with growing smoke: one jump face (see
// vtkFlowVolumeJumpVS.glsl, whose work this does for growth), clipped to
// its part where the release time, linear between its vertices' |Time|, is
// <= growthTime: the face of the drawn part of its tets. Clipped in
// geometry, not per fragment, so its new edge is the edge of the front
// that meets it (vtkFlowVolumeFrontGS, through the same fvCut): a
// per-fragment test and a rasterized front disagree on some pixels, and
// each costs a whole tau t.
layout(triangles) in;
layout(triangle_strip, max_vertices = 4) out;

in vec3 vertexMCVSOutput[];
in float vertexTimeVSOutput[];
uniform mat4 MCDC;
uniform samplerBuffer faceTets; // per face: tet0, and (tet1 + 1), as in vtkFlowVolumeJumpVS
out vec3 posMC;
flat out float tau0;
flat out float tau1;

//FV::Tau
//FV::GrowthCut

void main()
{
  vec2 ft = floor(texelFetch(faceTets, gl_PrimitiveIDIn).rg + 0.5);
  int tet0 = int(ft.x);
  int tet1 = int(abs(ft.y)) - 1;
  float t0 = fvTauOf(tet0);
  float t1 = (ft.y < 0.0 ? -1.0 : 1.0) * fvTauOf(tet1);
  if (t0 - t1 == 0.0)
  {
    return; // no jump, nothing to add
  }
  // Sutherland-Hodgman against time <= growthTime: the winding is kept.
  vec3 q[4];
  int n = 0;
  for (int i = 0; i < 3; ++i)
  {
    int j = (i + 1) % 3;
    vec3 vi = vertexMCVSOutput[i], vj = vertexMCVSOutput[j];
    float si = vertexTimeVSOutput[i] - growthTime, sj = vertexTimeVSOutput[j] - growthTime;
    if (si <= 0.0)
    {
      q[n++] = vi;
    }
    if ((si <= 0.0) != (sj <= 0.0))
    {
      q[n++] = si <= 0.0 ? fvCut(vi, si, vj, sj) : fvCut(vj, sj, vi, si);
    }
  }
  if (n < 3)
  {
    return;
  }
  // A cycle as a strip: 0, 1, 2 or 0, 1, 3, 2.
  int order[4] = int[4](0, 1, n == 4 ? 3 : 2, 2);
  for (int k = 0; k < n; ++k)
  {
    posMC = q[order[k]];
    tau0 = t0;
    tau1 = t1;
    gl_Position = MCDC * vec4(posMC, 1.0);
    EmitVertex();
  }
  EndPrimitive();
}
