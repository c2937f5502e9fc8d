# FlowVolumes: flow volumes (Max, Becker, Crawfis, Visualization '93) for VTK and ParaView.
#
# Two ways in:
#  * standalone (the usual one): configure this directory against an installed
#    ParaView; the VTK modules in Filters/ (and Rendering/) are built and
#    Python-wrapped here, and Plugin/ turns them into the FlowVolumes plugin;
#  * inside a ParaView build through PARAVIEW_EXTERNAL_PLUGIN_DIRS, which reads
#    the top-level paraview.plugin and adds this directory while building the
#    FlowVolumes plugin.
cmake_minimum_required(VERSION 3.12)

if (CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  # find_package(ParaView) needs C: its HDF5 lookup runs a C try-compile.
  project(FlowVolumes VERSION 0.1.0 LANGUAGES C CXX)
  set(flowvolumes_standalone ON)
else ()
  set(flowvolumes_standalone OFF)
endif ()

if (flowvolumes_standalone)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif ()
  find_package(ParaView REQUIRED)
  include(GNUInstallDirs)
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
  set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
  set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
  set(BUILD_SHARED_LIBS ON)
  option(BUILD_TESTING "Build the FlowVolumes tests" ON)
  option(FLOWVOLUMES_WRAP_PYTHON "Python-wrap the FlowVolumes VTK modules" ON)
endif ()

# The pure-VTK modules. They use nothing from ParaView.
vtk_module_scan(
  MODULE_FILES        "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module"
                      "${CMAKE_CURRENT_SOURCE_DIR}/Rendering/vtk.module"
  REQUEST_MODULES     FlowVolumes::Filters FlowVolumes::Rendering
  PROVIDES_MODULES    flowvolumes_modules
  ENABLE_TESTS        OFF)
vtk_module_build(
  MODULES             ${flowvolumes_modules}
  PACKAGE             FlowVolumesVTK
  INSTALL_EXPORT      FlowVolumesVTK
  INSTALL_HEADERS     OFF
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/FlowVolumes"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/FlowVolumes")

if (flowvolumes_standalone AND FLOWVOLUMES_WRAP_PYTHON)
  # Plain VTK Python: `import flowvolumes` next to ParaView's vtkmodules.
  vtk_module_wrap_python(
    MODULES           ${flowvolumes_modules}
    TARGET            FlowVolumes::Python
    PYTHON_PACKAGE    "flowvolumes"
    MODULE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    INSTALL_HEADERS   OFF
    BUILD_STATIC      OFF)
  configure_file("${CMAKE_CURRENT_SOURCE_DIR}/Filters/Python/__init__.py"
    "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/python3/dist-packages/flowvolumes/__init__.py" COPYONLY)
endif ()

# The ParaView plugin.
if (flowvolumes_standalone)
  # paraview_plugin_build() adds the directory holding the plugin file; the
  # top-level paraview.plugin serves PARAVIEW_EXTERNAL_PLUGIN_DIRS, and
  # Plugin/paraview.plugin (same content) serves this standalone build.
  paraview_plugin_scan(
    PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
    PROVIDES_PLUGINS  flowvolumes_plugins
    ENABLE_BY_DEFAULT ON)
  paraview_plugin_build(
    RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    LIBRARY_SUBDIRECTORY "paraview-5.11/plugins"
    PLUGINS ${flowvolumes_plugins})
else ()
  add_subdirectory(Plugin)
endif ()

if (flowvolumes_standalone AND BUILD_TESTING)
  enable_testing()
  add_subdirectory(Testing)
endif ()
