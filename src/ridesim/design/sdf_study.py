"""Axiomatic design studies (paper Section 3): the public entry points.

One module per idea, collected here:

* :mod:`ridesim.design.matrix` - Eq. 6 design matrices (finite differences and the exact
  implicit-function derivative), raw SDF sensitivities dC/dDP, step-convergence check.
* :mod:`ridesim.design.axiomatic` - classification (strong / normal / weak with sign), matrix type
  (Table 4), dominant DPs, grouping into new DPs (Tables 10, 11), the ordering closest to
  triangular and the design order (Table 12). Kind-agnostic: an SDF or a ride matrix.
* :mod:`ridesim.design.sequential` - sequential design (Eq. 9) with move limits and step control.
* :mod:`ridesim.reports.design_tables` - text tables, JSON and figures of all of the above.

:func:`sdf_study` runs the whole SDF chain for one axle and returns a :class:`Study`; the
ride half (Eq. 11, Tables 15-18, axiom 2) is :mod:`ridesim.studies.design_ride`.
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from ridesim.design.axiomatic import (NORMAL, STRONG, Classification, DesignOrder, Group, Grouping, MatrixType,
                               Ordering, best_ordering, classify, coupling_pattern, design_order, dominant_dps,
                               dominant_groups, matrix_type, parse_groups, resolve_groups, upper_measure)
from ridesim.design.matrix import (CONVERGENCE_STEPS_MM, DEFAULT_STEP_MM, DP, DesignMatrix, SdfSensitivity,
                                   StepCheck, axle_dps, fd_design_matrix, ift_design_matrix,
                                   relative_difference, sdf_design_matrix, sdf_sensitivities, step_convergence)
from ridesim.design.sequential import (DEFAULT_LIMIT_MM, DesignProblem, Evaluation, LinearProblem, SdfProblem,
                                       SequentialResult, Step, problem_matrix, sequential_design)
from ridesim.errors import UserError
from ridesim.templates import Template
from ridesim.vehicle.reader import Axle, Vehicle

GROUP_PRESETS = ("paper", "dominant", "all")


@dataclass(frozen=True)
class Study:
    """Everything one design study found, in the paper's order."""

    axle: str
    template: str
    matrix: DesignMatrix  # FRs x base DPs (Tables 8, 9)
    classification: Classification
    matrix_type: MatrixType
    dominant: dict[str, list[tuple[str, float]]]
    grouping: Grouping
    grouped: DesignMatrix  # FRs x new DPs (Eqs. 7, 8 before reordering)
    grouped_type: MatrixType
    ordering: Ordering | None  # None when the grouped matrix is not square
    order: DesignOrder | None
    paper_order: tuple[str, ...]  # Table 12 (FR labels), empty where the paper gives none
    result: SequentialResult
    new_axle: Axle
    groups: str = "paper"  # how the new DPs were chosen (preset name or spec)


def paper_groups(template: Template) -> tuple[Group, ...]:
    """The paper's new DPs for a template (Tables 10, 11); () where the paper gives none."""
    return tuple(Group(g.name, g.members, fr=g.fr, definition=g.definition) for g in template.paper_groups)


def paper_order_labels(template: Template, frs: tuple[str, ...]) -> tuple[str, ...]:
    """The paper's design order (Table 12) as FR labels; () where the paper gives none."""
    return tuple(frs[k - 1] for k in template.paper_order)


def default_groups(spec: str, axle: Axle) -> str:
    """'default' -> 'paper' where the paper gives new DPs for the axle's template, else
    'dominant'; any other spec as it is."""
    if spec != "default":
        return spec
    return "paper" if axle.template.paper_groups else "dominant"


def groups_for(spec: str, axle: Axle, dm: DesignMatrix) -> tuple[Group, ...]:
    """'paper' (Tables 10/11), 'dominant' (one DP per FR), 'all' (every base DP), or a spec."""
    if spec == "paper":
        if not axle.template.paper_groups:
            raise UserError(f"--groups paper: the paper gives no new DPs for a {axle.template.title}")
        return paper_groups(axle.template)
    if spec == "dominant":
        return dominant_groups(dm)
    if spec == "all":
        from ridesim.design.axiomatic import dp_number

        return tuple(Group(f"DP{dp_number(d)}'", (dp_number(d),), weights=(1.0,), definition=d) for d in dm.dps)
    return parse_groups(spec)


def sdf_study(axle: Axle, groups: str = "paper", strategy: str = "simultaneous",
              limit_mm: float = DEFAULT_LIMIT_MM, max_iter: int = 30, dp_set: str | None = None,
              strong: float = STRONG, normal: float = NORMAL) -> Study:
    """Design matrix -> classification -> new DPs -> ordering -> sequential design, for one axle."""
    groups = default_groups(groups, axle)
    dps = axle_dps(axle, dp_set)
    dm = ift_design_matrix(axle, dps)
    grouping = resolve_groups(groups_for(groups, axle, dm), dm)
    grouped = grouping.apply(dm)
    k, m = len(grouping.names), len(dm.frs)
    ordering = best_ordering(grouped) if k == m else None
    order = design_order(grouped, ordering) if ordering else None
    if strategy == "sequence" and ordering is None:
        raise UserError(f"--strategy sequence needs one new DP per FR ({m}); these groups give {k} "
                        "(use --strategy simultaneous)")
    problem = SdfProblem(axle, dps)
    pairs = tuple(zip(ordering.rows, ordering.cols)) if ordering else None
    result = sequential_design(problem, grouping.direction, grouping.names, pairs, strategy, limit_mm, max_iter)
    new_axle = problem.axle_at(result.final.x)
    return Study(axle.position, axle.template.name, dm, classify(dm, strong, normal), matrix_type(dm, strong, normal),
                 dominant_dps(dm, strong), grouping, grouped, matrix_type(grouped, strong, normal), ordering, order,
                 paper_order_labels(axle.template, dm.frs), result, new_axle, groups)


def designed_vehicle(vehicle: Vehicle, study: Study) -> Vehicle:
    """The vehicle with the study's axle replaced by the designed one (and a name that says so)."""
    return replace(vehicle.with_axle(study.new_axle), name=f"{vehicle.name}-{study.axle}-designed")


def vehicle_toml(vehicle: Vehicle, study: Study) -> str:
    """TOML of the designed vehicle, with a header saying what changed."""
    v = designed_vehicle(vehicle, study)
    r = study.result
    lines = [
        f"# ridesim design: {study.axle} axle hardpoints moved by sequential design (Eq. 9),",
        f"# {len(r.new_dps)} new DPs (--groups {study.groups}), strategy {r.strategy}, limits +-{r.limit_mm:g} mm;",
        f"# sum of indices {r.start.merit:.6g} -> {r.final.merit:.6g} ({100 * r.reduction:.1f} % lower), "
        f"stop: {r.stop}.",
        f"# Everything else as in the source vehicle {vehicle.name!r}; its comments are not copied.",
        "",
    ]
    return "\n".join(lines) + v.to_toml()


def hardpoint_changes(before: Axle, after: Axle) -> dict[str, tuple[float, float, float]]:
    """Per moved hardpoint, the move (dx, dy, dz) in mm."""
    out = {}
    for name, x in after.hardpoints.items():
        d = np.array(x) - np.array(before.hardpoints[name])
        if np.any(d != 0):
            out[name] = tuple(float(c) for c in d)
    return out


__all__ = [
    # matrices
    "DP", "DesignMatrix", "SdfSensitivity", "StepCheck", "axle_dps", "sdf_design_matrix", "fd_design_matrix",
    "ift_design_matrix", "sdf_sensitivities", "step_convergence", "relative_difference", "DEFAULT_STEP_MM",
    "CONVERGENCE_STEPS_MM",
    # axiomatic reading
    "STRONG", "NORMAL", "Classification", "classify", "MatrixType", "matrix_type", "coupling_pattern",
    "dominant_dps", "Group", "Grouping", "paper_groups", "resolve_groups", "dominant_groups", "parse_groups",
    "Ordering", "best_ordering", "upper_measure", "DesignOrder", "design_order", "paper_order_labels",
    # sequential design
    "DesignProblem", "Evaluation", "SdfProblem", "LinearProblem", "problem_matrix", "sequential_design",
    "SequentialResult", "Step", "DEFAULT_LIMIT_MM",
    # studies
    "Study", "sdf_study", "default_groups", "groups_for", "GROUP_PRESETS", "designed_vehicle", "vehicle_toml", "hardpoint_changes",
]
