"""Tables 10-12: the paper's SDF design of each suspension template (by its registry name).

:data:`NEW_DPS` (Tables 10 and 11): the new DPs, each a group of base DPs (the paper's
numbering) that move together, with the FR it is paired with in Eqs. 7 and 8 and the
paper's words for it. :data:`DESIGN_ORDER` (Table 12): the order the FRs are designed in,
by FR number.
"""

NEW_DPS: dict[str, tuple[dict, ...]] = {
    "mcpherson": (  # Table 10
        {"name": "DP1'", "members": (3, 6), "fr": 1, "definition": "Z of the tie rod (both ends)"},
        {"name": "DP2'", "members": (20,), "fr": 2, "definition": "Y of the strut top mount"},
        {"name": "DP3'", "members": (12, 15), "fr": 3, "definition": "Z of the lower-arm front and rear bushes"},
        {"name": "DP4'", "members": (8, 9), "fr": 4, "definition": "Y, Z of the lower ball joint"},
        {"name": "DP5'", "members": (7, 19), "fr": 5, "definition": "X of the ball joint and of the strut top"},
    ),
    "five_link": (  # Table 11
        {"name": "DP1'", "members": (3, 6), "fr": 1, "definition": "Z of the tie rod (both ends)"},
        {"name": "DP2'", "members": (21, 24), "fr": 2, "definition": "Z of the upper lateral link (both ends)"},
        {"name": "DP3'", "members": (27, 15), "fr": 3,
         "definition": "Z of the upper and lower trailing links at the wheel"},
    ),
}

DESIGN_ORDER: dict[str, tuple[int, ...]] = {"mcpherson": (5, 4, 3, 2, 1), "five_link": (2, 3, 1)}  # Table 12
