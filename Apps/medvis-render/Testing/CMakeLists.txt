# medvis-render's tests. Every entry goes through run_medvis_render.py, which checks the EXACT exit
# code (a crash or a different failure cannot pass, as it could with WILL_FAIL), the message, and
# for the images the comparison with the baseline in Testing/Baseline (a missing image fails).
set(render "$<TARGET_FILE:medvis-render>")
set(wrapper "${CMAKE_CURRENT_SOURCE_DIR}/run_medvis_render.py")
set(out "${CMAKE_BINARY_DIR}/Testing/Temporary/medvis-render")
# (x11-clean/: a folder only MedVis.Render.Phantom writes, so that its --clean-dir check sees no
# other test's temporary files.)
file(MAKE_DIRECTORY "${out}" "${out}/x11" "${out}/x11-clean")
set(ct "${MEDVIS_DATA_DIR}/ct-wholebody-tcga-thca")
set(mr "${MEDVIS_DATA_DIR}/mr-brain-t1post-btp")

# medvis_render_test(<name> [X11] [RC n] [MATCH regex...] [CHECKS wrapper-args...] ARGS medvis-render-args...)
# X11: in an X window, inside an Xvfb of the test's own (MEDVIS_WITH_X); otherwise the suite's
# DISPLAY-less environment gives the EGL window.
function(medvis_render_test name)
  cmake_parse_arguments(arg "X11" "RC" "MATCH;CHECKS;ARGS" ${ARGN})
  if(NOT DEFINED arg_RC)
    set(arg_RC 0)
  endif()
  set(checks --rc ${arg_RC})
  foreach(m IN LISTS arg_MATCH)
    list(APPEND checks --match "${m}")
  endforeach()
  set(with_x)
  set(labels render)
  if(arg_X11)
    set(with_x ${MEDVIS_WITH_X})
    list(APPEND labels x11)
  endif()
  add_test(NAME MedVis.Render.${name}
    COMMAND ${with_x} "${MEDVIS_PYTHON_EXECUTABLE}" "${wrapper}" ${checks} ${arg_CHECKS} -- ${render} ${arg_ARGS})
  set_tests_properties(MedVis.Render.${name} PROPERTIES TIMEOUT 300 LABELS "${labels}"
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${MEDVIS_PYTHON_SITE}"
    SKIP_RETURN_CODE ${MEDVIS_SKIP_RETURN_CODE})
endfunction()

# ---- Images against baselines. Phantom and PhantomCutAway render in an X window (their own
# Xvfb), the *Headless twins through EGL; both match the baselines, and *XEqualsEGL require the
# two pictures to be identical, pixel for pixel.
medvis_render_test(Phantom X11
  MATCH "preset: CT-Bone, composite" "render window: vtkXOpenGLRenderWindow" "wrote .*render-phantom.png"
  CHECKS --compare "${out}/x11-clean/render-phantom.png" "${MEDVIS_BASELINE_DIR}/MedVisRenderPhantom.png"
         --clean-dir "${out}/x11-clean"
  ARGS --phantom-size 96 --size 200x200 --azimuth -35 --elevation 20 --zoom 1.3
       -o "${out}/x11-clean/render-phantom.png")
# Proof that the comparison catches a wrong picture: the default phantom against the cut-away one.
medvis_render_test(WrongBaselineFails
  CHECKS --compare "${out}/render-phantom-wrong.png" "${MEDVIS_BASELINE_DIR}/MedVisRenderPhantomCutAway.png"
         --expect-different
  ARGS --phantom-size 96 --size 200x200 --azimuth -35 --elevation 20 --zoom 1.3 --quiet
       -o "${out}/render-phantom-wrong.png")
# A named preset at another window, an octant cut away, a background colour.
medvis_render_test(PhantomCutAway X11
  MATCH "render window: vtkXOpenGLRenderWindow"
  MATCH "preset: Muscle and Bone, composite, window -350..950 \\(W 1300, L 300\\)"
  CHECKS --compare "${out}/x11/render-phantom-cutaway.png" "${MEDVIS_BASELINE_DIR}/MedVisRenderPhantomCutAway.png"
  ARGS --phantom-size 96 --size 200x200 --preset "muscle and bone" --azimuth 40 --elevation 25
       --clip 0,0,0,1,0,0 --clip 0,0,0,0,-1,0 --clip 0,0,0,0,0,1 --cut-away --zoom 1.3
       --window-level 1300,300 --background 0.1,0.1,0.2 -o "${out}/x11/render-phantom-cutaway.png")
# The same pictures with DISPLAY empty: the EGL window (no X server), the X run's baselines.
medvis_render_test(PhantomHeadless
  MATCH "render window: ${MEDVIS_HEADLESS_WINDOW}" "wrote .*render-phantom-egl.png"
  CHECKS --compare "${out}/render-phantom-egl.png" "${MEDVIS_BASELINE_DIR}/MedVisRenderPhantom.png"
  ARGS --phantom-size 96 --size 200x200 --azimuth -35 --elevation 20 --zoom 1.3
       -o "${out}/render-phantom-egl.png")
medvis_render_test(PhantomCutAwayHeadless
  MATCH "render window: ${MEDVIS_HEADLESS_WINDOW}"
  CHECKS --compare "${out}/render-phantom-cutaway-egl.png" "${MEDVIS_BASELINE_DIR}/MedVisRenderPhantomCutAway.png"
  ARGS --phantom-size 96 --size 200x200 --preset "muscle and bone" --azimuth 40 --elevation 25
       --clip 0,0,0,1,0,0 --clip 0,0,0,0,-1,0 --clip 0,0,0,0,0,1 --cut-away --zoom 1.3
       --window-level 1300,300 --background 0.1,0.1,0.2 -o "${out}/render-phantom-cutaway-egl.png")
foreach(t IN ITEMS Phantom PhantomCutAway)
  set_tests_properties(MedVis.Render.${t} PROPERTIES FIXTURES_SETUP medvis_render_${t}_x11)
  set_tests_properties(MedVis.Render.${t}Headless PROPERTIES LABELS "render;headless"
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${MEDVIS_PYTHON_SITE};DISPLAY="
    FIXTURES_SETUP medvis_render_${t}_egl)
  string(TOLOWER "${t}" file)
  string(REPLACE "phantomcutaway" "phantom-cutaway" file "${file}")
  set(x11_png "${out}/x11/render-${file}.png")
  if(t STREQUAL "Phantom")
    set(x11_png "${out}/x11-clean/render-${file}.png")
  endif()
  add_test(NAME MedVis.Render.${t}XEqualsEGL
    COMMAND "${MEDVIS_PYTHON_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Testing/compare_png.py"
            "${x11_png}" "${out}/render-${file}-egl.png" --max-rmse 0 --max-error 0)
  set_tests_properties(MedVis.Render.${t}XEqualsEGL PROPERTIES LABELS "render;x11;image"
    FIXTURES_REQUIRED "medvis_render_${t}_x11;medvis_render_${t}_egl"
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${MEDVIS_PYTHON_SITE}")
endforeach()
medvis_render_test(CTBone
  MATCH "modality CT" "preset: CT-Bone, composite" "loading ct-wholebody-tcga-thca \\[.*\\]"
  CHECKS --requires "${ct}"
         --compare "${out}/render-ct-bone.png" "${MEDVIS_BASELINE_DIR}/MedVisRenderCTBone.png"
  ARGS "${ct}" --preset ct-bone --size 200x200 --zoom 1.4 --clip 0,-45,0,0,-1,0
       -o "${out}/render-ct-bone.png")
# Issue 16's real scale: the CT stacked 8x along z in memory (--stack-z 8: 512x512x2152, 1.1 GB of
# int16, beyond GL_MAX_3D_TEXTURE_SIZE = 2048 of llvmpipe) renders with no other setting, drawn
# from 36 bricks of 256^3 at full resolution. About 20 s and 2.5 GB peak RSS here (2 cores).
# The baseline is this run's own picture (eight copies of the CT, one above the other); that the
# stack's image is right is MedVis.Python.StackedCT's check (one copy of the 8x stack against the
# 1x CT's image of the same view, within 1/255).
medvis_render_test(CTStack8
  MATCH "input: ct-wholebody-tcga-thca stacked 8x along z \\(--stack-z\\), 512x512x2152 short"
        "^bricks: 36 of 256\\^3 voxels at level 1/1, [0-9]+ texture bytes for 1128267776 voxel bytes$"
  CHECKS --requires "${ct}"
         --compare "${out}/render-ct-stack8.png" "${MEDVIS_BASELINE_DIR}/MedVisRenderCTStack8.png"
  ARGS "${ct}" --stack-z 8 --size 100x400 --zoom 3.4 -o "${out}/render-ct-stack8.png")
# 2.5 GB at its peak: never beside the other real-scale test (MedVis.Python.StackedCT).
set_tests_properties(MedVis.Render.CTStack8 PROPERTIES RESOURCE_LOCK medvis-real-scale-memory)
# Issue 16's "Done when": a real volume 4x beyond GL_MAX_3D_TEXTURE_SIZE with no setting. The CT
# reduced 4x in plane (--shrink-xy 4: each voxel the mean of 4x4, 128x128) and stacked 31x along z
# (8339 slices, 273 MB of int16): 4.07x the 2048 of llvmpipe along z, drawn from 33 bricks of
# 128x128x256 at full resolution. The line "texture limit: ..." says the ratio to the limit this
# OpenGL implementation reports; the test asserts it is at least 4 (on an implementation with a
# larger limit the volume is one texture and the test fails, saying so). About 11 s and 0.8 GB
# peak RSS here. The baseline is this run's own picture (31 skeletons, one above the other), looked
# at; that the bricked stack draws right is MedVis.TestMedVisRaycastBricking.beyond's check (the
# whole stack against the reference raycaster, a part of it against one texture within 1/255).
medvis_render_test(CTBeyond4
  MATCH "input: ct-wholebody-tcga-thca shrunk 4x in plane \\(--shrink-xy\\), stacked 31x along z \\(--stack-z\\), 128x128x8339 short"
        "^bricks: 33 of 256\\^3 voxels at level 1/1, [0-9]+ texture bytes for 273252352 voxel bytes$"
        "^texture limit: GL_MAX_3D_TEXTURE_SIZE = [0-9]+, the volume's longest axis 8339 voxels, ([4-9]|[1-9][0-9]+)\\.[0-9]+x the limit$"
  CHECKS --requires "${ct}"
         --compare "${out}/render-ct-beyond4.png" "${MEDVIS_BASELINE_DIR}/MedVisRenderCTBeyond4.png"
  ARGS "${ct}" --shrink-xy 4 --stack-z 31 --size 40x1000 --zoom 24 -o "${out}/render-ct-beyond4.png")
set_tests_properties(MedVis.Render.CTBeyond4 PROPERTIES RESOURCE_LOCK medvis-real-scale-memory)
# --shrink-xy's bad values.
medvis_render_test(ErrorBadShrink RC 3 MATCH "error: --shrink-xy \"0\": needs a factor in 1..16"
  ARGS --shrink-xy 0)
# The modality comes from the DICOM tags and picks the MR preset.
medvis_render_test(MRDefault
  MATCH "modality MR" "preset: MR-Default, composite"
  CHECKS --requires "${mr}"
  ARGS "${mr}" --size 64x64 -o "${out}/render-mr.png")

# ---- Listing, help, benchmark.
medvis_render_test(ListPresets
  MATCH "presets from .*Presets" "^Bone +CT +composite" "^CT-Bone " "^CT-Soft-Tissue " "^CT-Lung "
        "^CT-Cardiac " "^CT-MIP +CT +mip" "^MR-Default +MR " "^MR-Angio " "^Cardiac " "^GE "
        "^Grayscale " "^Muscle and Bone " "^NIH " "^Red Vessels " "^Stern "
  ARGS --list-presets)
medvis_render_test(Help MATCH "^usage: medvis-render" "Exit codes:" "--raw-geometry +show a DICOM series" ARGS --help)
medvis_render_test(Benchmark
  MATCH "^benchmark: 4 frames 64x64 mip CT-MIP: min [0-9]+\\.[0-9]+ ms, median [0-9]+\\.[0-9]+ ms, mean [0-9]+\\.[0-9]+ ms, max [0-9]+\\.[0-9]+ ms \\(first frame [0-9]+\\.[0-9]+ ms\\)$"
  CHECKS --absent "${CMAKE_CURRENT_BINARY_DIR}/medvis-render.png"
  ARGS --phantom-size 32 --size 64x64 --mode mip --benchmark 4 --quiet)
set_tests_properties(MedVis.Render.Benchmark PROPERTIES WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")

# ---- Errors: exact exit code and message. Codes: 2 usage, 3 bad value, 4 missing path,
# 5 no volume, 6 unknown preset, 7 unwritable output.
medvis_render_test(ErrorMissingPath RC 4 MATCH "error: /no/such/folder does not exist"
  ARGS /no/such/folder -o "${out}/never.png")
medvis_render_test(ErrorNoSeries RC 5 MATCH "error: no readable DICOM series in .*Presets"
  ARGS "${PROJECT_SOURCE_DIR}/Presets" -o "${out}/never.png")
medvis_render_test(ErrorNotAVolume RC 5 MATCH "error: .*README.md: not a DICOM folder"
  ARGS "${PROJECT_SOURCE_DIR}/README.md" -o "${out}/never.png")
medvis_render_test(ErrorUnknownPreset RC 6 MATCH "error: unknown preset \"NoSuchPreset\"; known: .*CT-Bone"
  ARGS --preset NoSuchPreset -o "${out}/never.png")
medvis_render_test(ErrorBadSize RC 3 MATCH "error: --size \"0x5\": needs WxH" ARGS --size 0x5)
medvis_render_test(ErrorBadSizeText RC 3 MATCH "error: --size \"12xfoo\"" ARGS --size 12xfoo)
medvis_render_test(ErrorBadWindowLevel RC 3 MATCH "error: --window-level \"abc\"" ARGS --window-level abc)
medvis_render_test(ErrorZeroWindow RC 3 MATCH "error: --window-level \"0,40\"" ARGS --window-level 0,40)
medvis_render_test(ErrorBadZoom RC 3 MATCH "error: --zoom \"-2\"" ARGS --zoom -2)
medvis_render_test(ErrorBadStackZ RC 3 MATCH "error: --stack-z \"65\": needs a repeat count in 1..64" ARGS --stack-z 65)
medvis_render_test(ErrorBadClip RC 3 MATCH "error: --clip \"1,2,3\": needs px,py,pz,nx,ny,nz" ARGS --clip 1,2,3)
medvis_render_test(ErrorZeroNormal RC 3 MATCH "the normal must not be zero" ARGS --clip 0,0,0,0,0,0)
medvis_render_test(ErrorBadMode RC 3 MATCH "error: --mode \"isosurface\"" ARGS --mode isosurface)
medvis_render_test(ErrorBadBenchmark RC 3 MATCH "error: --benchmark \"0\"" ARGS --benchmark 0)
medvis_render_test(ErrorBadBackground RC 3 MATCH "error: --background \"1,1\"" ARGS --background 1,1)
medvis_render_test(ErrorUnknownOption RC 2 MATCH "error: unknown option --frobnicate" ARGS --frobnicate)
medvis_render_test(ErrorMissingValue RC 2 MATCH "error: option --preset needs a value" ARGS --preset)
medvis_render_test(ErrorForgottenValue RC 2 MATCH "error: option --mode needs a value"
  ARGS --mode --quiet)
medvis_render_test(ErrorTwoInputs RC 2 MATCH "error: one input only" ARGS a b)
medvis_render_test(ErrorOutputFolderMissing RC 7 MATCH "error: cannot write /no/such/folder/x.png: the folder /no/such/folder does not exist"
  ARGS -o /no/such/folder/x.png)
medvis_render_test(ErrorOutputIsFolder RC 7 MATCH "error: cannot write .*: .* is a folder"
  ARGS -o "${out}")

# The installed command finds the installed presets (share/medvis/presets beside its library),
# not the source tree's.
add_test(NAME MedVis.Install.Render
  COMMAND "${MEDVIS_PYTHON_EXECUTABLE}" "${wrapper}"
          --match "presets from ${CMAKE_BINARY_DIR}/test-install/share/medvis/presets"
          --match "^CT-Bone "
          -- "${CMAKE_BINARY_DIR}/test-install/${CMAKE_INSTALL_BINDIR}/medvis-render" --list-presets)
set_tests_properties(MedVis.Install.Render PROPERTIES
  FIXTURES_REQUIRED medvis_installed LABELS "install;render")

# A user preset file: listed, applied; a bad one is refused with the file and the field named.
medvis_render_test(PresetFile MATCH "^Custom Test +any +mip +500 +250"
  ARGS --preset-file "${CMAKE_CURRENT_SOURCE_DIR}/custom-preset.json" --list-presets)
medvis_render_test(PresetFileApply MATCH "preset: Custom Test, mip, window 0..500"
  ARGS --preset-file "${CMAKE_CURRENT_SOURCE_DIR}/custom-preset.json" --preset "custom test"
       --phantom-size 32 --size 64x64 -o "${out}/render-custom.png")
medvis_render_test(ErrorBadPresetFile RC 6
  MATCH "error: cannot load presets from .*bad-preset.json: .*bad-preset.json: field opacity\\[1\\]\\[1\\]: must be in \\[0, 1\\]"
  ARGS --preset-file "${CMAKE_CURRENT_SOURCE_DIR}/bad-preset.json" --list-presets)

# ---- File inputs: the phantom written as .vti, .mha and .nhdr by make_test_volumes.py.
set(volumes "${out}/volumes")
add_test(NAME MedVis.Render.MakeVolumes
  COMMAND "${MEDVIS_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/make_test_volumes.py" "${volumes}")
set_tests_properties(MedVis.Render.MakeVolumes PROPERTIES LABELS "render"
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${MEDVIS_PYTHON_SITE}"
  FIXTURES_SETUP medvis_render_volumes)
foreach(ext IN ITEMS vti mha nhdr nii nii.gz)
  medvis_render_test(File.${ext}
    MATCH "input: phantom.${ext}, 32x32x32 short, values -1000\\.\\.1000, modality CT"
          "preset: CT-Bone, composite" "wrote "
    ARGS "${volumes}/phantom.${ext}" --size 64x64 -o "${out}/render-file-${ext}.png")
  set_tests_properties(MedVis.Render.File.${ext} PROPERTIES FIXTURES_REQUIRED medvis_render_volumes)
endforeach()
# --labels: a label map over the volume (NRRD as Slicer writes it, .vti, and NIfTI with a RAS
# qform/sform and reversed slices), each label in its colour; the files give the same picture;
# a label map on another box is refused.
foreach(ext IN ITEMS nhdr vti nii.gz)
  medvis_render_test(Labels.${ext}
    MATCH "labels: phantom-labels.${ext}, 2 labels \\(1, 2\\)" "wrote "
    CHECKS --compare "${out}/render-labels-${ext}.png" "${MEDVIS_BASELINE_DIR}/MedVisRenderLabels.png"
    ARGS "${volumes}/phantom.vti" --labels "${volumes}/phantom-labels.${ext}" --size 128x128 --zoom 1.6
         -o "${out}/render-labels-${ext}.png")
  set_tests_properties(MedVis.Render.Labels.${ext} PROPERTIES FIXTURES_REQUIRED medvis_render_volumes)
endforeach()
medvis_render_test(ErrorLabelsOtherBox RC 1 MATCH "error: rendering failed: The mask does not cover the volume's world box"
  ARGS "${volumes}/phantom.vti" --labels "${volumes}/labels-shifted.vti" --size 64x64
       -o "${out}/never.png")
set_tests_properties(MedVis.Render.ErrorLabelsOtherBox PROPERTIES FIXTURES_REQUIRED medvis_render_volumes)
medvis_render_test(ErrorLabelsTruncatedNifti RC 5
  MATCH "error: could not read a label map from .*truncated.nii.gz: .*\\(truncated\\?\\)"
  CHECKS --absent "${out}/never.png"
  ARGS "${volumes}/phantom.vti" --labels "${volumes}/truncated.nii.gz" --size 64x64
       -o "${out}/never.png")
set_tests_properties(MedVis.Render.ErrorLabelsTruncatedNifti PROPERTIES
  FIXTURES_REQUIRED medvis_render_volumes)
# --overlay (issue 19): a second volume fused over the input with its own preset and window
# (here the phantom over itself from another file, in a red preset), and its errors.
medvis_render_test(Overlay
  MATCH "overlay: phantom.mha, 32x32x32 short, preset Red Vessels, window 0..600 \\(W 600, L 300\\)"
        "wrote "
  CHECKS --compare "${out}/render-overlay.png" "${MEDVIS_BASELINE_DIR}/MedVisRenderOverlay.png"
  ARGS "${volumes}/phantom.vti" --overlay "${volumes}/phantom.mha" --overlay-preset "red vessels"
       --overlay-window 600,300 --size 128x128 --zoom 1.6 -o "${out}/render-overlay.png")
set_tests_properties(MedVis.Render.Overlay PROPERTIES FIXTURES_REQUIRED medvis_render_volumes)
# The same fusion with both inputs shaded (--shade, --overlay-shade): it renders and differs from
# the unshaded baseline (the shaded numerics: MedVis.TestMedVisRaycastOverlays.shading).
medvis_render_test(OverlayShaded
  MATCH "overlay: phantom.mha, 32x32x32 short, preset Red Vessels, window 0..600 \\(W 600, L 300\\)"
        "wrote "
  CHECKS --compare "${out}/render-overlay-shaded.png" "${MEDVIS_BASELINE_DIR}/MedVisRenderOverlay.png"
         --expect-different
  ARGS "${volumes}/phantom.vti" --overlay "${volumes}/phantom.mha" --overlay-preset "red vessels"
       --overlay-window 600,300 --shade --overlay-shade --size 128x128 --zoom 1.6
       -o "${out}/render-overlay-shaded.png")
set_tests_properties(MedVis.Render.OverlayShaded PROPERTIES FIXTURES_REQUIRED medvis_render_volumes)
medvis_render_test(ErrorOverlayAdditive RC 1
  MATCH "error: rendering failed: With overlays \\(several inputs\\): only composite, maximum and minimum"
  ARGS "${volumes}/phantom.vti" --overlay "${volumes}/phantom.mha" --mode additive --size 64x64
       -o "${out}/never.png")
set_tests_properties(MedVis.Render.ErrorOverlayAdditive PROPERTIES
  FIXTURES_REQUIRED medvis_render_volumes)
medvis_render_test(ErrorOverlayMissing RC 4 MATCH "error: /no/such/pet.nrrd does not exist"
  ARGS --overlay /no/such/pet.nrrd --size 64x64 -o "${out}/never.png")
medvis_render_test(ErrorOverlayWindowAlone RC 2
  MATCH "error: --overlay-preset, --overlay-window and --overlay-shade need --overlay FILE"
  ARGS --overlay-window 8,4 --size 64x64 -o "${out}/never.png")
medvis_render_test(ErrorLabelsMissing RC 4 MATCH "error: /no/such/labels.nrrd does not exist"
  ARGS --labels /no/such/labels.nrrd --size 64x64 -o "${out}/never.png")
medvis_render_test(ErrorCorruptFile RC 5 MATCH "error: could not read a volume from .*corrupt.mha"
  ARGS "${volumes}/corrupt.mha" --size 64x64 -o "${out}/never.png")
set_tests_properties(MedVis.Render.ErrorCorruptFile PROPERTIES FIXTURES_REQUIRED medvis_render_volumes)

# ---- True geometry by default (Testing/MedVisMakeOddSeries writes the series of a ball, fixture
# medvis_odd_series): the silhouette is measured (Testing/silhouette_roundness.py, principal axes
# ratio), round by default, visibly not with --raw-geometry. Seen from the side (azimuth 90), across
# the shear of the tilt. Through EGL (DISPLAY empty): no X server involved.
set(odd "${MEDVIS_ODD_SERIES_DIR}")
set(round 1.0 1.03)
set(not_round 1.10 100)
medvis_render_test(GeometryTilted
  MATCH "^geometry: corrected gantry tilt of 20\\.0 deg \\(slices shifted in-plane by up to 28\\.4 mm, resampled to an orthogonal 96x96x40 grid of 1x1x2 mm\\)$"
  CHECKS --roundness "${out}/geometry-tilted.png" ${round}
  ARGS "${odd}/tilted" --azimuth 90 --size 256x256 -o "${out}/geometry-tilted.png")
medvis_render_test(GeometryTiltedRaw
  MATCH "^geometry: raw slice stack \\(--raw-geometry\\): gantry tilt of 20\\.0 deg not corrected \\(raw sheared stack, in-plane error up to 28\\.4 mm\\)$"
  CHECKS --roundness "${out}/geometry-tilted-raw.png" ${not_round}
  ARGS "${odd}/tilted" --azimuth 90 --size 256x256 --raw-geometry -o "${out}/geometry-tilted-raw.png")
# The same tilt written as a tilted ImageOrientationPatient: the volume's direction matrix is
# oblique, the ball must still be round.
medvis_render_test(GeometryTiltedOblique
  MATCH "^geometry: corrected gantry tilt of 20\\.0 deg"
  CHECKS --roundness "${out}/geometry-tilted-oblique.png" ${round}
  ARGS "${odd}/tilted-oblique" --azimuth 90 --size 256x256 -o "${out}/geometry-tilted-oblique.png")
medvis_render_test(GeometryTiltedObliqueRaw
  MATCH "^geometry: raw slice stack \\(--raw-geometry\\): gantry tilt of 20\\.0 deg not corrected"
  CHECKS --roundness "${out}/geometry-tilted-oblique-raw.png" ${not_round}
  ARGS "${odd}/tilted-oblique" --azimuth 90 --size 256x256 --raw-geometry
       -o "${out}/geometry-tilted-oblique-raw.png")
medvis_render_test(GeometryUneven
  MATCH "^geometry: resampled uneven slice spacing 1\\.0-2\\.5 mm to 1\\.0 mm \\(63 -> 81 slices\\)$"
        "input: uneven, 96x96x81 short"
  CHECKS --roundness "${out}/geometry-uneven.png" ${round}
  ARGS "${odd}/uneven" --azimuth 90 --size 256x256 -o "${out}/geometry-uneven.png")
medvis_render_test(GeometryUnevenRaw
  MATCH "^geometry: raw slice stack \\(--raw-geometry\\): uneven slice spacing 1\\.0-2\\.5 mm not resampled \\(raw stack at the mean 1\\.29 mm\\)$"
        "input: uneven, 96x96x63 short"
  CHECKS --roundness "${out}/geometry-uneven-raw.png" ${not_round}
  ARGS "${odd}/uneven" --azimuth 90 --size 256x256 --raw-geometry -o "${out}/geometry-uneven-raw.png")
# With --raw-geometry the "geometry:" line replaces the reader's warning (which names its C++
# switches); by default no warning at all.
medvis_render_test(GeometryRawNoReaderWarning
  CHECKS --no-match "CorrectGantryTiltOn|warning"
  ARGS "${odd}/tilted" --size 64x64 --raw-geometry -o "${out}/geometry-tilted-small.png")
foreach(t IN ITEMS Tilted TiltedRaw TiltedOblique TiltedObliqueRaw Uneven UnevenRaw RawNoReaderWarning)
  set_tests_properties(MedVis.Render.Geometry${t} PROPERTIES
    FIXTURES_REQUIRED medvis_odd_series LABELS "render;geometry;headless"
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${MEDVIS_PYTHON_SITE};DISPLAY=")
endforeach()

# ---- Corrupted headers and truncated payloads, one of each per format (make_test_volumes.py):
# exit code 5 and the reason, never a crash. Before vtkMedVisVolumeFileReader, bad-header.nhdr
# crashed medvis-render (a printf pattern as data file) and truncated.mha and bad-header.vti were
# rendered as if nothing was wrong.
set(medvis_bad_files
  "vti.BadHeader|bad-header.vti|no Piece whose Extent is the WholeExtent"
  "mha.BadHeader|bad-header.mha|DimSize \"32 32\" \\(needs 3 numbers\\)"
  "nhdr.BadHeader|bad-header.nhdr|a list or a pattern of files is not supported"
  "vti.Truncated|truncated.vti|the compressed blocks need [0-9]+ bytes past the header but the data hold [0-9]+ bytes \\(truncated\\?\\)"
  "mha.Truncated|truncated.mha|promises 65536 bytes of samples but the file after its header holds [0-9]+ bytes \\(truncated\\?\\)"
  "nhdr.Truncated|truncated.nhdr|promises 65536 bytes of samples but the data file .*truncated.raw holds 1000 bytes \\(truncated\\?\\)"
  "nii.BadHeader|bad-header.nii|no NIfTI-1 magic"
  "nii.Truncated|truncated.nii|promises 65536 bytes of samples but the file after vox_offset holds [0-9]+ bytes \\(truncated\\?\\)"
  "nii.gz.Truncated|truncated.nii.gz|promises 65536 bytes of samples but the inflated file after vox_offset holds [0-9]+ bytes \\(truncated\\?\\)")
foreach(entry IN LISTS medvis_bad_files)
  string(REPLACE "|" ";" entry "${entry}")
  list(GET entry 0 name)
  list(GET entry 1 file)
  list(GET entry 2 reason)
  medvis_render_test(File.${name} RC 5
    MATCH "error: could not read a volume from .*${file}: .*${reason}"
    CHECKS --absent "${out}/never.png"
    ARGS "${volumes}/${file}" --size 64x64 -o "${out}/never.png")
  set_tests_properties(MedVis.Render.File.${name} PROPERTIES FIXTURES_REQUIRED medvis_render_volumes)
endforeach()

# ---- The fuzzers' findings (Testing/Data/fuzz/README.md): each crashed, hung, leaked or returned
# garbage in VTK 9.1's reader (medvis-render before the guard: abort, SIGSEGV, an endless loop, a
# rendered volume of uninitialized memory); now exit code 5 and the reason.
set(medvis_fuzz_data "${PROJECT_SOURCE_DIR}/Testing/Data/fuzz")
set(medvis_fuzz_cases
  "mha-long-key-min.mha|header line 1 holds a control character"
  "mha-long-key.mha|header line 1: \"K+\" is not a field name"
  "mha-missing-data-file-min.mha|NDims \"1\" \\(needs 2 or 3\\)"
  "mha-missing-data-file.mha|its data file .*no-such-file.raw does not exist"
  "mha-zlib-dictionary-min.mha|header line 1 holds a control character"
  "mha-zlib-dictionary.mha|the compressed data in the file after its header ask for a preset dictionary"
  "nrrd-ascii-attached.nrrd|ascii samples in the header's own file are not supported"
  "nrrd-no-fields.nrrd|no sizes field"
  "nrrd-unterminated-header.nrrd|the header's last line has no line end"
  "vti-field-data-min.vti|a VTK XML file of type \\(none\\), not ImageData"
  "vti-field-data-offset.vti|FieldData array 0 \"numbers\" \\(raw data at byte 983\\): no compressed blocks"
  "vti-field-data-tuples.vti|FieldData array 0 \"f\": the header promises 900000000 values"
  "vti-piece-extent-min.vti|a VTK XML file of type e, not ImageData"
  "vti-piece-extent.vti|no Piece whose Extent is the WholeExtent"
  "vti-zero-blocks-min.vti|not well-formed XML"
  "vti-zero-blocks.vti|FieldData array 0 \"numbers\" \\(raw data at byte 984\\): no compressed blocks, but a last block of 167772160 bytes")
foreach(entry IN LISTS medvis_fuzz_cases)
  string(REPLACE "|" ";" entry "${entry}")
  list(GET entry 0 file)
  list(GET entry 1 reason)
  medvis_render_test(Fuzz.${file} RC 5
    MATCH "error: could not read a volume from .*${file}: .*${reason}"
    CHECKS --absent "${out}/never.png"
    ARGS "${medvis_fuzz_data}/${file}" --size 64x64 -o "${out}/never.png")
  # A regression that hangs must fail, not hold the suite.
  set_tests_properties(MedVis.Render.Fuzz.${file} PROPERTIES TIMEOUT 60)
endforeach()
# The DICOM finding: a 266-byte file whose PixelPaddingValue claims 4 GiB (the reader asked DCMTK
# for a 4 GiB buffer); alone in its folder it is no readable series.
medvis_render_test(Fuzz.dicom RC 5
  MATCH "error: no readable DICOM series in .*fuzz-dicom-findings"
  CHECKS --absent "${out}/never.png"
  ARGS "${MEDVIS_DICOM_FINDINGS_DIR}" --size 64x64 -o "${out}/never.png")
set_tests_properties(MedVis.Render.Fuzz.dicom PROPERTIES FIXTURES_REQUIRED medvis_dicom_findings)
