"""Tables 5 and 6: the hardpoints of the paper's car, right corner (mm, vehicle frame).

:data:`HARDPOINTS`: axle -> hardpoint -> ((x, y, z), note). The note says where the scan
was misread and the value reconstructed, or why a point is not among the paper's DPs; ""
where the value is as printed. The report puts them beside the vehicle file's.
"""

HARDPOINTS: dict[str, dict[str, tuple[tuple[float, float, float], str]]] = {
    "front": {  # Table 5, McPherson strut
        "tie_rod_outer": ((1855, 703, 265), ""), "tie_rod_inner": ((1915, 330, 264), ""),
        "lower_ball_joint": ((1716, 738, 135), ""), "lower_arm_front": ((1765, 375, 143), ""),
        "lower_arm_rear": ((2079, 358, 152), ""), "strut_lower": ((1728, 622, 325), ""),
        "strut_top": ((1756, 582, 787), ""), "wheel_centre": ((1724, 772, 256), ""),
        "tyre_contact": ((1724, 772, -67.4), ""),
    },
    "rear": {  # Table 6, five-link
        "tie_rod_outer": ((4505, 724, 143), ""), "tie_rod_inner": ((4505, 323, 162), 'X read "1505": reconstructed'),
        "lower_lateral_outer": ((4346, 679, 190), ""),
        "lower_lateral_inner": ((4316, 379, 198), 'X read "13 16": reconstructed'),
        "lower_trailing_outer": ((4387, 710, 114), ""),
        "lower_trailing_inner": ((4155, 195, 186), 'X read "1155": reconstructed'),
        "upper_lateral_outer": ((4434, 765, 644), ""), "upper_lateral_inner": ((4624, 542, 635), ""),
        "upper_trailing_outer": ((4431, 765, 611), 'X read "1131": reconstructed'),
        "upper_trailing_inner": ((4350, 561, 620), "not a DP in the paper's 27"),
        "wheel_centre": ((4421, 768, 210), 'X read "1121": reconstructed'),
        "tyre_contact": ((4424, 768, -85.4), ""),
    },
}
