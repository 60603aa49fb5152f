"""run.json's scene summary quotes the alpha term's equivalent viscosity nu = alpha h c0 / 10 (3D)."""
from pathlib import Path

import pytest

from shipwave.config import load_scene
from shipwave.scenes import build_scene

CASE = Path(__file__).resolve().parents[3] / "config" / "cases" / "dam_break_quasi2d.yaml"


@pytest.mark.parametrize("alpha", [0.01, 0.03])
def test_artificial_viscosity_in_summary(alpha):
    scene = build_scene(load_scene(CASE, scale=2, overrides={"numerics.alpha": alpha}))
    s = scene.summary()
    assert s["artificial_viscosity_m2_s"] == pytest.approx(alpha * scene.h * scene.eos.c0 / 10.0, rel=1e-15)


def test_no_alpha_term_no_viscosity():
    scene = build_scene(load_scene(CASE, scale=2, overrides={"numerics.alpha": 0.0}))
    assert scene.summary()["artificial_viscosity_m2_s"] == 0.0
