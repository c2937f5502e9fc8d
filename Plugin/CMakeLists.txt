# The FlowVolumes ParaView plugin: server-manager XML over the FlowVolumes VTK
# modules. Everything ParaView-specific lives in this directory.
paraview_add_plugin(FlowVolumes
  VERSION "0.1"
  MODULES FlowVolumes::Filters FlowVolumes::Rendering
  SERVER_MANAGER_XML FlowVolumesFilters.xml)
