"""Five-link (multi-link) rear suspension (paper Table 6, Fig. 3).

Five SS links between the wheel carrier and the body: tie rod (toe link), lower lateral,
lower trailing, upper lateral (UF) and upper trailing (UR). The paper's 27 DPs leave out
the tenth hardpoint (upper trailing, body side). The spring/damper is not in the paper:
it acts between a carrier point and a body point that the vehicle file states.
"""
from ridesim.paper import sdf_design
from ridesim.templates.base import Hardpoint, Joint, NewDP, Template

_LINKS = (
    ("tie_rod", "tie rod (toe link)"),
    ("lower_lateral", "lower lateral link"),
    ("lower_trailing", "lower trailing link"),
    ("upper_lateral", "upper lateral link (UF)"),
    ("upper_trailing", "upper trailing link (UR)"),
)

TEMPLATE = Template(
    name="five_link",
    title="five-link (multi-link)",
    hardpoints=tuple(
        hp
        for key, label in _LINKS
        for hp in (
            Hardpoint(f"{key}_outer", f"{label}, wheel side", "carrier"),
            Hardpoint(f"{key}_inner", f"{label}, body side", "body"),
        )
    )
    + (
        Hardpoint("wheel_centre", "wheel centre", "carrier", design_parameter=False),
        Hardpoint("spring_lower", "spring/damper, carrier side", "carrier", design_parameter=False),
        Hardpoint("spring_upper", "spring/damper, body side", "body", design_parameter=False),
    ),
    joints=tuple(Joint(key, label, "SS", (f"{key}_outer", f"{key}_inner")) for key, label in _LINKS),
    spring_points=("spring_lower", "spring_upper"),
    steering_axis=None,
    paper_dp_points=9,
    paper_groups=tuple(NewDP(*g) for g in sdf_design.FIVE_LINK_NEW_DPS),  # Table 11
    paper_order=sdf_design.FIVE_LINK_DESIGN_ORDER,  # Table 12
)
