"""`ridesim report -o DIR`: the whole axiomatic study as one self-contained HTML page.

Every table and figure of the paper in its order (hardpoints, Tables 5/6; SDF design
matrices with their classification, Tables 8/9; new DPs, Tables 10/11 and Eqs. 7/8; the
design order, Table 12; sequential design, Figs. 5/6; body modes, Table 14; ride design
matrices, Tables 15/16; combined marks, Tables 17/18; SDF curves, Fig. 8; mean RMSI, Fig. 9),
our numbers, the paper's published results beside them where it gives any, and notes on
why they differ. Figures are PNG files beside ``index.html`` (relative links); the folder
also gets ``report.json`` (the numbers), the matrices as CSV and the axiom 1 / axiom 2
vehicles as vehicle files (``ridesim simulate --vehicle DIR/axiom2.toml`` reproduces Fig. 9).
Every file is written atomically; ``index.html`` last.

``quick=True`` is a reduced configuration for tests and a first look (about a minute on two
cores): ride runs of 1 s instead of 3 s, ride matrices over a few DPs only
(:data:`QUICK_DPS`: SDF-dominant and SDF-weak ones, carrier- and body-side), one axiom-2
iteration. Its numbers are not the study's; the page says so at the top.
"""
from __future__ import annotations

import html
import json
import platform
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ridesim import __version__, files
from ridesim.paper import combined_marks, hardpoints

QUICK_DPS = {"front": (9, 12, 13, 21), "rear": (12, 14, 19)}
QUICK_DURATION_S = 1.0
QUICK_ITER = 1

BLANK = "\u00b7"  # shown in a table cell that is blank on purpose (no mark)

CSS = """
body { font-family: system-ui, sans-serif; max-width: 1200px; margin: 1em auto; padding: 0 1em; color: #222; }
h1 { font-size: 1.6em; } h2 { border-bottom: 1px solid #ccc; padding-top: 0.6em; } h3 { margin-bottom: 0.2em; }
table { border-collapse: collapse; margin: 0.6em 0 1em; font-size: 0.85em; }
th, td { border: 1px solid #bbb; padding: 2px 6px; text-align: right; }
th { background: #eee; } td.l, th.l { text-align: left; }
td.dom { background: #ffe08a; font-weight: bold; } td.A { background: #f4a582; } td.B { background: #92c5de; }
td.C { background: #b2abd2; } td.dec { outline: 2px solid #000; } td.bad { background: #f8c0c0; }
td.good { background: #c8ecc8; }
figure { margin: 0.6em 0 1.2em; } figure img { max-width: 100%; border: 1px solid #ddd; }
figcaption { font-size: 0.85em; color: #444; } pre { background: #f6f6f6; padding: 0.5em; overflow-x: auto;
font-size: 0.8em; } .note { background: #f3f7ff; border-left: 4px solid #6a8fd8; padding: 0.4em 0.8em; }
.warn { background: #fff4e5; border-left: 4px solid #e69a28; padding: 0.4em 0.8em; } .small { font-size: 0.85em; }
"""


def log(msg: str) -> None:
    print(f"report: {msg}", file=sys.stderr, flush=True)


# --- HTML building ---------------------------------------------------------------------------
class Page:
    """A small HTML builder: text is escaped unless passed through ``raw``."""

    def __init__(self, title: str):
        self.title = title
        self.parts: list[str] = []
        self.toc: list[tuple[str, str]] = []
        self.figures: list[str] = []

    def h(self, level: int, text: str, anchor: str | None = None) -> None:
        if anchor and level == 2:
            self.toc.append((anchor, text))
        aid = f' id="{anchor}"' if anchor else ""
        self.parts.append(f"<h{level}{aid}>{html.escape(text)}</h{level}>")

    def p(self, text: str, cls: str | None = None) -> None:
        c = f' class="{cls}"' if cls else ""
        self.parts.append(f"<p{c}>{html.escape(text)}</p>")

    def raw(self, s: str) -> None:
        self.parts.append(s)

    def ul(self, items) -> None:
        self.parts.append("<ul>" + "".join(f"<li>{html.escape(i)}</li>" for i in items) + "</ul>")

    def pre(self, text: str) -> None:
        self.parts.append(f"<pre>{html.escape(text)}</pre>")

    def table(self, head, rows, caption: str | None = None, left: int = 1) -> None:
        """rows: lists of cells; a cell is text or (text, css class). Empty text shows BLANK."""
        out = ["<table>"]
        if caption:
            out.append(f"<caption class='small'>{html.escape(caption)}</caption>")
        out.append("<thead><tr>" + "".join(f"<th class='l'>{html.escape(str(h))}</th>" if k < left else
                                           f"<th>{html.escape(str(h))}</th>" for k, h in enumerate(head))
                   + "</tr></thead><tbody>")
        for row in rows:
            cells = []
            for k, c in enumerate(row):
                text, cls = (c if isinstance(c, tuple) else (c, ""))
                text = str(text) if str(text) != "" else BLANK
                classes = " ".join(x for x in (cls, "l" if k < left else "") if x)
                cells.append(f"<td class='{classes}'>{html.escape(text)}</td>" if classes else
                             f"<td>{html.escape(text)}</td>")
            out.append("<tr>" + "".join(cells) + "</tr>")
        out.append("</tbody></table>")
        self.parts.append("".join(out))

    def figure(self, src: str, caption: str) -> None:
        self.figures.append(src)
        self.parts.append(f"<figure><img src='{html.escape(src)}' alt='{html.escape(caption)}'>"
                          f"<figcaption>{html.escape(caption)}</figcaption></figure>")

    def render(self) -> str:
        toc = "<ol class='small'>" + "".join(f"<li><a href='#{a}'>{html.escape(t)}</a></li>" for a, t in self.toc) \
              + "</ol>"
        body = "\n".join(self.parts).replace("<!--TOC-->", toc)
        return (f"<!DOCTYPE html>\n<html lang='en'><head><meta charset='utf-8'><title>{html.escape(self.title)}"
                f"</title><style>{CSS}</style></head><body>\n{body}\n</body></html>\n")


def _f(x: float, fmt: str = ".4g") -> str:
    return format(float(x), fmt) if np.isfinite(x) else "-"


def _pct(new: float, old: float) -> str:
    return f"{100 * (new / old - 1):+.3f} %" if old else "-"


# --- sections ----------------------------------------------------------------------------------
def _hardpoints(page: Page, v, axle: str, table_no: int) -> None:
    ax = v.axle(axle)
    dp_pts = {name: i for i, name in enumerate(ax.template.dp_points(ax.dp_set))}
    rows = []
    for name in list(ax.template.names) + ["tyre_contact"]:
        ours = ax.hardpoints[name]
        paper, note = hardpoints.HARDPOINTS.get(axle, {}).get(name, (None, ""))
        label = ax.template.hardpoint(name).label if name in ax.template.names else "tyre contact point"
        dp = f"DP{3 * dp_pts[name] + 1}-{3 * dp_pts[name] + 3}" if name in dp_pts else "-"
        same = paper is not None and np.allclose(ours, paper)
        cells = [name, label, dp] + [_f(c, ".1f") for c in ours]
        cells += [_f(c, ".1f") for c in paper] if paper else ["-", "-", "-"]
        if paper is None:
            note = note or "not in the paper (our assumption)"
        cells.append(("same" if same else "differs", "good" if same else ("bad" if paper else "")))
        cells.append(note or "-")
        rows.append(cells)
    page.table(["hardpoint", "description", "DPs", "X ours", "Y ours", "Z ours", "X paper", "Y paper", "Z paper",
                "ours vs paper", "note"], rows, f"Table {table_no}: {ax.template.title}, right corner (mm; X "
               "rearward, Y right, Z up); the left corner mirrors it", left=2)


def _classification_rows(dm, cl, dominant):
    from ridesim.design.axiomatic import normalised

    rel = normalised(dm.matrix)
    dom = {fr: {d for d, _ in v} for fr, v in dominant.items()}
    rows = []
    for j, dp in enumerate(dm.dps):
        row = [dp]
        for i, fr in enumerate(dm.frs):
            cell = f"{cl.mark(i, j).strip()} {rel[i, j]:+.3f}"
            row.append((cell, "dom" if dp in dom.get(fr, ()) else ""))
        rows.append(row)
    return rows


def _classification(page: Page, dm, cl, dominant, caption: str) -> None:
    page.table(["DP"] + list(dm.frs), _classification_rows(dm, cl, dominant),
               caption + f". Cells: sign, X strong (>= {cl.strong:g} of the FR's largest |A_ij|), o normal "
               f"(>= {cl.normal:g}), 0 weak; the number is A_ij / max_j |A_ij|; shaded: dominant DPs (strong).")


def _sdf_section(page: Page, st, outdir: Path, axle: str, table_no: int, fd_check: float | None) -> None:
    from ridesim.reports import design_tables as design_report

    s = st.sdf[axle]
    dm = s.matrix
    page.h(3, f"Table {table_no}: SDF design matrix, {axle} axle ({s.template}), {len(dm.frs)} x {len(dm.dps)}")
    page.p("A_ij = dI_i/dDP_j (Eq. 6, 1/mm) at the design, exact (implicit-function theorem). Indices at the "
           "design (Eq. 5): " + ", ".join(f"{f} {v:.4g}" for f, v in zip(dm.frs, dm.fr_values)) + ".")
    if fd_check is not None:
        page.p(f"Cross-check: central finite differences (0.05 mm) agree with it to {fd_check:.1e} (largest "
               "relative difference over the elements above 1e-3 of their row maximum).")
    _classification(page, dm, s.classification, s.dominant, f"Table {table_no} (ours)")
    name = f"fig_sdf_matrix_{axle}.png"
    design_report.plot_matrix(outdir / name, dm, s.classification, s.dominant,
                              title=f"SDF design matrix (Eq. 6), {axle} axle, row-normalised (cf. Table {table_no})")
    page.figure(name, f"Table {table_no} as a heat map: DP rows, FR columns; boxes mark the dominant DPs.")
    page.p(f"Matrix type (Table 4): {s.matrix_type.describe()}.")
    paper = {g.fr: g for g in s.grouping.groups} if s.groups == "paper" else {}
    rows = []
    for i, fr in enumerate(dm.frs):
        ours = [d for d, _ in s.dominant[fr]]
        g = paper.get(i + 1)
        pm = [f"DP{m}" for m in g.members] if g else []
        inside = [m for m in pm if any(d.split(" ")[0] == m for d in ours)]
        rows.append([fr, ", ".join(d.split(" ")[0] for d in ours) or "-", ", ".join(pm) or "-",
                     f"{len(inside)} of {len(pm)}" if pm else "-"])
    page.table(["FR", "our dominant DPs (strong, largest first)", "paper's new-DP members for this FR (Table "
                f"{10 if axle == 'front' else 11})", "paper's among ours"], rows,
               "Dominant DPs: ours beside the paper's choice (the scan lost the paper's symbols in Tables 8/9; "
               "its shaded DPs are known only through the new DPs of Tables 10/11)")


def _new_dps_section(page: Page, st, axle: str, table_no: int) -> None:
    from ridesim.reports import design_tables as design_report

    s = st.sdf[axle]
    page.h(3, f"Table {table_no}: new DPs, {axle} axle (groups '{s.groups}')")
    rows = [[g.name, " ".join(("+" if w > 0 else "-") + f"DP{m}" for m, w in zip(g.members, g.weights)),
             f"FR{g.fr}" if g.fr else "-", g.definition or "-"] for g in s.grouping.groups]
    page.table(["new DP", "base DPs moved together (equal moves, signs)", "meant for", "definition"], rows,
               f"Table {table_no}: the paper's new DPs (the default preset; signs from the FR's row)")
    page.p(f"Matrix over the new DPs (Eq. {7 if axle == 'front' else 8}): {s.grouped_type.describe()}.")
    if s.ordering is not None:
        re_dm = s.ordering.reorder(s.grouped)
        page.pre(design_report.matrix_pattern(re_dm) + "\n\n" + design_report.matrix_numbers(re_dm))
        page.p(f"Reordered closest to lower triangular ({'exhaustive' if s.ordering.exhaustive else 'greedy'} "
               f"search): ||strict upper||_F / ||A||_F = {s.ordering.measure:.4f} of the row-normalised matrix "
               f"(0 = triangular, i.e. decoupled); smallest |diagonal| {s.ordering.min_diagonal:.3f}."
               + (" The paper reports its Eq. 7 as nearly triangular, with FR1 and FR3 coupled to DP1' and DP3'."
                  if axle == "front" else " The paper gives Eq. 8 only as a pattern; the scan loses its marks."))


def _order_section(page: Page, st) -> None:
    rows = []
    for axle in ("front", "rear"):
        s = st.sdf[axle]
        ours = list(s.order.steps) if s.order else []
        paper = list(s.paper_order)
        for k in range(max(len(ours), len(paper))):
            o = f"{ours[k][0]} <- {ours[k][1]}" if k < len(ours) else "-"
            p = paper[k] if k < len(paper) else "-"
            same = k < len(ours) and k < len(paper) and ours[k][0] == paper[k]
            rows.append([axle if k == 0 else "", k + 1, o, p, ("same" if same else "differs", "good" if same else "")])
    page.table(["axle", "step", "ours (FR <- new DP)", "paper (Table 12)", "ours vs paper"], rows,
               "Table 12: design order, ours beside the paper's", left=4)
    page.p("Our order follows from our matrices at our targets: the desired curves of Eq. 5 are unpublished "
           "(Bae, 2003), so the built-in vehicle's targets are our own choice; the order of a coupled matrix "
           "depends on them, and on the reconstructed rear hardpoints.", "note")


def _sequential_section(page: Page, st, outdir: Path, axle: str, fig_no: int) -> None:
    from ridesim.design import sdf_study as design
    from ridesim.reports import design_tables as design_report

    s = st.sdf[axle]
    r = s.result
    name = f"fig_sequential_{axle}.png"
    design_report.plot_trace(outdir / name, r, title=f"Fig. {fig_no} (ours): sequential design, {axle} axle "
                             f"({100 * r.reduction:.1f} % lower sum of indices, stop: {r.stop})")
    page.h(3, f"Fig. {fig_no}: sequential design, {axle} axle")
    page.figure(name, f"Fig. {fig_no}: each FR (Eq. 5 index) and the hardpoint moves against the iteration "
                f"(Eq. 9, strategy {r.strategy}, limits +-{r.limit_mm:g} mm).")
    rows = [[st_.iteration] + [f"{v:.4g}" for v in st_.fr] + [f"{st_.merit:.4g}",
                                                               "-" if st_.iteration == 0 else f"{st_.alpha:.3g}"]
            for st_ in r.steps]
    page.table(["iteration"] + list(r.frs) + ["sum", "step"], rows, "FRs against the iteration")
    page.pre(design_report.outcome(r))
    moves = design.hardpoint_changes(st.vehicle.axle(axle), s.new_axle)
    if moves:
        page.table(["hardpoint", "dX mm", "dY mm", "dZ mm"],
                   [[k] + [f"{c:+.3f}" for c in v] for k, v in moves.items()], "axiom 1: hardpoint moves")


def _modes_section(page: Page, table) -> None:
    """The body's modes (Table 14) as its source shows them (a bodies.ModesTable)."""
    page.table(table.headers, table.rows, table.caption, left=table.left)
    if table.note:
        page.p(table.note, "note")


def _ride_section(page: Page, st, outdir: Path, axle: str, table_no: int) -> None:
    from ridesim.reports import design_tables as design_report
    from ridesim.design.axiomatic import classify, dominant_dps, matrix_type

    dm = st.ride[axle]
    cl, dom = classify(dm), dominant_dps(dm)
    page.h(3, f"Table {table_no}: ride design matrix, {axle} axle, {len(dm.frs)} x {len(dm.dps)}")
    page.p(f"A_ij = d(mean RMSI at position i)/dDP_j (Eq. 11, {dm.units}) by central differences of ride runs "
           f"(+-{dm.meta.get('step_mm', 1):g} mm, {dm.meta.get('runs', '?')} runs). Mean RMSI at the design: "
           + ", ".join(f"{f.split(' ', 1)[1]} {v:.5g}" for f, v in zip(dm.frs, dm.fr_values)) + " m/s^2.")
    _classification(page, dm, cl, dom, f"Table {table_no} (ours)")
    name = f"fig_ride_matrix_{axle}.png"
    design_report.plot_matrix(outdir / name, dm, cl, dom, title=f"ride design matrix (Eq. 11), {axle} axle, "
                              f"row-normalised (cf. Table {table_no}); boxes: dominant")
    page.figure(name, f"Table {table_no} as a heat map (the paper marks only strong and weak; we add normal).")
    page.p(f"Matrix type (Table 4): {matrix_type(dm).describe()}. Dominant DPs: " + "; ".join(
        f"{fr}: {', '.join(d.split(' ')[0] for d, _ in v) or '-'}" for fr, v in dom.items()) + ".")
    off = dm.meta.get("equilibrium_offset", {})
    if off:
        page.p("Equilibrium noise floor: every car starts from its exact static state (Newton's method on MuJoCo's "
               "accelerations at rest), warm-started from a nearby car or not, so no settling residue is left; "
               "what max_j |(f(+h) + f(-h))/2 - f(0)| measures is then the curvature of each FR over +-h, "
               + ", ".join(f"{p} {v:.1e}" for p, v in off.items())
               + " m/s^2. It cancels in the central differences; differences between designs smaller than it are "
               "taken as not significant.", "note")


def _combined_section(page: Page, st, outdir: Path, axle: str, table_no: int) -> None:
    from ridesim.reports.design_ride_figures import plot_combined

    cm = st.marks[axle]
    page.h(3, f"Table {table_no}: combined matrix, {axle} axle")
    heads = [f"{(s or '-').split(' ', 1)[-1]} ({(r or '-').split(' ', 1)[-1]})" for s, r in cm.columns]
    paper = combined_marks.FRONT if axle == "front" else {}
    rows = []
    for j, d in enumerate(cm.dps):
        cells = [d] + [(m, m) for m in cm.marks[j]]
        o = cm.overall[j]
        cells.append((o, (o + " dec") if o == "A" else o))
        cells.append(f"{np.max(cm.ride_rel[:, j]):.3f}")
        cells.append(f"{np.max(cm.sdf_rel[:, j]):.3f}")
        if axle == "front":
            num = int(d.split(" ")[0][2:])
            pm = paper.get(num)
            cells.append(" ".join(m or BLANK for m in pm) if pm else "(not legible / blank)")
        rows.append(cells)
    extra = ["paper Table 17 (read from the scan)"] if axle == "front" else []
    page.table(["DP"] + heads + ["overall", "max ride rel.", "max SDF rel."] + extra, rows,
               f"Table {table_no} (ours): A = ride-sensitive only, B = SDF-sensitive only, C = both, {BLANK} = "
               f"neither; sensitive = |A_ij| >= {cm.ride_threshold:g} (ride) / {cm.sdf_threshold:g} (SDF) of its "
               "row maximum. Columns pair SDF FR k with ride FR k as the paper does; 'overall' is over all FRs; "
               "outlined: decoupled from the SDFs (A overall), the DPs axiom 2 may move")
    name = f"fig_combined_{axle}.png"
    plot_combined(outdir / name, cm)
    page.figure(name, f"Table {table_no} as a picture.")
    c = cm.count()
    page.p(f"Overall: {c['A']} A, {c['B']} B, {c['C']} C, {c['blank']} blank; decoupled (A): "
           f"{', '.join(cm.decoupled) or 'none'}.")
    if axle == "front":
        page.p("Paper Table 17 columns are toe (driver), camber (floor), W/B (steering), KPO (passenger), caster "
               "(VIP); ours pair kingpin offset with the VIP and caster with the passenger (ridesim's order of the "
               "positions, docs/conventions.md). Compare the overall marks. The scan keeps the marks but garbles some row numbers and "
               "loses the shading of the decoupled DPs; Table 18 (multi-link) is lost entirely.", "note")


def _axiom2_section(page: Page, st) -> None:
    r = st.result
    page.h(3, "Axiom 2: moving the decoupled DPs")
    page.p(f"Start: axiom 1 (both axles' SDF sequential designs). Movable: the DPs marked A overall, "
           f"{', '.join(r.dps) or 'none'}; move limits +-{st.settings['limit_mm']:g} mm from the design; objective: "
           f"{'mean over the five positions' if r.objective == 'mean' else r.objective} of the mean RMSI; SDF "
           f"tolerance: each axle's sum of indices at most {100 * st.settings['sdf_tol']:g} % above axiom 1. "
           f"Method: projected steepest descent on the ride matrix over these DPs (central differences at the "
           f"current point) and a line search of real ride runs (full projected step, 1/2, 1/4, each shortened "
           f"until the SDF check passes), all warm-started from the axiom-1 car so that their comparison is "
           f"consistent. Stop: {r.stop}: {r.reason}.")
    if r.steps:
        rows = []
        for s in r.steps:
            acc = s.trials[s.accepted] if s.accepted is not None else None
            rows.append([s.iteration, f"{s.objective:.6g}", " ".join(f"{g:+.2e}" for g in s.gradient),
                         len(s.trials), "yes" if any(t.sdf_shortened for t in s.trials) else "no",
                         " ".join(f"{x:+.2f}" for x in acc.x) if acc else "rejected",
                         f"{acc.objective:.6g}" if acc else "-",
                         f"{acc.predicted:+.2e} / {acc.objective - s.objective:+.2e}" if acc else "-"])
        page.table(["iter", "objective (m/s^2)", "gradient (m/s^2/mm)", "trials", "SDF shortened",
                    "accepted moves (mm)", "objective after", "change predicted / actual"], rows,
                   "axiom-2 iterations (moves in the order of the movable DPs above)")
        page.table(["DP", "move from axiom 1 (mm)", "limits (mm)"],
                   [[d, f"{x:+.3f}", f"{lo:+.1f} .. {hi:+.1f}"] for d, x, lo, hi in zip(r.dps, r.x, r.lower, r.upper)],
                   "axiom 2: DP moves")
    if r.sdf:
        rows = []
        for c in r.sdf:
            for k, fr in enumerate(c.frs):
                rows.append([c.axle if k == 0 else "", fr, f"{c.design[k]:.4g}", f"{c.axiom1[k]:.4g}",
                             f"{c.axiom2[k]:.4g}", _pct(c.axiom2[k], c.axiom1[k]) if c.axiom1[k] else "-"])
            rows.append([("", ""), ("sum", ""), f"{np.sum(c.design):.4g}", f"{np.sum(c.axiom1):.4g}",
                         (f"{np.sum(c.axiom2):.4g}", "good" if c.ok else "bad"),
                         f"allowed <= {c.allowed:.4g}: {'ok' if c.ok else 'EXCEEDED'}"])
        page.table(["axle", "FR", "design", "axiom 1", "axiom 2", "axiom 2 vs axiom 1"], rows,
                   "SDF indices (Eq. 5) at the design, axiom 1 and axiom 2", left=2)


def _fig8_section(page: Page, st, outdir: Path) -> None:
    from ridesim.reports.design_ride_figures import plot_sdf_curves

    page.h(3, "Fig. 8: SDF curves of the design, the target, axiom 1 and axiom 2")
    for k, axle in enumerate(("front", "rear")):
        name = f"fig8_sdf_curves_{axle}.png"
        plot_sdf_curves(outdir / name, {"design": st.vehicle.axle(axle), "axiom 1": st.axiom1.axle(axle),
                                        "axiom 2": st.axiom2.axle(axle)},
                        title=f"Fig. 8({'ab'[k]}) (ours): {axle} axle SDFs against wheel travel")
        page.figure(name, f"Fig. 8({'ab'[k]}): {axle} axle ({st.vehicle.axle(axle).template.title}).")
    page.p("The paper: axiom 1 curves converge on the desired ones; axiom 2 curves lie farther from them than "
           "axiom 1 but closer than the design. Ours: see the SDF table above (axiom 2 is held within the stated "
           "tolerance of axiom 1). Our desired curves are our own (the paper's are unpublished).", "note")


def verdict(st) -> tuple[str, str]:
    """(short verdict, explanation) of the paper's headline: axiom 2 lowers the VIP's mean RMSI."""
    from ridesim.studies.design_ride import linear_prediction
    from ridesim.ride.run import POSITIONS

    r = st.result
    vip = POSITIONS.index("vip")
    noise = st.noise["vip"]
    cold = st.rmsi["axiom 2"]["vip"] - st.rmsi["axiom 1"]["vip"]
    if not r.dps:
        return ("no: axiom 2 is axiom 1", "No DP is marked A (ride-sensitive and decoupled from every SDF) at the "
                "stated thresholds, so axiom 2 has nothing to move.")
    warm = None if r.change is None else float(r.final_fr[vip] - r.start_fr[vip])
    why = []
    binding = [d for d, x, lo, hi in zip(r.dps, r.x, r.lower, r.upper) if min(abs(x - lo), abs(x - hi)) < 1e-6]
    shortened = any(t.sdf_shortened for s in r.steps for t in s.trials)
    if shortened:
        why.append(f"the SDF tolerance ({100 * st.settings['sdf_tol']:g} % on each axle's sum of indices) stopped "
                   f"the moves at {', '.join(f'{abs(x):.1f}' for x in r.x)} mm: DPs that are weak in the SDF matrix "
                   "(below the threshold of its row maximum at the design) still move indices that axiom 1 has made "
                   "small")
    if binding:
        why.append(f"{', '.join(binding)} reached the move limit")
    rel = []
    for d in r.dps:
        a, lab = d.split(" ", 1)
        dm = st.ride[a]
        j = dm.dps.index(lab)
        rm = np.max(np.abs(dm.matrix), axis=1)
        rel.append(float(np.max(np.abs(dm.matrix[:, j]) / rm)))
    full = linear_prediction(st.ride, st.marks, st.settings["limit_mm"], r.objective)["change"]["vip"]
    why.append("the decoupled DPs are weak for ride: their largest |A_ij| is "
               + ", ".join(f"{x:.2f}" for x in rel) + " of the row maximum (the strongly ride-sensitive DPs all "
               f"move SDFs too: C); even at the full +-{st.settings['limit_mm']:g} mm, ignoring the SDF tolerance, "
               f"the ride matrix predicts {full:+.1e} m/s^2 ({100 * full / r.start_fr[vip]:+.3f} %) at the VIP")
    if warm is not None and warm < 0 and abs(warm) > noise:
        rel = -warm / r.start_fr[vip]
        size = "negligibly" if rel < 1e-3 else "slightly" if rel < 1e-2 else "clearly"
        short = (f"yes, {size}: axiom 2 lowers the VIP's mean RMSI by {-warm:.2e} m/s^2 ({-100 * rel:+.3f} %) "
                 "relative to axiom 1")
    elif warm is not None and warm < 0:
        short = (f"only marginally: {100 * warm / r.start_fr[vip]:+.3f} % at the VIP ({warm:+.1e} m/s^2 in consistent "
                 f"warm runs), below the equilibrium noise floor ({noise:.1e}) of separately settled designs")
    else:
        short = f"no: axiom 2 changes the VIP's mean RMSI by {warm:+.1e} m/s^2" if warm is not None else "no"
    expl = ("What limits it: " + "; ".join(why) + f". Cold-run difference (Fig. 9): {cold:+.1e} m/s^2. "
            "The paper reports a 'remarkable' VIP improvement but publishes no numbers; with MSC/ADAMS, FTire and "
            "its own (unpublished) targets its decoupled DPs may have had stronger ride effects.")
    return short, expl


def _fig9_section(page: Page, st, outdir: Path) -> None:
    from ridesim.reports.design_ride_figures import plot_rmsi_bars
    from ridesim.ride.run import POSITIONS

    page.h(3, "Fig. 9: mean RMSI per position")
    name = "fig9_rmsi.png"
    plot_rmsi_bars(outdir / name, st.rmsi, st.noise,
                   title=f"Fig. 9 (ours): mean RMSI, {st.settings['run']['road']} at "
                   f"{st.settings['run']['speed_kph']:g} km/h, {st.settings['run']['duration_s']:g} s; % from design")
    page.figure(name, "Fig. 9: mean RMSI (Eq. 10, dT = 0.04 s) per position, z direction; each design a plain run "
                "settled from cold, as `ridesim simulate --vehicle` gives it; error bars: the equilibrium noise floor.")
    if st.rmsi_x:
        name_x = "fig9_rmsi_x.png"
        plot_rmsi_bars(outdir / name_x, st.rmsi_x, None,
                       title="Fig. 9 (ours), x direction: mean RMSI of the fore-aft acceleration, same runs; % from "
                       "design", ylabel="mean RMSI x (m/s^2), Eq. 10")
        page.figure(name_x, "Fig. 9 in x (the paper reports both directions): the same runs, the x column of the "
                    "saved accelerations: with the envelope tyre only the body's pitch, with the rigid ring also the "
                    "longitudinal cleat force.")
    d, a1, a2 = st.rmsi["design"], st.rmsi["axiom 1"], st.rmsi["axiom 2"]
    rows = []
    r = st.result
    for k, p in enumerate(POSITIONS):
        warm = "-" if r.change is None else f"{100 * r.change[k]:+.3f} %"
        rows.append([p, f"{d[p]:.5f}", f"{a1[p]:.5f}", f"{a2[p]:.5f}", _pct(a1[p], d[p]), _pct(a2[p], a1[p]), warm,
                     f"{st.noise[p]:.1e}"])
    page.table(["position", "design", "axiom 1", "axiom 2", "axiom 1 vs design", "axiom 2 vs axiom 1 (cold runs)",
                "axiom 2 vs axiom 1 (warm, consistent)", "noise floor"], rows,
               "mean RMSI (m/s^2) per position")
    short, expl = verdict(st)
    page.p(f"The paper's headline (axiom 2 lowers the mean RMSI at the VIP relative to axiom 1): {short}.",
           "warn" if not short.startswith("yes") else "note")
    page.p(expl)
    worse = [p for p in POSITIONS if a1[p] - d[p] > st.noise[p]]
    better = [p for p in POSITIONS if d[p] - a1[p] > st.noise[p]]
    ours = (f"ours: axiom 1 is worse than the design beyond the noise floor at {len(worse)} of 5 positions"
            + (f" and better at {', '.join(better)}" if better else "")
            + f" ({', '.join(f'{p} {_pct(a1[p], d[p])}' for p in POSITIONS)})")
    page.p("The paper: axiom 1 'was expected to exhibit poorer ride comfort than the original design'; axiom 2 "
           f"'a good ride comfort value ... In particular, the VIP position'. No values are published. For axiom 1 "
           f"{ours}.", "note")


CLIP = "design_vs_axiom2.mp4"


def _clip_section(page: Page, st, outdir: Path, quick: bool) -> list[str]:
    """A short side-by-side video of the design and axiom 2 on the study's road, one clock
    (ridesim render --compare); small and without slow motion under --quick. Returns the
    files written (none where no headless OpenGL works: the page says why)."""
    from ridesim.reports import render
    from ridesim.ride.run import RunSpec

    from dataclasses import replace

    spec = RunSpec(**st.settings["run"])
    duration = min(spec.duration_s, 1.2)  # both cleat crossings at 40 km/h
    spec = replace(spec, duration_s=duration, settle_s=min(spec.settle_s, 0.5 * duration))
    rs = (render.RenderSpec(width=320, height=180, fps=12, workers=1) if quick else
          render.RenderSpec(width=640, height=360, fps=30, slowmo=2))
    page.h(3, "Video: the design and axiom 2 on the road, side by side")
    try:
        res = render.render_run(st.vehicle, spec, outdir / CLIP, rs, progress=False, compare=st.axiom2,
                                labels=("design", "axiom 2"))
    except render.RenderError as e:
        page.p(f"No video: {e}", "warn")
        return []
    caption = (f"Design (left) and axiom 2 (right) on the same clock: {spec.road} at {spec.speed_kph:g} km/h, the "
               f"first {duration:g} s" + ("" if quick else ", half speed") + "; the strip charts: the driver seat's "
               "acceleration z and x with RMSI (ridesim render --compare).")
    poster = CLIP.replace(".mp4", ".png")
    _poster(outdir / CLIP, outdir / poster, res.frames // 2)
    page.raw(f"<figure><video src='{CLIP}' poster='{poster}' preload='none' controls loop muted playsinline "
             f"width='{res.width}'></video><figcaption>{html.escape(caption)}</figcaption></figure>")
    return [CLIP, poster]


def _poster(video: Path, png: Path, k: int) -> None:
    """Frame ``k`` of the video as its poster (PNG, atomically): the page shows it before play."""
    import imageio.v2 as iio2
    import imageio.v3 as iio3

    reader = iio2.get_reader(video, format="FFMPEG")
    try:
        frame = reader.get_data(k)
    finally:
        reader.close()
    with files.atomic_path(png) as tmp:
        iio3.imwrite(tmp, frame, extension=".png")


def _notes(page: Page, quick: bool) -> None:
    page.h(2, "Notes: why our numbers differ from the paper's", "notes")
    page.ul([
        "Targets: the desired SDF curves of Eq. 5 come from an unpublished thesis (Bae, 2003); the built-in "
        "vehicle's targets are our own choice. Indices, dominant DPs, the design order and the sequential design "
        "all depend on them.",
        "Rear hardpoints: five X values of Table 6 were unreadable in the scan and are reconstructed (marked in "
        "Table 6 above); the rear spring is not in the paper (our assumption).",
        "Ride model: MuJoCo multibody with a lumped-mass flexible body tuned to the paper's Table 14, and a tandem "
        "elliptical-cam enveloping tyre on a push-only radial spring (FTire is not available); sensor positions "
        "are ours (the paper gives none). Ride sensitivities are therefore not comparable element by element.",
        "Position order: ridesim's (docs/conventions.md: driver, floor, steering, vip, passenger) = paper Table 13; the paper's "
        "Tables 15-17 print VIP and passenger in the other order.",
        "Classification: three levels (strong >= 0.5, normal >= 0.1, weak, relative to the row maximum); the "
        "paper's ride tables show two. A/B/C: sensitive = not weak (>= 0.1 of the row maximum) by default.",
        "Equilibrium noise: separately settled designs differ by up to the noise floor shown with Tables 15/16; "
        "axiom 2's search compares warm-started runs only.",
        "Mount lumps: the body's suspension-mount lumps sit at a fixed offset from each wheel centre (not a DP), so "
        "they do not move with the DPs.",
    ] + (["QUICK configuration: short runs and a few DPs only; the numbers are not the study's."] if quick else []))


# --- the report --------------------------------------------------------------------------------------
@dataclass
class ReportResult:
    path: Path
    wall_s: float
    summary: dict


def _fd_check(axle) -> float:
    from ridesim.design.matrix import fd_design_matrix, ift_design_matrix, relative_difference

    return float(np.nanmax(relative_difference(fd_design_matrix(axle).matrix, ift_design_matrix(axle).matrix)))


def write_report(outdir, vehicle=None, quick: bool = False, executor: str = "processes", workers: int | None = None,
                 store=None, progress: bool = True, shown=None, **study_kw) -> ReportResult:
    """Run the whole study and write DIR/index.html with its figures, JSON, CSV and vehicle files.

    ``shown``: the folder the progress lines name (default ``outdir``; the CLI writes into a
    staged folder and names the one the user gave)."""
    import tempfile

    from ridesim.model import modal
    from ridesim import bodies
    from ridesim.studies import design_ride, sweep
    from ridesim.vehicle import reader as vehicle_mod
    from ridesim.design.axiomatic import dominant_dps
    from ridesim.ride.run import RunSpec

    t0 = time.perf_counter()
    outdir = Path(outdir)
    if outdir.exists() and not outdir.is_dir():
        from ridesim.errors import UserError

        raise UserError(f"-o {outdir}: exists and is not a folder")
    outdir.mkdir(parents=True, exist_ok=True)
    v = vehicle if vehicle is not None else vehicle_mod.load()
    spec = study_kw.pop("spec", None) or RunSpec(duration_s=QUICK_DURATION_S if quick else RunSpec().duration_s)
    spec = spec.resolved(spec.vehicle(v))  # the report states the step it ran at
    if quick:
        study_kw.setdefault("dps", {a: design_ride.select_dps(v.axle(a), QUICK_DPS[a]) for a in QUICK_DPS})
        study_kw.setdefault("max_iter", QUICK_ITER)
    shown = Path(outdir if shown is None else shown)
    log(f"{'QUICK ' if quick else ''}study of {v.name!r} into {shown} (executor {executor}, "
        f"workers {workers or 'all cores'})")
    timings = {}
    t = time.perf_counter()
    modes = modal.modes(v)
    timings["body modes"] = time.perf_counter() - t
    with tempfile.TemporaryDirectory(prefix="ridesim-report-") as tmp:
        st = design_ride.ride_study(v, spec, executor=executor, workers=workers,
                                    store=store if store is not None else sweep.Store(tmp, scratch=True), progress=progress,
                                    **study_kw)
    timings.update(st.timings)
    t = time.perf_counter()
    log("SDF finite-difference cross-check")
    fd = {a: _fd_check(v.axle(a)) for a in ("front", "rear")}
    timings["FD cross-check"] = time.perf_counter() - t
    t = time.perf_counter()
    log("figures and tables")
    page = Page(f"ridesim report: {v.name}")
    page.h(1, f"Axiomatic suspension design and ride comfort: {v.name}")
    page.p("A reproduction of 'Ride Comfort Evaluation and Suspension Design Using Axiomatic Design', J. Mech. "
           "Sci. Tech. 21 (2007) 1066-1076, on ridesim (MuJoCo). Tables and figures follow the paper's order; the "
           "paper's published values are shown beside ours where it gives any.")
    if quick:
        page.p("QUICK configuration (--quick): ride runs of "
               f"{QUICK_DURATION_S:g} s, ride matrices over DPs front {QUICK_DPS['front']}, rear {QUICK_DPS['rear']} "
               f"only, {QUICK_ITER} axiom-2 iteration. These numbers are not the study's.", "warn")
    short, expl = verdict(st)
    r = st.result
    page.h(2, "Summary", "summary")
    a1, a2 = st.rmsi["axiom 1"], st.rmsi["axiom 2"]
    page.ul([
        f"Sequential design (axiom 1): front sum of SDF indices {100 * st.sdf['front'].result.reduction:.1f} % lower "
        f"(stop: {st.sdf['front'].result.stop}), rear {100 * st.sdf['rear'].result.reduction:.1f} % lower "
        f"(stop: {st.sdf['rear'].result.stop}).",
        f"Decoupled DPs (A: ride-sensitive, no SDF): front {', '.join(st.marks['front'].decoupled) or 'none'}; "
        f"rear {', '.join(st.marks['rear'].decoupled) or 'none'}.",
        f"Axiom 2: {short}. {expl}",
        "Mean RMSI, axiom 1 -> axiom 2 (cold runs): " + ", ".join(f"{p} {a1[p]:.5f} -> {a2[p]:.5f}" for p in a1)
        + " m/s^2.",
    ])
    page.raw("<!--TOC-->")
    page.h(2, "Tables 5 and 6: hardpoints", "hardpoints")
    _hardpoints(page, v, "front", 5)
    _hardpoints(page, v, "rear", 6)
    page.h(2, "Tables 8 and 9: SDF design matrices and their classification", "sdf")
    page.p("FRs (Table 7): FR1 toe, FR2 camber, FR3 wheelbase change, FR4 kingpin offset, FR5 caster (rear FR1-FR3); "
           "each as the performance index of Eq. 5 over the wheel stroke against the vehicle file's desired curve.")
    _sdf_section(page, st, outdir, "front", 8, fd["front"])
    _sdf_section(page, st, outdir, "rear", 9, fd["rear"])
    page.h(2, "Tables 10 and 11: new DPs (Eqs. 7, 8)", "newdps")
    _new_dps_section(page, st, "front", 10)
    _new_dps_section(page, st, "rear", 11)
    page.h(2, "Table 12: design order", "order")
    _order_section(page, st)
    page.h(2, "Figs. 5 and 6: sequential design (Eq. 9)", "sequential")
    _sequential_section(page, st, outdir, "front", 5)
    _sequential_section(page, st, outdir, "rear", 6)
    page.h(2, "Table 14: natural frequencies of the flexible body", "modes")
    page.table(["FR", "position", "sensor X mm", "Y mm", "Z mm"],
               [[f"FR{k + 1}", p, *[f"{c:.0f}" for c in v.sensors[p]]] for k, p in enumerate(v.sensors)],
               "Table 13: the ride FRs (minimise the mean RMSI at each position); coordinates are ours (the paper "
               "gives none)", left=2)
    _modes_section(page, bodies.of(v).modes_table(modes))
    page.h(2, "Tables 15 and 16: ride design matrices (Eq. 11)", "ride")
    run = st.settings["run"]
    page.p(f"Run: {run['road']} road (paper: bar 10 x 10 mm) at {run['speed_kph']:g} km/h, {run['duration_s']:g} s "
           f"(metrics after {run['settle_s']:g} s), timestep {1e3 * run['timestep_s']:g} ms, {run['tyre']} tyre. The "
           "paper's Tables 15/16 survive the scan only as a layout (symbols lost): no element comparison is "
           "possible.")
    _ride_section(page, st, outdir, "front", 15)
    _ride_section(page, st, outdir, "rear", 16)
    page.h(2, "Tables 17 and 18: combined SDF and ride matrices", "combined")
    _combined_section(page, st, outdir, "front", 17)
    _combined_section(page, st, outdir, "rear", 18)
    page.h(2, "Axiom 1 and axiom 2 designs; Figs. 8 and 9", "axioms")
    _axiom2_section(page, st)
    _fig8_section(page, st, outdir)
    _fig9_section(page, st, outdir)
    t_clip = time.perf_counter()
    clip = _clip_section(page, st, outdir, quick)
    timings["video"] = time.perf_counter() - t_clip
    _notes(page, quick)
    # files beside the page
    written = ["index.html", "report.json"] + clip
    for a in ("front", "rear"):
        files.write_text(outdir / f"sdf_matrix_{a}.csv", st.sdf[a].matrix.to_csv())
        files.write_text(outdir / f"ride_matrix_{a}.csv", st.ride[a].to_csv())
        written += [f"sdf_matrix_{a}.csv", f"ride_matrix_{a}.csv"]
    for key, veh, what in (("axiom1", st.axiom1, "axiom 1: both axles' SDF sequential designs (Eq. 9)"),
                           ("axiom2", st.axiom2, "axiom 2: axiom 1 with the decoupled DPs moved for ride")):
        text = f"# ridesim report: {what}.\n# Source vehicle {v.name!r}.\n\n" + veh.to_toml()
        vehicle_mod.parse(text, f"{key}.toml")
        files.write_text(outdir / f"{key}.toml", text)
        written.append(f"{key}.toml")
    timings["figures and tables"] = time.perf_counter() - t - timings["video"]
    wall = time.perf_counter() - t0
    page.h(2, "Run", "run")
    page.table(["stage", "wall s"], [[k, f"{x:.1f}"] for k, x in timings.items()] + [["report total", f"{wall:.1f}"]],
               f"ridesim {__version__}, Python {platform.python_version()}, {platform.machine()}, executor "
               f"{executor}, workers {workers or 'all cores'}")
    page.p("Files beside this page: " + ", ".join(written + page.figures) + ". `ridesim simulate --vehicle "
           "axiom2.toml --json` reproduces the axiom-2 column of Fig. 9.", "small")
    summary = {
        "vehicle": v.name, "quick": quick, "wall_s": wall, "timings_s": timings, "settings": st.settings,
        "sdf": {a: {"reduction": st.sdf[a].result.reduction, "stop": st.sdf[a].result.stop,
                    "design_order": [f for f, _ in st.sdf[a].order.steps] if st.sdf[a].order else [],
                    "paper_order": list(st.sdf[a].paper_order), "fd_vs_ift": fd[a]} for a in st.sdf},
        "ride_matrix": {a: st.ride[a].as_json() for a in st.ride},
        "ride_dominant": {a: {fr: [d for d, _ in lst] for fr, lst in dominant_dps(st.ride[a]).items()}
                          for a in st.ride},
        "combined": {a: st.marks[a].as_json() for a in st.marks},
        "axiom2": r.as_json(), "rmsi_mean": st.rmsi, "rmsi_mean_x": st.rmsi_x, "noise_floor": st.noise,
        "verdict": short, "explanation": expl, "figures": page.figures,
    }
    files.write_text(outdir / "report.json", json.dumps(summary, indent=1, allow_nan=False, default=float))
    files.write_text(outdir / "index.html", page.render())
    log(f"wrote {shown / 'index.html'} ({len(page.figures)} figures) in {wall:.1f} s")
    return ReportResult(outdir / "index.html", wall, summary)
