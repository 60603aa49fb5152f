"""Scene files: format (scene.schema.yaml), loading and validation.

    from shipwave.config import load_scene, SceneError
    scene = load_scene("config/cases/dam_break_quasi2d.yaml", scale=2.0,
                       overrides={"run.t_end": 0.1})
    scene.numerics.dx, scene.physics.c0, scene.to_dict()

Every bad input raises :class:`SceneError` with a one-paragraph message naming
the file, the key path, what is wrong and how to fix it.
"""
from .errors import SceneError, SceneWarning
from .model import (Domain, FluidBlock, Numerics, Physics, RunSettings, SceneConfig,
                    Wall)
from .scene_file import load_scene, parse_override
from .schema import load_schema

__all__ = ["load_scene", "parse_override", "load_schema", "SceneError", "SceneWarning",
           "SceneConfig", "Domain", "Wall", "FluidBlock", "Physics", "Numerics",
           "RunSettings"]
