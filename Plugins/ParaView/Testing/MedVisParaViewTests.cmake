# Tests of the ParaView plugin (issue 17), included by the top-level Testing/CMakeLists.txt.
# They need Debian's ParaView 5.11 (paraview, paraview-dev), python3-paraview unpacked privately,
# mpiexec and Xvfb (scripts/install-deps.sh installs them all; CI runs them). Without them one
# test says so and reports "Skipped" (exit code 125), never "Passed".
# The plugin is configured and built by two fixture tests (like the downstream project), into
# <build>/paraview-plugin, from the same sources as the standalone build.
set(MEDVIS_PARAVIEW_PYTHON_PREFIX "/opt/medvis-paraview" CACHE PATH
  "Where scripts/install-deps.sh unpacked python3-paraview (not installed: it conflicts with python3-vtk9)")
set(medvis_paraview_config "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/paraview-5.11/paraview-config.cmake")
set(medvis_paraview_python "${MEDVIS_PARAVIEW_PYTHON_PREFIX}/usr/lib/python3/dist-packages")
find_program(MEDVIS_PVBATCH pvbatch)
find_program(MEDVIS_PVSERVER pvserver)
# pvpython comes with python3-paraview, unpacked privately (not installed: see above).
find_program(MEDVIS_PVPYTHON pvpython HINTS "${MEDVIS_PARAVIEW_PYTHON_PREFIX}/usr/bin" NO_DEFAULT_PATH)
find_program(MEDVIS_PARAVIEW paraview)
find_program(MEDVIS_MPIEXEC mpiexec)
find_program(MEDVIS_XVFB Xvfb)
set(medvis_paraview_missing)
if(NOT EXISTS "${medvis_paraview_config}")
  list(APPEND medvis_paraview_missing "ParaView 5.11's CMake config (paraview-dev)")
endif()
if(NOT EXISTS "${medvis_paraview_python}/paraview/simple.py")
  list(APPEND medvis_paraview_missing "python3-paraview unpacked in ${MEDVIS_PARAVIEW_PYTHON_PREFIX}")
endif()
foreach(program IN ITEMS PVBATCH PVSERVER PVPYTHON PARAVIEW MPIEXEC XVFB)
  if(NOT MEDVIS_${program})
    list(APPEND medvis_paraview_missing "${program}")
  endif()
endforeach()

if(medvis_paraview_missing)
  string(REPLACE ";" ", " missing "${medvis_paraview_missing}")
  add_test(NAME MedVis.ParaView.Skipped
    COMMAND "${MEDVIS_PYTHON_EXECUTABLE}" -c "import sys; print('ParaView plugin tests skipped: missing ${missing} (run scripts/install-deps.sh as root)'); sys.exit(125)")
  set_tests_properties(MedVis.ParaView.Skipped PROPERTIES
    SKIP_RETURN_CODE ${MEDVIS_SKIP_RETURN_CODE} LABELS "paraview")
  return()
endif()

set(medvis_plugin_build "${CMAKE_BINARY_DIR}/paraview-plugin")
file(MAKE_DIRECTORY "${CMAKE_BINARY_DIR}/Testing/Temporary/paraview")
set(medvis_plugin_launcher)
if(CMAKE_CXX_COMPILER_LAUNCHER)
  set(medvis_plugin_launcher "-DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}")
endif()
add_test(NAME MedVis.ParaView.Configure
  COMMAND "${CMAKE_COMMAND}" -S "${PROJECT_SOURCE_DIR}/Plugins/ParaView" -B "${medvis_plugin_build}"
          -G "${CMAKE_GENERATOR}" -DCMAKE_BUILD_TYPE=Release ${medvis_plugin_launcher}
          "-DMEDVIS_PARAVIEW_PYTHON_PREFIX=${MEDVIS_PARAVIEW_PYTHON_PREFIX}")
add_test(NAME MedVis.ParaView.Build COMMAND "${CMAKE_COMMAND}" --build "${medvis_plugin_build}")
set_tests_properties(MedVis.ParaView.Configure PROPERTIES
  FIXTURES_SETUP medvis_paraview_configured LABELS "paraview")
set_tests_properties(MedVis.ParaView.Build PROPERTIES
  FIXTURES_REQUIRED medvis_paraview_configured FIXTURES_SETUP medvis_paraview_plugin
  LABELS "paraview" TIMEOUT 1200)

# medvis_pvbatch_test(<name> RANKS <n> SCENE <scene> [SOURCE phantom|wavelet] [REFUSAL] [PIECES])
# A comparison of pictures that pvbatch drew: the scene on 1 rank (the reference) and on <n>
# ranks. pvbatch is not started by the test itself: per rank count one fixture run,
# MedVis.ParaView.Render.<n>rank(s) (medvis_pvbatch_render.py), draws every scene the tests of that
# count need, one after another in one process (each pvbatch start, with MPI, paraview.simple,
# the plugin and an X window, cost about as much as a scene, and the 1-rank references were
# drawn again by every test). The function only records the scene for those runs; the runs are
# added below, after every test. The test (medvis_pvbatch_test.py --rendered) keeps the
# assertions and bounds it had when it ran pvbatch itself, reads its own scene's part of each
# run's log only, and fails when a picture, a log or the scene's part of it is missing.
# One Xvfb per run, the project's (MEDVIS_WITH_X, Testing/run_with_xvfb.py): Debian's ParaView
# renders through X only, and under `xvfb-run -a` pvbatch aborted with "bad X server connection"
# (its second window met Xvfb's reset after the first closed; runs starting together can pick one
# display number): the wrapper runs Xvfb with -noreset and -displayfd.
set_property(GLOBAL PROPERTY medvis_pvbatch_rank_counts "")
function(medvis_pvbatch_test name)
  cmake_parse_arguments(arg "REFUSAL;PIECES" "RANKS;SCENE;SOURCE" "" ${ARGN})
  if(NOT arg_SOURCE)
    set(arg_SOURCE phantom)
  endif()
  set(extra)
  if(arg_REFUSAL)
    set(extra --expect-refusal)
  endif()
  # PIECES: 200 x 200 (a third less time than the default 300 under llvmpipe), and on several
  # ranks each rank saves what it drew.
  set(size 300)
  set(suffix)
  if(arg_PIECES)
    list(APPEND extra --pieces)
    set(size 200)
    set(suffix /pieces)
  endif()
  # The scenes of the runs: the reference on 1 rank, the scene itself on <n>.
  set(fixtures medvis_pvbatch_1rank)
  set_property(GLOBAL APPEND PROPERTY medvis_pvbatch_scenes_1 "${arg_SOURCE}/${arg_SCENE}/${size}")
  if(arg_RANKS GREATER 1)
    list(APPEND fixtures medvis_pvbatch_${arg_RANKS}ranks)
    set_property(GLOBAL APPEND PROPERTY medvis_pvbatch_scenes_${arg_RANKS}
      "${arg_SOURCE}/${arg_SCENE}/${size}${suffix}")
  endif()
  set_property(GLOBAL APPEND PROPERTY medvis_pvbatch_rank_counts 1 ${arg_RANKS})
  if(arg_SOURCE STREQUAL "ct")
    # The runs that draw the real CT need its .vti (the fixture MedVis.ParaView.CT below).
    set_property(GLOBAL PROPERTY medvis_pvbatch_ct_1 ON)
    set_property(GLOBAL PROPERTY medvis_pvbatch_ct_${arg_RANKS} ON)
  elseif(arg_SOURCE STREQUAL "dicom")
    # The runs that read the real CT's DICOM files with the plugin's reader need the series.
    set_property(GLOBAL PROPERTY medvis_pvbatch_dicom_1 ON)
    set_property(GLOBAL PROPERTY medvis_pvbatch_dicom_${arg_RANKS} ON)
  endif()
  add_test(NAME MedVis.ParaView.${name}
    COMMAND "${MEDVIS_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_LIST_DIR}/medvis_pvbatch_test.py"
      --rendered --ranks ${arg_RANKS} --scene ${arg_SCENE} --source ${arg_SOURCE} ${extra}
      --outdir "${CMAKE_BINARY_DIR}/Testing/Temporary/paraview")
  set_tests_properties(MedVis.ParaView.${name} PROPERTIES
    FIXTURES_REQUIRED "${fixtures}" LABELS "paraview" TIMEOUT 120
    PASS_REGULAR_EXPRESSION "medvis-pvbatch-test: passed"
    FAIL_REGULAR_EXPRESSION "FAILED")
endfunction()

# The fixture runs: one pvbatch per rank count, with the scenes recorded above (each once).
function(medvis_pvbatch_renders)
  get_property(counts GLOBAL PROPERTY medvis_pvbatch_rank_counts)
  list(REMOVE_DUPLICATES counts)
  foreach(ranks IN LISTS counts)
    get_property(scenes GLOBAL PROPERTY medvis_pvbatch_scenes_${ranks})
    list(REMOVE_DUPLICATES scenes)
    if(ranks EQUAL 1)
      set(fixture medvis_pvbatch_1rank)
      set(name MedVis.ParaView.Render.1rank)
    else()
      set(fixture medvis_pvbatch_${ranks}ranks)
      set(name MedVis.ParaView.Render.${ranks}ranks)
    endif()
    set(ct)
    set(required medvis_paraview_plugin)
    get_property(needs_ct GLOBAL PROPERTY medvis_pvbatch_ct_${ranks})
    if(needs_ct)
      set(ct --ct-file "${medvis_pvbatch_ct_vti}")
      list(APPEND required medvis_pvbatch_ct)
    endif()
    get_property(needs_dicom GLOBAL PROPERTY medvis_pvbatch_dicom_${ranks})
    if(needs_dicom)
      list(APPEND ct --dicom-dir "${medvis_pvbatch_ct_series}")
    endif()
    add_test(NAME ${name}
      COMMAND ${MEDVIS_WITH_X}
        "${MEDVIS_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_LIST_DIR}/medvis_pvbatch_render.py"
        --pvbatch "${MEDVIS_PVBATCH}" --mpiexec "${MEDVIS_MPIEXEC}"
        --paraview-pythonpath "${medvis_paraview_python}"
        --ranks ${ranks} --scenes ${scenes} ${ct}
        --outdir "${CMAKE_BINARY_DIR}/Testing/Temporary/paraview")
    set_tests_properties(${name} PROPERTIES
      FIXTURES_REQUIRED "${required}" FIXTURES_SETUP ${fixture}
      LABELS "paraview" TIMEOUT 600
      ENVIRONMENT "PV_PLUGIN_PATH=${medvis_plugin_build}/lib/paraview-5.11/plugins/MedVisVolume"
      PASS_REGULAR_EXPRESSION "medvis-pvbatch-render: passed"
      FAIL_REGULAR_EXPRESSION "medvis-pvbatch-render: failed")
  endforeach()
endfunction()

# ParaView's own N-rank picture against 1 rank for composite, shaded and clip (the phantom and
# the Wavelet) is a measurement, not a test: bench/paraview_parity.sh writes
# bench/results/paraview-parity.md. With ParaView 5.11's default FXAA off (medvis_pvbatch_scene.py;
# FXAA, applied on the IceT path only, was the 55/255 at the silhouettes) ParaView's path alone
# is exact (the whole volume on rank 0 of 2 or 4: max 0/255), and the split pictures are off by
# IceT's truncating 8-bit "over": max 2/255 but mean 0.027/255 on 2 ranks, above the bound, so
# they are no test. The bounds are not loosened to make them tests. Tested instead: our pieces'
# seams under ParaView. Each of 2 ranks saves what it drew (the representation's test hook
# MedVisPieceImagePrefix), the test composites the pictures front to back (8-bit "over",
# rounding) in visibility order and holds them to the 1-rank picture with issue 17's bounds
# (max 2/255, mean 0.02/255); ParaView's saved picture is reported beside it.
# 4 ranks meet the max but not the mean (0.042, 0.042, 0.037/255): the 8-bit rounding of each
# rank's picture alone gives that mean (bench/results/paraview-pieces.md), so they are no test.
foreach(scene IN ITEMS composite shaded clip)
  medvis_pvbatch_test(Ranks2.${scene}-pieces RANKS 2 SCENE ${scene} PIECES)
endforeach()
# The project's preset library in ParaView (MedVisPreset, issue 17 item 2): CT-Bone in place of
# ParaView's functions on 2 ranks against 1, the same bounds; the 1-rank picture must differ
# from the composite scene's (ParaView's functions), an unknown name must give an error, and
# None must bring ParaView's functions back (the composite picture, max 0/255).
medvis_pvbatch_test(Ranks2.preset-pieces RANKS 2 SCENE preset PIECES)
# MIP and MinIP on several ranks: each rank writes its extreme as depth and IceT keeps the
# nearest (the representation asks for no ordered compositing then); the test composites what
# the ranks drew by their depth, as IceT's z-buffer compositing does, against 1 rank with issue
# 17's bounds. ParaView's own saved picture is reported beside it (ParaView 5.11 changes the
# composited picture afterwards, as for composite: docs/PARAVIEW.md).
medvis_pvbatch_test(Ranks2.mip-pieces RANKS 2 SCENE mip PIECES)
medvis_pvbatch_test(Ranks4.mip-pieces RANKS 4 SCENE mip PIECES)
# (MinIP on the Wavelet: every ray through the phantom's box meets air, a black MinIP.)
medvis_pvbatch_test(Ranks2.minip-pieces RANKS 2 SCENE minip SOURCE wavelet PIECES)
# Refused with a message on 2 ranks (nothing drawn), drawn on 1: average intensity (neither
# "over" nor the nearest depth combines it), and MIP beside an opaque sphere (the encoded depth
# and the sphere's real depth cannot share IceT's z-buffer).
medvis_pvbatch_test(Ranks2.average-refused RANKS 2 SCENE average REFUSAL)
medvis_pvbatch_test(Ranks2.mipsphere-refused RANKS 2 SCENE mipsphere REFUSAL)
# The window with overrides from pvpython, and an opaque ParaView sphere in front of the volume
# (ParaView's framebuffer has depth + stencil), on 1 rank.
medvis_pvbatch_test(Ranks1.window RANKS 1 SCENE window)
medvis_pvbatch_test(Ranks1.sphere RANKS 1 SCENE sphere)
# The real CT (issue 17 item 6) on 2 ranks, composite, with the pieces' bounds: the series
# (shared/data/ct-wholebody-tcga-thca) read by the standalone build's DICOM reader, averaged down
# 4 x 4 x 2 to 128 x 128 x 134 and written as a .vti that ParaView's XML reader reads piece by
# piece (the plugin has no DICOM reader yet: docs/PARAVIEW.md), by the fixture MedVis.ParaView.CT.
set(medvis_pvbatch_ct_series "${MEDVIS_DATA_DIR}/ct-wholebody-tcga-thca")
set(medvis_pvbatch_ct_vti "${CMAKE_BINARY_DIR}/Testing/Temporary/paraview/ct-wholebody-4x4x2.vti")
if(EXISTS "${medvis_pvbatch_ct_series}")
  add_test(NAME MedVis.ParaView.CT
    COMMAND "${MEDVIS_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_LIST_DIR}/medvis_ct_to_vti.py"
      --series "${medvis_pvbatch_ct_series}" --shrink 4 4 2 --out "${medvis_pvbatch_ct_vti}")
  set_tests_properties(MedVis.ParaView.CT PROPERTIES
    FIXTURES_SETUP medvis_pvbatch_ct LABELS "paraview" TIMEOUT 120
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${MEDVIS_PYTHON_SITE}"
    PASS_REGULAR_EXPRESSION "medvis-ct-to-vti: passed" FAIL_REGULAR_EXPRESSION "FAILED")
  medvis_pvbatch_test(Ranks2.ct-composite-pieces RANKS 2 SCENE composite SOURCE ct PIECES)
  # The same CT at full resolution (512 x 512 x 269), read from its DICOM files by the plugin's
  # own reader (vtkMedVisDICOMSeriesReader, "MedVis DICOM Series Reader"): each rank's piece is a
  # slab of whole slices (the reader's SlabPieces, on in its proxy), and the test asserts from
  # the reader's own count, printed per rank, that each rank decoded only its slab and its ghost
  # slices. MIP, held to the bounds with what the ranks drew and with ParaView's saved picture,
  # on 2 and on 4 ranks (a scene more in each fixture's one pvbatch run). (Composite is no test
  # here: its 2 pieces split the CT front to back, every pixel sees both, and the 8-bit rounding
  # of each rank's picture alone predicts a mean of 0.026/255, above the bound: measured 0.027,
  # max 2/255; docs/PARAVIEW.md.)
  medvis_pvbatch_test(Ranks2.dicom-mip-pieces RANKS 2 SCENE mip SOURCE dicom PIECES)
  medvis_pvbatch_test(Ranks4.dicom-mip-pieces RANKS 4 SCENE mip SOURCE dicom PIECES)
else()
  foreach(name IN ITEMS Ranks2.ct-composite-pieces Ranks2.dicom-mip-pieces Ranks4.dicom-mip-pieces)
    add_test(NAME MedVis.ParaView.${name}
      COMMAND "${MEDVIS_PYTHON_EXECUTABLE}" -c "import sys; print('skipped: no CT series in ${medvis_pvbatch_ct_series} (MEDVIS_DATA_DIR)'); sys.exit(125)")
    set_tests_properties(MedVis.ParaView.${name} PROPERTIES
      SKIP_RETURN_CODE ${MEDVIS_SKIP_RETURN_CODE} LABELS "paraview")
  endforeach()
endif()
# Client-server: `mpiexec -np 2 pvserver` driven by a pvpython client. One server session (the
# fixture MedVis.ParaView.Server2.render, medvis_pvserver_render.py, one Xvfb of its own) draws
# every scene below in turn (a pvserver start costs seconds), and after each the client asks for
# the other renders a client asks for (interactive ones, with and without level of detail, a
# screenshot of another size, then the scene again: medvis_pvbatch_scene.py --client-checks).
# Each comparison (medvis_pvbatch_test.py --rendered --server-dir) holds the client's picture to
# pvbatch's on 2 ranks (max 0: still renders are delivered losslessly), what the server's ranks
# drew to pvbatch's 1 rank with issue 17's bounds (as the Ranks2.*-pieces tests: "over" for
# composite, the nearest depth for MIP and MinIP), and the picture after the other renders to
# the first (max 0). MIP and MinIP all-reduce over the ranks in each render
# (vtkMedVisVolumeRepresentation::UpdateMapperParameters): a render that reached some server ranks
# only would hang the run, which then fails.
set(medvis_pvserver_outdir "${CMAKE_BINARY_DIR}/Testing/Temporary/paraview/pvserver")
set_property(GLOBAL PROPERTY medvis_pvserver_scenes "")
function(medvis_pvserver_test name)
  cmake_parse_arguments(arg "REFUSAL" "SCENE;SOURCE" "" ${ARGN})
  if(arg_REFUSAL)
    # A mode refused on several ranks: the client must see the server's refusal (ParaView 5.11
    # forwards what the server's root rank writes to its output window, vtkPVProgressHandler::
    # RefreshMessage, to the client's output window) and draw no volume. The scene at the size
    # of the pvbatch refusal tests, whose 1-rank picture (the volume drawn) it shares.
    set_property(GLOBAL APPEND PROPERTY medvis_pvbatch_scenes_1 "${arg_SOURCE}/${arg_SCENE}/300")
    set_property(GLOBAL APPEND PROPERTY medvis_pvbatch_rank_counts 1)
    set_property(GLOBAL APPEND PROPERTY medvis_pvserver_scenes "${arg_SOURCE}/${arg_SCENE}/300")
    add_test(NAME MedVis.ParaView.Server2.${name}
      COMMAND "${MEDVIS_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_LIST_DIR}/medvis_pvbatch_test.py"
        --rendered --ranks 2 --scene ${arg_SCENE} --source ${arg_SOURCE} --expect-refusal
        --server-dir "${medvis_pvserver_outdir}"
        --outdir "${CMAKE_BINARY_DIR}/Testing/Temporary/paraview")
    set_tests_properties(MedVis.ParaView.Server2.${name} PROPERTIES
      FIXTURES_REQUIRED "medvis_pvbatch_1rank;medvis_pvserver_2ranks"
      LABELS "paraview" TIMEOUT 120
      PASS_REGULAR_EXPRESSION "medvis-pvbatch-test: passed" FAIL_REGULAR_EXPRESSION "FAILED")
    return()
  endif()
  # The pvbatch pictures it is held to: 1 rank (the reference) and 2 ranks (the same path).
  set_property(GLOBAL APPEND PROPERTY medvis_pvbatch_scenes_1 "${arg_SOURCE}/${arg_SCENE}/200")
  set_property(GLOBAL APPEND PROPERTY medvis_pvbatch_scenes_2
    "${arg_SOURCE}/${arg_SCENE}/200/pieces")
  set_property(GLOBAL APPEND PROPERTY medvis_pvbatch_rank_counts 1 2)
  set_property(GLOBAL APPEND PROPERTY medvis_pvserver_scenes "${arg_SOURCE}/${arg_SCENE}/200/pieces")
  add_test(NAME MedVis.ParaView.Server2.${name}
    COMMAND "${MEDVIS_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_LIST_DIR}/medvis_pvbatch_test.py"
      --rendered --ranks 2 --scene ${arg_SCENE} --source ${arg_SOURCE} --pieces
      --server-dir "${medvis_pvserver_outdir}"
      --outdir "${CMAKE_BINARY_DIR}/Testing/Temporary/paraview")
  set_tests_properties(MedVis.ParaView.Server2.${name} PROPERTIES
    FIXTURES_REQUIRED "medvis_pvbatch_1rank;medvis_pvbatch_2ranks;medvis_pvserver_2ranks"
    LABELS "paraview" TIMEOUT 120
    PASS_REGULAR_EXPRESSION "medvis-pvbatch-test: passed" FAIL_REGULAR_EXPRESSION "FAILED")
endfunction()
medvis_pvserver_test(composite SCENE composite SOURCE phantom)
medvis_pvserver_test(mip SCENE mip SOURCE phantom)
medvis_pvserver_test(minip SCENE minip SOURCE wavelet)
medvis_pvserver_test(average-refused SCENE average SOURCE phantom REFUSAL)
medvis_pvserver_test(mipsphere-refused SCENE mipsphere SOURCE phantom REFUSAL)
get_property(medvis_pvserver_scenes GLOBAL PROPERTY medvis_pvserver_scenes)
add_test(NAME MedVis.ParaView.Server2.render
  COMMAND ${MEDVIS_WITH_X}
    "${MEDVIS_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_LIST_DIR}/medvis_pvserver_render.py"
    --pvserver "${MEDVIS_PVSERVER}" --pvpython "${MEDVIS_PVPYTHON}"
    --mpiexec "${MEDVIS_MPIEXEC}" --paraview-pythonpath "${medvis_paraview_python}"
    --ranks 2 --scenes ${medvis_pvserver_scenes} --outdir "${medvis_pvserver_outdir}")
set_tests_properties(MedVis.ParaView.Server2.render PROPERTIES
  FIXTURES_REQUIRED medvis_paraview_plugin FIXTURES_SETUP medvis_pvserver_2ranks
  LABELS "paraview" TIMEOUT 600
  ENVIRONMENT "PV_PLUGIN_PATH=${medvis_plugin_build}/lib/paraview-5.11/plugins/MedVisVolume"
  PASS_REGULAR_EXPRESSION "medvis-pvserver-render: passed"
  FAIL_REGULAR_EXPRESSION "medvis-pvserver-render: failed")

medvis_pvbatch_renders()

# The `paraview` GUI (Qt) loads the plugin, offers "MedVis Volume" and draws with it; with the
# CT's series, its reader factory offers the series' folder to the MedVis DICOM Series Reader
# (File > Open on a folder) and OpenDataFile reads it.
set(medvis_gui_dicom)
if(EXISTS "${medvis_pvbatch_ct_series}")
  set(medvis_gui_dicom --dicom-dir "${medvis_pvbatch_ct_series}")
endif()
add_test(NAME MedVis.ParaView.GUI
  COMMAND ${MEDVIS_WITH_X}
    "${MEDVIS_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_LIST_DIR}/medvis_gui_test.py"
    --paraview "${MEDVIS_PARAVIEW}" --paraview-pythonpath "${medvis_paraview_python}"
    --out "${CMAKE_BINARY_DIR}/Testing/Temporary/paraview/gui-medvis-volume.png"
    ${medvis_gui_dicom})
set_tests_properties(MedVis.ParaView.GUI PROPERTIES
  FIXTURES_REQUIRED medvis_paraview_plugin LABELS "paraview" TIMEOUT 300
  ENVIRONMENT "PV_PLUGIN_PATH=${medvis_plugin_build}/lib/paraview-5.11/plugins/MedVisVolume"
  PASS_REGULAR_EXPRESSION "medvis-gui-test: passed" FAIL_REGULAR_EXPRESSION "FAILED")

# The example pvbatch script (Examples/ParaView) on 2 ranks (started through
# medvis_paraview_env.py, the environment every ParaView program of these tests gets).
add_test(NAME MedVis.ParaView.Example
  COMMAND ${MEDVIS_WITH_X}
    "${MEDVIS_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_LIST_DIR}/medvis_paraview_env.py" --
    "${MEDVIS_MPIEXEC}" --allow-run-as-root --oversubscribe -np 2
    "${MEDVIS_PVBATCH}" --force-offscreen-rendering
    "${PROJECT_SOURCE_DIR}/Examples/ParaView/medvis_pvbatch.py" --size 256 --shade
    --out "${CMAKE_BINARY_DIR}/Testing/Temporary/paraview/example-medvis-pvbatch.png")
set_tests_properties(MedVis.ParaView.Example PROPERTIES
  FIXTURES_REQUIRED medvis_paraview_plugin LABELS "paraview;example" TIMEOUT 600
  ENVIRONMENT "PV_PLUGIN_PATH=${medvis_plugin_build}/lib/paraview-5.11/plugins/MedVisVolume;PYTHONPATH=${medvis_paraview_python}"
  PASS_REGULAR_EXPRESSION "wrote .*example-medvis-pvbatch.png")
