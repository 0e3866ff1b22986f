"""Tables 17 and 18: the combined SDF + ride marks of each DP (A ride-sensitive, B
SDF-sensitive, C both, "" blank).

Only Table 17 (McPherson, front) can be read from the scan, and only in part: its row
numbers are partly garbled (read in sequence), so treat :data:`FRONT` as uncertain; Table 18
is not legible. :data:`COLUMNS`: the paper's columns, an SDF FR paired with a ride position.
"""

COLUMNS = ("toe (driver)", "camber (floor)", "W/B (steering)", "KPO (passenger)", "caster (VIP)")

FRONT: dict[int, tuple[str, str, str, str, str]] = {  # Table 17: DP number -> a mark per column
    2: ("A", "A", "", "", ""), 3: ("B", "A", "", "", ""), 5: ("", "", "", "", "A"), 6: ("B", "", "", "", ""),
    7: ("", "", "", "", "B"), 8: ("", "", "", "B", ""), 9: ("C", "C", "A", "A", ""), 12: ("C", "C", "C", "A", ""),
    15: ("", "", "B", "", ""), 16: ("A", "A", "A", "A", "A"), 17: ("A", "C", "A", "A", "A"),
    19: ("A", "A", "A", "A", "C"), 20: ("A", "C", "A", "A", ""),
}
