# Stand-alone build of the DICOM read benchmark (not a test, not part of the main build):
#   cmake -S bench -B <dir> -DMedVis_DIR=<build>/lib/cmake/MedVis && cmake --build <dir>
# bench/dicom_read.sh does this and runs it.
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

# libFuzzer target over the single-file decode path: only with clang whose libFuzzer runtime is
# installed (Debian: clang + libclang-rt-14-dev); otherwise it is left out with a message.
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
  # The reader's source is compiled into the target (not linked from the Release library) so
  # that libFuzzer sees coverage inside it and ASan/UBSan check it.
  get_target_property(medvis_dicom_includes MedVis::DICOMSeries INTERFACE_INCLUDE_DIRECTORIES)
  add_executable(dicom_fuzz dicom_fuzz.cxx
    "${CMAKE_CURRENT_SOURCE_DIR}/../Modules/DICOMSeries/vtkMedVisDICOMSeriesReader.cxx")
  target_include_directories(dicom_fuzz PRIVATE ${medvis_dicom_includes})
  target_compile_options(dicom_fuzz PRIVATE -fsanitize=fuzzer,address,undefined -g)
  target_link_options(dicom_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  find_package(VTK REQUIRED COMPONENTS CommonExecutionModel CommonMath)
  target_link_libraries(dicom_fuzz PRIVATE VTK::CommonExecutionModel VTK::CommonDataModel
    VTK::CommonMath DCMTK::dcmdata DCMTK::dcmjpeg DCMTK::dcmjpls)
else()
  message(STATUS "dicom_fuzz: not built (needs clang with libFuzzer)")
endif()

# Clip-plane frame-time benchmark (bench/clip_planes.sh runs it).
find_package(VTK REQUIRED COMPONENTS RenderingOpenGL2 RenderingCore)
add_executable(clip_planes clip_planes.cxx)
target_link_libraries(clip_planes PRIVATE MedVis::VolumeRaycast VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS clip_planes MODULES VTK::RenderingOpenGL2)

# Run time against error, ours against VTK's mappers (bench/perf.sh runs it).
find_package(VTK REQUIRED COMPONENTS RenderingVolumeOpenGL2 RenderingVolume ImagingCore IOXML)
add_executable(perf perf.cxx)
target_link_libraries(perf PRIVATE MedVis::VolumeRaycast MedVis::DICOMSeries VTK::RenderingOpenGL2
  VTK::RenderingVolumeOpenGL2 VTK::RenderingVolume VTK::ImagingCore VTK::IOXML)
vtk_module_autoinit(TARGETS perf MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
