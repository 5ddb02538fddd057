cmake_minimum_required(VERSION 3.16)
# C is required: VTK's exported VTK::mpi target wants MPI::MPI_C.
project(MedVis VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
# A static module cannot be wrapped for Python.
set(BUILD_SHARED_LIBS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  # Debug builds enable floating-point exceptions in VTK's test driver and Mesa dies with SIGFPE.
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# The `pip install` build (pyproject.toml, scikit-build-core, sets it ON): only the libraries and
# the Python package, laid out as a wheel (cmake/MedVisWheel.cmake). Off: the usual build.
option(MEDVIS_WHEEL "Build the medvis Python wheel's layout (set by pyproject.toml)" OFF)

find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonMath CommonTransforms
  RenderingCore RenderingOpenGL2 RenderingVolume RenderingVolumeOpenGL2
  ImagingCore FiltersSources FiltersCore IOImage IOXML InteractionStyle InteractionWidgets
  TestingRendering WrappingPythonCore jsoncpp zlib)
if(MEDVIS_WHEEL)
  # Before GNUInstallDirs: the wheel's folders replace lib/, share/ and dist-packages/.
  include(cmake/MedVisWheel.cmake)
endif()
find_package(glm REQUIRED)
# The render window that vtkRenderWindow::New() gives with DISPLAY unset or empty (tests match its
# name). Debian's VTK 9.1 is built for X only: our MedVis::RenderingEGL supplies an EGL window.
# VTK 9.4+ falls back to its own vtkEGLRenderWindow when no X display opens, so there that module
# is not built (its vtk.module CONDITION) and nothing links it (docs/HEADLESS.md).
if(VTK_VERSION VERSION_LESS 9.4)
  set(MEDVIS_HEADLESS_WINDOW vtkMedVisEGLRenderWindow)
else()
  set(MEDVIS_HEADLESS_WINDOW vtkEGLRenderWindow)
endif()
# The Qt viewer's VTK modules. Found here, in the top-level scope, because VTK's imported targets
# live here and their link interfaces (Qt5::OpenGL, JsonCpp::JsonCpp) must resolve in this scope.
option(MEDVIS_BUILD_VIEWER "Build the Qt viewer medvis-viewer (needs libvtk9-qt-dev, Qt 5.15)" ON)
if(MEDVIS_WHEEL)
  set(MEDVIS_BUILD_VIEWER OFF)
endif()
if(MEDVIS_BUILD_VIEWER)
  find_package(VTK 9.1 REQUIRED COMPONENTS
    GUISupportQt IOXML IOGeometry IOPLY RenderingAnnotation RenderingFreeType RenderingImage
    FiltersGeneral)
  find_package(Qt5 5.12 REQUIRED COMPONENTS Widgets OpenGL)
endif()

include(GNUInstallDirs)
include(CTest)
# The VTK config does not load the testing helpers itself.
include("${VTK_DIR}/vtkModuleTesting.cmake")
set(ExternalData_OBJECT_STORES "${CMAKE_BINARY_DIR}/ExternalData/Objects" CACHE STRING "")

set(MEDVIS_SHADER_DIR "${PROJECT_SOURCE_DIR}/Shaders")
set(MEDVIS_BASELINE_DIR "${PROJECT_SOURCE_DIR}/Testing/Baseline")
# The real CT/MR series (never copied into the repository). Tests that need them report
# "Skipped" (exit code 125) with a message when the folder is absent, never "Passed".
set(MEDVIS_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH
  "Folder holding the real DICOM series (ct-wholebody-tcga-thca, ...)")
set(MEDVIS_SKIP_RETURN_CODE 125)
# The suite runs with DISPLAY unset (scripts/test.sh): every window is the EGL one. A test that
# truly needs X (the Qt viewer; the scenes proving X and EGL pictures identical) prefixes its
# command with this: an Xvfb of its own for that one command (docs/HEADLESS.md says why not one
# xvfb-run around the suite).
set(MEDVIS_WITH_X "${PROJECT_SOURCE_DIR}/Testing/run_with_xvfb.py" --)
# Odd CT series (gantry tilt, uneven spacing) written at test time by Testing/MedVisMakeOddSeries
# (test fixture medvis_odd_series) for the applications' geometry tests.
# The DICOM fuzz findings, written at test time by Testing/Fuzz/make_dicom_findings.py (fixture
# medvis_dicom_findings): no DICOM file is committed.
set(MEDVIS_DICOM_FINDINGS_DIR "${CMAKE_BINARY_DIR}/Testing/Temporary/fuzz-dicom-findings")
set(MEDVIS_ODD_SERIES_DIR "${CMAKE_BINARY_DIR}/Testing/Temporary/odd-series")
if(MEDVIS_WHEEL)
  # The interpreter pip builds the wheel for (scikit-build-core passes it).
  set(medvis_default_python "${Python3_EXECUTABLE}")
else()
  set(medvis_default_python "/usr/bin/python3")
endif()
set(MEDVIS_PYTHON_EXECUTABLE "${medvis_default_python}" CACHE FILEPATH
  "Interpreter that can import Debian's vtk (the first python3 on PATH may not)")
set(Python3_EXECUTABLE "${MEDVIS_PYTHON_EXECUTABLE}" CACHE FILEPATH "" FORCE)

# Installed binaries find the library beside them: programs in bin/, the Python extension in
# lib/python3/dist-packages/medvis/.
if(NOT MEDVIS_WHEEL) # (the wheel's RPATH: cmake/MedVisWheel.cmake)
  set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR};$ORIGIN/../../..")
  # And VTK's library folder where the loader would not look by itself: nothing with Debian's VTK
  # (/usr/lib/x86_64-linux-gnu is an implicit folder), the unpacked vtk wheel's vtkmodules/ in
  # the 9.5 leg, whose installed tree would otherwise not find VTK (MedVis.Install.*,
  # MedVis.Downstream.*). (CMAKE_INSTALL_RPATH_USE_LINK_PATH does not do it there: it leaves out
  # folders inside the source tree, and build-vtk95/sdk is one.)
  get_target_property(medvis_vtk_library VTK::CommonCore IMPORTED_LOCATION_RELEASE)
  if(NOT medvis_vtk_library)
    get_target_property(medvis_vtk_library VTK::CommonCore LOCATION)
  endif()
  get_filename_component(medvis_vtk_library_dir "${medvis_vtk_library}" DIRECTORY)
  if(medvis_vtk_library_dir AND NOT medvis_vtk_library_dir IN_LIST
      CMAKE_CXX_IMPLICIT_LINK_DIRECTORIES AND NOT medvis_vtk_library_dir IN_LIST
      CMAKE_PLATFORM_IMPLICIT_LINK_DIRECTORIES)
    list(APPEND CMAKE_INSTALL_RPATH "${medvis_vtk_library_dir}")
  endif()
endif()
# Where the Python tests of the installed tree find the `vtkmodules` package of the VTK built
# against, when it is not the interpreter's own: empty for Debian's python3-vtk9; the unpacked vtk
# wheel in the 9.5 leg (scripts/test-vtk95.sh).
set(MEDVIS_VTK_PYTHON_SITE "" CACHE PATH
  "Folder holding the vtkmodules package of VTK_DIR's VTK, if /usr/bin/python3 does not have it")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

if(BUILD_TESTING)
  set(medvis_enable_tests ON)
else()
  set(medvis_enable_tests OFF)
endif()
vtk_module_find_modules(medvis_module_files "${CMAKE_CURRENT_SOURCE_DIR}/Modules")
# Every module under Modules/ is built (WANT_BY_DEFAULT): adding a module is adding its folder.
vtk_module_scan(
  MODULE_FILES      ${medvis_module_files}
  WANT_BY_DEFAULT   ON
  PROVIDES_MODULES  medvis_modules
  ENABLE_TESTS      ${medvis_enable_tests})

# Test helpers shared by every module's C++ tests (Testing/Cxx): each test driver links this
# target, so no module's tests reach into another module's folder for them.
if(BUILD_TESTING)
  add_library(medvis_test_helpers INTERFACE)
  target_include_directories(medvis_test_helpers INTERFACE "${PROJECT_SOURCE_DIR}/Testing/Cxx")
  # The test drivers' own code (checks, loops over pictures) is built at -O1: a quarter to a
  # third less compile time per test file (TestMedVisStress.cxx 10.5 -> 8.1 s, TestMedVisImage-
  # Metrics.cxx 7.2 -> 5.0 s), which on 2 cores is about a minute of CI. The libraries they test,
  # the apps and the examples keep the build type's flags (Release: -O3); x86-64's SSE2 floating
  # point gives the same results at either level (no FMA contraction without -march).
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(medvis_test_helpers INTERFACE -O1)
  endif()
  # The numeric bounds of every image test (read by each module's tests that compare images).
  set(MEDVIS_IMAGE_BOUNDS "${PROJECT_SOURCE_DIR}/Testing/Cxx/MedVisImageBounds.cmake")
endif()

set(MEDVIS_CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/MedVis")
# Versioned library files and SONAMEs (libvtkMedVis*.so.0 -> .so.0.1.0), except in the wheel: a
# wheel (a zip) holds no symbolic links, so there the file is its SONAME, libvtkMedVis*.so, as
# in pip's vtk wheel.
set(medvis_library_versions VERSION "${PROJECT_VERSION}" SOVERSION "0")
if(MEDVIS_WHEEL)
  set(medvis_library_versions)
endif()
# Set before vtk_module_build: the module's Testing/ folder (read by it) points tests here.
if(NOT DEFINED MEDVIS_PYTHON_SITE) # (the wheel's: its root, cmake/MedVisWheel.cmake)
  set(MEDVIS_PYTHON_SITE "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages")
endif()
vtk_module_build(
  MODULES               ${medvis_modules}
  INSTALL_EXPORT        MedVis
  CMAKE_DESTINATION     "${MEDVIS_CMAKE_DESTINATION}"
  HEADERS_DESTINATION   "${CMAKE_INSTALL_INCLUDEDIR}/medvis"
  HIERARCHY_DESTINATION "${CMAKE_INSTALL_LIBDIR}/vtk/hierarchy/MedVis"
  ${medvis_library_versions}
  TEST_DATA_TARGET      MedVisData)

# Python wrapping: the package `medvis` holds the wrapped module and a small __init__.py.
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
vtk_module_wrap_python(
  MODULES            ${medvis_modules}
  TARGET             MedVis::Python
  PYTHON_PACKAGE     medvis
  MODULE_DESTINATION "${MEDVIS_PYTHON_SITE}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  CMAKE_DESTINATION  "${MEDVIS_CMAKE_DESTINATION}"
  INSTALL_EXPORT     MedVisPython
  BUILD_STATIC       OFF
  INSTALL_HEADERS    OFF)
add_subdirectory(Wrapping/Python)

include(cmake/MedVisPackage.cmake)

if(MEDVIS_WHEEL)
  # The wheel holds the libraries and the package: no examples, applications or tests.
  include(cmake/MedVisWheelRuntimeDeps.cmake)
  return()
endif()

add_subdirectory(Examples)
# Applications (medvis-render, the Qt viewer medvis-viewer).
add_subdirectory(Apps)

if(BUILD_TESTING)
  add_subdirectory(Testing)
endif()
