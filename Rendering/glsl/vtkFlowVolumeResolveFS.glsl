//VTK::System::Dec
//VTK::Output::Dec
// FlowVolumes: resolve the accumulated optical depth D once per pixel:
// colour C with opacity 1 - exp(-D), blended over the scene.
in vec2 texCoord;
uniform sampler2D opticalDepth;
uniform vec3 smokeColor;
void main()
{
  float d = texture(opticalDepth, texCoord).r;
  if (!(d > 0.0))
  {
    discard;
  }
  gl_FragData[0] = vec4(smokeColor, 1.0 - exp(-d));
}
