"""Corner world (N2): ray casting, noise, collisions, the hand-written program."""
import math

import numpy as np
import pytest

from relnav.sim.corner import (BEAM_NAMES, CornerConfig, CornerWorld, Teacher, cast,
                               random_layout, segments)


def test_ray_casting_is_exact_in_an_empty_box():
    cfg = CornerConfig()
    segs = segments(cfg, [])
    r, inc = cast(segs, 1.0, 1.0, np.array([0.0, math.pi / 2, math.pi, -math.pi / 2]), 10.0)
    assert np.allclose(r, [5.0, 3.0, 1.0, 1.0])
    assert np.allclose(inc, 0.0)
    r, inc = cast(segs, 1.0, 1.0, np.array([math.pi / 4]), 10.0)
    assert np.isclose(r[0], math.sqrt(2) * 3) and np.isclose(inc[0], math.pi / 4)


def test_obstacles_block_beams_and_moves():
    w = CornerWorld(CornerConfig(sigma=0, sigma_rel=0, specular_p=0))
    w.reset(options={"pose": (1.0, 2.0, 0.0), "obstacles": [(1.5, 1.5, 2.0, 2.5)]})
    assert np.isclose(w.reading()[0], 0.5)
    for _ in range(5):
        w.step("forward")
    assert w.collisions > 0 and w.pose[0] <= 1.5 - 0.2 + 1e-9


def test_noise_and_specular_loss_are_seeded():
    a = CornerWorld().reset(seed=5)[0]
    b = CornerWorld().reset(seed=5)[0]
    assert np.allclose(a, b) and a.shape == (16,)
    w = CornerWorld(CornerConfig(specular_p=1.0, sigma=0, sigma_rel=0))
    w.reset(options={"pose": (1.0, 1.0, 0.3), "obstacles": []})
    r = w.reading()
    assert np.isclose(r.max(), w.config.range_max)    # steep beams are lost


def test_layouts_keep_clearance():
    cfg = CornerConfig()
    rng = np.random.default_rng(0)
    for _ in range(20):
        for x0, y0, x1, y1 in random_layout(rng, cfg, n=2):
            assert x0 >= cfg.clearance and y0 >= cfg.clearance
            assert x1 <= cfg.width - cfg.clearance and y1 <= cfg.height - cfg.clearance


def test_teacher_stops_in_a_corner():
    w, t = CornerWorld(), Teacher()
    for seed in range(5):
        w.reset(seed=seed)
        t.reset()
        for _ in range(600):
            _, _, term, trunc, _ = w.step(t(w))
            if term or trunc:
                break
        assert term and w.in_corner()


def test_hand_written_program_finds_corners():
    pytest.importorskip("relnav.bridge")
    from relnav.sim.corner import HAND_PROGRAM, TRAdapter
    from relnav.tr.interpreter import Interpreter
    from relnav.tr.program import load_programs
    it = Interpreter(load_programs(HAND_PROGRAM))
    w = CornerWorld()
    for seed in range(8):
        w.reset(seed=seed)
        run = it.run(TRAdapter(w), "find_corner", max_ticks=600)
        assert run.status == "goal" and w.in_corner() and w.collisions == 0
    assert list(w.percepts()) == list(BEAM_NAMES)
