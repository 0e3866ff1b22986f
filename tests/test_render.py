"""Headless rendering (``ridesim render``): mp4, PNG frames, a still, errors. Low resolution, short runs."""
from __future__ import annotations

import io
import json
from pathlib import Path

import imageio.v2 as iio2
import imageio.v3 as iio3
import numpy as np
import pytest

from ridesim.reports import render
from ridesim.ride.run import RunSpec

ROOT = Path(__file__).resolve().parents[1]

SHORT = RunSpec(duration_s=0.3, settle_s=0.1)  # front wheels meet the 5 m cleat at 0.45 s: not in here
SMALL = dict(width=160, height=90)


def _left_over(folder):
    return [p.name for p in folder.iterdir() if p.name.startswith(".")]


def test_frame_times_count_and_spacing():
    spec = render.RenderSpec(fps=20)
    assert list(render.frame_times(0.3, spec, "mp4")) == pytest.approx([0, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3])
    slow = render.frame_times(0.3, render.RenderSpec(fps=20, slowmo=4), "mp4")  # 4x slower: every 12.5 ms
    assert len(slow) == 25 and slow[1] == pytest.approx(0.0125) and slow[-1] == pytest.approx(0.3)
    assert list(render.frame_times(0.3, render.RenderSpec(at_s=0.2), "png")) == [0.2]


def test_progress_bar_quiet_off_a_terminal_drawn_on_one():
    off = io.StringIO()
    bar = render.Progress(20, "rendering x.mp4", stream=off)
    for _ in range(20):
        bar.update()
    bar.close()
    assert off.getvalue() == ""  # a log file or pipe gets no bar

    class Terminal(io.StringIO):
        def isatty(self):
            return True

    on = Terminal()
    bar = render.Progress(20, "rendering x.mp4", stream=on)
    for _ in range(20):
        bar.update()
    bar.close()
    last = on.getvalue().replace("\r", "\n").strip().splitlines()[-1]
    assert last.startswith("rendering x.mp4") and "20/20" in last and "frame" in last


def test_output_kind_by_suffix(tmp_path):
    assert render.output_kind(tmp_path / "a.mp4") == "mp4"
    assert render.output_kind(tmp_path / "a.GIF") == "gif"
    assert render.output_kind(tmp_path / "a.png") == "png"
    assert render.output_kind(tmp_path / "frames") == "frames"
    assert render.output_kind(tmp_path) == "frames"
    with pytest.raises(render.RenderError, match="unknown suffix"):
        render.output_kind(tmp_path / "a.avi")


def test_mp4_decodes_with_expected_frames_and_motion(builtin, tmp_path):
    out = tmp_path / "run.mp4"
    res = render.render_run(builtin, SHORT, out, render.RenderSpec(fps=20, **SMALL), progress=False)
    assert res.backend in render.BACKENDS and res.kind == "mp4"
    assert res.frames == 7  # floor(0.3 s * 20 fps) + 1 (t = 0 included)
    reader = iio2.get_reader(out, format="FFMPEG")
    try:
        assert reader.get_meta_data()["fps"] == pytest.approx(20.0)
        frames = [np.asarray(f) for f in reader]
    finally:
        reader.close()
    assert len(frames) == 7
    assert all(f.shape == (90, 160, 3) for f in frames)
    assert frames[0].std() > 5.0  # a picture, not a blank frame
    # the camera tracks the car while the road (1 m checker) slides under it and the wheels turn
    diff = np.abs(frames[-1].astype(float) - frames[0].astype(float)).mean()
    assert diff > 1.0
    assert _left_over(tmp_path) == []  # no temporary files left beside the output


def test_png_frames_folder_replaces_previous_frames(builtin, tmp_path):
    out = tmp_path / "frames"
    spec = render.RenderSpec(fps=10, slowmo=2, camera="three_quarter", **SMALL)  # 0.3 s * 10 * 2 -> 7 frames
    res = render.render_run(builtin, SHORT, out, spec, progress=False)
    names = sorted(p.name for p in out.iterdir())
    assert res.kind == "frames" and res.frames == 7
    assert names == [f"frame_{k:05d}.png" for k in range(7)]
    first, last = iio3.imread(out / names[0]), iio3.imread(out / names[-1])
    assert first.shape == (90, 160, 3)
    assert np.abs(last.astype(float) - first.astype(float)).mean() > 1.0
    # a second render into the same folder replaces the frames (fewer now), atomically
    render.render_run(builtin, SHORT, out, render.RenderSpec(fps=10, **SMALL), progress=False)
    assert sorted(p.name for p in out.iterdir()) == [f"frame_{k:05d}.png" for k in range(4)]
    assert _left_over(tmp_path) == []
    # a folder holding anything else is not ours to replace
    (out / "notes.txt").write_text("keep me")
    with pytest.raises(render.RenderError, match="other than frame"):
        render.render_run(builtin, SHORT, out, render.RenderSpec(fps=10, **SMALL), progress=False)
    assert (out / "notes.txt").read_text() == "keep me"


def test_bad_options_fail_before_rendering(builtin, tmp_path):
    with pytest.raises(render.RenderError, match="even width and height"):
        render.render_run(builtin, SHORT, tmp_path / "a.mp4", render.RenderSpec(width=161, height=90))
    with pytest.raises(render.RenderError, match="--camera"):
        render.RenderSpec(camera="top")
    with pytest.raises(render.RenderError, match="--slowmo"):
        render.RenderSpec(slowmo=0.0)
    for bad in (0.0, -1.0, float("nan"), float("inf"), True, "2"):
        with pytest.raises(render.RenderError, match="--exaggerate"):
            render.RenderSpec(exaggerate=bad)
    with pytest.raises(render.RenderError, match="--overlay"):
        render.RenderSpec(overlay="most")
    with pytest.raises(render.RenderError, match="--at"):
        render.render_run(builtin, SHORT, tmp_path / "a.mp4", render.RenderSpec(at_s=0.1))
    assert list(tmp_path.iterdir()) == []


def test_cli_render_still_json(cli, tmp_path):
    r = cli("render", "-o", "still.png", "--duration", "0.3", "--at", "0.2", "--width", "160", "--height", "90",
            "--json", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    info = json.loads(r.stdout)
    assert info["format"] == "png" and info["frames"] == 1 and info["sim_time_s"] == pytest.approx(0.2)
    assert info["backend"] in render.BACKENDS
    assert f"OpenGL: {info['backend']}" in r.stderr  # says which backend it used
    for key in ("output", "format", "frames", "width", "height", "fps", "slowmo", "camera", "backend", "gl_renderer",
                "sim_time_s", "setup_s", "loop_s", "render_fps"):  # the keys before [R] stay
        assert key in info, key
    assert info["overlay"] == "full" and info["exaggerate"] == 1.0 and info["compare"] is None
    assert iio3.imread(tmp_path / "still.png").shape == (90, 160, 3)


# --- the car, the road, the overlay, two cars (issue [R]) ---------------------------------
CLEAT_AT_S = 0.45  # the front wheels of the built-in car meet the 5 m cleat at 40 km/h


def _orange(img):
    """Pixels of the cleat's colour (visuals.CLEAT_RGBA, lit)."""
    r, g, b = (img[..., k].astype(int) for k in range(3))
    return (r > 150) & (r - b > 100) & (g > 0.35 * r) & (g < 0.8 * r)


def test_still_at_the_cleat_draws_the_cleat_and_the_overlay(builtin, tmp_path):
    from ridesim.reports import overlay

    spec = dict(width=320, height=180, at_s=CLEAT_AT_S)
    run = RunSpec(duration_s=0.5, settle_s=0.1)
    far = RunSpec(road="bar:height_mm=10,position_m=60", duration_s=0.5, settle_s=0.1)  # the same car, no cleat in view
    shots = {}
    for name, rs, ov in (("full", run, "full"), ("none", run, "none"), ("far", far, "none")):
        render.render_run(builtin, rs, tmp_path / f"{name}.png", render.RenderSpec(overlay=ov, **spec), progress=False)
        shots[name] = iio3.imread(tmp_path / f"{name}.png")
    # the cleat: its colour under the wheels only when the cleat is there
    assert _orange(shots["none"]).sum() >= _orange(shots["far"]).sum() + 8
    # the overlay: the strip chart along the bottom and the text box top left are drawn over the scene
    chart = slice(180 - int(round(overlay.CHART_FRACTION * 180)), 180)
    full, bare = shots["full"].astype(int), shots["none"].astype(int)
    assert np.abs(full[chart] - bare[chart]).mean() > 20
    assert np.abs(full[:20, :60] - bare[:20, :60]).mean() > 20
    z_trace = np.all(np.abs(full[chart] - overlay.Z_RGB) < 40, axis=-1)
    x_trace = np.all(np.abs(full[chart] - overlay.X_RGB) < 40, axis=-1)
    assert z_trace.sum() > 20 and x_trace.sum() > 20  # both accelerations plotted
    above = slice(chart.start - 40, chart.start - 5)  # between the text box and the chart: the scene alone
    assert np.abs(full[above, 100:] - bare[above, 100:]).max() == 0


def test_overlay_running_mean_ends_at_simulates_rmsi(builtin):
    from ridesim.reports import overlay
    from ridesim.ride import run as ride

    res = ride.simulate(builtin, SHORT)
    tr = overlay.trace(res, "car", "road")
    assert tr.mean_z[-1] == pytest.approx(res.rmsi_means()["driver"], rel=1e-12)
    assert tr.mean_x[-1] == pytest.approx(res.rmsi_means(axis=0)["driver"], rel=1e-12)
    assert np.all(np.isnan(tr.mean_z[tr.t < SHORT.settle_s - 1e-9]))
    assert tr.acc_z == pytest.approx(res.acc["driver"][:, 2])


def test_render_runs_the_run_simulate_runs(builtin, tmp_path):
    from ridesim.ride import run as ride

    times = render.frame_times(SHORT.duration_s, render.RenderSpec(fps=20), "mp4")
    sc = render.scene(builtin, SHORT, times, "car")
    assert sc.result.rmsi_means() == ride.simulate(builtin, SHORT).rmsi_means()  # bitwise: the same run
    assert np.abs(sc.states[:, 0] - times).max() <= 0.5 * sc.model.opt.timestep + 1e-12  # frame k shows t_k


def test_two_cars_share_one_clock(builtin, tmp_path):
    """Different time steps (rigid ring 0.8 ms, envelope 0.5 ms): each frame shows both at its time."""
    from ridesim.vehicle import reader as vehicle

    other = vehicle.load(ROOT / "docs/examples/sla_sedan.toml")
    times = render.frame_times(0.3, render.RenderSpec(fps=30), "mp4")
    a, b = (render.scene(v, SHORT, times, v.name) for v in (builtin, other))
    assert a.model.opt.timestep != b.model.opt.timestep
    for sc in (a, b):
        assert np.abs(sc.states[:, 0] - times).max() <= 0.5 * sc.model.opt.timestep + 1e-12


def test_cli_compare_doubles_the_width_and_labels_both(cli, tmp_path):
    r = cli("render", "--compare", ROOT / "docs/examples/sla_sedan.toml", "-o", "c.png", "--duration", "0.3",
            "--at", "0.2", "--width", "160", "--height", "90", "--overlay", "none", "--json", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    info = json.loads(r.stdout)
    assert info["width"] == 320 and info["height"] == 90 and info["overlay"] == "none"
    assert info["compare"] == ["paper-sedan", "sla-sedan"]
    img = iio3.imread(tmp_path / "c.png").astype(int)
    assert img.shape == (90, 320, 3)
    for half in (img[:, :160], img[:, 160:]):  # each half's label: light text on a dark box, top left
        box = half[:10, :40]
        assert (box.sum(-1) < 300).mean() > 0.5 and (box.min(-1) > 180).sum() >= 3


def test_body_deformation_is_the_blend_of_its_points_times_n(builtin):
    """Every body point moved by the same d relative to the chassis: each shell vertex moves N d."""
    import mujoco

    times = np.array([0.0])
    sc = render.scene(builtin, SHORT, times, "car")
    m = sc.model
    backend, ctx, _ = render.open_gl(64, 64)
    try:
        fr = render.FrameRenderer(m, 64, 64, "side", exaggerate=50.0)
        d = mujoco.MjData(m)
        mujoco.mj_setState(m, d, sc.states[0], mujoco.mjtState.mjSTATE_FULLPHYSICS)
        mid, a, nv, base, rot, idx, w = fr.deform.meshes[0]
        flex = [j for j in range(m.njnt) if m.jnt_bodyid[j] in set(fr.deform.points)]
        assert flex and all(m.jnt_type[j] == mujoco.mjtJoint.mjJNT_SLIDE and m.jnt_axis[j][2] == 1 for j in flex)
        mujoco.mj_kinematics(m, d)
        fr.deform.set_rest(d)  # the settled start: no deflection drawn
        fr.deform.apply(d)
        assert np.abs(m.mesh_vert[a:a + nv] - base).max() < 1e-6
        for j in flex:
            d.qpos[m.jnt_qposadr[j]] += 0.001  # 1 mm up, all of them
        mujoco.mj_kinematics(m, d)
        fr.deform.apply(d)
        moved = (m.mesh_vert[a:a + nv] - base) @ rot.T  # back into the body frame
        assert moved[:, 2] == pytest.approx(np.full(nv, 0.05), abs=1e-6)  # 50 x 1 mm
        assert np.abs(moved[:, :2]).max() < 1e-6
        fr.close()
    finally:
        ctx.free()


# --- a user's body mesh and bad input --------------------------------------------------------
def _box_stl(path, extents_mm, centre_mm):
    import trimesh

    box = trimesh.creation.box(extents=extents_mm)
    box.apply_translation(centre_mm)
    box.export(path)


def _with_mesh(exported_text, folder, mesh="body.stl", units=None):
    extra = f'\n[body.visual]\nmesh = "{mesh}"\n' + (f'units = "{units}"\n' if units else "")
    path = folder / "car.toml"
    path.write_text(exported_text + extra)
    return path


def test_user_mesh_is_the_shell_in_its_units(exported_text, tmp_path):
    from ridesim.vehicle import reader as vehicle

    _box_stl(tmp_path / "body.stl", [4600.0, 1800.0, 1300.0], [3000.0, 0.0, 500.0])  # mm, vehicle frame
    v = vehicle.load(_with_mesh(exported_text, tmp_path))
    sc = render.scene(v, SHORT, np.array([0.0]), "car")
    m = sc.model
    g = m.geom("shell_body").id
    mid = int(m.geom_dataid[g])
    verts = m.mesh_vert[m.mesh_vertadr[mid]:m.mesh_vertadr[mid] + m.mesh_vertnum[mid]]
    assert sorted(np.ptp(verts, axis=0)) == pytest.approx([1.3, 1.8, 4.6], rel=1e-6)  # mm -> m (MuJoCo may turn it)
    assert m.geom("shell_body").pos == pytest.approx(np.array([3.0, 0.0, 0.5]), abs=1e-6)  # where the file put it
    import mujoco

    assert mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, "shell_glass") < 0  # the user's mesh only


@pytest.mark.parametrize("case, fragments", [
    ("missing", ["body.visual.mesh", "no file"]),
    ("broken", ["body.visual.mesh", "expected"]),
    ("metres", ["body.visual.mesh", "wrong units", "4500 m"]),
    ("fifo", ["body.visual.mesh", "not a regular file"]),
])
def test_bad_body_mesh_refused_in_one_line(exported_text, tmp_path, case, fragments):
    import os

    from hostile import assert_refused, files_in, run_main

    if case == "broken":
        (tmp_path / "body.stl").write_bytes(b"solid x\nfacet normal nonsense\n\x00\x01garbage")
    elif case == "metres":
        _box_stl(tmp_path / "body.stl", [4500.0, 1800.0, 1300.0], [3000.0, 0.0, 500.0])  # mm, but says m
    elif case == "fifo":
        os.mkfifo(tmp_path / "body.stl")
    car = _with_mesh(exported_text, tmp_path, units="m" if case == "metres" else None)
    before = files_in(tmp_path)
    r = run_main("render", "--vehicle", car, "-o", "x.png", "--duration", "0.3", "--width", "64", "--height", "64",
                 cwd=tmp_path)
    assert_refused(r, *fragments)
    assert files_in(tmp_path) == before


@pytest.mark.parametrize("args, fragment", [
    (["--exaggerate", "0"], "--exaggerate"), (["--exaggerate", "-3"], "--exaggerate"),
    (["--exaggerate", "nan"], "--exaggerate"), (["--overlay", "most"], "--overlay"),
    (["--compare", "missing.toml"], "missing.toml"), (["--workers", "0"], "--workers"),
    (["--compare", "pipe.toml"], "FIFO"), (["--compare", "."], "folder"),
    (["--compare", "car.toml", "--width", "4000"], "--compare doubles the width"),
])
def test_bad_render_options_refused_in_one_line(exported_text, tmp_path, args, fragment):
    import os

    from hostile import assert_refused, files_in, run_main

    if "pipe.toml" in args:
        os.mkfifo(tmp_path / "pipe.toml")
    if "car.toml" in args:
        (tmp_path / "car.toml").write_text(exported_text)
    before = files_in(tmp_path)
    r = run_main("render", "-o", "x.png", "--duration", "0.3", *args, cwd=tmp_path)
    assert_refused(r, fragment)
    assert files_in(tmp_path) == before


def test_visual_units_key_checked(exported_text, tmp_path):
    from hostile import assert_refused, run_main

    car = _with_mesh(exported_text, tmp_path, units="inch")
    assert_refused(run_main("vehicle", "check", car, cwd=tmp_path), "body.visual.units", "'mm'")


def test_road_surface_follows_the_profile_and_keeps_its_edges():
    from ridesim.model import visuals
    from ridesim import roads

    for road in (roads.Pothole(depth=0.03, length=0.4, position=5.0), roads.BarCleat()):
        v, f, tex = visuals.road_surface(road, 10.0, -2.0, 12.0)
        u = 10.0 - v[:, 0]
        track = np.where(v[:, 1] < 0, "left", "right")
        want = np.array([road.height(np.array([uu]), t)[0] for uu, t in zip(u, track)])
        assert v[:, 2] == pytest.approx(want, abs=1e-12)  # on the profile at every vertex
        assert len(v) < 300  # thinned where straight
        fine = np.arange(-2.0, 12.0, 0.0007)  # between its rows the surface is the linear interpolant
        rows = np.unique(u)
        edges = np.array([road.position, road.position + road.length])
        away = np.abs(fine[:, None] - edges[None, :]).min(axis=1) > visuals.ROAD_DX_M
        assert np.interp(fine, rows, road.height(rows, "left"))[away] == pytest.approx(
            road.height(fine, "left")[away], abs=1e-12)  # exact but within one 5 mm sample of an edge
        assert tex == pytest.approx(v[:, :2] / 2.0)
    assert roads.BarCleat().obstacles() == (((5.0, 5.01), 0.01),)
    assert roads.Pothole(depth=0.03, length=0.4).obstacles() == ()


def test_tread_tyre_is_the_tyres_size_with_grooves():
    from ridesim.model import visuals

    v, f = visuals.tread_tyre(0.3, 0.2)
    r = np.hypot(v[:, 0], v[:, 2])
    assert r.max() == pytest.approx(0.3, abs=1e-9)
    crown = r > 0.3 - 0.02
    assert np.any(np.abs(r[crown] - (0.3 - 0.006)) < 1e-9)  # the grooves, 6 mm deep
    assert np.ptp(v[:, 1]) <= 0.2 + 1e-9 and f.max() < len(v)


def test_renderer_processes_draw_the_frames_in_process_drawing_draws(builtin, tmp_path):
    spec = dict(fps=10, width=96, height=64, overlay="full")
    one = render.render_run(builtin, SHORT, tmp_path / "one", render.RenderSpec(workers=1, **spec), progress=False)
    two = render.render_run(builtin, SHORT, tmp_path / "two", render.RenderSpec(workers=2, **spec), progress=False)
    assert (one.workers, two.workers) == (1, 2) and one.frames == two.frames == 4
    for k in range(4):
        a, b = (iio3.imread(tmp_path / d / render.FRAME_PATTERN.format(k)) for d in ("one", "two"))
        assert np.array_equal(a, b), k  # in order, the same pictures


def test_report_clip_is_design_and_axiom2_side_by_side(builtin, tmp_path):
    import types

    from ridesim.reports import study_page as report
    from ridesim.vehicle import reader as vehicle

    other = vehicle.load(ROOT / "docs/examples/sla_sedan.toml")  # stands in for axiom 2
    st = types.SimpleNamespace(settings={"run": RunSpec(duration_s=0.4, settle_s=0.1).as_dict()}, vehicle=builtin,
                               axiom2=other)
    page = report.Page("x")
    written = report._clip_section(page, st, tmp_path, quick=True)
    assert written == [report.CLIP, report.CLIP.replace(".mp4", ".png")]
    reader = iio2.get_reader(tmp_path / report.CLIP, format="FFMPEG")
    try:
        frames = [np.asarray(f) for f in reader]
    finally:
        reader.close()
    assert len(frames) == 5 and frames[0].shape == (180, 640, 3)  # 0.4 s at 12 frames/s, two 320 px cars
    assert iio3.imread(tmp_path / written[1]).shape == (180, 640, 3)
    assert f"<video src='{report.CLIP}'" in page.parts[-1]


def test_vehicle_check_reads_the_body_mesh(exported_text, tmp_path):
    from hostile import assert_refused, run_main

    car = _with_mesh(exported_text, tmp_path)  # body.stl is not there
    assert_refused(run_main("vehicle", "check", car, cwd=tmp_path), "body.visual.mesh", "no file")
