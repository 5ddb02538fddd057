# The wheel's third_party.libs (cmake/MedVisWheel.cmake): at install time, the shared libraries
# our libraries need besides pip's VTK, Python and the system libraries that every manylinux
# system has (the manylinux2014 list: libc, libm, libstdc++, libgcc_s, libpthread, libGL, X11,
# ...) are copied into medvis/third_party.libs, where RPATH $ORIGIN/third_party.libs finds them.
# Today that is zlib (libz.so.1, which the static DCMTK uses). DCMTK itself is linked in
# statically and needs no copy. Costs one ldd-like scan of four libraries per install.
set(medvis_wheel_libraries)
foreach(module IN LISTS medvis_modules)
  list(APPEND medvis_wheel_libraries "$<TARGET_FILE:${module}>")
endforeach()
install(CODE "
  file(GET_RUNTIME_DEPENDENCIES
    LIBRARIES ${medvis_wheel_libraries}
    RESOLVED_DEPENDENCIES_VAR medvis_resolved
    UNRESOLVED_DEPENDENCIES_VAR medvis_unresolved
    # Ours and pip's VTK (found at run time through \$ORIGIN/../vtkmodules), and Python.
    PRE_EXCLUDE_REGEXES \"^libvtk\" \"^libpython\"
    POST_EXCLUDE_REGEXES
      \"/(ld-linux[^/]*|libc|libm|libdl|librt|libpthread|libnsl|libutil|libresolv|libcrypt)\\\\.so[^/]*$\"
      \"/(libstdc\\\\+\\\\+|libgcc_s)\\\\.so[^/]*$\"
      \"/(libGL|libX11|libXext|libXrender|libICE|libSM|libglib-2\\\\.0|libgobject-2\\\\.0|libgthread-2\\\\.0)\\\\.so[^/]*$\")
  if(medvis_unresolved)
    message(FATAL_ERROR \"medvis wheel: cannot find the shared libraries \${medvis_unresolved}\")
  endif()
  foreach(lib IN LISTS medvis_resolved)
    # Under its SONAME-named file (the name the loader asks for), the real file copied.
    get_filename_component(name \"\${lib}\" NAME)
    get_filename_component(real \"\${lib}\" REALPATH)
    message(STATUS \"medvis wheel: bundling \${lib} as third_party.libs/\${name}\")
    file(INSTALL \"\${real}\" DESTINATION \"\${CMAKE_INSTALL_PREFIX}/medvis/third_party.libs\"
      RENAME \"\${name}\")
  endforeach()
" COMPONENT runtime)
