"""Migrating prototype points (§VIII-D): each update rule on hand-computed cases."""
from __future__ import annotations

import numpy as np
import pytest

from relnav.errors import InputError, ModelError
from relnav.rl import botworld_rl as br
from relnav.rl.episodes import run_learning_episode, run_policy_episode
from relnav.rl.prototypes import PrototypeLearner, decay_rank, update_prototype


# ------------------------------------------------------------ pure rules
def test_higher_rank_first_success_moves_to_xavg():
    pos, m, r, kind = update_prototype([0.5, 0.5], 0, 0.0, 50.0, [1.0, 0.0])
    assert kind == "higher"
    np.testing.assert_allclose(pos, [1.0, 0.0])
    assert (m, r) == (1.0, 25.0)


def test_higher_rank_running_mean_with_mass():
    pos, m, r, kind = update_prototype([0.0, 0.0], 2, 10.0, 30.0, [1.0, 1.0], rank_mix=0.25)
    np.testing.assert_allclose(pos, [1 / 3, 1 / 3])
    assert m == 3.0 and r == pytest.approx(15.0)


def test_lower_rank_paper_rule_as_printed():
    pos, m, r, kind = update_prototype([0.5, 0.5], 1, 60.0, 20.0, [1.0, 0.0])
    assert kind == "lower"
    np.testing.assert_allclose(pos, [(0.5 - 1.0) / 2, (0.5 - 0.0) / 2])   # (mP - x)/(m+1)
    assert m == 1.0 and r == 40.0


def test_lower_rank_paper_rule_with_zero_mass_reflects():
    pos, *_ = update_prototype([0.5, 0.5], 0, 60.0, 20.0, [1.0, 0.25])
    np.testing.assert_allclose(pos, [-1.0, -0.25])


def test_lower_rank_clipped_and_repel_variants():
    pos, *_ = update_prototype([0.5, 0.5], 1, 60.0, 20.0, [1.0, 0.0], lower_rule="paper_clipped")
    np.testing.assert_allclose(pos, [0.0, 0.25])
    pos, m, r, _ = update_prototype([0.5, 0.5], 1, 60.0, 20.0, [1.0, 0.0], lower_rule="repel")
    np.testing.assert_allclose(pos, [0.25, 0.75])   # P + (P - x)/(m+1)
    assert (m, r) == (1.0, 40.0)
    pos, *_ = update_prototype([0.9, 0.1], 0, 60.0, 20.0, [0.5, 0.5], lower_rule="repel")
    np.testing.assert_allclose(pos, [1.0, 0.0])     # clipped into [0, 1]


def test_goal_entry_is_higher_even_at_goal_rank():
    pos, m, r, kind = update_prototype([0.0], 3, 99.0, 100.0, [1.0], goal=True)
    assert kind == "higher" and r == 99.5 and m == 4.0
    np.testing.assert_allclose(pos, [0.25])
    _, m, r, kind = update_prototype([0.0], 3, 100.0, 100.0, [1.0], goal=True)
    assert kind == "higher" and r == 100.0 and m == 4.0


def test_equal_rank_changes_nothing():
    pos, m, r, kind = update_prototype([0.2, 0.3], 4, 30.0, 30.0, [1.0, 1.0])
    assert kind == "equal" and (m, r) == (4.0, 30.0)
    np.testing.assert_allclose(pos, [0.2, 0.3])


def test_mass_reset_when_rank_falls_below_threshold():
    _, m, r, kind = update_prototype([0.5], 5, 8.0, 0.0, [1.0], threshold=5.0)
    assert kind == "lower" and (m, r) == (0.0, 0.0)      # 8 -> 4 <= 5


def test_decay():
    assert decay_rank(1.0, 3, 0.3) == pytest.approx((0.7, 3))
    assert decay_rank(0.2, 3, 0.3) == (0.0, 0.0)          # falls to zero: mass reset
    assert decay_rank(0.7, 3, 0.3, threshold=0.5) == (0.0, 0.0)
    assert decay_rank(0.0, 0, 0.3) == (0.0, 0.0)


# ------------------------------------------------------------ learner
def _learner(**kw):
    kw.setdefault("n_features", 2)
    return PrototypeLearner(["move", "turn", "grab"], ["A", "T", "G"], **kw).reset_learning()


def test_teacher_selects_prototype_and_goal_updates_it():
    ln = _learner(decay=1.0)
    assert ln.begin([1.0, 1.0], teacher="G") == "grab"
    assert ln.segment.kind == "teacher"
    u = ln.tick([0.0, 0.0], in_goal=True, teacher="G")
    assert (u.reason, u.kind, u.proto) == ("goal", "higher", 2)
    np.testing.assert_allclose(ln.positions_[2], [1.0, 1.0])   # x_avg excludes the goal input
    assert ln.ranks_[2] == 50.0 and ln.masses_[2] == 1.0
    np.testing.assert_allclose(ln.positions_[:2], 0.5)          # others untouched


def test_teacher_segment_ends_when_teacher_changes_choice():
    ln = _learner(decay=0.0)
    ln.positions_[2] = [1.0, 1.0]
    ln.ranks_[2], ln.masses_[2] = 80.0, 3
    ln.begin([0.0, 0.0], teacher="A")
    assert ln.tick([0.2, 0.2], teacher="A") is None
    u = ln.tick([0.9, 0.9], teacher="G")
    assert (u.reason, u.kind, u.target) == ("switch", "higher", 2)
    np.testing.assert_allclose(ln.positions_[0], [0.1, 0.1])    # mean of the two inputs before
    assert ln.ranks_[0] == 40.0 and ln.masses_[0] == 1.0


def test_greedy_switch_to_lower_rank_uses_paper_rule_and_decayed_rank():
    ln = _learner(decay=2.0)
    ln.positions_[:] = [[0.0, 0.0], [1.0, 1.0], [5.0, 5.0]]
    ln.ranks_[:] = [50.0, 10.0, 0.0]
    ln.masses_[:] = [1, 1, 0]
    assert ln.begin([0.2, 0.0]) == "move" and ln.segment.kind == "greedy"
    assert ln.tick([0.0, 0.2]) is None                      # rank 50 -> 48, still nearest
    u = ln.tick([0.9, 0.9])                                 # rank 48 -> 46, nearest is T (10)
    assert (u.reason, u.kind, u.target, u.old_rank) == ("switch", "lower", 1, 46.0)
    assert ln.ranks_[0] == 28.0 and ln.masses_[0] == 1.0
    np.testing.assert_allclose(ln.positions_[0], [(0 - 0.1) / 2, (0 - 0.1) / 2])


def test_greedy_segment_expires_when_rank_decays_to_zero():
    ln = _learner(decay=3.0)
    ln.positions_[0] = [0.0, 0.0]
    ln.ranks_[0], ln.masses_[0] = 5.0, 2
    ln.begin([0.0, 0.0])
    assert ln.tick([0.0, 0.0]) is None                      # 5 -> 2
    u = ln.tick([0.0, 0.0])                                 # 2 -> 0
    assert u.reason == "expired" and u.kind == "none"
    assert ln.ranks_[0] == 0.0 and ln.masses_[0] == 0.0


def test_random_action_for_random_duration_when_nearest_rank_zero():
    ln = _learner(random_duration=(3, 3), seed=1)
    a = ln.begin([0.1, 0.1])
    seg = ln.segment
    assert seg.kind == "explore" and seg.remaining == 3 and a in ("move", "turn", "grab")
    assert ln.tick([0.1, 0.1]) is None and ln.tick([0.1, 0.1]) is None
    u = ln.tick([0.1, 0.1])
    assert u.reason == "duration" and u.kind == "none"


def test_explore_credit_goes_to_nearest_prototype_with_that_action():
    ln = PrototypeLearner(["move", "move", "grab"], n_features=1, seed=0).reset_learning()
    ln.positions_[:, 0] = [0.0, 1.0, 0.5]
    for _ in range(20):
        a = ln.begin([0.9])
        assert ln.segment.proto == (1 if a == "move" else 2)
        ln.abort()


def test_explore_then_switch_to_higher_rank_credits_explored_prototype():
    ln = _learner(random_duration=(50, 50), seed=3)
    ln.positions_[:] = [[0.0, 0.0], [0.0, 0.1], [1.0, 1.0]]
    ln.ranks_[2], ln.masses_[2] = 90.0, 5
    while True:                        # draw until a non-grab action is explored
        a = ln.begin([0.0, 0.0])
        if a != "grab":
            break
        ln.abort()
    p = ln.segment.proto
    assert ln.actions[p] == a
    u = ln.tick([1.0, 1.0])
    assert u.kind == "higher" and u.target == 2 and u.proto == p
    assert ln.ranks_[p] == 45.0


def test_nearest_breaks_ties_by_rank_then_index():
    ln = _learner()
    assert ln.nearest([0.5, 0.5]) == 0
    ln.ranks_[1] = 3.0
    assert ln.nearest([0.5, 0.5]) == 1


def test_seeded_determinism():
    def run(seed):
        ln = _learner(seed=seed, random_duration=(1, 9))
        out = []
        for _ in range(30):
            out.append((ln.begin([0.3, 0.3]), ln.segment.remaining))
            ln.abort()
        return out
    assert run(7) == run(7)
    assert run(7) != run(8)


def test_errors():
    with pytest.raises(InputError):
        PrototypeLearner(["a"], lower_rule="nope")
    with pytest.raises(InputError):
        _learner().begin([0.0, 0.0], teacher="nobody")
    with pytest.raises(InputError):
        _learner().begin([0.0, 0.0, 0.0])
    with pytest.raises(ModelError):
        _learner().tick([0.0, 0.0])


# ------------------------------------------------------------ abstract Botworld
class AbstractBot:
    """A discrete Botworld over the nine inputs: each (state, action) leads to a
    next state after a number of ticks of that action; other actions do nothing."""

    STATES = {
        "off_ccw": [0, 0, 0, 0, 0, 1, 0, 0, 0], "off_cw": [0, 0, 0, 0, 0, 0, 1, 0, 0],
        "off_face": [0, 0, 0, 0, 0, 0, 0, 0, 0], "mid_ccw": [0, 0, 0, 1, 1, 0, 0, 1, 0],
        "mid_cw": [0, 0, 0, 1, 1, 0, 0, 0, 1], "mid_face": [0, 0, 1, 1, 1, 0, 0, 0, 0],
        "at_bar": [0, 1, 1, 1, 0, 0, 0, 0, 0], "grabbing": [1, 0, 0, 0, 0, 0, 0, 0, 0],
    }
    T = {("off_ccw", "turn_ccw"): ("off_face", 5), ("off_cw", "turn_cw"): ("off_face", 5),
         ("off_face", "move"): ("mid_ccw", 8), ("mid_ccw", "turn_ccw"): ("mid_face", 4),
         ("mid_cw", "turn_cw"): ("mid_face", 4), ("mid_face", "move"): ("at_bar", 10),
         ("at_bar", "grab"): ("grabbing", 1)}

    def __init__(self):
        self.np_random = np.random.default_rng()

    def reset(self, *, seed=None, options=None):
        if seed is not None:
            self.np_random = np.random.default_rng(seed)
        starts = [s for s in self.STATES if s != "grabbing"]
        self.state = (options or {}).get("state") or starts[int(self.np_random.integers(len(starts)))]
        self.last, self.count = None, 0
        return self.state, {}

    def step(self, action):
        self.count = self.count + 1 if action == self.last else 1
        self.last = action
        nxt = self.T.get((self.state, action))
        if nxt and self.count >= nxt[1]:
            self.state, self.last, self.count = nxt[0], None, 0
        done = self.state == "grabbing"
        return self.state, float(done), done, False, {"action_done": True}

    def features(self):
        return np.array(self.STATES[self.state], dtype=float)


def _feat(w):
    return w.features()


def test_backward_priming_then_greedy_succeeds_in_abstract_botworld():
    w = AbstractBot()
    ln = PrototypeLearner.nilsson(decay=0.2, seed=0).reset_learning()
    order = ["at_bar", "mid_face", "mid_ccw", "mid_cw", "off_face", "off_ccw", "off_cw"]
    for state in order:
        for _ in range(3):
            r = run_learning_episode(w, ln, features=_feat, goal=br.goal,
                                     options={"state": state}, teacher=br.ideal_teacher,
                                     max_steps=200)
            assert r.success
    # the teacher drives every priming run to the grab: E is updated 21 times
    assert ln.masses_[ln.index("E")] == 21 and ln.ranks_[ln.index("E")] > 99
    assert (ln.ranks_ > 0).all()
    for state in order:
        r = run_policy_episode(w, ln.select, features=_feat, goal=br.goal,
                               options={"state": state}, max_steps=200)
        assert r.success, state
    # continued learning without the teacher keeps the skill
    for s in range(30):
        run_learning_episode(w, ln, features=_feat, goal=br.goal, seed=s, max_steps=300)
    for state in order:
        assert run_policy_episode(w, ln.select, features=_feat, goal=br.goal,
                                  options={"state": state}, max_steps=200).success


def test_nearest_memo_follows_changes_of_positions_and_ranks():
    ln = _learner()
    ln.positions_[:] = [[0.0, 0.0], [1.0, 1.0], [1.0, 1.0]]
    assert ln.nearest([0.1, 0.1]) == 0
    ln.positions_[0] = [5.0, 5.0]                 # edited in place: the memo must notice
    assert ln.nearest([0.1, 0.1]) == 1            # tie of T and G: lower index
    ln.ranks_[2] = 7.0
    assert ln.nearest([0.1, 0.1]) == 2            # tie broken by rank, not memoised
    d = ln.distances([0.1, 0.1])
    assert ln.nearest([0.1, 0.1]) == int(np.flatnonzero(d == d.min())[-1])
