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
