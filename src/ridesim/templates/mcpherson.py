"""McPherson strut front suspension (paper Table 5, Fig. 2).

Carrier = knuckle with the strut tube. Tie rod: SS link to a fixed rack (non-steered
study). Lower arm: SR (ball joint on the knuckle, bush axis on the body). Strut: SC/CU
(the knuckle's strut axis slides through the top mount). Steering axis: lower ball
joint to strut top mount. The spring and damper act along the strut.
"""
from ridesim.paper import sdf_design
from ridesim.templates.base import Hardpoint, Joint, NewDP, Template

TEMPLATE = Template(
    name="mcpherson",
    title="McPherson strut",
    hardpoints=(
        Hardpoint("tie_rod_outer", "tie rod, wheel side", "carrier"),
        Hardpoint("tie_rod_inner", "tie rod, body side (rack)", "body"),
        Hardpoint("lower_ball_joint", "lower arm, ball joint", "carrier"),
        Hardpoint("lower_arm_front", "lower arm, front bush", "body"),
        Hardpoint("lower_arm_rear", "lower arm, rear bush", "body"),
        Hardpoint("strut_lower", "strut, wheel side", "carrier"),
        Hardpoint("strut_top", "strut, top mount", "body"),
        Hardpoint("wheel_centre", "wheel centre", "carrier", design_parameter=False),
    ),
    joints=(
        Joint("tie_rod", "tie rod", "SS", ("tie_rod_outer", "tie_rod_inner")),
        Joint("lower_arm", "lower arm", "SR", ("lower_ball_joint", "lower_arm_front", "lower_arm_rear")),
        Joint("strut", "strut", "SC", ("strut_lower", "strut_top")),
    ),
    spring_points=("strut_lower", "strut_top"),
    steering_axis=("lower_ball_joint", "strut_top"),
    paper_dp_points=7,
    paper_groups=tuple(NewDP(*g) for g in sdf_design.MCPHERSON_NEW_DPS),  # Table 10
    paper_order=sdf_design.MCPHERSON_DESIGN_ORDER,  # Table 12
)
