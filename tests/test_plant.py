"""The plant's conditions that the controller is never told (issue 10's scripting): friction,
actuation delay, payload and velocity kicks, from Python, scenario files and the CLI."""

import numpy as np
import pytest

import legato
from legato import errors
from legato.sim.plant import Disturbance, DisturbanceSchedule, Plant, PlantOptions
from legato.sim.runner import CommandPoint, CommandSchedule, Simulation


def plant(**options):
    model, profile = legato.load_robot("hyq")
    return Plant(profile, list(model.joint_names), plant=PlantOptions(**options))


def test_friction_is_every_geoms():
    p = plant(friction=0.3)
    assert np.all(p.model.geom_friction[:, 0] == 0.3)  # feet, floor, robot: a contact takes the larger
    assert np.all(plant().model.geom_friction[:, 0] > 0.3)


def test_actuation_delay_holds_the_commands_back():
    p = plant(actuation_delay=0.003)
    assert p.delay_ticks == 3
    applied = []
    for k in range(8):
        p.apply_torques(np.full(12, float(k + 1)))
        applied.append(p.data.ctrl[0])
    assert applied == [0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 4.0, 5.0]


def test_payload_adds_mass_the_controller_does_not_know():
    base = plant().model.body_mass.sum()
    assert plant(payload_kg=12.5).model.body_mass.sum() == pytest.approx(base + 12.5)
    ctrl = legato.make_locomotion("hyq")
    assert ctrl.model.total_mass == pytest.approx(legato.load_robot("hyq")[0].total_mass)


def test_a_velocity_kick_changes_the_trunk_velocity_at_once():
    p = plant()
    schedule = DisturbanceSchedule([Disturbance(t=0.5, velocity=(0.0, 1.0, 0.0))], walk_start=1.0, dt=p.dt)
    before = p.data.qvel[:3].copy()
    schedule.apply_due(p, 1499)
    np.testing.assert_array_equal(p.data.qvel[:3], before)
    schedule.apply_due(p, 1500)
    np.testing.assert_allclose(p.data.qvel[:3] - before, [0.0, 1.0, 0.0])
    schedule.apply_due(p, 1600)  # once
    np.testing.assert_allclose(p.data.qvel[:3] - before, [0.0, 1.0, 0.0])


def test_plant_options_are_checked():
    for kwargs, message in ((dict(friction=0.0), "friction must be a finite number > 0"),
                            (dict(actuation_delay=-0.001), "actuation_delay must be a finite number >= 0"),
                            (dict(actuation_delay=1.0), "at most 0.1 s"),
                            (dict(payload_kg=float("nan")), "payload_kg must be a finite number >= 0")):
        with pytest.raises(errors.InvalidParameterError, match=message):
            PlantOptions(**kwargs)
    with pytest.raises(errors.UnknownNameError, match="unknown keys \\['frictoin'\\]"):
        PlantOptions.from_dict({"frictoin": 0.3})
    with pytest.raises(errors.InvalidParameterError, match="needs a force, a torque or a velocity"):
        Disturbance(t=1.0)
    with pytest.raises(errors.InvalidParameterError, match="duration must be > 0 s for a force"):
        Disturbance(t=1.0, force=(10.0, 0.0, 0.0))
    with pytest.raises(errors.InvalidParameterError, match="velocity must be finite and within"):
        Disturbance(t=1.0, velocity=(100.0, 0.0, 0.0))


def test_scenario_plant_table_and_cli(tmp_path):
    from legato.cli import main
    from legato.scenarios import Scenario

    sc = Scenario.from_dict({"name": "x", "plant": {"friction": 0.5, "actuation_delay": 0.001},
                             "disturbance": [{"t": 1.0, "velocity": [0.0, 0.3, 0.0]}]})
    again = Scenario.from_dict(__import__("tomllib").loads(sc.to_toml()))
    assert again == sc
    with pytest.raises(errors.UnknownNameError, match="\\[plant\\] has unknown keys \\['mu'\\]"):
        Scenario.from_dict({"name": "x", "plant": {"mu": 0.5}})
    out = tmp_path / "run.npz"
    assert main(["run", "--duration", "1", "--friction", "0.6", "--delay", "0.001", "--payload", "5",
                 "--log", str(out), "--quiet"]) == 0
    meta = legato.sim.runner.RunLog.load(out).meta
    assert meta["plant"] == {"friction": 0.6, "actuation_delay": 0.001, "payload_kg": 5.0}


def test_a_kick_pushes_the_walking_robot():
    def run(kicks):
        return Simulation("hyq").run(2.0, CommandSchedule([CommandPoint(t=0.0, gait="trot", walk=True)]),
                                     disturbances=kicks)
    calm, kicked = run([]), run([Disturbance(t=1.0, velocity=(0.0, 0.4, 0.0))])
    i = int(round(4.0 / calm.dt))  # walk start 3 s + 1 s
    jump = kicked.arrays["qvel"][i, 1] - calm.arrays["qvel"][i, 1]
    assert jump == pytest.approx(0.4, abs=1e-3)  # the logged state after the kick's tick
    assert kicked.arrays["qpos"][-1, 1] - calm.arrays["qpos"][-1, 1] > 0.01
