# The FlowVolumes ParaView plugin: server-manager XML over the FlowVolumes VTK
# modules, and the ParaView-only "Flow Volume" representation module.
# Everything ParaView-specific lives in this directory.
paraview_add_plugin(FlowVolumes
  VERSION "0.1"
  MODULES FlowVolumes::Filters FlowVolumes::Rendering FlowVolumes::ParaViewRepresentation
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Representation/vtk.module"
  SERVER_MANAGER_XML FlowVolumesFilters.xml FlowVolumesRepresentation.xml)
