//VTK::System::Dec
//VTK::Output::Dec
// FlowVolumes, inside VTK's dual depth peeling: the smoke in front of the
// nearest translucent surface goes to the peeling's front buffer, the rest
// (the whole smoke "minus" the front part: whole = front over back, both
// premultiplied) to its back buffer, under the translucent layers.
in vec2 texCoord;
uniform sampler2D frontLayer;
uniform sampler2D wholeLayer;
void main()
{
  vec4 front = texture(frontLayer, texCoord);
  vec4 whole = texture(wholeLayer, texCoord);
  vec4 back = vec4(0.0);
  if (front.a < 1.0)
  {
    back = clamp((whole - front) / (1.0 - front.a), 0.0, 1.0);
  }
  gl_FragData[0] = back;
  gl_FragData[1] = front;
}
