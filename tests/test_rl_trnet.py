"""T-R nets (§VIII-B/C): AND layer, gradients, TD(0), extraction; exporters; regression."""
from __future__ import annotations

import itertools

import numpy as np
import pytest

from relnav.rl.export import LinearRule, program_text, prototype_rules, rules_policy
from relnav.rl.prototypes import PrototypeLearner
from relnav.rl.qlearning import ReplayBuffer, TabularQ, run_q_episode, train_trnet
from relnav.rl.regression import active_rule, empirical_model, empirical_regression
from relnav.rl.trnet import TRNet, and_product, and_tlu, and_weights


# ------------------------------------------------------------------ AND layer
@pytest.mark.parametrize("m", [1, 2, 3, 4, 5, 6])
def test_tlu_and_layer_passes_exactly_the_highest_true_condition(m):
    for bits in itertools.product([0.0, 1.0], repeat=m):
        c = np.array(bits)
        out = and_tlu(c)
        if c.any():
            first = int(np.argmax(c))
            assert out.sum() == 1 and out[first] == 1, bits
        else:
            assert out.sum() == 0
        np.testing.assert_array_equal(and_product(c), out)


def test_tlu_and_layer_with_constant_last_condition_always_exactly_one():
    m = 5
    for bits in itertools.product([0.0, 1.0], repeat=m - 1):
        c = np.array(bits + (1.0,))
        assert and_tlu(c).sum() == 1


def test_sigmoid_and_layer_is_nearly_one_hot_on_binary_conditions():
    net = TRNet(3, ["a"], n_conditions=4, and_gain=10.0, last_true=False).reset_learning()
    A, beta = net.and_weights_, net.and_bias_
    for bits in itertools.product([0.0, 1.0], repeat=4):
        c = np.array(bits)
        g = 1 / (1 + np.exp(-(A @ c + beta)))
        want = and_tlu(c)
        assert np.all(np.where(want == 1, g > 0.99, g < 0.01)), bits


def test_and_weights_inhibition_pattern():
    A, beta = and_weights(3, 2.0)
    np.testing.assert_array_equal(A, [[2, 0, 0], [-2, 2, 0], [-2, -2, 2]])
    np.testing.assert_array_equal(beta, [-1, -1, -1])


# --------------------------------------------------------- a hand-set T-R net
def _program_net(mode):
    """Net for: x0 -> a2 ; x1 & x2 -> a1 ; true -> a0 (inputs binary, 3 of them)."""
    net = TRNet(3, ["a0", "a1", "a2"], n_conditions=3, and_mode=mode, cond_gain=10.0,
                and_gain=20.0).reset_learning()
    net.W_[:] = [[1, 0, 0], [0, 1, 1], [0, 0, 0]]
    net.b_[:] = [-0.5, -1.5, 0.0]
    net.V_[:] = 0.0
    net.V_[2, 0] = net.V_[1, 1] = net.V_[0, 2] = 1.0
    return net


@pytest.mark.parametrize("mode", ["sigmoid", "product"])
def test_hand_set_net_implements_program_and_extracts_it(mode):
    net = _program_net(mode)
    rules = net.extract_rules(digits=None)
    pol = rules_policy(rules)
    for bits in itertools.product([0.0, 1.0], repeat=3):
        x = np.array(bits)
        want = "a2" if x[0] else ("a1" if x[1] and x[2] else "a0")
        assert net.select(x) == want == pol(x), bits
    assert [r.action for r in rules] == ["a2", "a1", "a0"]
    assert rules[-1].tests == ()


# ------------------------------------------------------------------ gradients
@pytest.mark.parametrize("mode", ["sigmoid", "product"])
def test_gradients_match_finite_differences(mode):
    net = TRNet(4, ["a", "b"], n_conditions=4, and_mode=mode, and_gain=3.0, cond_gain=1.5,
                init_scale=0.7, seed=3).reset_learning()
    net.V_ = np.random.default_rng(0).normal(0, 1, net.V_.shape)
    x = np.array([0.3, 1.0, 0.0, 0.7])
    gW, gb, gV = net.gradients(x, 1)
    eps = 1e-6
    for arr, g in ((net.W_, gW), (net.b_, gb), (net.V_, gV)):
        num = np.zeros_like(arr)
        for idx in np.ndindex(arr.shape):
            old = arr[idx]
            arr[idx] = old + eps
            qp = net.q(x)[1]
            arr[idx] = old - eps
            qm = net.q(x)[1]
            arr[idx] = old
            num[idx] = (qp - qm) / (2 * eps)
        np.testing.assert_allclose(g, num, atol=1e-6)


def test_td_update_moves_q_towards_target_and_leaves_and_layer_fixed():
    net = TRNet(3, ["a", "b"], n_conditions=3, lr=0.05, seed=1).reset_learning()
    A0, b0 = net.and_weights_.copy(), net.and_bias_.copy()
    x, y = np.array([1.0, 0.0, 1.0]), np.array([0.0, 1.0, 0.0])
    q0 = net.q(x)[0]
    Vb = net.V_[1].copy()
    d = net.td_update(x, "a", 1.0, terminal=True)
    assert d == pytest.approx(1.0 - q0)
    assert abs(1.0 - net.q(x)[0]) < abs(1.0 - q0)
    np.testing.assert_array_equal(net.V_[1], Vb)          # other associator untouched
    target = 0.2 + net.gamma * net.q(y).max()
    before = abs(target - net.q(x)[1])
    net.td_update(x, 1, 0.2, y)
    assert abs(target - net.q(x)[1]) < before
    for _ in range(200):
        net.td_update(x, 0, 1.0, terminal=True)
        net.td_update(y, 1, 0.0, x)
    np.testing.assert_array_equal(net.and_weights_, A0)
    np.testing.assert_array_equal(net.and_bias_, b0)
    assert net.q(x)[0] == pytest.approx(1.0, abs=0.05)


def test_td_update_explicit_discount():
    net = TRNet(2, ["a"], n_conditions=2, lr=1.0, seed=0).reset_learning()
    x, y = np.array([1.0, 0.0]), np.array([0.0, 1.0])
    want = 0.5 + 0.25 * net.q(y).max() - net.q(x)[0]
    assert net.td_update(x, 0, 0.5, y, discount=0.25) == pytest.approx(want)


def test_tabular_q_update():
    q = TabularQ(["a", "b"], lr=0.5, gamma=0.9).reset_learning()
    q.td_update([1, 0], "b", 1.0, terminal=True)
    assert q.q([1, 0]).tolist() == [0.0, 0.5]
    q.td_update([0, 0], "a", 0.0, [1, 0])
    assert q.q([0, 0])[0] == pytest.approx(0.5 * 0.9 * 0.5)


# ------------------------------------------------------- a tiny chain world
class Chain:
    """Inputs one-hot over 4 cells; 'right' moves one cell after 2 ticks, 'left' never
    helps; goal = cell 3."""

    def __init__(self):
        self.np_random = np.random.default_rng()

    def reset(self, *, seed=None, options=None):
        if seed is not None:
            self.np_random = np.random.default_rng(seed)
        self.cell = (options or {}).get("cell", int(self.np_random.integers(3)))
        self.n = 0
        return self.cell, {}

    def step(self, action):
        if action == "right":
            self.n += 1
            if self.n >= 2:
                self.cell, self.n = min(self.cell + 1, 3), 0
        else:
            self.n = 0
        done = self.cell == 3
        return self.cell, float(done), done, False, {"action_done": True}

    def features(self):
        x = np.zeros(4)
        x[self.cell] = 1
        return x


def _f(w):
    return w.features()


def _goal(x):
    return bool(x[3] == 1)


def _train_chain(seed):
    w = Chain()
    net = TRNet(4, ["left", "right"], n_conditions=4, lr=0.3, epsilon=0.2, seed=seed,
                init_scale=0.1, init_bias=-0.5).reset_learning()
    curve = train_trnet(w, net, 60, features=_f, goal=_goal,
                        start=lambda ep, rng: (int(rng.integers(1000)), None), replay=20,
                        evaluate=lambda n: float(all(run_q_episode(
                            Chain(), n, features=_f, goal=_goal, options={"cell": c},
                            learn=False, max_steps=50).success for c in range(3))),
                        eval_every=20, max_steps=50)
    return net, curve


def test_trnet_learns_chain_and_training_is_seeded():
    net, curve = _train_chain(4)
    assert curve[-1]["success"] == 1.0
    assert all(net.select(np.eye(4)[c]) == "right" for c in range(3))
    net2, curve2 = _train_chain(4)
    np.testing.assert_array_equal(net.W_, net2.W_)
    assert curve == curve2


def test_replay_buffer_is_bounded():
    buf = ReplayBuffer(3)
    for i in range(5):
        buf.add([i], 0, 0.0, None, True)
    assert len(buf.items) == 3 and sorted(int(it[0][0]) for it in buf.items) == [2, 3, 4]


# ------------------------------------------------------------- export
def test_prototype_export_is_nearest_prototype_policy_on_all_binary_inputs():
    rng = np.random.default_rng(0)
    ln = PrototypeLearner.nilsson(seed=0).reset_learning()
    ln.positions_[:] = rng.random((7, 9))
    ln.ranks_[:] = rng.integers(0, 5, 7) * 10.0   # includes ties in rank
    ln.positions_[3] = ln.positions_[2]           # and an exact tie in position
    pol = rules_policy(prototype_rules(ln))
    for b in range(512):
        x = np.array([(b >> j) & 1 for j in range(9)], float)
        assert pol(x) == ln.select(x)


def test_program_text_format():
    rules = [LinearRule("A", "grab", (((1.0, 0.0), 0.5),)), LinearRule("B", "move", ())]
    txt = program_text("p", rules, ["x1", "x2"], goal=("x1", 0.5), binary=True,
                       action_kinds={"grab": "ballistic"})
    assert "tr_program(p)." in txt and "tr_rule(p, 1,\n    (x1),\n    nil)." in txt
    assert "(x1 -> V1 = 1 ; V1 = 0), 1.0*V1 >= 0.5 - 1e-09" in txt
    assert "tr_rule(p, 3,\n    (true),\n    durative(move))." in txt
    txt2 = program_text("p", rules, ["x1", "x2"])
    assert "val(x1, V1)" in txt2


def test_exported_program_loads_and_runs_in_interpreter(engine):
    pytest.importorskip("relnav.tr.interpreter")
    from relnav.rl.tr_run import run_program
    w = Chain()
    rules = [LinearRule("R", "right", ())]
    txt = program_text("chain", rules, ["c0", "c1", "c2", "c3"], goal=("c3", 0.5), binary=True)
    out = run_program(txt, "chain", w, _f, ["c0", "c1", "c2", "c3"], [1, 2, 3],
                      policy=rules_policy(rules), max_ticks=50, engine=engine)
    assert out["success"] == 1.0 and out["agree"] is True


# ---------------------------------------------------------- regression
def test_empirical_regression_holds_for_good_program_and_finds_planted_violation():
    w = Chain()
    good = [LinearRule("R", "right", ())]
    rep = empirical_regression(w, good, features=_f, goal=_goal, seeds=range(5), max_ticks=50)
    assert rep.holds
    class Cycling(Chain):                 # start cell = seed mod 3
        def reset(self, *, seed=None, options=None):
            return super().reset(options={"cell": seed % 3})
    w = Cycling()
    bad = [LinearRule("L", "left", (((1, 0, 0, 0), 0.5),)), LinearRule("R", "right", ())]
    rep = empirical_regression(w, bad, features=_f, goal=_goal, seeds=range(10), max_ticks=30)
    assert not rep.holds and 1 in rep.violating_rules      # rule 1 ('left' in cell 0) is stuck
    assert active_rule(bad, np.eye(4)[0], _goal) == 1
    model = empirical_model(rep, ["c0", "c1", "c2", "c3"])
    assert "fluent(c0)." in model and "action(right," in model


def test_extraction_from_behaviour_takes_the_nets_majority_action_per_rule():
    net = TRNet(4, ["a", "b", "c"], n_conditions=4, init_scale=1.0, seed=11).reset_learning()
    net.V_ = np.random.default_rng(2).normal(0, 1, net.V_.shape)
    xs = [np.array(b, float) for b in itertools.product([0, 1], repeat=4)]
    plain = net.extract_rules(digits=None)
    beh = net.extract_rules(digits=None, inputs=xs)
    assert [r.tests for r in plain] == [r.tests for r in beh]      # same conditions
    for i, r in enumerate(beh):
        acts = [net.select(x) for x in xs if net.hard_rule(x) == i]
        assert rules_policy(beh)(xs[0]) in net.actions
        if acts:
            counts = {a: acts.count(a) for a in set(acts)}
            top = [a for a, k in counts.items() if k == max(counts.values())]
            assert r.action == max(top, key=lambda a: net.V_[net.actions.index(a), i])
        else:
            assert r.action == plain[i].action
    for x in xs:       # hard_rule is the first true rule of the extracted program
        assert next(k for k, r in enumerate(beh) if r.holds(x)) == net.hard_rule(x)
    agree = np.mean([rules_policy(beh)(x) == net.select(x) for x in xs])
    assert agree >= np.mean([rules_policy(plain)(x) == net.select(x) for x in xs])


def test_crisp_net_extraction_is_the_same_either_way():
    net = _program_net("sigmoid")
    xs = [np.array(b, float) for b in itertools.product([0, 1], repeat=3)]
    assert ([r.action for r in net.extract_rules(inputs=xs)]
            == [r.action for r in net.extract_rules()] == ["a2", "a1", "a0"])


def test_calibrated_extraction_is_never_worse_and_keeps_the_normals():
    from relnav.rl.trnet import calibrate_rules
    xs = [np.array(b, float) for b in itertools.product([0, 1], repeat=4)]
    for seed in range(5):
        net = TRNet(4, ["a", "b", "c"], n_conditions=5, init_scale=1.0, seed=seed).reset_learning()
        net.V_ = np.random.default_rng(seed).normal(0, 1, net.V_.shape)
        beh = net.extract_rules(digits=None, inputs=xs)
        cal = calibrate_rules(net, xs, digits=None)
        assert [r.tests[0][0] if r.tests else None for r in cal] == \
               [r.tests[0][0] if r.tests else None for r in beh]
        agree = (lambda rules: sum(rules_policy(rules)(x) == net.select(x) for x in xs))
        assert agree(cal) >= agree(beh)
        assert calibrate_rules(net, xs, digits=None) == cal           # deterministic
