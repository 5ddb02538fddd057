#!/usr/bin/env python3
"""Compares the raycasting fragment shader of two Shaders/ folders variant by variant, after the
C preprocessor (cpp -P): the code a variant really compiles. Why: a feature that must cost
nothing where it is off (e.g. shading with overlays, issue 19: unshaded fusion and single-input
frames must run what they ran before) shows here as identical token streams, or as the few
spans that differ. The files are joined as Private/vtkMedVisShaderSource.cxx joins them; the
injected constants are placeholders (the same for both sides: only the comparison counts).

    scripts/compare_shader_variants.py OLD/Shaders NEW/Shaders
    (OLD: e.g. `git archive <commit> Shaders | tar -x -C /tmp/old`)
"""
import difflib
import re
import subprocess
import sys

CONSTANTS = {
    "MEDVIS_TABLE_SIZE": "4096", "MEDVIS_PLANE_ROW": "8", "MEDVIS_GRADIENT_TABLE_SIZE": "1024",
    "MEDVIS_PLANE_ROW_SHIFT": "3", "MEDVIS_LIGHT_DIRECTIONAL": "0", "MEDVIS_LIGHT_POSITIONAL": "1",
    "MEDVIS_LIGHT_HEADLIGHT": "2", "MEDVIS_LIGHT_NO_CONE": "-2.0", "MEDVIS_PROXY_NONE": "1e30",
    "MEDVIS_CROP_MAX_SEGMENTS": "8", "MEDVIS_WORK_FRAGMENTS": "0", "MEDVIS_WORK_RAYS": "1",
    "MEDVIS_WORK_SAMPLES": "2", "MEDVIS_WORK_VISIBLE": "3", "MEDVIS_WORK_BRICKS": "4",
    "MEDVIS_WORK_LEAPS": "5", "MEDVIS_WORK_COUNT": "6",
}
BLEND_FILES = ["components", "composite", "mip", "average", "additive", "isosurface", "drr",
               "slice"]
TAGS = ["Common", "Atlas", "Mask", "Clipping", "Cropping", "Bricks", "Shading", "Pieces",
        "Overlays"]

# Variants whose code must not change with shading for several inputs, and neighbours: the
# MEDVIS_* defines of each (vtkMedVisShaderVariant::Defines).
VARIANTS = {
    "fusion-composite": ["BLEND_Composite", "BRICKS", "LEAP", "OVERLAYS 1"],
    "fusion-3-clip": ["BLEND_Composite", "CLIP_KEEP", "BRICKS", "LEAP", "OVERLAYS 3"],
    "fusion-mip": ["BLEND_MaximumIntensity", "OVERLAYS 1"],
    "single-composite-proxy": ["BLEND_Composite", "BRICKS", "LEAP", "PROXY"],
    "single-shaded-cut-go": ["BLEND_Composite", "CLIP_KEEP", "BRICKS", "LEAP", "SHADE",
                             "LIGHTS 2", "GRADIENT_OPACITY", "CUT_FACES"],
    "single-iso-shaded": ["BLEND_IsoSurface", "SHADE", "LIGHTS 1", "ISO_COUNT 1"],
    "components-shaded": ["BLEND_Composite", "SHADE", "LIGHTS 1", "COMPONENTS 2"],
}


def define_lines(names):
    lines = []
    for name in names:
        key, _, value = name.partition(" ")
        lines.append("#define MEDVIS_%s %s\n" % (key, value or "1"))
    return "".join(lines)


def assemble(shaders, variant):
    """The fragment shader of `variant` (MEDVIS_* names), preprocessed, as one token line."""
    def part(name):
        with open("%s/medvis_raycast_%s.glsl" % (shaders, name)) as f:
            return f.read()
    defines = "".join("#define %s %s\n" % kv for kv in CONSTANTS.items()) + define_lines(variant)
    source = part("fs").replace("//MEDVIS::Defines", defines, 1)
    for tag in TAGS:
        source = source.replace("//MEDVIS::" + tag, part(tag.lower()), 1)
    source = source.replace("//MEDVIS::Blend", "".join(part(n) + "\n" for n in BLEND_FILES), 1)
    source = re.sub(r"^\s*#extension.*$", "", source, flags=re.M)
    out = subprocess.run(["cpp", "-P", "-undef", "-nostdinc", "-w"], input=source,
                         capture_output=True, text=True, check=True)
    return out.stdout.split()


def main():
    old, new = sys.argv[1], sys.argv[2]
    for name, variant in VARIANTS.items():
        a, b = assemble(old, variant), assemble(new, variant)
        if a == b:
            print("%s: identical after preprocessing (%d tokens)" % (name, len(a)))
            continue
        spans = [(op, " ".join(a[i1:i2]), " ".join(b[j1:j2])) for op, i1, i2, j1, j2 in
                 difflib.SequenceMatcher(None, a, b, autojunk=False).get_opcodes()
                 if op != "equal"]
        print("%s: %d differing spans (%d against %d tokens)" % (name, len(spans), len(a), len(b)))
        for span in spans[:8]:
            print("    %s: %r -> %r" % span)


if __name__ == "__main__":
    main()
