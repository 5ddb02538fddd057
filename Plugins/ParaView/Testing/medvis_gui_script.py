"""Run inside the `paraview` GUI (paraview --test-script=this --exit; medvis_gui_test.py drives
it): the plugin is loaded from PV_PLUGIN_PATH, "MedVis Volume" is among the image data's
representations, the head phantom is drawn with it in the GUI's render view and saved to the
PNG named by MEDVIS_GUI_SCREENSHOT. What it finds goes, one line each, to that name + ".log"
for the driver (the GUI keeps a script's prints in its own output window).
"""

import os
import sys
import traceback

# As in medvis_pvbatch_scene.py: PYTHONPATH's folders before Debian's VTK 9.1.
sys.path[:0] = [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p]

out = os.environ["MEDVIS_GUI_SCREENSHOT"]
log = open(out + ".log", "w")


def say(line):
    log.write(line + "\n")
    log.flush()


try:
    from paraview import servermanager
    import paraview.simple as pv
except Exception:
    say("medvis-gui: FAILED to import paraview: " + traceback.format_exc().replace("\n", " | "))
    raise

loaded = hasattr(servermanager.sources, "MedVisHeadPhantom")
say("medvis-gui: plugin loaded %s" % ("yes" if loaded else "no"))
if loaded:
    source = servermanager.sources.MedVisHeadPhantom(Dimensions=[64, 64, 64])
    pv.SetActiveSource(source)
    view = pv.GetActiveViewOrCreate("RenderView")
    view.OrientationAxesVisibility = 0
    # Black, so that the driver can count the volume's pixels (the GUI's palette is grey).
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    view.Background = [0.0, 0.0, 0.0]
    display = pv.Show(source, view)
    available = list(display.GetProperty("Representation").Available)
    say("medvis-gui: representations %s" % ", ".join(available))
    display.SetRepresentationType("MedVis Volume")
    pv.ColorBy(display, ("POINTS", "HU"))
    lut = pv.GetColorTransferFunction("HU")
    lut.AutomaticRescaleRangeMode = "Never"
    lut.RGBPoints = [-1000, 0.0, 0.0, 0.0, -200, 0.55, 0.25, 0.15, 300, 0.95, 0.9, 0.8,
                     1000, 1.0, 1.0, 0.95]
    pv.GetOpacityTransferFunction("HU").Points = [-1000, 0.0, 0.5, 0.0, -200, 0.0, 0.5, 0.0,
                                                  300, 0.05, 0.5, 0.0, 1000, 0.3, 0.5, 0.0]
    display.MedVisWindow = [-1000, 1000]
    say("medvis-gui: representation %s" % display.Representation)
    view.CameraPosition = [-220, -360, 140]
    view.CameraFocalPoint = [0, 0, 0]
    view.CameraViewUp = [0, 0, 1]
    pv.Render(view)
    pv.SaveScreenshot(out, view, ImageResolution=[300, 300])
    say("medvis-gui: wrote %s" % out)
    folder = os.environ.get("MEDVIS_GUI_DICOM_DIR")
    if folder:
        # What File > Open does with a folder (pqLoadDataReaction asks ParaView's reader
        # factory, as paraview.simple.OpenDataFile does): the folder must be offered to the
        # MedVis DICOM Series Reader (its ReaderFactory hint, is_directory="1"), a folder of
        # other files must not.
        try:
            factory = servermanager.vtkSMProxyManager.GetProxyManager().GetReaderFactory()
            session = servermanager.ActiveConnection.Session

            def readers(path):
                found = factory.GetReaders(path, session)
                return [found.GetString(i + 1) for i in range(0, found.GetNumberOfStrings(), 3)]
            say("medvis-gui: readers for the DICOM folder: %s" % ", ".join(readers(folder)))
            other = os.environ["MEDVIS_GUI_OTHER_DIR"]  # (no __file__ in the GUI's --script)
            say("medvis-gui: readers for a folder of scripts: %s" % ", ".join(readers(other)))
            opened = pv.OpenDataFile(folder)
            opened.UpdatePipeline()
            extent = opened.GetDataInformation().DataInformation.GetExtent()
            say("medvis-gui: OpenDataFile(folder) made %s, extent %s"
                % (opened.GetXMLName(), " ".join(str(e) for e in extent)))
        except Exception:
            say("medvis-gui: FAILED to open the DICOM folder: "
                + traceback.format_exc().replace("\n", " | "))
log.close()
if os.environ.get("MEDVIS_GUI_EXIT"):
    # Run with --script (not --test-script): the GUI would stay open; leave it now, with the
    # screenshot and the log written.
    os._exit(0)
