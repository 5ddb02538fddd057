# Fuzzing in ctest (docs/TESTING.md, "Fuzzing"): the libFuzzer targets of bench/ are built with
# clang by a fixture (a sub-build: the main build may use g++), seeded from corpora written at
# test time, and run for a fixed number of runs from a fixed seed with ASan, UBSan and leak
# detection on. Any finding fails the test and leaves its input under Testing/Temporary/fuzz.
set(medvis_fuzz_build "${CMAKE_BINARY_DIR}/fuzz")
set(medvis_fuzz_work "${CMAKE_BINARY_DIR}/Testing/Temporary/fuzz")
set(medvis_fuzz_run "${MEDVIS_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.py")
set(medvis_fuzz_corpus "${MEDVIS_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/make_fuzz_corpus.py")
# Budgets (libFuzzer -runs): about a minute each on a loaded 2-core machine (measured rates in
# docs/TESTING.md); -DMEDVIS_FUZZ_DICOM_RUNS=... / -DMEDVIS_FUZZ_VOLUME_RUNS=... override them.
if(NOT DEFINED MEDVIS_FUZZ_DICOM_RUNS)
  set(MEDVIS_FUZZ_DICOM_RUNS 4000)
endif()
if(NOT DEFINED MEDVIS_FUZZ_VOLUME_RUNS)
  set(MEDVIS_FUZZ_VOLUME_RUNS 40000)
endif()

add_test(NAME MedVis.Fuzz.Build
  COMMAND "${CMAKE_COMMAND}" "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}" "-DBINARY_DIR=${medvis_fuzz_build}"
          "-DMEDVIS_DIR=${CMAKE_BINARY_DIR}/${MEDVIS_CMAKE_DESTINATION}"
          "-DGENERATOR=${CMAKE_GENERATOR}" "-DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}"
          "-DVTK_DIR=${VTK_DIR}" "-DDCMTK_DIR=${DCMTK_DIR}" "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/build_fuzzers.cmake")
# No PROCESSORS 2 although its build runs 2 jobs: ctest -j2 starts a 2-processor test only when
# both slots are free at once, which under a full queue is at the very end, so the build and the
# fuzz runs that wait on it always ran last (12-14 min into a 14.5 min suite); in one slot it
# starts early and its runs overlap the rest.
set_tests_properties(MedVis.Fuzz.Build PROPERTIES FIXTURES_SETUP medvis_fuzzers
  TIMEOUT 900 LABELS "fuzz" PASS_REGULAR_EXPRESSION "built dicom_fuzz and volume_fuzz")

# DICOM: seeds from the shared series (Skipped without them).
add_test(NAME MedVis.Fuzz.DICOMCorpus
  COMMAND ${medvis_fuzz_corpus} dicom "${MEDVIS_DATA_DIR}" "${medvis_fuzz_work}/dicom-seeds")
set_tests_properties(MedVis.Fuzz.DICOMCorpus PROPERTIES FIXTURES_SETUP medvis_fuzz_dicom_seeds
  LABELS "fuzz;dicom" SKIP_RETURN_CODE ${MEDVIS_SKIP_RETURN_CODE})
add_test(NAME MedVis.Fuzz.DICOM
  COMMAND ${medvis_fuzz_run} --fuzzer "${medvis_fuzz_build}/dicom_fuzz"
          --seeds "${medvis_fuzz_work}/dicom-seeds" --work "${medvis_fuzz_work}/dicom"
          --runs ${MEDVIS_FUZZ_DICOM_RUNS} --seed 1
          --require "${MEDVIS_DATA_DIR}/ct-wholebody-tcga-thca"
          --require "${MEDVIS_DATA_DIR}/ct-chest-midrc-ricord-1a"
          --require "${MEDVIS_DATA_DIR}/mr-brain-t1post-btp")
set_tests_properties(MedVis.Fuzz.DICOM PROPERTIES
  FIXTURES_REQUIRED "medvis_fuzzers;medvis_fuzz_dicom_seeds" TIMEOUT 300 LABELS "fuzz;dicom"
  SKIP_RETURN_CODE ${MEDVIS_SKIP_RETURN_CODE})

# Volume files: seeds from the head phantom written in every format and encoding.
add_test(NAME MedVis.Fuzz.VolumeCorpus
  COMMAND ${medvis_fuzz_corpus} volume "${medvis_fuzz_work}/volume-seeds")
set_tests_properties(MedVis.Fuzz.VolumeCorpus PROPERTIES FIXTURES_SETUP medvis_fuzz_volume_seeds
  LABELS "fuzz" ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${MEDVIS_PYTHON_SITE}")
add_test(NAME MedVis.Fuzz.Volume
  COMMAND ${medvis_fuzz_run} --fuzzer "${medvis_fuzz_build}/volume_fuzz"
          --seeds "${medvis_fuzz_work}/volume-seeds" --work "${medvis_fuzz_work}/volume"
          --runs ${MEDVIS_FUZZ_VOLUME_RUNS} --seed 1)
set_tests_properties(MedVis.Fuzz.Volume PROPERTIES
  FIXTURES_REQUIRED "medvis_fuzzers;medvis_fuzz_volume_seeds" TIMEOUT 300 LABELS "fuzz")

# Earlier findings (Testing/Data/fuzz/README.md) through the instrumented targets: each input
# once, no crash, no hang, no leak, no allocation over the 2 GiB limit. medvis-render's tests run
# the same files without clang.
file(GLOB medvis_fuzz_findings CONFIGURE_DEPENDS
  "${PROJECT_SOURCE_DIR}/Testing/Data/fuzz/*.vti" "${PROJECT_SOURCE_DIR}/Testing/Data/fuzz/*.mha"
  "${PROJECT_SOURCE_DIR}/Testing/Data/fuzz/*.nrrd")
add_test(NAME MedVis.Fuzz.Regression.Volume
  COMMAND ${medvis_fuzz_run} --fuzzer "${medvis_fuzz_build}/volume_fuzz"
          --work "${medvis_fuzz_work}/regression-volume" --format-byte --inputs ${medvis_fuzz_findings})
add_test(NAME MedVis.Fuzz.DICOMFindings
  COMMAND "${MEDVIS_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/make_dicom_findings.py"
          "${MEDVIS_DICOM_FINDINGS_DIR}")
set_tests_properties(MedVis.Fuzz.DICOMFindings PROPERTIES LABELS "fuzz;dicom"
  FIXTURES_SETUP medvis_dicom_findings PASS_REGULAR_EXPRESSION "wrote string-length-4gb.dcm")
add_test(NAME MedVis.Fuzz.Regression.DICOM
  COMMAND ${medvis_fuzz_run} --fuzzer "${medvis_fuzz_build}/dicom_fuzz"
          --work "${medvis_fuzz_work}/regression-dicom"
          --inputs "${MEDVIS_DICOM_FINDINGS_DIR}/padding-length-4gb.dcm"
                   "${MEDVIS_DICOM_FINDINGS_DIR}/string-length-4gb.dcm")
set_tests_properties(MedVis.Fuzz.Regression.Volume MedVis.Fuzz.Regression.DICOM PROPERTIES
  FIXTURES_REQUIRED medvis_fuzzers TIMEOUT 120 LABELS "fuzz")
set_tests_properties(MedVis.Fuzz.Regression.DICOM PROPERTIES
  FIXTURES_REQUIRED "medvis_fuzzers;medvis_dicom_findings")
