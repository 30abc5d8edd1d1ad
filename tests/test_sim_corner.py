"""Corner world (N2): ray casting, noise, collisions, the hand-written program."""
import math

import numpy as np
import pytest

from relnav.sim.corner import (BEAM_NAMES, CornerConfig, CornerWorld, RayCaster, Teacher, cast,
                               random_layout, segments)


def _cast_plain(segs, x, y, angles, range_max):
    """The ray casting written out directly on the segment array (the reference)."""
    d = np.stack([np.cos(angles), np.sin(angles)], axis=1)[:, None, :]
    p = segs[None, :, :2]
    e = (segs[:, 2:] - segs[:, :2])[None, :, :]
    denom = d[..., 0] * e[..., 1] - d[..., 1] * e[..., 0]
    qx, qy = p[..., 0] - x, p[..., 1] - y
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (qx * e[..., 1] - qy * e[..., 0]) / denom
        u = (qx * d[..., 1] - qy * d[..., 0]) / denom
    ok = (np.abs(denom) > 1e-12) & (t > 1e-9) & (u >= 0) & (u <= 1)
    t = np.where(ok, t, np.inf)
    k = np.argmin(t, axis=1)
    dist = t[np.arange(len(angles)), k]
    ev = e[0, k]
    ev = ev / np.linalg.norm(ev, axis=1, keepdims=True)
    cosang = np.abs(d[:, 0, 0] * ev[:, 0] + d[:, 0, 1] * ev[:, 1])
    incidence = np.pi / 2 - np.arccos(np.clip(cosang, 0, 1))
    hit = np.isfinite(dist) & (dist <= range_max)
    return np.where(hit, dist, range_max), np.where(hit, incidence, np.pi / 2)


def _seg_dist_plain(segs, x, y):
    a, b = segs[:, :2], segs[:, 2:]
    ab = b - a
    t = np.clip(((x - a[:, 0]) * ab[:, 0] + (y - a[:, 1]) * ab[:, 1]) / (ab ** 2).sum(1), 0, 1)
    return float(np.min(np.hypot(a[:, 0] + t * ab[:, 0] - x, a[:, 1] + t * ab[:, 1] - y)))


def test_ray_caster_is_bit_identical_to_the_plain_formulation():
    # inside and outside the enclosure, on grid points (rays through segment ends and along
    # walls), at headings that are multiples of 90 degrees (rays parallel to every edge)
    cfg = CornerConfig()
    rng = np.random.default_rng(7)
    for _ in range(60):
        segs = segments(cfg, random_layout(rng, cfg, n=int(rng.integers(0, 3))))
        geom = RayCaster(segs)
        for _ in range(40):
            x, y = rng.uniform(-0.5, cfg.width + 0.5), rng.uniform(-0.5, cfg.height + 0.5)
            if rng.random() < 0.3:
                x, y = float(np.round(x, 1)), float(np.round(y, 1))
            h = rng.uniform(-4, 4) if rng.random() < 0.6 else int(rng.integers(0, 4)) * math.pi / 2
            angles = h + np.arange(16) * (2 * math.pi / 16)
            want, got = _cast_plain(segs, x, y, angles, cfg.range_max), geom.cast(x, y, angles, cfg.range_max)
            assert want[0].tobytes() == got[0].tobytes() and want[1].tobytes() == got[1].tobytes()
            assert geom.distance(x, y) == _seg_dist_plain(segs, x, y)


def test_the_teacher_reads_the_ranges_the_step_sensed():
    w = CornerWorld()
    w.reset(seed=2)
    for a in ("forward", "turn_left", "forward"):
        w.step(a)
        x, y, h = w.pose
        want = _cast_plain(w.segs, x, y, h + np.arange(16) * (2 * math.pi / 16), w.config.range_max)[0]
        assert w.true_ranges().tobytes() == want.tobytes()
        w.true_ranges()[:] = -1.0           # a copy: the kept cast is not changed through it
        assert w.true_ranges().tobytes() == want.tobytes()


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
