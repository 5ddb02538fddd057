"""The mouse of the page, turned into camera moves and windowing on a Scene, for trame-rca.

What it does: implements trame-rca's RemoteControlledAreaProtocol (img_cols_rows,
process_resize_event, process_interaction_event) on a Scene, without VTK's vtkWebCore (which
trame-rca's own VtkRemoteControlledArea needs and Debian's VTK 9.1 lacks). The events are
vtk-js's (LeftButtonPress, MouseMove, ... with x, y in pixels, y up): left drag rotates,
shift+left or middle drag pans, ctrl+left drag or the wheel zooms, right drag windows as in
the Qt viewer (vtkMedVisViewerInteractorStyle: one pixel is range/size data units; right:
wider window, up: higher level). While a button is down, frames are interactive (the mapper's
level of detail); the release asks for one still frame.
What it does not: encode or send frames (trame-rca's scheduler does) or change the data.
Cost: nothing beyond the Scene's render per frame the scheduler asks for.
"""
import time

ROTATE_DEGREES_PER_PIXEL = 0.4
WHEEL_ZOOM_PER_STEP = 1.1


class SceneRemoteArea:
    def __init__(self, scene, on_frame=None, on_window_level=None, on_error=None):
        self.scene = scene
        self.on_frame = on_frame
        self.on_window_level = on_window_level
        self.on_error = on_error
        self.last_key = None
        self.last_frame = None
        self.drag = None  # (kind, last x, last y, start x, start y, start window, start level)

    # ---- RemoteControlledAreaProtocol
    @property
    def img_cols_rows(self):
        # trame-rca asks again for the same view to send it at still quality: that is an
        # encoding, not a new render.
        key = self.scene.change_key()
        if key == self.last_key and self.last_frame is not None:
            return self.last_frame
        try:
            self.scene.render()
        except Exception as e:  # a failed frame is reported in the page, the server goes on
            if self.on_error:
                self.on_error(str(e))
        self.last_key = self.scene.change_key()
        self.last_frame = self.scene.pixels()
        if self.on_frame:
            self.on_frame()
        return self.last_frame

    def process_resize_event(self, width, height):
        self.scene.resize(width, height)

    def process_interaction_event(self, event):
        kind = event.get("type", "")
        x, y = float(event.get("x", 0)), float(event.get("y", 0))
        if kind.endswith("ButtonPress"):
            button = kind[: -len("ButtonPress")]
            if button == "Left":
                if event.get("shiftKey"):
                    mode = "pan"
                elif event.get("controlKey") or event.get("ctrlKey"):
                    mode = "zoom"
                else:
                    mode = "rotate"
            elif button == "Middle":
                mode = "pan"
            elif button == "Right":
                mode = "window"
            else:
                return
            w, l = self.scene.window_level()
            self.drag = (mode, x, y, x, y, w, l)
            self.scene.set_interactive(True)
        elif kind == "MouseMove" and self.drag is not None:
            self._move(x, y)
        elif kind.endswith("ButtonRelease") and self.drag is not None:
            self._move(x, y)
            self.drag = None
            self.scene.set_interactive(False)
        elif kind == "MouseWheel":
            spin = float(event.get("spinY", event.get("deltaY", 0)) or 0)
            if spin:
                self.scene.zoom(WHEEL_ZOOM_PER_STEP ** (-spin if abs(spin) < 10 else -spin / 100))

    def _move(self, x, y):
        mode, lx, ly, sx, sy, w0, l0 = self.drag
        dx, dy = x - lx, y - ly
        self.drag = (mode, x, y, sx, sy, w0, l0)
        if mode == "rotate":
            self.scene.rotate(-dx * ROTATE_DEGREES_PER_PIXEL, -dy * ROTATE_DEGREES_PER_PIXEL)
        elif mode == "pan":
            self.scene.pan(dx, dy)
        elif mode == "zoom":
            self.scene.zoom(1.01 ** dy)
        elif mode == "window":
            width, level = window_level_after_drag(
                self.scene.data_range, self.scene.window.GetSize(), w0, l0, x - sx, y - sy)
            self.scene.set_window_level(width, level)
            if self.on_window_level:
                self.on_window_level()


def window_level_after_drag(data_range, size, start_width, start_level, dx, dy):
    """The Qt viewer's rule (vtkMedVisViewerInteractorStyle): the whole view is one data range."""
    span = max(data_range[1] - data_range[0], 1e-12)
    width = max(start_width + dx * span / max(size[0], 1), 1e-3 * span)
    level = start_level + dy * span / max(size[1], 1)
    return width, level
