"""Example inputs built in code, for trying ridesim and for checking it: :mod:`ridesim.examples.fe_frame`,
a beam-frame FE car body with its own eigensolve (NPZ and Nastran BDF + OP2 writers)."""
