//VTK::System::Dec
//VTK::Output::Dec
// FlowVolumes: resolve the accumulated optical depth D once per pixel:
// colour C with opacity 1 - exp(-D), blended over the scene. The target
// holds D / tau (the density scales, at most 1, times the distances), so it
// cannot overflow whatever tau is; D beyond 100 is opaque, tested without
// forming tau g (tau may be the largest float).
in vec2 texCoord;
uniform sampler2D opticalDepth;
uniform vec3 smokeColor;
uniform float tau;
void main()
{
  float g = texture(opticalDepth, texCoord).r;
  if (!(g > 0.0))
  {
    discard;
  }
  float d = g >= 100.0 / tau ? 100.0 : tau * g;
  gl_FragData[0] = vec4(smokeColor, 1.0 - exp(-d));
}
