//VTK::System::Dec
//VTK::Output::Dec
// FlowVolumes, outside the depth peeling of volumes: the opaque depth into
// the target the translucent geometry's nearest depth is then drawn into.
in vec2 texCoord;
uniform sampler2D opaqueDepth;
void main()
{
  gl_FragDepth = texture(opaqueDepth, texCoord).r;
  gl_FragData[0] = vec4(0.0);
}
