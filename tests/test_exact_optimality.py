"""Optimal actions are exact at any distance from the goal (issue 12, item 8).

Discounted values at 10^5 steps from the goal underflow (0.9**7000 is not a
double), so optimal actions must not be read off them with a tolerance.
"""
import numpy as np
import pytest
import scipy.sparse as sp
from hypothesis import given, settings, strategies as st
from scipy.sparse.csgraph import shortest_path

from relnav.mdp.exact import exact_values, goal_structure
from relnav.mdp.grounding import GroundMDP, ground
from relnav.mdp.solve import solve_mdp
from relnav.mdp.value_iteration import compile_pairs, value_iteration
from relnav.world import World


def graph_mdp(n, moves, goals, p=0.9, r=10.0):
    """A navigation-like MDP: ``moves`` lists (state, action, target); ``goals`` are absorbing.

    Each move succeeds with probability ``p`` (reward ``r`` into a goal) and
    otherwise stays.
    """
    moves = np.asarray(moves, dtype=np.int64).reshape(-1, 3)
    goals = np.asarray(goals, dtype=np.int64)
    absorbing = np.zeros(n, dtype=bool)
    absorbing[goals] = True
    s, a, t = moves.T
    rew = np.where(absorbing[t], r, 0.0)
    pp = np.broadcast_to(np.asarray(p, dtype=float), s.shape)
    src = np.concatenate([s, s])
    act = np.concatenate([a, a])
    dst = np.concatenate([t, s])
    prob = np.concatenate([pp, 1 - pp])
    reward = np.concatenate([rew, np.zeros(len(s))])
    keep = prob > 0
    return GroundMDP(states=[f"s{i}" for i in range(n)], actions=[f"a{j}" for j in range(int(a.max()) + 1)],
                     src=src[keep], act=act[keep], dst=dst[keep], prob=prob[keep],
                     reward=reward[keep], absorbing=absorbing, value=np.where(absorbing, r, 0.0),
                     place=[None] * n)


def chain_mdp(n):
    """States 0..n-1, goal n-1; state i has 'left' (action 2i) and 'right' (action 2i+1)."""
    moves = []
    for i in range(n - 1):
        if i > 0:
            moves.append((i, 2 * i, i - 1))
        moves.append((i, 2 * i + 1, i + 1))
    return graph_mdp(n, moves, [n - 1])


@pytest.mark.parametrize("n", [50_000, 100_001])
def test_chain_every_place_points_to_the_goal(n):
    sol = solve_mdp(chain_mdp(n))
    assert sol.exact is not None
    assert sol.optimal[: n - 1] == [[2 * i + 1] for i in range(n - 1)]
    assert sol.optimal[n - 1] == [] and sol.unreachable == []


def test_the_old_absolute_tolerance_fails_on_the_same_chain():
    """What the exact criterion replaces: Q >= V - 1e-6 ties both directions far away."""
    from relnav.mdp.value_iteration import optimal_pairs

    mdp = chain_mdp(50_000)
    m = compile_pairs(mdp.n_states, mdp.src, mdp.act, mdp.dst, mdp.prob, mdp.reward)
    mask = optimal_pairs(value_iteration(m, gamma=0.9, tol=1e-9))
    assert mask[m.pair_state == 100].sum() == 2


def fork(length_a, length_b):
    """Start 0 with two branches of the given lengths (in moves) that meet at the goal."""
    moves, nxt = [], 1
    goal = 0
    ids = {}

    def new():
        nonlocal nxt
        nxt += 1
        return nxt - 1
    goal = new()
    act = 0
    firsts = []
    for length in (length_a, length_b):
        prev = 0
        for k in range(length - 1):
            q = new()
            moves.append((prev, act, q)); act += 1
            moves.append((q, act, prev)); act += 1
            if k == 0:
                firsts.append(act - 2)
            prev = q
        moves.append((prev, act, goal)); act += 1
        if length == 1:
            firsts.append(act - 1)
    return graph_mdp(nxt, moves, [goal]), firsts


@pytest.mark.parametrize("length", [3, 60_000])
def test_symmetric_fork_keeps_both_branches(length):
    mdp, firsts = fork(length, length)
    sol = solve_mdp(mdp)
    assert sorted(sol.optimal[0]) == sorted(firsts)


def test_fork_one_move_longer_keeps_only_the_shorter_branch_far_away():
    mdp, firsts = fork(60_000, 60_001)
    sol = solve_mdp(mdp)
    assert sol.optimal[0] == [firsts[0]]


def test_values_agree_with_value_iteration_and_closed_form():
    n, g, p = 40, 0.9, 0.9
    sol = solve_mdp(chain_mdp(n), gamma=g)
    c = p / (1 - g * (1 - p))
    expected = [10 * c * (c * g) ** (n - 2 - i) for i in range(n - 1)] + [0.0]
    np.testing.assert_allclose(sol.exact.V, expected, rtol=1e-12)
    np.testing.assert_allclose(sol.vi.V, expected, rtol=1e-9)
    assert sol.vi.converged and sol.vi.iterations <= 2


@st.composite
def goal_mdps(draw):
    n = draw(st.integers(2, 9))
    moves = []
    act = 0
    for s in range(1, n):
        for t in draw(st.lists(st.integers(0, n - 1), min_size=1, max_size=3)):
            if t != s:
                moves.append((s, act, t)); act += 1
    if not moves:
        moves.append((1, 0, 0))
    p = draw(st.lists(st.sampled_from([0.3, 0.5, 0.9, 1.0]), min_size=len(moves), max_size=len(moves)))
    return graph_mdp(n, moves, [0], p=np.array(p), r=draw(st.sampled_from([1.0, 10.0])))


@settings(max_examples=60, deadline=None)
@given(goal_mdps(), st.sampled_from([0.5, 0.9, 0.99]))
def test_exact_agrees_with_value_iteration_on_small_mdps(mdp, gamma):
    """Values match a tight value iteration; optimal sets match wherever VI's gap is clear."""
    sol = solve_mdp(mdp, gamma=gamma)
    m = sol.vi.model
    cold = value_iteration(m, gamma=gamma, tol=1e-14, max_iter=100_000)
    np.testing.assert_allclose(sol.exact.V, cold.V, atol=1e-9)
    gap = cold.V[m.pair_state] - cold.Q
    exact_mask = np.zeros(len(m.pair_state), dtype=bool)
    for s, acts in enumerate(sol.optimal):
        for a in acts:
            exact_mask[(m.pair_state == s) & (m.pair_action == a)] = True
    clear = (gap > 1e-7) | (gap < 1e-12)
    useful = cold.V[m.pair_state] > 0
    assert np.array_equal(exact_mask[clear & useful], (gap < 1e-12)[clear & useful])


def test_intermediate_rewards_fall_back_to_value_iteration():
    # reward 1 for entering state 1, which has actions: not a goal MDP
    mdp = graph_mdp(3, [(0, 0, 1), (1, 1, 2), (1, 2, 0)], [2])
    mdp.reward[(mdp.src == 0) & (mdp.dst == 1)] = 1.0
    sol = solve_mdp(mdp)
    assert sol.exact is None
    assert sol.optimal[0] == [0]


def test_goal_structure_rejects_two_successors():
    m = compile_pairs(3, [0, 0], [0, 0], [1, 2], [0.5, 0.5], [0.0, 0.0])
    assert goal_structure(m, [0, 0], [0, 0], [1, 2], [0.5, 0.5], [0.0, 0.0]) is None


def corridor_world(n):
    labels = {f"c{i}": "hPass" for i in range(n)}
    labels[f"c{n - 1}"] = "main"
    edges = tuple((f"c{i}", f"c{i + 1}") for i in range(n - 1))
    return World("corridor", labels, edges)


@pytest.mark.slow
def test_corridor_world_of_50000_places_points_to_the_goal():
    n = 50_000
    sol = solve_mdp(ground(corridor_world(n)))
    opt = sol.place_optimal()
    assert opt[f"c{n - 1}"] == []
    for i in range(n - 2):
        assert opt[f"c{i}"] == [f"gotoHPHP(c{i}, c{i + 1})"], i
    assert opt[f"c{n - 2}"] == [f"gotoHPM(c{n - 2}, c{n - 1})"]


@pytest.mark.slow
def test_generated_building_of_100000_places_matches_bfs():
    """Optimal successors are exactly the neighbours one move closer to the goal (BFS)."""
    from relnav.buildings.generator import generate_building

    w = generate_building(100_000, seed=7)
    sol = solve_mdp(ground(w))
    mdp = sol.mdp
    moved = mdp.src != mdp.dst
    s, a, d = mdp.src[moved], mdp.act[moved], mdp.dst[moved]
    n = mdp.n_states
    g = sp.csr_matrix((np.ones(len(s)), (d, s)), shape=(n, n))  # reversed action graph
    goals = np.flatnonzero(mdp.absorbing)
    dist = shortest_path(g, unweighted=True, indices=goals, directed=True).min(axis=0)
    want = np.zeros(len(s), dtype=bool)
    want = (dist[d] == dist[s] - 1) & np.isfinite(dist[s])
    got = np.zeros(len(s), dtype=bool)
    opt = {(i, j) for i, acts in enumerate(sol.optimal) for j in acts}
    got = np.array([(int(x), int(y)) in opt for x, y in zip(s, a)])
    assert np.isfinite(dist[~mdp.absorbing]).all()
    assert dist.max() > 100  # far enough that discounted values are below 1e-9
    assert np.array_equal(got, want)
