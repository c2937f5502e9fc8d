//VTK::System::Dec
//FV::Defines
// FlowVolumes, Exact mode: the optical depth of a ray is
//   D = sum_i tau_i (t_exit,i - t_enter,i) = sum_faces (tau_front - tau_back) t_face
// so only faces where tau jumps contribute: the flow volume's boundary when
// tau is uniform, more with compressible smoke or puffs. Three vertices per
// face, in order: face = gl_VertexID / 3. The jump is computed here, per
// view (which side faces the eye), and a face without a jump is culled.
in vec3 vertexMC;
uniform mat4 MCDC;
uniform samplerBuffer facePlanes; // per face: unit normal (from tet0 into tet1), offset
uniform samplerBuffer faceTets;   // per face: tet0, tet1 (-1: outside), as exact floats
#ifdef FV_CELL_DATA
uniform samplerBuffer cellData; // per tet: density scale, step index
#endif
uniform int compressible;
uniform int puffs;
uniform float puffPeriod;
uniform float puffDuty;
uniform float puffPhase;
uniform float tau;
uniform int parallelProjection;
uniform vec3 eyeMC;
uniform vec3 viewDirMC;
out vec3 posMC;
flat out float jump;

float tauOf(int tet)
{
  if (tet < 0)
  {
    return 0.0;
  }
  float t = tau;
#ifdef FV_CELL_DATA
  vec2 cd = texelFetch(cellData, tet).rg;
  if (compressible == 1)
  {
    t *= cd.r;
  }
  if (puffs == 1 && fract((cd.g - puffPhase) / puffPeriod) >= puffDuty)
  {
    t = 0.0;
  }
#endif
  return t;
}

void main()
{
  int face = gl_VertexID / 3;
  vec4 pl = texelFetch(facePlanes, face);
  ivec2 tets = ivec2(floor(texelFetch(faceTets, face).rg + 0.5));
  // Viewer on the normal side (tet1's side): the ray goes from tet1 to tet0.
  float side = parallelProjection == 1 ? -dot(pl.xyz, viewDirMC) : dot(pl.xyz, eyeMC) - pl.w;
  float t0 = tauOf(tets.x), t1 = tauOf(tets.y);
  jump = side > 0.0 ? t1 - t0 : t0 - t1;
  posMC = vertexMC;
  gl_Position = jump == 0.0 ? vec4(2.0, 2.0, 2.0, 1.0) : MCDC * vec4(vertexMC, 1.0);
}
