"""Headless video of a ride run: MuJoCo's offscreen renderer to mp4, GIF, PNG frames or a still.

No screen and no GPU needed: the OpenGL context comes from EGL (default) or OSMesa, both
Mesa's software rasteriser (llvmpipe) on a machine without a GPU. ``MUJOCO_GL`` picks one
(``egl`` or ``osmesa``); unset, EGL is tried first and OSMesa after it. The backend is
chosen before PyOpenGL is first imported (it fixes its platform then), and this module
makes its own context from ``mujoco.egl`` / ``mujoco.osmesa``, so it works whatever
``mujoco`` picked when it was imported. Debian/Ubuntu packages: ``libegl1 libegl-mesa0
libgl1-mesa-dri`` for EGL, ``libosmesa6`` for OSMesa.

The run is ``simulate``'s: ``ride.prepare`` / ``ride.execute`` / ``ride.postprocess`` on the
very run model, keeping the states at the frame times; they are drawn in a render model (the
run's spec plus ``model.visuals.dress``: same state layout, visual parts only). A frame is
drawn every ``1 / (fps * slowmo)`` s of simulated time, so ``slowmo = 4`` plays four times
slower than real time; ``--compare``'s second car shares the clock (each shows its state
nearest the frame's time). Frames go through one renderer, or a pool of renderer processes
over chunks of frames, with the overlay (``overlay.py``) and the body's deflection drawn
``exaggerate`` times (``BodyDeformation``). Output by suffix: ``.mp4`` (H.264, imageio-ffmpeg's
bundled ffmpeg), ``.gif``, ``.png`` (one still at ``at_s``), or a folder (no suffix) of
``frame_00000.png`` ... Files are written atomically. docs/video.md is the user's page.
"""
from __future__ import annotations

from concurrent.futures.process import BrokenProcessPool

import importlib
import os
import sys
import time
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Iterator

import numpy as np

from ridesim.errors import UserError
from ridesim.files import atomic_path
from ridesim.reports import overlay
from ridesim.vehicle.reader import si

BACKENDS = ("egl", "osmesa")
CAMERAS = ("side", "three_quarter")
INSTALL_HINT = ("install Mesa's EGL (Debian/Ubuntu: apt-get install libegl1 libegl-mesa0 libgl1-mesa-dri) "
                "or OSMesa (apt-get install libosmesa6)")
_LIBRARY = {"egl": "libEGL", "osmesa": "libOSMesa"}
FRAME_PATTERN = "frame_{:05d}.png"
MAX_SIZE = 7680
HIDDEN_GEOM_GROUPS = (2,)  # visuals.HIDDEN_GROUP: the body's lumps, the run model's plain shell and plane
MAX_EXAGGERATE = 1e5


class RenderError(UserError):
    """Rendering cannot start or an option is out of range; the message says what to do."""


@dataclass(frozen=True)
class RenderSpec:
    """How to draw a run: image size (px), video frame rate, slow-motion factor, camera."""

    width: int = 1280
    height: int = 720
    fps: float = 30.0
    slowmo: float = 1.0
    camera: str = "side"
    at_s: float | None = None  # still (.png): the time shown; None = the end of the run
    exaggerate: float = 1.0  # the body's elastic deflection drawn this many times larger
    overlay: str = "full"  # none, basic (time, speed) or full (+ strip chart of the driver seat)
    workers: int | None = None  # renderer processes; None: default_workers

    def __post_init__(self):
        for name in ("width", "height"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or not 16 <= v <= MAX_SIZE:
                raise RenderError(f"--{name}: found {v!r}, expected a whole number of pixels in 16..{MAX_SIZE}")
        for name, lo, hi in (("fps", 1.0, 240.0), ("slowmo", 0.01, 1000.0)):
            v = getattr(self, name)
            if not (np.isfinite(v) and lo <= v <= hi):
                raise RenderError(f"--{name}: found {v!r}, expected a number in {lo:g}..{hi:g}")
        if self.camera not in CAMERAS:
            raise RenderError(f"--camera: found {self.camera!r}, expected one of {', '.join(CAMERAS)}")
        if self.at_s is not None and not (np.isfinite(self.at_s) and self.at_s >= 0):
            raise RenderError(f"--at: found {self.at_s!r}, expected a time >= 0 s")
        x = self.exaggerate
        if isinstance(x, bool) or not isinstance(x, (int, float)) or not (np.isfinite(x) and 0 < x <= MAX_EXAGGERATE):
            raise RenderError(f"--exaggerate: found {x!r}, expected a factor > 0 and <= {MAX_EXAGGERATE:g} "
                              "(1: true scale)")
        if self.overlay not in overlay.OVERLAYS:
            raise RenderError(f"--overlay: found {self.overlay!r}, expected one of {', '.join(overlay.OVERLAYS)}")
        if self.workers is not None and (isinstance(self.workers, bool) or not isinstance(self.workers, int)
                                         or not 1 <= self.workers <= 64):
            raise RenderError(f"--workers: found {self.workers!r}, expected a whole number in 1..64")


@dataclass
class RenderResult:
    path: Path
    kind: str  # mp4, gif, png (still) or frames (folder of PNGs)
    frames: int
    width: int
    height: int
    fps: float
    slowmo: float
    camera: str
    backend: str  # egl or osmesa
    gl_renderer: str  # e.g. "llvmpipe (LLVM 15.0.6, 256 bits)": Mesa on the CPU
    sim_time_s: float  # simulated time shown
    setup_s: float  # model builds, static equilibrium and the run(s) themselves
    loop_s: float  # renderers' start, drawing, overlays and encoding the frames
    overlay: str = "full"
    exaggerate: float = 1.0
    workers: int = 1  # renderer processes
    compare: list[str] | None = None  # the two cars' labels, left to right (--compare)
    first_frame_s: float = 0.0  # of loop_s: until the first frame came (renderer processes' start)
    rmsi_driver: dict[str, float] | None = None  # each car's mean RMSI z at the driver (m/s^2), as simulate
    draw_cpu_ms: float = 0.0  # CPU per frame of drawing it (state, GL, readback, overlay), all renderer threads

    @property
    def render_fps(self) -> float:
        """Frames per second of the frame loop (renderers' start, drawing, readback, encoding)."""
        return self.frames / self.loop_s if self.loop_s > 0 else float("nan")

    @property
    def steady_fps(self) -> float:
        """Frames per second after the first frame (the renderers running)."""
        dt = self.loop_s - self.first_frame_s
        return (self.frames - 1) / dt if self.frames > 1 and dt > 0 else float("nan")

    def as_json(self) -> dict:
        return {"output": str(self.path), "format": self.kind, "frames": self.frames, "width": self.width,
                "height": self.height, "fps": self.fps, "slowmo": self.slowmo, "camera": self.camera,
                "backend": self.backend, "gl_renderer": self.gl_renderer, "sim_time_s": self.sim_time_s,
                "setup_s": self.setup_s, "loop_s": self.loop_s, "render_fps": self.render_fps,
                "overlay": self.overlay, "exaggerate": self.exaggerate, "workers": self.workers,
                "steady_fps": None if np.isnan(self.steady_fps) else self.steady_fps, "compare": self.compare,
                "rmsi_mean_driver": self.rmsi_driver,
                "draw_cpu_ms_per_frame": self.draw_cpu_ms}


# --- output kinds -------------------------------------------------------------------
def output_kind(path: str | Path) -> str:
    """``mp4``, ``gif``, ``png`` (one still) or ``frames`` (a folder: no suffix) from the path."""
    p = Path(path)
    suffix = p.suffix.lower()
    if str(path).endswith(("/", os.sep)) or p.is_dir() or not suffix:
        return "frames"
    kinds = {".mp4": "mp4", ".gif": "gif", ".png": "png"}
    if suffix not in kinds:
        raise RenderError(f"output {str(path)!r}: unknown suffix {suffix!r}; expected .mp4, .gif, .png (one "
                          "still) or a folder name without a suffix (PNG frames)")
    return kinds[suffix]


# --- OpenGL context ---------------------------------------------------------------------
def _forget_opengl() -> None:
    """Drop PyOpenGL and mujoco's context modules so another platform can be imported."""
    for name in list(sys.modules):
        if name == "OpenGL" or name.startswith("OpenGL.") or name in ("mujoco.egl", "mujoco.egl.egl_ext",
                                                                        "mujoco.osmesa"):
            del sys.modules[name]


def open_gl(width: int, height: int):
    """Make a headless OpenGL context current; returns (backend, context, GL renderer string).

    Tries ``MUJOCO_GL`` if it names egl or osmesa, else egl then osmesa. Raises RenderError
    (one line, what to install) when none works.
    """
    requested = os.environ.get("MUJOCO_GL", "").strip().lower()
    order = [requested] if requested in BACKENDS else list(BACKENDS)
    # PyOpenGL fixes its platform when it is first imported; if that happened, only it can work
    fixed = os.environ.get("PYOPENGL_PLATFORM", "").lower() if "OpenGL.platform" in sys.modules else ""
    tried = []
    for name in order:
        if fixed and fixed != name:
            tried.append(f"{name}: PyOpenGL already loaded for {fixed}")
            continue
        saved = {k: os.environ.get(k) for k in ("MUJOCO_GL", "PYOPENGL_PLATFORM")}
        os.environ["MUJOCO_GL"] = name
        os.environ["PYOPENGL_PLATFORM"] = name
        ctx = None
        try:
            module = importlib.import_module(f"mujoco.{name}")
            ctx = module.GLContext(width, height)
            ctx.make_current()
            from OpenGL import GL

            info = GL.glGetString(GL.GL_RENDERER)
            renderer = info.decode(errors="replace") if info else "unknown renderer"
            return name, ctx, renderer
        except Exception as e:  # noqa: BLE001 - any failure means: try the next backend
            if isinstance(e, AttributeError) and "NoneType" in str(e):  # PyOpenGL found no library
                why = f"{_LIBRARY[name]} could not be loaded"
            else:
                why = " ".join(str(e).split()) or type(e).__name__
            tried.append(f"{name}: {why}")
            if ctx is not None:
                try:
                    ctx.free()
                except Exception:  # noqa: BLE001
                    pass
            for k, v in saved.items():
                if v is None:
                    os.environ.pop(k, None)
                else:
                    os.environ[k] = v
            if not fixed:
                _forget_opengl()
    raise RenderError(f"no headless OpenGL backend works ({'; '.join(tried)}); {INSTALL_HINT}")


# --- writers ----------------------------------------------------------------------------
def check_frames_folder(target: Path) -> None:
    """A frames folder may be new, or hold only frames of an earlier render (which it replaces)."""
    if target.exists():
        if not target.is_dir():
            raise RenderError(f"output {str(target)!r} exists and is not a folder")
        others = [p.name for p in target.iterdir() if not (p.name.startswith("frame_") and p.suffix == ".png")]
        if others:
            raise RenderError(f"output folder {str(target)!r} holds files other than frame_*.png "
                              f"(e.g. {others[0]!r}); give a new or empty folder")


@contextmanager
def _atomic_dir(target: Path) -> Iterator[Path]:
    """A staged folder that replaces ``target`` on success (a previous frames folder as a whole), all or
    nothing (:class:`ridesim.outputs.OutputPlan`)."""
    from ridesim.outputs import OutputPlan

    check_frames_folder(target)
    with OutputPlan() as plan:
        yield plan.folder(target, "output folder", replace=True)


class _Writer:
    """Frames -> the output (its kind from the suffix), written to a temporary path."""

    def __init__(self, kind: str, tmp: Path, fps: float):
        import imageio.v2 as iio2
        import imageio.v3 as iio3

        self.kind, self.tmp, self.count = kind, tmp, 0
        self._iio3 = iio3
        if kind == "mp4":
            self._w = iio2.get_writer(tmp, format="FFMPEG", mode="I", fps=fps, codec="libx264", quality=8,
                                      pixelformat="yuv420p", macro_block_size=1, ffmpeg_log_level="error",
                                      output_params=["-preset", "veryfast", "-movflags", "+faststart"])
        elif kind == "gif":
            self._w = iio3.imopen(tmp, "w", plugin="pillow", extension=".gif")
            self._duration_ms = 1000.0 / fps  # GIF stores 10 ms units
        else:
            self._w = None

    def append(self, frame: np.ndarray) -> None:
        if self.kind == "mp4":
            self._w.append_data(frame)
        elif self.kind == "gif":
            self._w.write(frame, duration=self._duration_ms, loop=0)
        elif self.kind == "frames":
            self._iio3.imwrite(self.tmp / FRAME_PATTERN.format(self.count), frame, extension=".png")
        else:  # png still: the last frame given wins
            self._iio3.imwrite(self.tmp, frame, extension=".png")
        self.count += 1

    def close(self) -> None:
        if self._w is not None:
            self._w.close()
            self._w = None


# --- progress ---------------------------------------------------------------------------
class Progress:
    """Frames drawn, as a tqdm bar on ``stream`` (stderr); see :mod:`ridesim.progress`."""

    def __init__(self, total: int, label: str = "rendering", stream=None):
        from ridesim.progress import bar

        self._bar = bar(max(int(total), 1), label, "frame", True, stream)

    def update(self, n: int = 1) -> None:
        self._bar.update(n)

    def close(self) -> None:
        self._bar.close()


# --- the run ----------------------------------------------------------------------------
def check_options(output: str | Path, run_spec, spec: RenderSpec) -> str:
    """The output's kind, after the checks that need no model or GL (RenderError otherwise)."""
    kind = output_kind(output)
    if kind == "mp4" and (spec.width % 2 or spec.height % 2):
        raise RenderError(f"mp4 (H.264, yuv420p) needs an even width and height, found {spec.width}x{spec.height}")
    if spec.at_s is not None and kind != "png":
        raise RenderError(f"--at picks the time of a .png still; {str(output)!r} is {kind} output")
    if spec.at_s is not None and spec.at_s > run_spec.duration_s + 1e-9:  # before any model or GL work
        raise RenderError(f"--at: {spec.at_s:g} s is after the end of the run ({run_spec.duration_s:g} s)")
    return kind


@dataclass
class Scene:
    """One car's run, ready to draw: its render model, the states at the frame times, the overlay's numbers."""

    label: str
    model: object  # mujoco.MjModel: the run model plus visuals.dress's parts (same state layout)
    states: np.ndarray  # (frames, full-physics state)
    controls: np.ndarray | None  # (frames, nu + 7 nmocap): the rigid rings' road anchors, else None
    trace: overlay.Trace
    result: object  # the run's RunResult (ride.postprocess): the numbers simulate gives
    rest_state: np.ndarray  # the settled start (static equilibrium): the undeflected shape for --exaggerate


def frame_times(duration_s: float, spec: RenderSpec, kind: str) -> np.ndarray:
    """Times (s) of the frames: one clock for every car (a still: at_s or the end)."""
    if kind == "png":
        return np.array([duration_s if spec.at_s is None else spec.at_s])
    return np.arange(int(np.floor(duration_s * spec.fps * spec.slowmo + 1e-9)) + 1) / (spec.fps * spec.slowmo)


def scene(vehicle, run_spec, times: np.ndarray, label: str, exaggerate: float = 1.0,
          log: Callable[[str], None] | None = None) -> Scene:
    """Run ``run_spec`` on ``vehicle`` exactly as ``simulate`` does (the same model, rollout and
    post-processing) keeping the states at ``times``, and build its render model."""
    from ridesim.model import builder, visuals
    from ridesim.ride import run as ride
    from ridesim import roads

    prep = ride.prepare(vehicle, run_spec)
    dt, n = prep.spec.timestep_s, prep.nstep
    steps = np.minimum(np.round(np.asarray(times) / dt).astype(int), n)
    keep = np.unique(steps[steps > 0])
    kept = np.empty((len(keep), prep.initial_state.size))
    sd = ride.execute(prep, keep=keep, states=kept)
    veh = run_spec.vehicle(vehicle)
    result = ride.postprocess(prep, sd, veh)
    states = np.array([prep.initial_state if k == 0 else kept[np.searchsorted(keep, k)] for k in steps])
    controls = None
    if prep.model.nmocap:  # the rigid rings' road anchors are inputs, not state
        controls = prep.control[0, np.maximum(steps - 1, 0)]
    road = prep.spec.road if isinstance(prep.spec.road, roads.Road) else roads.road_from_spec(prep.spec.road)
    behind = float(si(veh.axle("rear").design_contact_mm[0] - veh.axle("front").design_contact_mm[0]))
    spec_r, _ = builder.build(veh, ride.equilibrium(veh).preloads, road=road, speed_mps=prep.spec.speed_mps,
                              textures=True, video=True)
    visuals.dress(spec_r, veh, road, (-behind - 8.0, prep.spec.speed_mps * prep.spec.duration_s + 8.0))
    model = spec_r.compile()
    if (model.nq, model.nv, model.nu, model.nmocap) != (prep.model.nq, prep.model.nv, prep.model.nu,
                                                         prep.model.nmocap):
        raise AssertionError("the render model's state differs from the run model's")
    if log:
        log(f"{label}: ran {n} steps; render model {model.ngeom} geoms, {model.nmesh} meshes")
    tr = overlay.trace(result, label, road.describe(), exaggerate)
    return Scene(label, model, states, controls, tr, result, prep.initial_state.copy())


class BodyDeformation:
    """Draws the shell bent by ``factor`` x the body's elastic deflection (for the picture only).

    The body's points are its lumps or FE nodes (``visuals.body_point_ids``); each
    shell vertex moves by an inverse-distance-squared blend of the nearest 8's displacement relative
    to the chassis (body frame) from where they are at rest (``set_rest``: the settled
    start, so the static sag is not exaggerated), times ``factor``. Uploaded per frame.
    """

    NEAREST = 8  # body points blended per vertex

    def __init__(self, model, context, factor: float):
        import mujoco
        from scipy.spatial import cKDTree

        from ridesim.model import visuals

        self.mujoco, self.model, self.context, self.factor = mujoco, model, context, factor
        self.points = visuals.body_point_ids(model)
        self.rest = model.body_pos[self.points].copy()  # design; set_rest: the settled state
        self.meshes = []
        if factor == 1.0 or not len(self.points):
            return  # true scale: the shell rides on the chassis
        tree, k = cKDTree(self.rest), min(self.NEAREST, len(self.points))
        for name in visuals.SHELL_GEOMS:
            g = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, name)
            if g < 0:
                continue
            mid = int(model.geom_dataid[g])
            a, nv = int(model.mesh_vertadr[mid]), int(model.mesh_vertnum[mid])
            rot = np.zeros(9)
            mujoco.mju_quat2Mat(rot, model.geom_quat[g])
            rot = rot.reshape(3, 3)
            base = model.mesh_vert[a:a + nv].astype(float)
            dist, idx = tree.query(base @ rot.T + model.geom_pos[g], k=k)  # vertices in the body frame
            dist, idx = dist.reshape(nv, k), idx.reshape(nv, k)
            w = 1.0 / (dist ** 2 + 0.04) ** 2  # 0.2 m softening: a smooth field between the points
            self.meshes.append((mid, a, nv, base, rot, idx, w / w.sum(axis=1, keepdims=True)))

    def _local(self, data) -> np.ndarray:
        ch = self.model.body("chassis").id
        return (data.xpos[self.points] - data.xpos[ch]) @ data.xmat[ch].reshape(3, 3)

    def set_rest(self, data) -> None:
        """The body points' positions in ``data`` (after kinematics) are the undeflected shape."""
        self.rest = self._local(data)

    def apply(self, data) -> None:
        if not self.meshes:
            return
        disp = self._local(data) - self.rest
        for mid, a, nv, base, rot, idx, w in self.meshes:
            blend = np.einsum("vk,vkj->vj", w, disp[idx])
            self.model.mesh_vert[a:a + nv] = base + (self.factor * blend) @ rot
            self.mujoco.mjr_uploadMesh(self.model, self.context, mid)


class FrameRenderer:
    """Offscreen frames of one model from one of its cameras, on a current GL context.

    Shows the car (visuals.dress: shell, glass, seats, sensors, treaded tyres), the
    suspension's arms, struts, links and springs (tendons), the anti-roll bar, the road;
    hides geom group 2 (the run model's plain shell and plane, the body's lumps) and all
    sites. No multisampling (2.7x the time per frame on llvmpipe, measured), shadows, reflections or haze.
    """

    def __init__(self, model, width: int, height: int, camera: str, exaggerate: float = 1.0):
        import mujoco

        self.mujoco = mujoco
        self.model = model
        gl = model.vis.global_
        gl.offwidth, gl.offheight = width, height  # the frame's size: llvmpipe clears the whole buffer
        self.context = mujoco.MjrContext(model, mujoco.mjtFontScale.mjFONTSCALE_150)
        mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN, self.context)
        self.scene = mujoco.MjvScene(model, maxgeom=max(1000, 4 * model.ngeom + 4 * model.ntendon * 32))
        for flag in ("mjRND_REFLECTION", "mjRND_HAZE", "mjRND_SHADOW"):
            self.scene.flags[getattr(mujoco.mjtRndFlag, flag)] = 0
        self.option = mujoco.MjvOption()
        for g in HIDDEN_GEOM_GROUPS:
            self.option.geomgroup[g] = 0
        self.option.sitegroup[:] = 0  # hardpoint and sensor sites: the dressing marks the sensors
        self.option.flags[mujoco.mjtVisFlag.mjVIS_TENDON] = 1  # SS links, springs
        self.camera = mujoco.MjvCamera()
        self.camera.type = mujoco.mjtCamera.mjCAMERA_FIXED
        try:
            self.camera.fixedcamid = model.camera(camera).id
        except KeyError:
            raise RenderError(f"--camera: the model has no camera {camera!r}") from None
        self.rect = mujoco.MjrRect(0, 0, width, height)
        self._rgb = np.empty((height, width, 3), dtype=np.uint8)
        self.deform = BodyDeformation(model, self.context, exaggerate)

    def render(self, data) -> np.ndarray:
        mj = self.mujoco
        mj.mjr_setBuffer(mj.mjtFramebuffer.mjFB_OFFSCREEN, self.context)  # this model's buffer (--compare: two)
        self.deform.apply(data)
        mj.mjv_updateScene(self.model, data, self.option, None, self.camera, mj.mjtCatBit.mjCAT_ALL, self.scene)
        mj.mjr_render(self.rect, self.scene, self.context)
        mj.mjr_readPixels(self._rgb, None, self.rect, self.context)
        return np.flipud(self._rgb)

    def close(self) -> None:
        self.context.free()


# --- drawing frames (in this process or in a pool of renderer processes) -----------------
class _Painter:
    """Draws the frames of one or two scenes (side by side) with their overlays."""

    def __init__(self, scenes: list[Scene], times: np.ndarray, spec: RenderSpec):
        import mujoco

        from ridesim import mjlog

        mjlog.install()
        self.backend, self.ctx, self.gl_renderer = open_gl(spec.width, spec.height)
        self.mujoco, self.scenes, self.times, self.spec = mujoco, scenes, times, spec
        self.drawers = [FrameRenderer(sc.model, spec.width, spec.height, spec.camera, spec.exaggerate)
                        for sc in scenes]
        self.data = [mujoco.MjData(sc.model) for sc in scenes]
        for sc, drawer, data in zip(scenes, self.drawers, self.data):
            mujoco.mj_setState(sc.model, data, sc.rest_state, mujoco.mjtState.mjSTATE_FULLPHYSICS)
            mujoco.mj_kinematics(sc.model, data)
            drawer.deform.set_rest(data)
        self.overlays = [overlay.Overlay(spec.overlay, spec.width, spec.height, sc.trace, label=len(scenes) > 1)
                         for sc in scenes]

    def frame(self, k: int) -> np.ndarray:
        mj, out = self.mujoco, []
        for sc, drawer, data, ov in zip(self.scenes, self.drawers, self.data, self.overlays):
            mj.mj_setState(sc.model, data, sc.states[k], mj.mjtState.mjSTATE_FULLPHYSICS)
            if sc.controls is not None:
                from ridesim.ride.run import set_inputs

                set_inputs(sc.model, data, sc.controls[k])
            mj.mj_forward(sc.model, data)
            img = np.ascontiguousarray(drawer.render(data))
            ov.draw(img, float(self.times[k]))
            out.append(img)
        return out[0] if len(out) == 1 else np.concatenate(out, axis=1)

    def close(self) -> None:
        for d in self.drawers:
            d.close()
        self.ctx.free()


_WORKER: _Painter | None = None


def _worker_init(scenes, times, spec, threads: int) -> None:
    global _WORKER
    os.environ.setdefault("LP_NUM_THREADS", str(threads))  # llvmpipe's own threads per process
    _WORKER = _Painter(scenes, times, spec)


def _cpu_s() -> float:
    """CPU seconds of this process, all its threads (llvmpipe draws on several)."""
    import resource

    r = resource.getrusage(resource.RUSAGE_SELF)
    return r.ru_utime + r.ru_stime


def _worker_frames(ks: list[int]) -> tuple[list[np.ndarray], str, str, float]:
    c0 = _cpu_s()
    frames = [_WORKER.frame(k) for k in ks]
    return frames, _WORKER.backend, _WORKER.gl_renderer, _cpu_s() - c0


def default_workers(frames: int) -> int:
    """Renderer processes: one where llvmpipe's own threads already fill the cores (<= 2) or for a
    short clip (a process's start and its shaders compiled by llvmpipe cost seconds), else one per
    two cores up to 4 (each then draws on cores / processes threads). Measured on 2 loaded cores:
    a pool of 2 was slower than one process (tools/bench_render.py)."""
    cores = os.cpu_count() or 1
    return 1 if frames < 48 or cores <= 2 else min(4, cores // 2)


def _frames(scenes: list[Scene], times: np.ndarray, spec: RenderSpec, workers: int, info: dict):
    """Yield the frames in order; ``info`` gets the GL backend and renderer."""
    if workers <= 1:
        painter = _Painter(scenes, times, spec)
        info.update(backend=painter.backend, gl_renderer=painter.gl_renderer, draw_cpu_s=0.0)
        try:
            for k in range(len(times)):
                c0 = _cpu_s()
                img = painter.frame(k)
                info["draw_cpu_s"] += _cpu_s() - c0
                yield img
        finally:
            painter.close()
        return
    import multiprocessing as mp
    from concurrent.futures import ProcessPoolExecutor

    chunk = int(np.clip(len(times) // (4 * workers), 1, 8))
    batches = [list(range(a, min(a + chunk, len(times)))) for a in range(0, len(times), chunk)]
    threads = max(1, (os.cpu_count() or 1) // workers)
    with ProcessPoolExecutor(workers, mp_context=mp.get_context("spawn"), initializer=_worker_init,
                             initargs=(scenes, times, spec, threads)) as pool:
        pending = [pool.submit(_worker_frames, b) for b in batches[:2 * workers]]
        nxt = len(pending)
        info["draw_cpu_s"] = 0.0
        while pending:
            frames, backend, renderer, cpu = pending.pop(0).result()
            info.update(backend=backend, gl_renderer=renderer)
            info["draw_cpu_s"] += cpu
            if nxt < len(batches):
                pending.append(pool.submit(_worker_frames, batches[nxt]))
                nxt += 1
            yield from frames


def render_run(vehicle, run_spec, output: str | Path, spec: RenderSpec = RenderSpec(), progress: bool = True,
               log: Callable[[str], None] | None = None, label: str | None = None, compare=None,
               labels: tuple[str, str] | None = None) -> RenderResult:
    """Run ``run_spec`` on ``vehicle`` (and on ``compare``, a second Vehicle, side by side on
    the same clock) and draw it to ``output`` (kind from its suffix); ``label``: the name the
    progress bar shows (default: the output's); ``labels``: the cars' names on screen."""
    output = Path(output)
    kind = check_options(output, run_spec, spec)
    t_start = time.perf_counter()
    cars = [vehicle] if compare is None else [vehicle, compare]
    names = list(labels) if labels else [v.name for v in cars]
    times = frame_times(run_spec.duration_s, spec, kind)
    from ridesim.model import visuals

    for v in cars:
        visuals.check(v)  # a body mesh that cannot be drawn: before the runs
    scenes = [scene(v, run_spec, times, n, spec.exaggerate, log) for v, n in zip(cars, names)]
    workers = spec.workers or default_workers(len(times))
    workers = max(1, min(workers, len(times)))
    info: dict = {}
    bar = Progress(len(times), f"rendering {label or output.name}") if progress else None
    t_loop = time.perf_counter()
    try:
        with (_atomic_dir(output) if kind == "frames" else atomic_path(output)) as tmp:
            writer = _Writer(kind, tmp, spec.fps)
            try:
                for k, img in enumerate(_frames(scenes, times, spec, workers, info)):
                    if k == 0:
                        t_first = time.perf_counter()
                        if log:
                            log(f"OpenGL: {info['backend']} ({info['gl_renderer']}), {workers} renderer "
                                f"process{'es' if workers > 1 else ''}")
                    writer.append(img)
                    if bar:
                        bar.update()
            finally:
                writer.close()
                if bar:
                    bar.close()
    except (BrokenPipeError, BrokenProcessPool):  # a renderer that died, or whose GL context failed
        raise RenderError("a renderer process failed (out of memory?); try --workers 1") from None
    t_end = time.perf_counter()
    return RenderResult(output, kind, writer.count, spec.width * len(cars), spec.height, spec.fps, spec.slowmo,
                        spec.camera, info.get("backend", ""), info.get("gl_renderer", ""), float(times[-1]),
                        t_loop - t_start, t_end - t_loop, spec.overlay, spec.exaggerate, workers,
                        names if compare is not None else None, t_first - t_loop,
                        {sc.label: sc.result.rmsi_means()["driver"] for sc in scenes},
                        1e3 * info.get("draw_cpu_s", 0.0) / max(writer.count, 1))
