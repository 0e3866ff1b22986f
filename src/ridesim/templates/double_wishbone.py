"""Double wishbone (short-long arm, SLA) suspension, front (steered) or rear (fixed toe).

Carrier = knuckle (upright). Lower and upper arms: SR (ball joint on the knuckle, bush
axis through the two body-side bushes). Tie rod (front, to a fixed rack) or toe link
(rear): SS. Steering axis (caster, kingpin offset): lower to upper ball joint. The
spring/damper acts between a point on the lower arm (it rotates with the arm about its
bush axis) and a body point. DPs: the eight linkage hardpoints, 24 coordinates.
"""
from ridesim.templates.base import Hardpoint, Joint, Template

TEMPLATE = Template(
    name="double_wishbone",
    title="double wishbone (SLA)",
    hardpoints=(
        Hardpoint("tie_rod_outer", "tie rod / toe link, wheel side", "carrier"),
        Hardpoint("tie_rod_inner", "tie rod / toe link, body side", "body"),
        Hardpoint("lower_ball_joint", "lower arm, ball joint", "carrier"),
        Hardpoint("lower_arm_front", "lower arm, front bush", "body"),
        Hardpoint("lower_arm_rear", "lower arm, rear bush", "body"),
        Hardpoint("upper_ball_joint", "upper arm, ball joint", "carrier"),
        Hardpoint("upper_arm_front", "upper arm, front bush", "body"),
        Hardpoint("upper_arm_rear", "upper arm, rear bush", "body"),
        Hardpoint("wheel_centre", "wheel centre", "carrier", design_parameter=False),
        Hardpoint("spring_lower", "spring/damper, on the lower arm", "lower_arm", design_parameter=False),
        Hardpoint("spring_upper", "spring/damper, body side", "body", design_parameter=False),
    ),
    joints=(
        Joint("tie_rod", "tie rod / toe link", "SS", ("tie_rod_outer", "tie_rod_inner")),
        Joint("lower_arm", "lower arm", "SR", ("lower_ball_joint", "lower_arm_front", "lower_arm_rear")),
        Joint("upper_arm", "upper arm", "SR", ("upper_ball_joint", "upper_arm_front", "upper_arm_rear")),
    ),
    spring_points=("spring_lower", "spring_upper"),
    steering_axis=("lower_ball_joint", "upper_ball_joint"),
    paper_dp_points=8,
)
