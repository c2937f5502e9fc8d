// FlowVolumes: tau of one tet (shared by the smoke shaders, substituted at
// //FV::Tau): the uniform tau (1 in Exact mode, which applies tau when
// resolving), times the density scale over the largest (Compressible: at
// most 1), zero outside a puff (Puffs). tet < 0 is outside the smoke: 0.
uniform float tau;
uniform int compressible;
uniform int puffs;
uniform float puffPeriod;
uniform float puffDuty;
uniform float puffPhase;
#ifdef FV_CELL_DATA
uniform samplerBuffer cellData; // per tet: density scale, step index
#endif
#ifdef FV_GROWTH
// Growing smoke: the part of a tet where its linear release time |Time| is
// <= growthTime is drawn.
uniform float growthTime;
#endif
#ifdef FV_TIME_PLANES
// LinearAlpha and ExpTexture: the release time of tet is
// dot(plane.xyz, xMC) + plane.w.
uniform samplerBuffer timePlanes; // per tet: gradient of |Time| (model units), offset
vec4 fvTimePlane(int tet)
{
  return texelFetch(timePlanes, tet);
}
#endif
float fvTauOf(int tet)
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
