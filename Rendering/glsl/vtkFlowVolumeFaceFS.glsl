//VTK::System::Dec
//VTK::Output::Dec
//FV::Defines
// FlowVolumes, ExpTexture mode: from the back-face point P, march toward the
// eye to the tet's entry plane (face planes precomputed per tet, model
// coordinates), clipped by the near plane and the opaque depth; alpha =
// 1 - exp(-tau l) from the 1D texture. Growing smoke (FV_GROWTH): the
// segment is clipped to where the tet's linear release time is <= the
// growth time, exactly.
in vec3 posMC;
//FV::Tau
#ifdef FV_GROWTH
//FV::GrowthClip
#endif

uniform samplerBuffer planes; // 4 texels per tet: outward unit normal, offset
uniform int parallelProjection;
uniform vec3 eyeMC;
uniform vec3 viewDirMC;
uniform float nearMC; // near-plane distance from the eye, model units
uniform mat4 DCMC;
uniform mat4 MCWC;
uniform vec2 viewportOrigin;
uniform vec2 viewportSize;
uniform sampler2D opaqueDepth;
uniform vec3 smokeColor;
uniform sampler1D expTable;
uniform float expTableMax;

void main()
{
  int tet = gl_PrimitiveID >> 2;
  float t = fvTauOf(tet);
  if (!(t > 0.0))
  {
    discard;
  }
  vec3 dir = parallelProjection == 1 ? viewDirMC : normalize(posMC - eyeMC);
  float sIn = 3.0e38;
  for (int k = 0; k < 4; ++k)
  {
    vec4 pl = texelFetch(planes, 4 * tet + k);
    float den = -dot(pl.xyz, dir);
    if (den > 0.0)
    {
      sIn = min(sIn, (pl.w - dot(pl.xyz, posMC)) / den);
    }
  }
  vec2 tc = (gl_FragCoord.xy - viewportOrigin) / viewportSize;
  vec2 ndc = tc * 2.0 - 1.0;
  // Near plane: points X with dot(X - eyeMC, viewDirMC) = nearMC.
  sIn = min(sIn, (dot(posMC - eyeMC, viewDirMC) - nearMC) / dot(dir, viewDirMC));
  float sOut = 0.0;
  float depth = texture(opaqueDepth, tc).r;
  if (depth < 1.0)
  {
    vec4 o = DCMC * vec4(ndc, 2.0 * depth - 1.0, 1.0);
    sOut = max(0.0, dot(posMC - o.xyz / o.w, dir));
  }
#ifdef FV_GROWTH
  vec4 tp = fvTimePlane(tet);
  float tIn = dot(tp.xyz, posMC - sIn * dir) + tp.w;
  float tOut = dot(tp.xyz, posMC - sOut * dir) + tp.w;
  if (!fvGrowthClip(tIn, tOut, sIn, sOut))
  {
    discard;
  }
#endif
  float l = sIn - sOut;
  if (!(l > 0.0))
  {
    discard;
  }
  l *= length((MCWC * vec4(dir, 0.0)).xyz); // model to world length
  // t l / expTableMax, saturated without forming t l (t may be the largest float).
  float u = l / expTableMax;
  u = u >= 1.0 / t ? 1.0 : t * u;
  gl_FragData[0] = vec4(smokeColor, texture(expTable, u).r);
}
