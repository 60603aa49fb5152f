"""shipwave: the campaign toolkit around the delta-SPH solver (config -> scenes, stage CLIs, products)."""
__version__ = "0.1.0"
