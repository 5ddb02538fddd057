# The ParaView plugin "MedVisVolume": the project's VolumeRaycast module built a second time, from
# the same sources, against ParaView's own VTK (Debian's ParaView 5.11 ships VTK 9.2; the VTK 9.1
# library of the standalone build cannot load into ParaView: two VTKs in one process), plus the
# "MedVis Volume" representation. A CMake entry point of its own, because one CMake project cannot
# find two VTKs; the standalone build (the top-level CMakeLists.txt) is unchanged by it.
#   cmake -S Plugins/ParaView -B build-paraview -G Ninja -DCMAKE_BUILD_TYPE=Release
#   cmake --build build-paraview
# docs/PARAVIEW.md says how to load and run it.
cmake_minimum_required(VERSION 3.18)
# C is required: VTK's exported VTK::mpi target wants MPI::MPI_C.
project(MedVisParaView VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(BUILD_SHARED_LIBS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# The plugin's modules are not tested here (the top-level build's tests drive pvbatch with it).
set(BUILD_TESTING OFF)

include("${CMAKE_CURRENT_SOURCE_DIR}/MedVisParaViewPythonTargets.cmake")
# RemotingViews and RemotingServerManager only: asking for the whole of ParaView requires Qt5Svg.
find_package(ParaView 5.11 REQUIRED COMPONENTS RemotingViews RemotingServerManager)
medvis_paraview_use_private_hierarchies()
include(GNUInstallDirs)

# The shared sources of the standalone build (read by Modules/VolumeRaycast/CMakeLists.txt).
get_filename_component(MEDVIS_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
set(MEDVIS_SHADER_DIR "${MEDVIS_SOURCE_DIR}/Shaders")

# The plugin compiles the project's module a second time (against ParaView's VTK): as a unity
# build, where most of the time would go to parsing the same VTK and ParaView headers once per
# source file. MEDVIS_PARAVIEW_UNITY_BUILD=OFF compiles file by file.
option(MEDVIS_PARAVIEW_UNITY_BUILD "Compile the plugin's sources in unity batches" ON)
set(CMAKE_UNITY_BUILD ${MEDVIS_PARAVIEW_UNITY_BUILD})
set(CMAKE_UNITY_BUILD_BATCH_SIZE 16)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/MedVisVolume/paraview.plugin"
  ENABLE_BY_DEFAULT ON
  PROVIDES_PLUGINS  medvis_plugins)
# PV_PLUGIN_PATH=<build>/lib/paraview-5.11/plugins/MedVisVolume loads it (docs/PARAVIEW.md).
paraview_plugin_build(
  PLUGINS              ${medvis_plugins}
  RUNTIME_DESTINATION  "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION  "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "paraview-5.11/plugins"
  AUTOLOAD             ${medvis_plugins})

if(MEDVIS_PARAVIEW_UNITY_BUILD)
  # Three sources of the module define file-local helpers under names that other sources use
  # too (TableSize, Inf, ...): they are compiled alone (set here: the module's directory exists
  # only once paraview_plugin_build has added it).
  set_source_files_properties(
    "${MEDVIS_SOURCE_DIR}/Modules/VolumeRaycast/vtkMedVisRaycastMapper.cxx"
    "${MEDVIS_SOURCE_DIR}/Modules/VolumeRaycast/vtkMedVisReferenceRaycaster.cxx"
    "${MEDVIS_SOURCE_DIR}/Modules/VolumeRaycast/Private/vtkMedVisRenderRequest.cxx"
    DIRECTORY "${MEDVIS_SOURCE_DIR}/Modules/VolumeRaycast"
    PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
endif()
