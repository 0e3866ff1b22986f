"""Tables 10-12: the paper's SDF design of its McPherson front and five-link rear.

``*_NEW_DPS`` (Tables 10 and 11): the new DPs, each a group of base DPs (the paper's
numbering) that move together, the FR (1-based) it is paired with in Eqs. 7 and 8 and the
paper's words for it, as (name, members, fr, definition). ``*_DESIGN_ORDER`` (Table 12): the
order the FRs are designed in, by FR number. The templates (ridesim.templates) carry them.
"""

MCPHERSON_NEW_DPS = (  # Table 10
    ("DP1'", (3, 6), 1, "Z of the tie rod (both ends)"),
    ("DP2'", (20,), 2, "Y of the strut top mount"),
    ("DP3'", (12, 15), 3, "Z of the lower-arm front and rear bushes"),
    ("DP4'", (8, 9), 4, "Y, Z of the lower ball joint"),
    ("DP5'", (7, 19), 5, "X of the ball joint and of the strut top"),
)
FIVE_LINK_NEW_DPS = (  # Table 11
    ("DP1'", (3, 6), 1, "Z of the tie rod (both ends)"),
    ("DP2'", (21, 24), 2, "Z of the upper lateral link (both ends)"),
    ("DP3'", (27, 15), 3, "Z of the upper and lower trailing links at the wheel"),
)
MCPHERSON_DESIGN_ORDER = (5, 4, 3, 2, 1)  # Table 12
FIVE_LINK_DESIGN_ORDER = (2, 3, 1)  # Table 12
