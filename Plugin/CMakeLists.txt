# The FlowVolumes ParaView plugin: server-manager XML over the FlowVolumes VTK
# modules, the ParaView-only "Flow Volume" representation module, and the
# server-manager module (the Vectors property's domain).
# Everything ParaView-specific lives in this directory.
paraview_add_plugin(FlowVolumes
  VERSION "0.1"
  MODULES FlowVolumes::Filters FlowVolumes::Rendering FlowVolumes::ParaViewRepresentation
    FlowVolumes::ParaViewServerManager
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Representation/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/ServerManager/vtk.module"
  SERVER_MANAGER_XML FlowVolumesFilters.xml FlowVolumesRepresentation.xml)
