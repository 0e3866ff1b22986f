"""ridesim: full-vehicle ride simulation and axiomatic suspension design on MuJoCo."""
__version__ = "0.1.0"
