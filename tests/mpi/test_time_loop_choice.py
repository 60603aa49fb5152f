"""The one place that picks the time loop (solver.parallel.launch.time_loop), without starting MPI."""
import types

from solver import Simulation
from solver.open_boundaries import OpenChannelSimulation
from solver.parallel.launch import simulation_factory, time_loop


def _clean(monkeypatch):
    for key in ("PMI_SIZE", "OMPI_COMM_WORLD_SIZE"):
        monkeypatch.delenv(key, raising=False)


def test_a_serial_closed_scene_gets_the_plain_loop_and_an_open_one_the_channel_loop(monkeypatch):
    _clean(monkeypatch)
    assert time_loop(types.SimpleNamespace(channel=None)) is Simulation
    assert time_loop(types.SimpleNamespace()) is Simulation  # a scene type without open boundaries at all
    assert time_loop(types.SimpleNamespace(channel=object())) is OpenChannelSimulation


def test_under_a_launcher_with_more_than_one_rank_every_scene_gets_the_distributed_factory(monkeypatch):
    _clean(monkeypatch)
    monkeypatch.setenv("PMI_SIZE", "2")
    for scene in (types.SimpleNamespace(channel=None), types.SimpleNamespace(channel=object())):
        make = time_loop(scene)
        assert make not in (Simulation, OpenChannelSimulation)
        assert make.__qualname__ == simulation_factory().__qualname__  # the factory's constructor
    monkeypatch.setenv("PMI_SIZE", "1")  # mpiexec -n 1 is a serial run
    assert time_loop(types.SimpleNamespace(channel=None)) is Simulation
