//VTK::System::Dec
//FV::Defines
//VTK::Output::Dec
// FlowVolumes, LinearAlpha mode (the paper's untextured method): alpha of
// the thick vertex, 1 - exp(-tau lmax), scaled by l / lmax, where l is this
// pixel's exact segment, clipped by the near plane and the opaque depth.
// Growing smoke (FV_GROWTH): l is the part of the segment where the tet's
// linear release time is <= the growth time (lmax stays the whole tet's).
flat in vec4 plane0;
flat in vec4 plane1;
flat in vec4 plane2;
flat in vec4 plane3;
flat in float tauCell;
flat in float lmaxCell;

uniform mat4 DCVC;
uniform vec2 viewportOrigin;
uniform vec2 viewportSize;
uniform sampler2D opaqueDepth;
uniform int mode; // 0 linear alpha, 1 exp texture, 2 exact (optical depth)
uniform vec3 smokeColor;
#ifdef FV_EXP_TABLE
uniform sampler1D expTable;
uniform float expTableMax;
#endif
//FV::RayInTet
#ifdef FV_GROWTH
flat in vec4 timePlaneCell;
uniform mat4 VCMC;
uniform float growthTime;
//FV::GrowthClip
#endif

void main()
{
  vec2 tc = (gl_FragCoord.xy - viewportOrigin) / viewportSize;
  vec2 ndc = tc * 2.0 - 1.0;
  vec4 a = DCVC * vec4(ndc, -1.0, 1.0);
  vec4 b = DCVC * vec4(ndc, 1.0, 1.0);
  a /= a.w;
  b /= b.w;
  vec3 o = a.xyz;
  vec3 dir = normalize(b.xyz - a.xyz);
  vec4 P[4] = vec4[4](plane0, plane1, plane2, plane3);
  float tin, tout;
  if (!fvRayInTet(P, o, dir, tin, tout))
  {
    discard;
  }
  float depth = texture(opaqueDepth, tc).r;
  if (depth < 1.0)
  {
    vec4 s = DCVC * vec4(ndc, 2.0 * depth - 1.0, 1.0);
    s /= s.w;
    tout = min(tout, dot(s.xyz - o, dir));
  }
#ifdef FV_GROWTH
  vec4 xIn = VCMC * vec4(o + tin * dir, 1.0);
  vec4 xOut = VCMC * vec4(o + tout * dir, 1.0);
  float tIn = dot(timePlaneCell.xyz, xIn.xyz / xIn.w) + timePlaneCell.w;
  float tOut = dot(timePlaneCell.xyz, xOut.xyz / xOut.w) + timePlaneCell.w;
  if (!fvGrowthClip(tIn, tOut, tin, tout))
  {
    discard;
  }
#endif
  float l = tout - tin;
  if (!(l > 0.0))
  {
    discard;
  }
  // tau lmax saturated at 100 without forming it (tau may be the largest float).
  float od = lmaxCell >= 100.0 / tauCell ? 100.0 : tauCell * lmaxCell;
  float alpha = (1.0 - exp(-od)) * min(1.0, l / max(lmaxCell, 1.0e-30));
  gl_FragData[0] = vec4(smokeColor, alpha);
}
