# The `pip install` build (issue 18): pyproject.toml's scikit-build-core sets MEDVIS_WHEEL=ON and
# installs into the wheel's root (site-packages). The layout follows Kitware's VTK SDK wheels
# (vtk-sdk-python-wheel-helper), so that our package sits beside pip's `vtk` and uses its
# libraries instead of bringing its own:
#   medvis/__init__.py, medvis/vtkMedVis*.cpython-*.so   the package (wrapped modules)
#   medvis/libvtkMedVis*.so                              our libraries (DCMTK linked in, static)
#   medvis/presets/*.json                                the built-in presets
#   medvis/third_party.libs/                             other shared libraries they need that a
#                                                        manylinux system does not promise (zlib)
# with RPATH $ORIGIN/../vtkmodules (pip's VTK), $ORIGIN/third_party.libs and $ORIGIN.
# What it does not do: build against any VTK but the one pyproject.toml pins (checked below), or
# make a manylinux wheel (it is built for the machine it is built on: linux_x86_64).
# Included from the top-level CMakeLists.txt after find_package(VTK), before GNUInstallDirs.

# The wheel must load into exactly the VTK it was compiled against: pip's `vtk` wheels keep no
# ABI promise between releases. The pin is read from pyproject.toml (one place for it).
file(STRINGS "${PROJECT_SOURCE_DIR}/pyproject.toml" medvis_vtk_pin REGEX "^[ \t]*\"vtk==")
string(REGEX MATCH "vtk==([0-9.]+)" medvis_vtk_pin "${medvis_vtk_pin}")
set(MEDVIS_WHEEL_VTK_VERSION "${CMAKE_MATCH_1}")
if(NOT MEDVIS_WHEEL_VTK_VERSION)
  message(FATAL_ERROR "MEDVIS_WHEEL: no \"vtk==X.Y.Z\" dependency found in pyproject.toml")
endif()
if(NOT VTK_VERSION VERSION_EQUAL MEDVIS_WHEEL_VTK_VERSION)
  message(FATAL_ERROR "MEDVIS_WHEEL: pyproject.toml pins vtk==${MEDVIS_WHEEL_VTK_VERSION}, but "
    "VTK_DIR (${VTK_DIR}) is VTK ${VTK_VERSION}: the wheel would load into a VTK it was not "
    "built for. Build against the stand-in SDK of scripts/vtk95-sdk.sh (scripts/build-wheel.sh).")
endif()

# pip's x86_64 `vtk` wheels (9.4.2-9.7.2) are built with the old libstdc++ string ABI; every C++
# file linked to them must be too (DCMTK as well: scripts/vtk95-sdk.sh builds it so).
# (In CMAKE_CXX_FLAGS, as scripts/test-vtk95.sh passes it, so that ccache shares the objects.)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND
    NOT CMAKE_CXX_FLAGS MATCHES "_GLIBCXX_USE_CXX11_ABI")
  string(APPEND CMAKE_CXX_FLAGS " -D_GLIBCXX_USE_CXX11_ABI=0")
endif()

# No tests, examples or applications in a wheel (the top-level CMakeLists.txt stops after the
# Python package).
set(BUILD_TESTING OFF)

# Folders, relative to the wheel's root. The package folder is the library folder.
set(CMAKE_INSTALL_LIBDIR "medvis")
set(MEDVIS_PYTHON_SITE ".")
set(MEDVIS_PRESET_DESTINATION "medvis/presets")
set(CMAKE_INSTALL_RPATH "$ORIGIN/../vtkmodules;$ORIGIN/third_party.libs;$ORIGIN")
