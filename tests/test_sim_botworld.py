"""Botworld (N1): geometry, percepts, Nilsson's features, Gymnasium-style API."""
import math

import numpy as np
import pytest

from relnav.sim.botworld import ACTIONS, Botworld, Teacher


def test_reset_seed_and_pose_option():
    w = Botworld()
    a, _ = w.reset(seed=3)
    b, _ = Botworld().reset(seed=3)
    assert np.allclose(a, b)
    obs, info = w.reset(options={"pose": (0.0, -1.0, math.pi / 2)})
    assert np.allclose(obs, [0, -1, math.pi / 2])
    assert info["percepts"]["at_bar"] and info["percepts"]["facing_bar"]
    assert set(ACTIONS) == {"move", "turn_ccw", "turn_cw", "grab"}


def test_features_follow_nilsson_viii_d():
    w = Botworld()
    w.reset(options={"pose": (0.0, -4.0, 0.0)})      # on midline, in prep box, facing east
    f = w.features()
    assert f.shape == (9,) and f.dtype == float
    assert f.tolist() == [0, 0, 0, 1, 1, 0, 0, 1, 0]   # x8: turn ccw to the normal
    w.reset(options={"pose": (0.0, -4.0, math.pi / 2)})  # on midline facing the bar
    assert w.features().tolist() == [0, 0, 1, 1, 1, 0, 0, 0, 0]
    w.reset(options={"pose": (3.0, -4.0, 0.0)})      # off midline, facing away
    f = w.features()
    assert f[3] == 0 and f[5] + f[6] == 1 and f[7] == f[8] == 0


def test_grab_is_ballistic_and_needs_at_bar_and_facing_bar():
    w = Botworld()
    w.reset(options={"pose": (0.0, -1.0, math.pi / 2)})
    _, r, term, _, info = w.step("grab")
    assert not info["action_done"] and not term
    _, r, term, _, info = w.step("move")             # ignored while grabbing
    assert info["busy"] and np.isclose(w.pose[1], -1.0)
    _, r, term, _, info = w.step("turn_cw")
    assert term and r == 1.0 and info["action_done"]
    w.reset(options={"pose": (3.0, -1.0, math.pi / 2)})
    for _ in range(3):
        _, r, term, _, _ = w.step("grab")
    assert not term and r == 0.0


def test_moves_into_the_bar_are_refused():
    w = Botworld()
    w.reset(options={"pose": (0.0, -0.85, math.pi / 2)})
    w.step("move")
    assert np.isclose(w.pose[1], -0.85)


def test_teacher_grabs_from_random_starts():
    w, teacher = Botworld(), Teacher()
    for seed in range(10):
        w.reset(seed=seed)
        teacher.reset()
        for _ in range(1000):
            _, _, term, trunc, _ = w.step(teacher(w))
            if term or trunc:
                break
        assert term, seed


def test_hand_written_program_grabs_via_interpreter():
    pytest.importorskip("relnav.bridge")
    from relnav.sim.botworld import TRAdapter
    from relnav.tr.interpreter import Interpreter
    from relnav.tr.program import load_programs
    from relnav.sim.botworld import HAND_PROGRAM
    it = Interpreter(load_programs(HAND_PROGRAM))
    w = Botworld()
    for seed in range(5):
        w.reset(seed=seed)
        run = it.run(TRAdapter(w), "grab_bar", max_ticks=1000)
        assert run.status == "goal" and w.grabbing
        assert run.rules[-1] == 2        # the grab rule came last


def test_unknown_action_is_an_input_error():
    from relnav.errors import InputError
    w = Botworld()
    w.reset(seed=0)
    with pytest.raises(InputError, match="unknown Botworld action"):
        w.step("jump")
