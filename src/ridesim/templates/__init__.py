"""Suspension templates: each suspension type written once, as data.

A template names the hardpoints of the right-hand corner (in DP order: the paper's
Tables 5 and 6), the composite joints that connect the wheel carrier to the body
(paper Table 2), where the spring, damper and steering axis are, and the paper's new
DPs and design order for it. The kinematic solver, the DP list, the vehicle file's
``masses`` and ``bushings`` keys, the MJCF builder's corner and the design study all read
the same template, so a new suspension type is one new module and its name in ``TEMPLATES``' list.
"""
from __future__ import annotations

from ridesim.registry import Registry
from ridesim.templates.base import Hardpoint, Joint, Masses, NewDP, Part, Template, dp_label

__all__ = ["TEMPLATES", "Hardpoint", "Joint", "Masses", "NewDP", "Part", "Template", "dp_label"]

#: Suspension type name (the vehicle file's ``suspension``) -> its template.
TEMPLATES: Registry[Template] = Registry.of_modules("suspension type", __name__,
                                                    ("mcpherson", "five_link", "double_wishbone"), "TEMPLATE")
