//VTK::System::Dec
// FlowVolumes (fast path): the four faces of every tetrahedron, outward
// wound; front faces are culled, so each pixel of a tet's projection gets
// one fragment, on the tet's back face.
in vec3 vertexMC;
uniform mat4 MCDC;
out vec3 posMC;
void main()
{
  posMC = vertexMC;
  gl_Position = MCDC * vec4(vertexMC, 1.0);
}
