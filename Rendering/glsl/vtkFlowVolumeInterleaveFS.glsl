//VTK::System::Dec
//VTK::Output::Dec
// FlowVolumes, outside the depth peeling of volumes: the smoke composited
// with the translucent geometry VTK has drawn already. The frame holds
// FB = T over B (T: the translucent layers, B: the opaque scene). Wanted:
// F over (T over (R over B)), F the smoke in front of the nearest
// translucent surface, R the rest (W = F over R, all premultiplied). With
// (1 - T.a) B = FB - T.rgb that is S + (1 - W.a) FB,
//   S = F.rgb + (1 - T.a) (W.rgb - F.rgb) + (W.a - F.a) T.rgb,
// written as (S, W.a) with blending (ONE, ONE_MINUS_SRC_ALPHA): no division,
// and the frame is not read.
in vec2 texCoord;
uniform sampler2D frontLayer;
uniform sampler2D wholeLayer;
uniform sampler2D translucentLayer;
void main()
{
  vec4 f = texture(frontLayer, texCoord);
  vec4 w = texture(wholeLayer, texCoord);
  if (!(w.a > 0.0))
  {
    discard; // no smoke: the frame stays
  }
  vec4 t = texture(translucentLayer, texCoord);
  vec3 s = f.rgb + (1.0 - t.a) * max(w.rgb - f.rgb, vec3(0.0)) + max(w.a - f.a, 0.0) * t.rgb;
  gl_FragData[0] = vec4(s, w.a);
}
