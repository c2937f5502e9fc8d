//VTK::System::Dec
// FlowVolumes, Exact mode with growing smoke: the tets' vertices in model
// coordinates, four per lines_adjacency primitive, for vtkFlowVolumeFrontGS.
in vec3 vertexMC;
in float vertexTime; // |Time| of the vertex
out vec3 vertexMCVSOutput;
out float vertexTimeVSOutput;
void main()
{
  vertexMCVSOutput = vertexMC;
  vertexTimeVSOutput = vertexTime;
  gl_Position = vec4(vertexMC, 1.0);
}
