//VTK::System::Dec
//VTK::Output::Dec
// FlowVolumes, Exact mode: this face's term of the optical depth,
// jump x (distance along the ray from the near plane, clamped at the opaque
// surface). Measuring from the near plane makes a tet cut by it (camera in
// the smoke) count from the near plane on: its clipped entry face would
// have added jump x 0.
in vec3 posMC;
flat in float tau0;
flat in float tau1;
uniform int mirrored; // the model matrix flips the winding
uniform int parallelProjection;
uniform vec3 eyeMC;
uniform vec3 viewDirMC;
uniform mat4 DCMC;
uniform mat4 MCWC;
uniform vec2 viewportSize;
uniform sampler2D opaqueDepth;
uniform float nearMC; // near-plane distance from the eye, model units

void main()
{
  vec3 dir = parallelProjection == 1 ? viewDirMC : normalize(posMC - eyeMC);
  float t = dot(posMC - eyeMC, dir);
  vec2 tc = gl_FragCoord.xy / viewportSize;
  float depth = texture(opaqueDepth, tc).r;
  if (depth < 1.0)
  {
    vec4 o = DCMC * vec4(tc * 2.0 - 1.0, 2.0 * depth - 1.0, 1.0);
    t = min(t, dot(o.xyz / o.w - eyeMC, dir));
  }
  // Back-facing (the face wound outward from tet0): the ray leaves tet0
  // here and enters tet1 (or leaves it too, in a fold).
  bool leaving = gl_FrontFacing == (mirrored == 1);
  float jump = leaving ? tau0 - tau1 : tau1 - tau0;
  float tNear = nearMC / dot(dir, viewDirMC);
  float scale = length((MCWC * vec4(dir, 0.0)).xyz); // model to world length
  gl_FragData[0] = vec4(jump * max(0.0, t - tNear) * scale, 0.0, 0.0, 1.0);
}
