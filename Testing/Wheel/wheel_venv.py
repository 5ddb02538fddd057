"""MedVis.Wheel.Install (issue 18): a fresh venv with pip's vtk==9.5.0 and the built medvis wheel.

    wheel_venv.py --venv DIR --requirements requirements/wheel-runtime.txt
                  --find-links DIST --find-links WHEELS [--find-links ...]

Makes DIR anew (`python -m venv`, its own pip from ensurepip), then installs the medvis wheel and
what it depends on with `pip install --no-index --only-binary=:all:` from the --find-links
folders only: the wheel scripts/build-wheel.sh built (build-vtk95/dist) and the pinned wheels
scripts/vtk95-sdk.sh downloaded (build-vtk95/sdk/wheels). So the test needs no network, and pip
itself resolves medvis's `vtk==9.5.0` requirement. Then checks what was installed: `pip check`,
exactly one medvis and vtk 9.5.0, our libraries beside the package with RPATH
$ORIGIN/../vtkmodules, zlib in medvis/third_party.libs, no headers or CMake files. Exits non-zero
with a message on the first failure. The renders are MedVis.Wheel.EGL / .OSMesa (render_ct.py),
which use this venv (ctest fixture medvis_wheel_venv).
"""
import argparse
import glob
import os
import shutil
import subprocess
import sys
import zipfile


def fail(message):
    sys.exit(f"ERROR: {message}")


def run(command, **kwargs):
    print("+", " ".join(command), flush=True)
    result = subprocess.run(command, **kwargs)
    if result.returncode != 0:
        fail(f"{command[0]} ... exited with {result.returncode}")
    return result


def rpath(library):
    """The DT_RUNPATH/DT_RPATH of an ELF file, read with readelf (binutils)."""
    out = subprocess.run(["readelf", "-d", library], capture_output=True, text=True, check=True)
    for line in out.stdout.splitlines():
        if "(RUNPATH)" in line or "(RPATH)" in line:
            return line.split("[", 1)[1].rstrip("]")
    return ""


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--venv", required=True)
    parser.add_argument("--requirements", required=True)
    parser.add_argument("--find-links", action="append", required=True)
    parser.add_argument("--python", default=sys.executable)
    args = parser.parse_args()

    wheels = [w for d in args.find_links for w in glob.glob(os.path.join(d, "medvis-*.whl"))]
    if len(wheels) != 1:
        fail(f"expected exactly one medvis wheel in {args.find_links}, found {wheels}: run "
             "scripts/build-wheel.sh (scripts/test.sh --vtk 9.5 does)")
    wheel = wheels[0]
    with zipfile.ZipFile(wheel) as z:
        names = z.namelist()
    print(f"wheel: {os.path.basename(wheel)}, {len(names)} files")
    for must in ("medvis/__init__.py", "medvis/third_party.libs/libz.so.1"):
        if must not in names:
            fail(f"{must} is not in the wheel")
    for pattern in (".h", ".cmake", ".a"):
        extra = [n for n in names if n.endswith(pattern)]
        if extra:
            fail(f"the wheel holds development files ({pattern}): {extra[:5]}")
    if not any(n.startswith("medvis/presets/") and n.endswith(".json") for n in names):
        fail("the wheel holds no presets (medvis/presets/*.json)")

    shutil.rmtree(args.venv, ignore_errors=True)
    run([args.python, "-m", "venv", args.venv])
    python = os.path.join(args.venv, "bin", "python")
    links = [item for d in args.find_links for item in ("--find-links", d)]
    env = dict(os.environ, PIP_DISABLE_PIP_VERSION_CHECK="1", PIP_NO_INPUT="1")
    env.pop("PYTHONPATH", None)
    run([python, "-m", "pip", "install", "-q", "--no-index", "--only-binary=:all:", *links,
         "-r", args.requirements, wheel], env=env)
    run([python, "-m", "pip", "check"], env=env)
    listing = run([python, "-m", "pip", "list", "--format=freeze"], env=env, capture_output=True,
                  text=True).stdout
    print(listing)
    if "vtk==9.5.0" not in listing.split() or not any(
            line.startswith("medvis==") for line in listing.split()):
        fail("the venv does not hold vtk==9.5.0 and medvis")

    site = subprocess.run([python, "-c", "import sysconfig; print(sysconfig.get_paths()['platlib'])"],
                          capture_output=True, text=True, env=env, check=True).stdout.strip()
    package = os.path.join(site, "medvis")
    libraries = sorted(glob.glob(os.path.join(package, "libvtkMedVis*.so*")))
    modules = sorted(glob.glob(os.path.join(package, "vtkMedVis*.so")))
    if not libraries or not modules:
        fail(f"no libraries or extension modules in {package}")
    for path in libraries + modules:
        value = rpath(path)
        print(f"{os.path.basename(path)}: RUNPATH {value}")
        if "$ORIGIN/../vtkmodules" not in value.split(":"):
            fail(f"{path} does not look for VTK in $ORIGIN/../vtkmodules (RUNPATH {value!r})")
    print(f"venv ready: {args.venv} ({len(libraries)} libraries, {len(modules)} modules)")


if __name__ == "__main__":
    main()
