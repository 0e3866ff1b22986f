"""Tables, JSON and figures of design studies (what `ridesim design-matrix` and `ridesim design` show).

Kind-agnostic like :mod:`ridesim.design.axiomatic`: a ride design matrix prints and plots the same way.
"""
from __future__ import annotations

import numpy as np

from ridesim import files
from ridesim.design.axiomatic import Classification, classify, normalised
from ridesim.design.matrix import DesignMatrix
from ridesim.design.sequential import SequentialResult

GOAL_REDUCTION = 0.90  # the study's goal for the sum of the front indices


# --- text ---------------------------------------------------------------------------------
def classification_table(dm: DesignMatrix, cl: Classification | None = None, dominant=None) -> str:
    """The paper's Tables 8/9 layout: a row per DP, a column per FR, sign + symbol.

    X = strong, o = normal, 0 = weak (relative to the FR's largest |A_ij|); '*' marks a
    dominant DP of that FR (strong); the numbers are A_ij / max_j |A_ij|.
    """
    cl = cl or classify(dm)
    rel = normalised(dm.matrix)
    dom = {fr: {d for d, _ in v} for fr, v in (dominant or {}).items()}
    w = max(len(d) for d in dm.dps)
    head = f"{'DP':<{w}}" + "".join(f"{fr[:16]:>18}" for fr in dm.frs)
    lines = [head]
    for j, dp in enumerate(dm.dps):
        cells = []
        for i, fr in enumerate(dm.frs):
            star = "*" if dp in dom.get(fr, ()) else " "
            cells.append(f"{cl.mark(i, j):>3}{star}{rel[i, j]:+8.3f}     ")
        lines.append(f"{dp:<{w}}" + "".join(f"{c:>18}" for c in cells))
    lines.append(f"X strong (>= {cl.strong:g} of the FR's max |A|), o normal (>= {cl.normal:g}), 0 weak; "
                 "- negative; * dominant DP; numbers: A_ij / max_j |A_ij|")
    return "\n".join(lines)


def matrix_pattern(dm: DesignMatrix, cl: Classification | None = None) -> str:
    """The square (new-DP) matrix as the paper's Eqs. 7/8: FR rows, DP columns, marks."""
    cl = cl or classify(dm)
    w = max(len(f) for f in dm.frs)
    lines = [f"{'':<{w}}  " + " ".join(f"{d:>6}" for d in dm.dps)]
    for i, fr in enumerate(dm.frs):
        lines.append(f"{fr:<{w}}  " + " ".join(f"{cl.mark(i, j):>6}" for j in range(len(dm.dps))))
    return "\n".join(lines)


def matrix_numbers(dm: DesignMatrix, normalise: bool = True) -> str:
    a = normalised(dm.matrix) if normalise else dm.matrix
    w = max(len(f) for f in dm.frs)
    lines = [f"{'':<{w}}  " + " ".join(f"{d:>9}" for d in dm.dps)]
    for i, fr in enumerate(dm.frs):
        lines.append(f"{fr:<{w}}  " + " ".join(f"{x:+9.3f}" if normalise else f"{x:+9.2e}" for x in a[i]))
    return "\n".join(lines)


def trace_table(result: SequentialResult) -> str:
    frs = [f.split(" ", 1)[0] for f in result.frs]
    head = f"{'iter':>4} " + "".join(f"{f:>11}" for f in frs) + f"{'sum':>11}{'step':>7}  new DPs (mm)"
    lines = [head]
    for s in result.steps:
        t = " ".join(f"{n}={v:+.2f}" for n, v in zip(result.new_dps, s.t)) if len(s.t) <= 6 else \
            f"{int(np.sum(np.abs(s.x) > 1e-9))} coords moved, max |move| {np.max(np.abs(s.x)):.2f} mm"
        step = "-" if s.iteration == 0 else (f"{s.alpha:.3g}" + ("d" if s.damping else ""))
        lines.append(f"{s.iteration:>4} " + "".join(f"{v:11.3e}" for v in s.fr) + f"{s.merit:11.3e}{step:>7}  {t}")
    return "\n".join(lines)


def outcome(result: SequentialResult, goal: float = GOAL_REDUCTION) -> str:
    r = result
    lines = [f"stop: {r.stop}: {r.reason} (after {r.iterations} iterations, strategy {r.strategy}, "
             f"limits +-{r.limit_mm:g} mm)",
             f"sum of FRs: {r.start.merit:.6g} -> {r.final.merit:.6g} ({100 * r.reduction:.1f} % lower)"]
    at = r.final.at_limit
    lines.append(f"at the move limit: {', '.join(at) if at else 'none'}")
    if r.binding:
        lines.append(f"binding limits (the step would push past them): {', '.join(r.binding)}")
    if r.reduction >= goal:
        lines.append(f"goal (sum down by >= {100 * goal:.0f} %): reached")
    else:
        if r.binding:
            why = "the move limits bind"
        elif r.stop == "no_descent" and r.strategy == "sequence":
            why = ("no move limit binds: the successive step (triangular part of A) ignores the upper "
                   "couplings and finds no descent (try --strategy simultaneous)")
        else:
            why = "no move limit binds: the chosen new DPs reach no lower (try more DPs, e.g. --groups all)"
        lines.append(f"goal (sum down by >= {100 * goal:.0f} %): not reached, {100 * r.reduction:.1f} %; {why}")
    return "\n".join(lines)


# --- figures -----------------------------------------------------------------------------------
def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def plot_matrix(path, dm: DesignMatrix, cl: Classification | None = None, dominant=None, title: str = "") -> None:
    """Heat map in the layout of the paper's Tables 8/9 (DP rows, FR columns), marks and signs."""
    plt = _plt()
    cl = cl or classify(dm)
    rel = normalised(dm.matrix).T  # DPs x FRs
    n_dp, n_fr = rel.shape
    fig, ax = plt.subplots(figsize=(2.0 + 1.5 * n_fr, 1.2 + 0.32 * n_dp))
    im = ax.imshow(rel, cmap="RdBu_r", vmin=-1, vmax=1, aspect="auto")
    dom = {fr: {d for d, _ in v} for fr, v in (dominant or {}).items()}
    for j in range(n_dp):
        for i in range(n_fr):
            mark = cl.mark(i, j).strip()
            strength = cl.strength[i, j]
            # the cells' marks and boxes lie inside the axes: out of tight_layout's measuring (the same
            # layout; measuring every cell's text was most of a large matrix's figure time)
            ax.text(i, j, mark, ha="center", va="center", fontsize=9, in_layout=False,
                    fontweight="bold" if strength == "strong" else "normal",
                    color="white" if abs(rel[j, i]) > 0.6 else "black")
            if dm.dps[j] in dom.get(dm.frs[i], ()):
                ax.add_patch(plt.Rectangle((i - 0.5, j - 0.5), 1, 1, fill=False, lw=2, ec="black", in_layout=False))
    ax.set_xticks(range(n_fr), [f.replace(" ", "\n", 1) for f in dm.frs], fontsize=8)
    ax.set_yticks(range(n_dp), dm.dps, fontsize=8)
    ax.xaxis.tick_top()
    cb = fig.colorbar(im, ax=ax, shrink=0.6)
    cb.set_label("A_ij / max_j |A_ij|")
    ax.set_title(title or f"{dm.kind.upper()} design matrix, {dm.axle} axle ({dm.method})\n"
                 f"X strong (>= {cl.strong:g}), o normal (>= {cl.normal:g}), 0 weak, - negative, box: dominant",
                 fontsize=9)
    fig.tight_layout()
    files.save_figure(fig, path, dpi=110)


def plot_trace(path, result: SequentialResult, title: str = "") -> None:
    """Each FR and their sum against the iteration (the paper's Figs. 5 and 6)."""
    plt = _plt()
    it = [s.iteration for s in result.steps]
    fr = np.array([s.fr for s in result.steps])
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    for i, name in enumerate(result.frs):
        axes[0].semilogy(it, np.maximum(fr[:, i], 1e-16), "o-", label=name)
    axes[0].semilogy(it, [s.merit for s in result.steps], "k--", lw=2, label="sum")
    axes[0].set_xlabel("iteration")
    axes[0].set_ylabel("FR (performance index, Eq. 5)")
    axes[0].grid(alpha=0.3, which="both")
    axes[0].legend(fontsize=8)
    axes[0].set_title("FRs against the iteration")
    x = np.array([s.x for s in result.steps])
    moved = np.flatnonzero(np.any(np.abs(x) > 1e-9, axis=0))
    for i in moved:
        axes[1].plot(it, x[:, i], ".-", label=result.base_dps[i] if len(moved) <= 12 else None)
    axes[1].axhline(result.limit_mm, color="grey", ls=":")
    axes[1].axhline(-result.limit_mm, color="grey", ls=":")
    axes[1].set_xlabel("iteration")
    axes[1].set_ylabel("hardpoint move (mm)")
    axes[1].grid(alpha=0.3)
    if 0 < len(moved) <= 12:
        axes[1].legend(fontsize=7)
    axes[1].set_title(f"DP moves (limits +-{result.limit_mm:g} mm)")
    from matplotlib.ticker import MaxNLocator

    for a in axes:
        a.xaxis.set_major_locator(MaxNLocator(integer=True))
    fig.suptitle(title or f"sequential design ({result.strategy}): {100 * result.reduction:.1f} % lower sum, "
                 f"stop: {result.stop}")
    fig.tight_layout()
    files.save_figure(fig, path, dpi=110)


# --- JSON --------------------------------------------------------------------------------------------
def result_json(result: SequentialResult) -> dict:
    return {
        "strategy": result.strategy,
        "limit_mm": result.limit_mm,
        "new_dps": list(result.new_dps),
        "stop": result.stop,
        "reason": result.reason,
        "binding": list(result.binding),
        "at_limit": list(result.final.at_limit),
        "reduction": result.reduction,
        "sum_start": result.start.merit,
        "sum_final": result.final.merit,
        "iterations": [
            {"iteration": s.iteration, "fr": dict(zip(result.frs, map(float, s.fr))), "sum": s.merit,
             "alpha": s.alpha, "damping": s.damping, "new_dp_mm": dict(zip(result.new_dps, map(float, s.t)))}
            for s in result.steps
        ],
    }


# --- whole reports ---------------------------------------------------------------------------------
def matrix_report(dm: DesignMatrix, cl: Classification, dominant, mtype, checks=None) -> str:
    """What `ridesim design-matrix` prints: the FR values, Table 8/9 layout, type, dominant DPs."""
    eq = "Eq. 11" if dm.kind == "ride" else "Eq. 6"
    lines = [f"{dm.kind.upper()} design matrix ({eq}), {dm.axle} axle: {len(dm.frs)} FRs x {len(dm.dps)} DPs, "
             f"A_ij = dFR_i/dDP_j in {dm.units}, method {dm.method}"
             + (f" (step {dm.meta['step_mm']:g} mm)" if "step_mm" in dm.meta else "")]
    if dm.fr_values is not None:
        lines.append("FRs at the design: " + ", ".join(f"{f} {v:.4g}" for f, v in zip(dm.frs, dm.fr_values)))
    lines += ["", classification_table(dm, cl, dominant), "", f"matrix type (Table 4): {mtype.describe()}",
              "dominant DPs (strong, largest first):"]
    for fr, dps in dominant.items():
        lines.append(f"  {fr:22} " + ", ".join(f"{d} ({r:+.2f})" for d, r in dps))
    if checks:
        lines += ["", step_table(checks)]
    return "\n".join(lines)


def step_table(checks) -> str:
    lines = ["finite-difference step convergence (max relative difference over elements > 1e-3 of the row max):",
             f"{'step mm':>9} {'vs IFT':>10} {'vs previous step':>17}"]
    for c in checks:
        prev = "-" if not np.isfinite(c.max_rel_vs_previous) else f"{c.max_rel_vs_previous:.2e}"
        lines.append(f"{c.step_mm:9.3g} {c.max_rel_vs_ift:10.2e} {prev:>17}")
    return "\n".join(lines)


def order_table(study) -> str:
    """Our design order beside the paper's Table 12."""
    ours = list(study.order.steps) if study.order else []
    paper = list(study.paper_order)
    lines = [f"{'order':>5}  {'ours (FR <- new DP)':34} paper (Table 12)"]
    for k in range(max(len(ours), len(paper))):
        o = f"{ours[k][0]} <- {ours[k][1]}" if k < len(ours) else "-"
        p = paper[k] if k < len(paper) else "-"
        lines.append(f"{k + 1:>5}  {o:34} {p}")
    return "\n".join(lines)


def study_text(study, written: str | None = None) -> str:
    """What `ridesim design` prints: classification, dominant DPs, ordering, order, trace, outcome."""
    s = study
    lines = [matrix_report(s.matrix, s.classification, s.dominant, s.matrix_type), "",
             f"new DPs ({len(s.grouping.names)}): equal moves with the signs shown (mm per mm of the new DP)"]
    lines += [f"  {s.grouping.describe(g)}" for g in range(len(s.grouping.groups))]
    lines += ["", f"matrix over the new DPs: {s.grouped_type.describe()}"]
    if s.ordering is not None:
        re_dm = s.ordering.reorder(s.grouped)
        lines += [f"ordering closest to lower triangular ({'exhaustive' if s.ordering.exhaustive else 'greedy'} "
                  f"search): ||strict upper||_F / ||A||_F = {s.ordering.measure:.4f} (row-normalised; "
                  f"0 = triangular), smallest |diagonal| {s.ordering.min_diagonal:.3f}",
                  matrix_pattern(re_dm), "", matrix_numbers(re_dm), "", order_table(s)]
    else:
        lines.append(f"ordering: not applicable ({len(s.grouping.names)} new DPs for {len(s.matrix.frs)} FRs: "
                     "a redundant design, solved in the least-squares sense)")
    lines += ["", "sequential design (Eq. 9 as Gauss-Newton on the residual curves; FRs = indices):",
              trace_table(s.result), "", outcome(s.result)]
    if written:
        lines.append(f"new vehicle written to {written}")
    return "\n".join(lines)


def study_json(study, written: str | None = None) -> dict:
    s = study
    out = {
        "axle": s.axle,
        "matrix": s.matrix.as_json(),
        "fr_values": dict(zip(s.matrix.frs, map(float, s.matrix.fr_values))),
        "matrix_type": s.matrix_type.describe(),
        "dominant_dps": {fr: [d for d, _ in v] for fr, v in s.dominant.items()},
        "new_dps": [{"name": g.name, "members": [f"DP{m}" for m in g.members], "weights": list(g.weights),
                     "fr": g.fr, "definition": g.definition} for g in s.grouping.groups],
        "grouped_matrix": s.grouped.as_json(),
        "grouped_type": s.grouped_type.describe(),
        "ordering": None,
        "design_order": [],
        "paper_design_order": list(s.paper_order),
        "sequential": result_json(s.result),
        "hardpoint_moves_mm": {k: list(v) for k, v in _moves(s).items()},
        "new_vehicle": written,
    }
    if s.ordering is not None:
        re_dm = s.ordering.reorder(s.grouped)
        out["ordering"] = {"frs": list(re_dm.frs), "dps": list(re_dm.dps), "measure": s.ordering.measure,
                           "min_diagonal": s.ordering.min_diagonal, "exhaustive": s.ordering.exhaustive}
        out["design_order"] = [{"fr": f, "dp": d} for f, d in s.order.steps]
    return out


def _moves(study) -> dict:
    out = {}
    for dp, x in zip(study.result.base_dps, study.result.final.x):
        if x != 0.0:
            name = dp.split(" ", 1)[1].rsplit(".", 1)[0]
            out.setdefault(name, [0.0, 0.0, 0.0])["xyz".index(dp[-1])] = float(x)
    return out
