"""Value iteration against closed forms and against shortest paths (networkx)."""
import networkx as nx
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from relnav.errors import ModelError
from relnav.mdp.solve import solve_world
from relnav.mdp.value_iteration import compile_pairs, optimal_pairs, value_iteration
from relnav.world import World


def chain(n, p, r=10.0):
    """States 0..n, state n absorbing; one action moves right with probability p."""
    src, act, dst, prob, rew = [], [], [], [], []
    for s in range(n):
        src += [s, s]; act += [0, 0]; dst += [s + 1, s]; prob += [p, 1 - p]
        rew += [r if s + 1 == n else 0.0, 0.0]
    return compile_pairs(n + 1, src, act, dst, prob, rew)


@pytest.mark.parametrize("p", [1.0, 0.9, 0.5])
def test_chain_closed_form(p):
    n, g = 6, 0.9
    res = value_iteration(chain(n, p), gamma=g, tol=1e-12)
    # V(n-1) = p r / (1 - g (1-p)); V(s) = c V(s+1) with c = g p / (1 - g (1-p))
    c = g * p / (1 - g * (1 - p))
    expected = [10 * p / (1 - g * (1 - p)) * c ** (n - 1 - s) for s in range(n)] + [0.0]
    assert res.converged
    np.testing.assert_allclose(res.V, expected, rtol=1e-9)


def test_iteration_cap_reports_non_convergence():
    res = value_iteration(chain(30, 0.5), gamma=0.99, tol=1e-15, max_iter=3)
    assert res.iterations == 3 and not res.converged


def test_bad_probabilities_are_rejected():
    with pytest.raises(ModelError, match="sum to"):
        compile_pairs(2, [0], [0], [1], [0.7], [0.0])
    with pytest.raises(ModelError):
        value_iteration(chain(3, 1.0), gamma=1.0)


def test_ties_are_all_kept():
    # two actions from 0 reach the goal equally
    m = compile_pairs(3, [0, 0, 1], [0, 1, 2], [2, 2, 2], [1, 1, 1], [1, 1, 1])
    res = value_iteration(m, gamma=0.9)
    mask = optimal_pairs(res)
    assert mask[m.pair_state == 0].all()


labels = st.sampled_from(["ro", "hPass", "vPass"])


@st.composite
def connected_buildings(draw):
    n = draw(st.integers(3, 12))
    edges = [(f"p{draw(st.integers(0, i - 1))}", f"p{i}") for i in range(1, n)]
    extra = draw(st.lists(st.tuples(st.integers(0, n - 1), st.integers(0, n - 1)), max_size=n))
    edges += [(f"p{a}", f"p{b}") for a, b in extra if a != b]
    goal = draw(st.integers(0, n - 1))
    lab = {f"p{i}": ("main" if i == goal else draw(labels)) for i in range(n)}
    return World("random", lab, tuple(edges), success_probability=1.0)


@settings(max_examples=25, deadline=None)
@given(connected_buildings())
def test_optimal_actions_are_first_steps_of_shortest_paths(world):
    """With success probability 1, the optimal moves are exactly shortest-path first steps.

    The navigation domain has no direct move from a vertical passage to a
    non-lower place labelled main other than gotoVPLC, so the comparison is on
    the MDP's own action graph: the successor places of applicable actions.
    """
    sol = solve_world(world, tol=1e-12)
    mdp = sol.mdp
    g = nx.DiGraph()
    for (s, a), d in sol.successors.items():
        g.add_edge(mdp.place[s], mdp.place[d])
    goal = world.goals()[0]
    dist = nx.single_target_shortest_path_length(g, goal) if goal in g else {}
    dist = dict(dist)
    for place, acts in sol.place_optimal().items():
        if place == goal:
            continue
        s = mdp.state_of_place()[place]
        got = {mdp.place[sol.successors[(s, a)]] for a in sol.optimal[s]}
        if place not in dist:
            assert got == set()
            continue
        want = {n for n in g.successors(place) if dist.get(n, np.inf) == dist[place] - 1}
        assert got == want, (place, got, want)
