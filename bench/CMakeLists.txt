# Stand-alone build of the benchmarks and the fuzz targets (not part of the main build):
#   cmake -S bench -B <dir> -DMedVis_DIR=<build>/lib/cmake/MedVis && cmake --build <dir>
# bench/dicom_read.sh does this and runs it; the fuzz targets are built with clang by the ctest
# fixture MedVis.Fuzz.Build (Testing/Fuzz/build_fuzzers.cmake) and bench/fuzz.sh.
cmake_minimum_required(VERSION 3.16)
project(MedVisBench LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
find_package(MedVis REQUIRED)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOImage)
find_package(DCMTK REQUIRED)
add_executable(dicom_read dicom_read.cxx)
target_link_libraries(dicom_read PRIVATE MedVis::DICOMSeries VTK::IOImage VTK::CommonDataModel
  DCMTK::dcmdata)

# libFuzzer targets (docs/TESTING.md, "Fuzzing"): dicom_fuzz over the DICOM reader's single-file
# decode path, volume_fuzz over vtkMedVisVolumeFileReader (.vti/.mha/.nrrd). Only with clang whose
# libFuzzer runtime is installed (Debian: clang + libclang-rt-14-dev); otherwise they are left out
# with a message. The ctest entries MedVis.Fuzz.* build them here from the main build (with
# CC=clang CXX=clang++, against the build tree's MedVis config) and run them.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  include(CheckCXXSourceCompiles)
  set(CMAKE_REQUIRED_FLAGS "-fsanitize=fuzzer")
  set(CMAKE_REQUIRED_LINK_OPTIONS "-fsanitize=fuzzer")
  check_cxx_source_compiles(
    "#include <cstddef>\n#include <cstdint>\nextern \"C\" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }"
    MEDVIS_HAVE_LIBFUZZER)
  unset(CMAKE_REQUIRED_FLAGS)
  unset(CMAKE_REQUIRED_LINK_OPTIONS)
endif()
if(MEDVIS_HAVE_LIBFUZZER)
  # The readers' sources are compiled into the targets (not linked from the Release libraries) so
  # that libFuzzer sees coverage inside them and ASan/UBSan check them. VTK and DCMTK are not
  # instrumented: their crashes (SEGV, aborts) and leaks still show, their coverage does not.
  find_package(VTK REQUIRED COMPONENTS CommonExecutionModel CommonMath IOXML IOXMLParser vtksys zlib)
  # Further arguments after the module: more sources of that module (the reader's private steps).
  function(medvis_fuzz_target name source module)
    get_target_property(includes ${module} INTERFACE_INCLUDE_DIRECTORIES)
    get_filename_component(folder "${CMAKE_CURRENT_SOURCE_DIR}/../${source}" DIRECTORY)
    set(sources "${CMAKE_CURRENT_SOURCE_DIR}/../${source}")
    foreach(extra IN LISTS ARGN)
      list(APPEND sources "${CMAKE_CURRENT_SOURCE_DIR}/../${extra}")
    endforeach()
    add_executable(${name} ${name}.cxx ${sources})
    target_include_directories(${name} PRIVATE ${includes} "${folder}")
    # -O1 -g: the usual fuzzing build (fast to compile, readable stacks); it overrides -O3.
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined -g -O1)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  endfunction()
  # Every source of the reader's Private/ folder: the module's CMakeLists is the one list of
  # them, this glob follows it without a second list to keep in step.
  file(GLOB dicom_steps RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}/.."
    "${CMAKE_CURRENT_SOURCE_DIR}/../Modules/DICOMSeries/Private/*.cxx")
  medvis_fuzz_target(dicom_fuzz Modules/DICOMSeries/vtkMedVisDICOMSeriesReader.cxx
    MedVis::DICOMSeries ${dicom_steps})
  target_link_libraries(dicom_fuzz PRIVATE VTK::CommonExecutionModel VTK::CommonDataModel
    VTK::CommonMath DCMTK::dcmdata DCMTK::dcmjpeg DCMTK::dcmjpls)
  medvis_fuzz_target(volume_fuzz Modules/VolumeIO/vtkMedVisVolumeFileReader.cxx
    MedVis::VolumeIO)
  target_link_libraries(volume_fuzz PRIVATE VTK::CommonExecutionModel VTK::CommonDataModel
    VTK::IOImage VTK::IOXML VTK::IOXMLParser VTK::vtksys VTK::zlib)
else()
  message(STATUS "dicom_fuzz, volume_fuzz: not built (needs clang with libFuzzer)")
endif()

# Clip-plane frame-time benchmark (bench/clip_planes.sh runs it).
find_package(VTK REQUIRED COMPONENTS RenderingOpenGL2 RenderingCore)
add_executable(clip_planes clip_planes.cxx)
target_link_libraries(clip_planes PRIVATE MedVis::VolumeRaycast VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS clip_planes MODULES VTK::RenderingOpenGL2)

# Run time against error, ours against VTK's mappers (bench/perf.sh runs it).
find_package(VTK REQUIRED COMPONENTS RenderingVolumeOpenGL2 RenderingVolume ImagingCore IOXML
  TestingRendering)
add_executable(perf perf.cxx)
# MedVis::RenderingEGL (VTK 9.1; on 9.4+ VTK's own EGL window, the module is not built): with
# DISPLAY unset, vtkRenderWindow::New() gives our EGL window (its
# include folder makes Testing/Cxx/MedVisTestHelpers.h include vtkMedVisHeadlessFactory.h and
# install the factory); under an X server VTK's X window as before (bench/perf.sh WINDOW=egl|x).
target_link_libraries(perf PRIVATE MedVis::VolumeRaycast MedVis::DICOMSeries $<TARGET_NAME_IF_EXISTS:MedVis::RenderingEGL>
  VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::RenderingVolume VTK::ImagingCore
  VTK::IOXML VTK::TestingRendering)
# The read-back the tests use (Testing/Cxx/MedVisTestHelpers.h), not a copy of it.
target_include_directories(perf PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../Testing/Cxx")
vtk_module_autoinit(TARGETS perf MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
