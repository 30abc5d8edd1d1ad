"""The corner world on IR-SIM (relnav/sim/corner_irsim.py)."""
import math

import numpy as np
import pytest

pytest.importorskip("irsim")

from relnav.sim.corner import CornerConfig, CornerWorld, cast, segments  # noqa: E402
from relnav.sim.corner_irsim import IrsimCornerWorld, make_world  # noqa: E402

EXACT = CornerConfig(sigma=0, sigma_rel=0, specular_p=0)


@pytest.fixture(scope="module")
def world():
    return IrsimCornerWorld(EXACT)


def test_lidar_beam_0_points_ahead_and_beams_turn_counter_clockwise(world):
    world.reset(options={"pose": (1.0, 1.0, 0.0), "obstacles": []})
    r = world.true_ranges()
    assert r.shape == (16,)
    assert np.isclose(r[0], 2.0)                 # 5 m ahead, clipped at range_max
    assert np.isclose(r[4], 2.0)                 # 3 m to the left
    assert np.isclose(r[8], 1.0, atol=1e-6)      # the wall x = 0 behind
    assert np.isclose(r[12], 1.0, atol=1e-6)     # the wall y = 0 on the right


def test_ranges_match_exact_ray_casting_with_obstacles(world):
    rng = np.random.default_rng(3)
    for _ in range(10):
        world.reset(seed=int(rng.integers(1 << 30)))
        x, y, h = world.pose
        want, _ = cast(segments(world.config, world.obstacles), x, y,
                       h + np.arange(16) * (2 * math.pi / 16), world.config.range_max)
        assert np.allclose(world.true_ranges(), want, atol=1e-6)
        assert np.allclose(world.reading(), want, atol=1e-6)   # no noise configured


def test_moves_into_obstacles_are_refused_and_counted(world):
    world.reset(options={"pose": (1.0, 2.0, 0.0), "obstacles": [(1.5, 1.5, 2.0, 2.5)]})
    for _ in range(6):
        world.step("forward")
    assert world.collisions > 0
    assert world.pose[0] <= 1.5 - world.config.radius + 1e-6
    world.step("turn_left")                       # turning is still possible
    assert world.pose[2] > 0


def test_same_seed_same_run_and_same_motion_as_the_own_simulator():
    a, b = IrsimCornerWorld(), IrsimCornerWorld()
    own = CornerWorld()
    outs = []
    for w in (a, b, own):
        w.reset(seed=11)
        for k in range(40):
            w.step(("forward", "forward", "turn_right")[k % 3])
        outs.append((w.pose.copy(), w.reading(), w.collisions))
    assert np.allclose(outs[0][0], outs[1][0]) and np.allclose(outs[0][1], outs[1][1])
    assert np.allclose(outs[0][0][:2], outs[2][0][:2], atol=1e-9)   # same kinematics
    assert outs[0][2] == outs[2][2]


def test_hand_written_program_finds_corners_on_irsim():
    pytest.importorskip("relnav.bridge")
    from relnav.sim.corner import HAND_PROGRAM, TRAdapter
    from relnav.tr.interpreter import Interpreter
    from relnav.tr.program import load_programs
    w = make_world("irsim")
    with Interpreter(load_programs(HAND_PROGRAM)) as it:
        for seed in range(4):
            w.reset(seed=seed)
            run = it.run(TRAdapter(w), "find_corner", max_ticks=600)
            assert run.status == "goal" and w.in_corner() and w.collisions == 0


def test_a_program_run_is_the_same_on_both_backends():
    """Same seed, same layout, same noise draws: the T-R run is identical on IR-SIM and on
    the own ray caster (so N2's tables agree between the backends)."""
    pytest.importorskip("relnav.bridge")
    from relnav.sim.corner import HAND_PROGRAM, TRAdapter
    from relnav.tr.interpreter import Interpreter
    from relnav.tr.program import load_programs
    with Interpreter(load_programs(HAND_PROGRAM)) as it:
        for seed in (5, 6):
            runs = []
            for backend in ("irsim", "own"):
                w = make_world(backend)
                w.reset(seed=seed)
                run = it.run(TRAdapter(w), "find_corner", max_ticks=600)
                runs.append((run.rules, w.pose[:2].round(9).tolist(), w.collisions))
            assert runs[0] == runs[1]
