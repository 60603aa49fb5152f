"""Frozen dataclass tree of a validated scene (all defaults filled in, SI units).

Instances are built by :func:`shipwave.config.load_scene`.  The scene-value
fields deliberately carry no defaults of their own -- the schema's ``default``
fields are the single source of default values.  A key whose default depends on
another value is null in the schema and None here; its rule is one function of
:mod:`shipwave.config.derived`.  Derived quantities of the numerics (h, support
radius, skin, neighbour reach) are properties of :class:`Numerics`.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from .derived import neighbour_reach, neighbour_skin, smoothing_length, support_radius

__all__ = ["Vec3", "AXES", "Domain", "Wall", "FluidBlock", "Physics", "Numerics",
           "RunSettings", "SceneConfig", "OpenBoundariesConfig", "Relaxation", "ParticleShifting"]

Vec3 = tuple[float, float, float]
AXES = ("x", "y", "z")


@dataclass(frozen=True)
class Domain:
    """Axis-aligned box holding the simulation, m."""
    min: Vec3
    max: Vec3

    @property
    def size(self) -> Vec3:
        return tuple(b - a for a, b in zip(self.min, self.max))  # type: ignore[return-value]

    def to_dict(self) -> dict:
        return {"min": list(self.min), "max": list(self.max)}


@dataclass(frozen=True)
class Wall:
    """Free-slip mirror wall on a face of the domain: plane ``x[axis_index] == position``."""
    axis: str       # 'x' | 'y' | 'z'
    side: str       # 'min' | 'max'
    position: float  # m, the coordinate of the domain face

    @property
    def axis_index(self) -> int:
        return AXES.index(self.axis)

    @property
    def normal(self) -> Vec3:
        """Unit normal pointing into the fluid."""
        n = [0.0, 0.0, 0.0]
        n[self.axis_index] = 1.0 if self.side == "min" else -1.0
        return tuple(n)  # type: ignore[return-value]

    def to_dict(self) -> dict:
        return {"axis": self.axis, "side": self.side}


@dataclass(frozen=True)
class FluidBlock:
    """Box filled with fluid particles on a cubic lattice of spacing dx, m."""
    min: Vec3
    max: Vec3

    @property
    def size(self) -> Vec3:
        return tuple(b - a for a, b in zip(self.min, self.max))  # type: ignore[return-value]

    def to_dict(self) -> dict:
        return {"box": {"min": list(self.min), "max": list(self.max)}}


@dataclass(frozen=True)
class Body:
    """A fixed body imposed by boundary integrals: ``kind`` box | wigley | file and its parameters."""
    name: str
    kind: str
    params: tuple          # sorted (key, value) pairs of the kind's mapping (file: (("path", abs path),))
    element_size: Any      # m, or None for the kind's default (derived.default_element_size)

    def param(self, key, default=None):
        return dict(self.params).get(key, default)

    def to_dict(self) -> dict:
        spec = dict(self.params)
        value = spec["path"] if self.kind == "file" else {k: _plain(v) for k, v in spec.items()}
        return {"name": self.name, self.kind: value, "element_size": self.element_size}


@dataclass(frozen=True)
class Probe:
    """A probe sampled during the run: quantity height [m] or pressure [Pa] at position [m]."""
    name: str
    quantity: str
    position: Vec3

    def to_dict(self) -> dict:
        return {"name": self.name, "quantity": self.quantity, "position": list(self.position)}


@dataclass(frozen=True)
class Physics:
    rho0: float           # kg/m^3
    gravity: Vec3          # m/s^2
    c0: float             # m/s, effective (given, or derived when c0_derived)
    c0_factor: float      # -
    u_max: float          # m/s
    c0_derived: bool      # True when the file had c0: null

    @property
    def g(self) -> float:
        return math.sqrt(sum(c * c for c in self.gravity))

    def to_dict(self) -> dict:
        return {"rho0": self.rho0, "gravity": list(self.gravity), "c0": self.c0,
                "c0_factor": self.c0_factor, "u_max": self.u_max}


@dataclass(frozen=True)
class Numerics:
    dx: float             # m, after --scale
    h_over_dx: float
    kernel: str           # 'gaussian' | 'wendland_c2'
    cfl: float
    density_diffusion: str  # 'antuono' | 'molteni_colagrossi' | 'none'
    delta: float
    alpha: float
    neighbour_skin: float   # fraction of the kernel support radius
    density_bound: float    # max |rho-rho0|/rho0
    body_pressure_form: str  # "symmetric" | "difference" (next to bodies)
    body_fill_gap: float     # fraction of dx: the fill keeps particles at least this far from bodies

    @property
    def h(self) -> float:
        """Smoothing length, m."""
        return smoothing_length(self.h_over_dx, self.dx)

    @property
    def support_radius(self) -> float:
        """Kernel support radius, m (3h Gaussian, 2h Wendland C2)."""
        return support_radius(self.kernel, self.h)

    @property
    def skin(self) -> float:
        """Verlet-list skin, m: neighbour_skin x the support radius (the solver Scene's ``skin``)."""
        return neighbour_skin(self.neighbour_skin, self.kernel, self.h)

    @property
    def reach(self) -> float:
        """Neighbour reach, m: support radius + skin."""
        return neighbour_reach(self.neighbour_skin, self.kernel, self.h)

    def to_dict(self) -> dict:
        return {k: getattr(self, k) for k in self.__dataclass_fields__}


@dataclass(frozen=True)
class RunSettings:
    t_end: float                # s
    snapshot_interval: float    # s (derived.snapshot_interval when not given)
    diagnostics_interval: float  # s, 0 = every step
    progress_interval_s: float  # wall-clock s

    def to_dict(self) -> dict:
        return {k: getattr(self, k) for k in self.__dataclass_fields__}


@dataclass(frozen=True)
class OpenBoundariesConfig:
    """The open channel of ``open_boundaries:`` (SI units; None = the rule of :mod:`.derived`)."""
    inflow_position: float    # m
    velocity: float           # m/s
    depth: float              # m
    ramp_time: Any            # s or None (derived.ramp_time: half a flow-through)
    outflow_position: float   # m
    outflow_length: Any       # m or None (derived.outflow_length: 3h + skin + dx)
    damping_length: Any       # m or None (derived.damping_length: 2 pi U^2 / g); 0 = no damping zone
    sigma_max: Any            # 1/s or None (derived.sigma_max: 3 g / U)
    relax_density: bool
    outflow_mode: str         # hydrostatic | free
    lateral_width: float      # m; 0 = no lateral damping strips
    lateral_sides: tuple      # ("min", "max") or one of them

    def to_dict(self) -> dict:
        return {"inflow": {"position": self.inflow_position, "velocity": self.velocity, "depth": self.depth,
                           "ramp_time": self.ramp_time},
                "outflow": {"position": self.outflow_position, "length": self.outflow_length,
                            "mode": self.outflow_mode},
                "damping": {"length": self.damping_length, "sigma_max": self.sigma_max,
                            "relax_density": self.relax_density, "lateral_width": self.lateral_width,
                            "lateral_sides": list(self.lateral_sides)}}


@dataclass(frozen=True)
class Relaxation:
    """Damped relaxation at rest before t = 0 (``relaxation:``; solver.relaxation)."""
    duration: float          # s
    damping_time: Any        # s, or None (solver.relaxation.default_damping_time: 10 h/c0)

    def to_dict(self) -> dict:
        return {"duration": self.duration, "damping_time": self.damping_time}


@dataclass(frozen=True)
class ParticleShifting:
    """Particle shifting after each step (``particle_shifting:``; solver.shifting)."""
    coefficient: float

    def to_dict(self) -> dict:
        return {"coefficient": self.coefficient}


@dataclass(frozen=True)
class Packing:
    """Particle packing next to the bodies before t = 0 (``packing:``; solver.packing)."""
    iterations: int

    def to_dict(self) -> dict:
        return {"iterations": self.iterations}


@dataclass(frozen=True)
class MultiResolution:
    """Two-band layout (``multi_resolution:``): fine band ``band_depth`` [m] under the still-water level,
    coarse spacing ``ratio`` x dx below (shipwave.scenes.two_band_fluid)."""
    band_depth: float
    ratio: float

    def to_dict(self) -> dict:
        return {"band_depth": self.band_depth, "ratio": self.ratio}


@dataclass(frozen=True)
class ExtractSettings:
    """Free-surface product settings of ``extract:`` (shipwave extract; None/() = the rule of :mod:`.derived`)."""
    mean_window: Any  # (t0, t1) s, or None (derived.mean_window: the second half of the run)
    cuts: tuple       # y of the longitudinal cuts [m]; () = one mid-domain (derived.extract_cuts)
    spacing: Any      # grid spacing [m], or None (derived.extract_spacing: dx)

    def to_dict(self) -> dict:
        return {"mean_window": None if self.mean_window is None else list(self.mean_window),
                "cuts": list(self.cuts), "spacing": self.spacing}


@dataclass(frozen=True)
class SceneConfig:
    name: str
    description: str
    domain: Domain
    walls: tuple[Wall, ...]
    fluid: tuple[FluidBlock, ...]
    physics: Physics
    numerics: Numerics
    run: RunSettings
    source: Path                 # the scene file, as given to load_scene
    bodies: tuple                # Body, ...
    probes: tuple                # Probe, ...
    open_boundaries: Any         # OpenBoundariesConfig or None (closed scene)
    relaxation: Any              # Relaxation or None (start from the lattice)
    packing: Any                 # Packing or None (no packing)
    multi_resolution: Any        # MultiResolution or None (one resolution)
    extract: ExtractSettings
    particle_shifting: Any       # ParticleShifting or None (no shifting)
    scale: float = 1.0           # dx multiplier that was applied
    overrides: tuple[tuple[str, Any], ...] = field(default=(), compare=False, hash=False)

    @property
    def still_water_level(self) -> float | None:
        """z [m] of the still water (:func:`still_water_level`; None: blocks of different tops)."""
        return still_water_level(self.to_dict(provenance=False))

    def to_dict(self, provenance: bool = True) -> dict:
        """Plain JSON-able dict of the effective scene.

        Without provenance it is a valid scene in file format (dx already
        scaled, c0 resolved): dumping it to YAML and loading it again gives
        equal domain, walls, fluid, physics values, numerics and run.  With
        provenance, a ``provenance`` entry records the source file, scale,
        overrides and whether c0 was derived.
        """
        out: dict[str, Any] = {
            "name": self.name,
            "description": self.description,
            "domain": self.domain.to_dict(),
            "walls": [w.to_dict() for w in self.walls],
            "fluid": [b.to_dict() for b in self.fluid],
            "bodies": [b.to_dict() for b in self.bodies],
            "probes": [p.to_dict() for p in self.probes],
            "physics": self.physics.to_dict(),
            "numerics": self.numerics.to_dict(),
            "run": self.run.to_dict(),
            "extract": self.extract.to_dict(),
        }
        if self.open_boundaries is not None:
            out["open_boundaries"] = self.open_boundaries.to_dict()
        if self.relaxation is not None:
            out["relaxation"] = self.relaxation.to_dict()
        if self.packing is not None:
            out["packing"] = self.packing.to_dict()
        if self.multi_resolution is not None:
            out["multi_resolution"] = self.multi_resolution.to_dict()
        if self.particle_shifting is not None:
            out["particle_shifting"] = self.particle_shifting.to_dict()
        if provenance:
            out["provenance"] = {
                "source": str(self.source),
                "source_resolved": str(Path(self.source).resolve()),
                "scale": self.scale,
                "overrides": {k: _plain(v) for k, v in self.overrides},
                "c0_derived": self.physics.c0_derived,
            }
        return out


def still_water_level(d: dict) -> float | None:
    """The still-water level z [m] of a scene in file form (``SceneConfig.to_dict()``, run.json's
    ``scene_config``): the bed plus the inflow depth in an open channel; in a closed scene with gravity
    along -z, the common top of the fluid blocks; None when the blocks' tops differ (no single level)."""
    ob = d.get("open_boundaries")
    if ob:
        return float(d["domain"]["min"][2] + ob["inflow"]["depth"])
    tops = {round(float(b["box"]["max"][2]), 12) for b in d["fluid"]}
    g = d["physics"]["gravity"]
    if len(tops) != 1 or g[0] != 0.0 or g[1] != 0.0 or not g[2] < 0.0:
        return None
    return float(d["fluid"][0]["box"]["max"][2])


def _plain(value: Any) -> Any:
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    return value
