# A tiny project that uses MedVis from its install tree, as a user's project would.
cmake_minimum_required(VERSION 3.16)
project(MedVisDownstream LANGUAGES C CXX)
find_package(MedVis REQUIRED)
find_package(VTK REQUIRED COMPONENTS RenderingOpenGL2)
add_executable(MedVisDownstream main.cxx)
target_link_libraries(MedVisDownstream PRIVATE MedVis::VolumeRaycast $<TARGET_NAME_IF_EXISTS:MedVis::RenderingEGL> VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS MedVisDownstream MODULES VTK::RenderingOpenGL2)
