"""The vehicle file (TOML) read into a validated, immutable Vehicle (reader); run bounds (bounds), force elements (force_elements), roll rates at design (roll). Tyres: ridesim.tyres."""
