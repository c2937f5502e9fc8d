//VTK::System::Dec
//VTK::Output::Dec
// FlowVolumes, inside VTK's dual depth peeling: the depth the smoke in front
// of the translucent geometry ends at, the nearer of the opaque depth and
// the nearest translucent depth (the peeling's inner depths hold
// (-nearest, farthest), -1 where there is no translucent geometry).
in vec2 texCoord;
uniform sampler2D innerDepthTex;
uniform sampler2D opaqueDepth;
void main()
{
  float d = texture(opaqueDepth, texCoord).r;
  vec2 inner = texture(innerDepthTex, texCoord).xy;
  if (inner.x != -1.0)
  {
    d = min(d, -inner.x);
  }
  gl_FragDepth = d;
  gl_FragData[0] = vec4(0.0);
}
