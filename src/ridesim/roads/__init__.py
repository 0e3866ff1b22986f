"""Road profiles: the built-in kinds, CSV and ISO 8608 (profiles), ASAM OpenCRG files (crg), and
a road from a spec string or TOML table (specs). The public names of all three are here."""
from ridesim.roads.crg import CrgRoad
from ridesim.roads.profiles import (ISO8608_CLASS_GD, TRACKS, BarCleat, CsvProfile, HaversineBump, Iso8608, Pothole,
                                    Road, RoadError, Step, write_profile_csv)
from ridesim.roads.specs import load_road_file, road_from_spec, source_file

__all__ = ["CrgRoad", "ISO8608_CLASS_GD", "TRACKS", "BarCleat", "CsvProfile", "HaversineBump", "Iso8608", "Pothole",
           "Road", "RoadError", "Step", "write_profile_csv", "load_road_file", "road_from_spec", "source_file"]
