"""The paper's data, kept apart from the tool: the published values and targets of
'Ride Comfort Evaluation and Suspension Design Using Axiomatic Design', J. Mech. Sci. Tech. 21
(2007) 1066-1076, Tables 5-18, as far as its scan can be read.

One module per table group; the tool reads them (the design presets, the report's "paper"
columns) and nothing here depends on the tool. The built-in paper sedan itself is a vehicle
file (``ridesim/data/paper_sedan.toml`` and its .tir files), like any other car.
"""
