//VTK::System::Dec
//FV::Defines
// FlowVolumes, Exact mode with growing smoke: the growth front inside one
// tetrahedron. The tet's release time is linear, so its drawn part (time <=
// growthTime) is the tet cut by a plane, and the cut is one more face of
// that convex part: a triangle or a quad through the points of its edges
// where the time crosses growthTime. Computed from the vertices' own times
// (the same in every tet using them, as on the jump faces), so the fronts
// of neighbouring tets meet on their shared faces exactly: a tet's own
// float time plane would disagree with its neighbour's by round-off, and
// where a front is missing the sum loses a whole tau t. It is emitted wound outward from the drawn part (its normal
// along the time gradient), with tau0 = the tet's tau and tau1 = 0, so
// vtkFlowVolumeJumpFS adds +tau t where the ray leaves the drawn part
// through it and -tau t where it enters: with the jump faces clipped at the
// same time (vtkFlowVolumeJumpGS), the optical depth is exact.
layout(lines_adjacency) in;
layout(triangle_strip, max_vertices = 4) out;

in vec3 vertexMCVSOutput[];
in float vertexTimeVSOutput[];
uniform mat4 MCDC;
out vec3 posMC;
flat out float tau0;
flat out float tau1;

//FV::Tau
//FV::GrowthCut

vec3 v[4];
float s[4];

// Where the time crosses growthTime on edge (i below, j above).
vec3 cut(int i, int j)
{
  return fvCut(v[i], s[i], v[j], s[j]);
}

void main()
{
  float t = fvTauOf(gl_PrimitiveIDIn);
  if (!(t > 0.0))
  {
    return;
  }
  int below[4], above[4];
  int nb = 0, na = 0;
  for (int i = 0; i < 4; ++i)
  {
    v[i] = vertexMCVSOutput[i];
    s[i] = vertexTimeVSOutput[i] - growthTime;
    if (s[i] <= 0.0)
    {
      below[nb++] = i;
    }
    else
    {
      above[na++] = i;
    }
  }
  if (nb == 0 || na == 0)
  {
    return; // all drawn or none: no front in this tet
  }
  vec3 q[4];
  int n = 3;
  if (nb == 1)
  {
    q[0] = cut(below[0], above[0]);
    q[1] = cut(below[0], above[1]);
    q[2] = cut(below[0], above[2]);
  }
  else if (na == 1)
  {
    q[0] = cut(below[0], above[0]);
    q[1] = cut(below[1], above[0]);
    q[2] = cut(below[2], above[0]);
  }
  else
  {
    // The quad's cycle is b0a0, b0a1, b1a1, b1a0; as a strip: 0, 1, 3, 2.
    n = 4;
    q[0] = cut(below[0], above[0]);
    q[1] = cut(below[0], above[1]);
    q[2] = cut(below[1], above[0]);
    q[3] = cut(below[1], above[1]);
  }
  // The polygon's normal (for the quad, from its diagonals: robust when a
  // cut falls on a vertex) must point toward later times: from the mean of
  // the vertices below to the mean of those above (the front separates them).
  vec3 nrm = n == 3 ? cross(q[1] - q[0], q[2] - q[0]) : cross(q[3] - q[0], q[2] - q[1]);
  vec3 up = vec3(0.0);
  for (int i = 0; i < 4; ++i)
  {
    up += (s[i] <= 0.0 ? -1.0 / float(nb) : 1.0 / float(na)) * v[i];
  }
  if (dot(nrm, up) < 0.0)
  {
    vec3 w = q[0];
    q[0] = q[1];
    q[1] = w;
    if (n == 4)
    {
      w = q[2];
      q[2] = q[3];
      q[3] = w;
    }
  }
  for (int k = 0; k < n; ++k)
  {
    posMC = q[k];
    tau0 = t;
    tau1 = 0.0;
    gl_Position = MCDC * vec4(q[k], 1.0);
    EmitVertex();
  }
  EndPrimitive();
}
