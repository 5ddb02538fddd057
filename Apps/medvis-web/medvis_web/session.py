"""One viewer session: a trame server with its own Scene, for exactly one browser page.

What it does: builds the page (volume list, open by id, progress, blend mode and preset menus,
window/level readout, clip plane, screenshot, frame time), streams the Scene's frames through
trame-rca (JPEG, interactive and still quality) and answers the page's actions. A bad id, a
path outside the data folder or a corrupt file becomes a message in the page; the server goes on.
What it does not: serve several users. A trame server has one state shared by all its pages,
so launcher.py starts one session process per page (independent views, one crash cannot take
the others down); this process exits when its page has been gone for --timeout seconds.
Cost: one process (Python, VTK, one EGL context, the volume) per open page.
"""
import asyncio
import os
import sys

from trame.app import get_server
from trame.ui.vuetify3 import SinglePageWithDrawerLayout
from trame.widgets import html, rca
from trame.widgets import vuetify3 as v3
from trame_rca.schedulers import RcaImageRenderScheduler
from trame_rca.view_adapter import RcaViewAdapter

from .catalog import Catalog, CatalogError
from .remote_area import SceneRemoteArea
from .scene import BLEND_MODES, Scene, SceneError, read_volume

READY_LINE = "MEDVIS-WEB-SESSION-READY port="


class CountingAdapter(RcaViewAdapter):
    """trame-rca's view adapter that also counts what it streams (bytes per frame)."""

    def __init__(self, *args, on_push=None, **kwargs):
        super().__init__(*args, **kwargs)
        self.on_push = on_push

    def push(self, content, meta):
        super().push(content, meta)
        if content is not None and self.on_push:
            self.on_push(len(content), meta)


class Session:
    def __init__(self, server, data_dir, size=(512, 512)):
        self.server = server
        self.state, self.ctrl = server.state, server.controller
        self.catalog = Catalog(data_dir)
        self.scene = Scene(*size)
        self.remote = SceneRemoteArea(self.scene, on_frame=self.on_frame,
                                      on_window_level=self.on_window_level,
                                      on_error=self.show_error)
        self.view = None
        self.adapter = None
        self.loading_task = None
        self.last_key = None
        s = self.state
        s.volumes = self.catalog.items()
        s.volume_id = next((v["id"] for v in s.volumes if "wholebody" in v["id"]),
                           s.volumes[0]["id"] if s.volumes else "")
        s.loaded = ""
        s.loading = False
        s.progress = 0
        s.error = ""
        s.blend_modes = BLEND_MODES
        s.blend = "composite"
        s.presets = self.scene.preset_names()
        s.preset = ""
        s.wl_text = ""
        s.clip_enabled = False
        s.clip_axis = "y"
        s.clip_position = 50
        s.clip_mode = "keep"
        s.clip_text = "no clip plane"
        s.frame_text = "no frame yet"
        s.frame_count = 0
        s.frame_ms = 0
        s.stream_frames = 0
        s.stream_bytes = 0
        s.stream_last_bytes = 0
        s.stream_text = ""
        s.change("blend")(self.on_blend)
        s.change("preset")(self.on_preset)
        s.change("clip_enabled", "clip_axis", "clip_position", "clip_mode")(self.on_clip)
        self.ctrl.on_server_ready.add(self.on_ready)
        server.trigger("open_volume")(self.open_volume)
        server.trigger("screenshot")(self.screenshot)
        server.trigger("reset_view")(self.reset_view)
        self.build_ui()

    # ---- page
    def build_ui(self):
        with SinglePageWithDrawerLayout(self.server, full_height=True) as layout:
            layout.title.set_text("MedVis Web")
            with layout.toolbar:
                v3.VSpacer()
                html.Span("{{ frame_text }}", id="medvis-frame", classes="text-caption mr-4")
            with layout.drawer as drawer:
                drawer.width = 320
                with html.Div(classes="pa-3 d-flex flex-column", style="gap: 8px"):
                    html.Label("Volume", classes="text-subtitle-2")
                    with html.Select(v_model=("volume_id",), id="medvis-volume",
                                     style="border: 1px solid #999; padding: 2px"):
                        html.Option("{{ v.title }}", v_for="v in volumes", key="v.id",
                                    value=("v.id",))
                    html.Input(v_model=("volume_id",), id="medvis-volume-id",
                               style="border: 1px solid #999; padding: 2px",
                               placeholder="id (path in the data folder)")
                    v3.VBtn("Open", id="medvis-open", click=(self.open_volume, "[volume_id]"),
                            disabled=("loading",), color="primary", size="small")
                    v3.VProgressLinear(id="medvis-progress", v_show="loading",
                                       model_value=("progress",), height=18, color="primary",
                                       children=["loading {{ Math.round(progress) }}%"])
                    html.Div("{{ loaded }}", id="medvis-loaded", classes="text-caption")
                    v3.VAlert("{{ error }}", id="medvis-error", v_show="error", type="error",
                              density="compact")
                    html.Label("Blend mode", classes="text-subtitle-2")
                    with html.Select(v_model=("blend",), id="medvis-blend",
                                     style="border: 1px solid #999; padding: 2px"):
                        html.Option("{{ m }}", v_for="m in blend_modes", key="m", value=("m",))
                    html.Label("Preset", classes="text-subtitle-2")
                    with html.Select(v_model=("preset",), id="medvis-preset",
                                     style="border: 1px solid #999; padding: 2px"):
                        html.Option("{{ p }}", v_for="p in presets", key="p", value=("p",))
                    html.Div("{{ wl_text }}", id="medvis-wl", classes="text-body-2")
                    html.Div("right-drag: window/level, left: rotate, shift+left or middle: "
                             "pan, wheel or ctrl+left: zoom", classes="text-caption")
                    with html.Label(classes="text-subtitle-2"):
                        html.Input(type="checkbox", v_model=("clip_enabled",), id="medvis-clip")
                        html.Span(" Clip plane")
                    with html.Div(classes="d-flex", style="gap: 8px"):
                        with html.Select(v_model=("clip_axis",), id="medvis-clip-axis",
                                         style="border: 1px solid #999"):
                            for axis, text in (("x", "x (R-L)"), ("y", "y (A-P)"),
                                               ("z", "z (F-H)")):
                                html.Option(text, value=axis)
                        with html.Select(v_model=("clip_mode",), id="medvis-clip-mode",
                                         style="border: 1px solid #999"):
                            html.Option("keep", value="keep")
                            html.Option("cut away", value="cut-away")
                    html.Input(type="range", min=0, max=100, step=1, id="medvis-clip-position",
                               v_model_number=("clip_position",))
                    html.Div("{{ clip_text }}", id="medvis-clip-text", classes="text-caption")
                    with html.Div(classes="d-flex", style="gap: 8px"):
                        v3.VBtn("Screenshot", id="medvis-screenshot", size="small",
                                click="utils.download('medvis-web.png', "
                                      "trigger('screenshot'), 'image/png')")
                        v3.VBtn("Reset view", id="medvis-reset", size="small",
                                click=(self.reset_view,))
                    html.Div("{{ stream_text }}", id="medvis-stream", classes="text-caption")
                    # The counters as numbers, for scripts (bench/web.py).
                    with html.Div(id="medvis-stats", style="display: none"):
                        for key in ("stream_frames", "stream_bytes", "stream_last_bytes",
                                    "frame_count", "frame_ms"):
                            html.Span(f"{{{{ {key} }}}}", id=f"medvis-{key}")
            layout.footer.hide()
            # v-main pads itself for the bar and the drawer: border-box height is the view's.
            layout.content.style = "height: 100vh"
            with layout.content:
                # The area's size (CSS pixels x device ratio) is the render window's size.
                with html.Div(id="medvis-view",
                              style="position: relative; width: 100%; height: 100%; "
                                    "background: black; overflow: hidden",
                              oncontextmenu="return false"):
                    self.view = rca.RemoteControlledArea(
                        name="view", display="image", send_mouse_move=True)

    # ---- life cycle
    def on_ready(self, **_):
        scheduler = RcaImageRenderScheduler(self.remote, target_fps=30.0, interactive_quality=60,
                                            still_quality=92, rca_encoder="jpeg")
        self.adapter = CountingAdapter(self.remote, self.view.name, scheduler=scheduler,
                                       on_push=self.on_push)
        self.view.add_view_handler(self.adapter)
        print(f"{READY_LINE}{self.server.port}", flush=True)

    def schedule_render(self):
        if self.adapter is not None:
            self.adapter.schedule_render()

    # ---- actions
    def show_error(self, text):
        with self.state:
            self.state.error = text

    def open_volume(self, item_id=None):
        item_id = self.state.volume_id if item_id is None else item_id
        if self.state.loading:
            return
        try:
            path, kind = self.catalog.resolve(item_id)
        except CatalogError as e:
            self.state.error = str(e)
            return
        self.state.error = ""
        self.state.loading = True
        self.state.progress = 0
        self.loading_task = asyncio.ensure_future(self._load(path, kind, item_id))

    async def _load(self, path, kind, item_id):
        loop = asyncio.get_running_loop()

        def progress(fraction):
            loop.call_soon_threadsafe(self._set_progress, fraction)

        try:
            files = self.catalog.dicom_files(path) if kind == "dicom" else None
            image, modality, text = await loop.run_in_executor(
                None, read_volume, path, kind, progress, files)
            self.scene.set_image(image, modality)
            with self.state:
                self.state.loaded = text
                self.state.presets = self.scene.preset_names(modality)
                self.state.preset = self.scene.preset
                self.state.blend = self.scene.blend_mode()
                self.state.clip_enabled = False
                self.update_wl_text()
                self.update_clip_text()
        except (SceneError, OSError) as e:
            with self.state:
                self.state.error = str(e)
        except Exception as e:  # never let a bad file take the session down
            with self.state:
                self.state.error = f"could not open {item_id}: {type(e).__name__}: {e}"
        finally:
            with self.state:
                self.state.loading = False
            self.schedule_render()

    def _set_progress(self, fraction):
        with self.state:
            self.state.progress = max(0.0, min(100.0, 100.0 * fraction))

    def on_blend(self, blend, **_):
        if self.scene.image is None or blend == self.scene.blend_mode():
            return
        try:
            self.scene.set_blend_mode(blend)
        except SceneError as e:
            self.state.error = str(e)
        self.schedule_render()

    def on_preset(self, preset, **_):
        if self.scene.image is None or not preset or preset == self.scene.preset:
            return
        try:
            self.scene.apply_preset(preset)
            self.state.blend = self.scene.blend_mode()
            self.update_wl_text()
        except SceneError as e:
            self.state.error = str(e)
        self.schedule_render()

    def on_clip(self, clip_enabled, clip_axis, clip_position, clip_mode, **_):
        if clip_axis not in ("x", "y", "z") or clip_mode not in ("keep", "cut-away"):
            self.state.error = "unknown clip plane setting"
            return
        try:
            position = min(1.0, max(0.0, float(clip_position) / 100.0))
        except (TypeError, ValueError):
            position = 0.5
        self.scene.set_clip(enabled=bool(clip_enabled), axis=clip_axis, position=position,
                            mode=clip_mode)
        self.update_clip_text()
        self.schedule_render()

    def update_clip_text(self):
        if not self.scene.clip["enabled"] or self.scene.image is None:
            self.state.clip_text = "no clip plane"
            return
        origin, normal = self.scene.clip_origin_normal()
        self.state.clip_text = ("plane through ({:.4f}, {:.4f}, {:.4f}) mm, normal ({:g}, {:g}, "
                                "{:g}), {}").format(*origin, *normal, self.scene.clip["mode"])

    def reset_view(self):
        if self.scene.image is not None:
            self.scene.reset_camera()
        self.schedule_render()

    def screenshot(self):
        png = self.scene.png()
        return self.server.protocol.addAttachment(png)

    # ---- feedback
    def update_wl_text(self):
        w, l = self.scene.window_level()
        self.state.wl_text = f"W {w:.1f} L {l:.1f}"

    def on_window_level(self):
        with self.state:
            self.update_wl_text()

    def on_frame(self):
        factor, grid = self.scene.lod()
        kind = "interactive" if self.scene.interactive else "still"
        w, h = self.scene.window.GetSize()
        with self.state:
            self.state.frame_count = self.scene.frames
            self.state.frame_ms = round(self.scene.last_frame_ms, 1)
            self.state.frame_text = (f"{kind} frame {self.scene.last_frame_ms:.0f} ms, {w}x{h}, "
                                     f"step x{factor:.2f}, grid {grid:g}")

    def on_push(self, size, meta):
        with self.state:
            self.state.stream_frames += 1
            self.state.stream_bytes += size
            self.state.stream_last_bytes = size
            self.state.stream_text = (f"streamed {self.state.stream_frames} frames, last "
                                      f"{size / 1024:.1f} KiB ({meta.get('type', '')})")


def main(argv=None):
    server = get_server(client_type="vue3")
    server.cli.add_argument("--data", required=True, help="the data folder")
    args, _ = server.cli.parse_known_args(argv)
    Session(server, args.data)
    server.start(open_browser=False, show_connection_info=False)


if __name__ == "__main__":
    sys.exit(main())
