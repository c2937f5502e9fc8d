//VTK::System::Dec
// FlowVolumes: tetrahedron vertices to view coordinates (the geometry shader
// gets the four vertices of a tetrahedron as one lines_adjacency primitive).
in vec3 vertexMC;
uniform mat4 MCVC;
out vec4 vertexVCVSOutput;
void main()
{
  vertexVCVSOutput = MCVC * vec4(vertexMC, 1.0);
  gl_Position = vertexVCVSOutput;
}
