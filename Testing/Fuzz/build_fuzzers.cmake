# Builds the libFuzzer targets (bench/dicom_fuzz.cxx, bench/volume_fuzz.cxx) with clang, against
# the main build tree's MedVis config: the ctest fixture MedVis.Fuzz.Build runs it.
#   cmake -DSOURCE_DIR=<repo> -DBINARY_DIR=<build>/fuzz -DMEDVIS_DIR=<build>/lib/cmake/MedVis
#         -DGENERATOR=<generator> [-DLAUNCHER=ccache] [-DVTK_DIR=<dir>] [-DDCMTK_DIR=<dir>]
#         [-DCXX_FLAGS=<flags>] -P build_fuzzers.cmake
# VTK_DIR, DCMTK_DIR and CXX_FLAGS: the main build's, so that the sub-build uses the same VTK and
# DCMTK (the 9.5 leg's stand-in SDK and static DCMTK, with the wheel's -D_GLIBCXX_USE_CXX11_ABI=0)
# and not whatever it finds (Debian's VTK 9.1, Debian's DCMTK of the other libstdc++ ABI).
# A sub-build of its own (the main build may use g++) configured at test time, so a missing or
# broken clang fails these tests with a message and never the main build.
foreach(var SOURCE_DIR BINARY_DIR MEDVIS_DIR GENERATOR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "build_fuzzers.cmake: -D${var}=... is missing")
  endif()
endforeach()
find_program(MEDVIS_CLANG clang)
find_program(MEDVIS_CLANGXX clang++)
if(NOT MEDVIS_CLANG OR NOT MEDVIS_CLANGXX)
  message(FATAL_ERROR "clang/clang++ not found: the fuzz targets need clang and its libFuzzer "
    "runtime (scripts/install-deps.sh installs clang and libclang-rt-14-dev)")
endif()
set(configure "${CMAKE_COMMAND}" -S "${SOURCE_DIR}/bench" -B "${BINARY_DIR}" -G "${GENERATOR}"
  -DCMAKE_BUILD_TYPE=Release "-DCMAKE_C_COMPILER=${MEDVIS_CLANG}"
  "-DCMAKE_CXX_COMPILER=${MEDVIS_CLANGXX}" "-DMedVis_DIR=${MEDVIS_DIR}")
foreach(var VTK_DIR DCMTK_DIR)
  if(${var})
    list(APPEND configure "-D${var}=${${var}}")
  endif()
endforeach()
if(CXX_FLAGS)
  list(APPEND configure "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}")
endif()
if(LAUNCHER)
  list(APPEND configure "-DCMAKE_C_COMPILER_LAUNCHER=${LAUNCHER}"
    "-DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER}")
endif()
execute_process(COMMAND ${configure} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring bench/ with clang failed:\n${out}")
endif()
file(STRINGS "${BINARY_DIR}/CMakeCache.txt" have REGEX "^MEDVIS_HAVE_LIBFUZZER:INTERNAL=1$")
if(NOT have)
  message(FATAL_ERROR "${MEDVIS_CLANGXX} cannot link -fsanitize=fuzzer: install its libFuzzer "
    "runtime (Debian: libclang-rt-14-dev; scripts/install-deps.sh does)")
endif()
execute_process(COMMAND "${CMAKE_COMMAND}" --build "${BINARY_DIR}" --target dicom_fuzz volume_fuzz
  --parallel 2 RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the fuzz targets failed:\n${out}")
endif()
foreach(target dicom_fuzz volume_fuzz)
  if(NOT EXISTS "${BINARY_DIR}/${target}")
    message(FATAL_ERROR "${BINARY_DIR}/${target} was not built")
  endif()
endforeach()
message(STATUS "built dicom_fuzz and volume_fuzz in ${BINARY_DIR} with ${MEDVIS_CLANGXX}")
