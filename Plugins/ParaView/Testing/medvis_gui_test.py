"""A ctest of the ParaView plugin in the `paraview` GUI (Qt), run by /usr/bin/python3 inside one
Xvfb of its own: `paraview --dr --script=medvis_gui_script.py` loads the plugin from
PV_PLUGIN_PATH, offers "MedVis Volume" for image data, draws the head phantom with it and saves
a screenshot, which must show the volume. --dr: the user's ParaView settings are neither read nor
written. With --dicom-dir: the GUI's reader factory must offer that folder to the MedVis DICOM
Series Reader (and a folder of scripts to no reader), and a second GUI run plays File > Open on
the folder with ParaView's own test player (open_folder_in_gui below).

    medvis_gui_test.py --paraview paraview --out DIR/gui.png
"""

import argparse
import os
import subprocess
import sys
from xml.etree import ElementTree
from xml.sax.saxutils import quoteattr

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from medvis_image_compare import read, volume_pixels  # noqa: E402
from medvis_paraview_env import paraview_environment  # noqa: E402

here = os.path.dirname(os.path.abspath(__file__))
parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--paraview", default="paraview")
parser.add_argument("--out", required=True)
parser.add_argument("--paraview-pythonpath", default="")
parser.add_argument("--timeout", type=float, default=180.0)
parser.add_argument("--dicom-dir", help="a DICOM series' folder: the GUI's reader factory must "
                                        "offer it to the MedVis DICOM Series Reader (File > Open "
                                        "on a folder), and OpenDataFile must read it")
args = parser.parse_args()



def open_folder_in_gui(folder):
    """File > Open on `folder` in a second GUI run, played by ParaView's own test player
    (`--test-script` with QtTesting events, as ParaView's GUI tests do): the Open Data action,
    the folder selected in the file dialog and accepted (pqFileDialog::selectFile: the dialog's
    own OK on a selected folder), Apply, then File > Save State. The state must hold a MedVis
    DICOM Series Reader whose DirectoryName is the folder itself (pqLoadDataReaction asked the
    reader factory; a UseDirectoryName hint would have given it the folder's parent). Returns
    the failures."""
    base = os.path.splitext(args.out)[0] + "-open-folder"
    state = base + ".pvsm"
    for old in (state, base + ".xml"):
        if os.path.exists(old):
            os.remove(old)
    events = [("pqClientMainWindow/MainControlsToolbar/actionOpenData", "activate", ""),
              ("pqClientMainWindow/FileOpenDialog", "filesSelected", folder),
              ("pqClientMainWindow/propertiesDock/propertiesPanel/Accept", "activate", ""),
              ("pqClientMainWindow/menubar/menu_File", "activate", "actionFileSaveServerState"),
              ("pqClientMainWindow/FileSaveServerStateDialog", "filesSelected", state)]
    with open(base + ".xml", "w") as f:
        f.write('<?xml version="1.0" ?>\n<pqevents>\n')
        for what, command, arguments in events:
            f.write('  <pqevent object=%s command=%s arguments=%s />\n'
                    % (quoteattr(what), quoteattr(command), quoteattr(arguments)))
        f.write("</pqevents>\n")
    command = [args.paraview, "--dr", "--test-script=%s" % (base + ".xml"), "--exit"]
    print("running:", " ".join(command), flush=True)
    try:
        result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                text=True, timeout=args.timeout, env=environment)
    except subprocess.TimeoutExpired:
        return ["File > Open on the folder did not finish in %g s (a dialog waiting?)"
                % args.timeout]
    print(result.stdout, flush=True)
    if result.returncode != 0:
        return ["paraview returned %d playing File > Open on the folder" % result.returncode]
    if not os.path.exists(state):
        return ["File > Open on the folder: no state saved (%s)" % state]
    readers = [p for p in ElementTree.parse(state).iter("Proxy")
               if p.get("group") == "sources" and p.get("type") == "MedVisDICOMSeriesReader"]
    names = [e.get("value") for p in readers for prop in p.iter("Property")
             if prop.get("name") == "DirectoryName" for e in prop.iter("Element")]
    print("File > Open on %s: the state has %d MedVis DICOM Series Reader(s), DirectoryName %s"
          % (folder, len(readers), names))
    if len(readers) != 1 or [os.path.realpath(n) for n in names] != [os.path.realpath(folder)]:
        return ["File > Open on the folder did not make one MedVis DICOM Series Reader of that "
                "folder (readers %d, DirectoryName %s)" % (len(readers), names)]
    if "found no DICOM image" in result.stdout:
        return ["File > Open on the folder: the reader found no DICOM image"]
    return []


environment = paraview_environment(args.paraview_pythonpath)
environment["MEDVIS_GUI_SCREENSHOT"] = args.out
if args.dicom_dir:
    environment["MEDVIS_GUI_DICOM_DIR"] = args.dicom_dir
    environment["MEDVIS_GUI_OTHER_DIR"] = here  # a folder of scripts, no DICOM file
for old in (args.out, args.out + ".log"):
    if os.path.exists(old):
        os.remove(old)
# --script runs it in the GUI's Python once the GUI is up; the script then ends the process
# (MEDVIS_GUI_EXIT), since --script leaves the GUI open.
environment["MEDVIS_GUI_EXIT"] = "1"
command = [args.paraview, "--dr", "--script=%s" % os.path.join(here, "medvis_gui_script.py")]
print("running:", " ".join(command), flush=True)
failures = []
try:
    result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            timeout=args.timeout, env=environment)
    log = result.stdout
    print(log, flush=True)
    if result.returncode != 0:
        failures.append("paraview returned %d" % result.returncode)
except subprocess.TimeoutExpired as e:
    log = e.stdout.decode() if isinstance(e.stdout, bytes) else (e.stdout or "")
    print(log, flush=True)
    failures.append("paraview did not finish in %g s" % args.timeout)
if os.path.exists(args.out + ".log"):
    log += open(args.out + ".log").read()
    print(open(args.out + ".log").read(), flush=True)
if "medvis-gui: plugin loaded yes" not in log:
    failures.append("the GUI did not load the plugin")
if not any(line.startswith("medvis-gui: representations") and "MedVis Volume" in line
           for line in log.splitlines()):
    failures.append("\"MedVis Volume\" is not among the image data's representations")
if not any(line.startswith("medvis-gui: representation ") and "MedVis Volume" in line
           for line in log.splitlines()):
    failures.append("the display did not take the MedVis Volume representation")
if args.dicom_dir:
    lines = {line.split(":", 2)[1].strip(): line.split(":", 2)[2].strip()
             for line in log.splitlines() if line.startswith("medvis-gui: readers for")}
    if "MedVisDICOMSeriesReader" not in lines.get("readers for the DICOM folder", ""):
        failures.append("the reader factory does not offer the DICOM folder to the MedVis DICOM "
                        "Series Reader (%s)" % lines.get("readers for the DICOM folder"))
    if "MedVisDICOMSeriesReader" in lines.get("readers for a folder of scripts", "MedVis"):
        failures.append("the reader factory offers a folder without DICOM files to the MedVis "
                        "DICOM Series Reader (%s)" % lines.get("readers for a folder of scripts"))
    if not any(line.startswith("medvis-gui: OpenDataFile(folder) made MedVisDICOMSeriesReader")
               for line in log.splitlines()):
        failures.append("OpenDataFile on the DICOM folder did not make the MedVis reader")
if args.dicom_dir:
    failures += open_folder_in_gui(args.dicom_dir)
if not os.path.exists(args.out):
    failures.append("no screenshot %s" % args.out)
else:
    image = read(args.out)
    shown = volume_pixels(image)
    print("screenshot: %d of %d pixels show the volume" % (shown, image.shape[0] * image.shape[1]))
    if shown < 0.05 * image.shape[0] * image.shape[1]:
        failures.append("the screenshot shows almost nothing (%d pixels)" % shown)
for failure in failures:
    print("FAILED:", failure)
print("medvis-gui-test: %s" % ("failed" if failures else "passed"))
sys.exit(1 if failures else 0)
