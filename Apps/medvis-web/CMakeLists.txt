# medvis-web: the browser viewer (Python: trame, trame-rca; server-side rendering through the EGL
# window). Its PyPI packages live in the venv that scripts/install-web-deps.sh makes (pinned in
# requirements.txt); bin/medvis-web runs it with the built `medvis` package.
set(MEDVIS_WEB_VENV "${PROJECT_SOURCE_DIR}/build-web-venv" CACHE PATH
  "The venv made by scripts/install-web-deps.sh (trame, trame-rca, selenium)")
set(medvis_web_python "${MEDVIS_WEB_VENV}/bin/python")
if(NOT EXISTS "${medvis_web_python}")
  message(STATUS "medvis-web: no venv at ${MEDVIS_WEB_VENV} (scripts/install-web-deps.sh makes it); "
    "bin/medvis-web and MedVis.Web.Browser need it")
endif()

# Build tree: the sources in place and the wrapped package of the build.
set(medvis_web_pythonpath "${CMAKE_CURRENT_SOURCE_DIR}:${MEDVIS_PYTHON_BUILD_DIR}")
configure_file(medvis-web.in "${CMAKE_BINARY_DIR}/bin/medvis-web" @ONLY
  FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
  WORLD_READ WORLD_EXECUTE)
# Install tree: the package beside `medvis` in the Python site folder, found from the script's
# own place (so that `cmake --install --prefix P` works for any P).
file(RELATIVE_PATH medvis_web_bin_to_site "/prefix/${CMAKE_INSTALL_BINDIR}"
  "/prefix/${MEDVIS_PYTHON_SITE}")
set(medvis_web_pythonpath "$(dirname \"$(readlink -f \"$0\")\")/${medvis_web_bin_to_site}")
configure_file(medvis-web.in "${CMAKE_CURRENT_BINARY_DIR}/install/medvis-web" @ONLY)
install(DIRECTORY medvis_web DESTINATION "${MEDVIS_PYTHON_SITE}" COMPONENT python
  PATTERN "__pycache__" EXCLUDE)
install(PROGRAMS "${CMAKE_CURRENT_BINARY_DIR}/install/medvis-web"
  DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT runtime)

if(BUILD_TESTING)
  # In a real browser: headless chromium + chromium-driver driven by Selenium (from the venv).
  # (Through Testing/sanitizers/host.py: in the sanitizer build the venv's Python, which imports
  # our instrumented module, gets the sanitizer runtimes; elsewhere it changes nothing.)
  add_test(NAME MedVis.Web.Browser
    COMMAND "${MEDVIS_PYTHON_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Testing/sanitizers/host.py" --
            "${medvis_web_python}" -m pytest -q -rs -p no:cacheprovider
            "${CMAKE_CURRENT_SOURCE_DIR}/Testing"
    WORKING_DIRECTORY "${CMAKE_BINARY_DIR}")
  set_tests_properties(MedVis.Web.Browser PROPERTIES
    ENVIRONMENT "PYTHONPATH=${MEDVIS_PYTHON_BUILD_DIR};MEDVIS_WEB_VTK_VERSION=${VTK_VERSION};MEDVIS_WEB_DATA=${MEDVIS_DATA_DIR};MEDVIS_RENDER=$<TARGET_FILE:medvis-render>;MEDVIS_WEB_BASELINE=${PROJECT_SOURCE_DIR}/Testing/Baseline/MedVisWebScreenshot.png;MEDVIS_WEB_OUTPUT=${CMAKE_BINARY_DIR}/Testing/Temporary/medvis-web"
    # A browser, two launchers, their sessions and medvis-render: it takes both cores.
    PROCESSORS 2
    TIMEOUT 1500
    LABELS "web;browser;python"
    # Without the shared CT its CT tests are skipped: the entry then says Skipped, not Passed.
    SKIP_REGULAR_EXPRESSION "SKIPPED.*real DICOM data missing")
endif()
