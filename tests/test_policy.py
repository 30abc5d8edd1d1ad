"""Navigation policies learned from optimal traces (hotel h and the training buildings)."""
import shutil
import subprocess

import pytest
from hypothesis import given, settings, strategies as st

from relnav.prolog_text import Compound as C, term
from relnav.navigation.treepolicy import TreePolicy, learn_policy, view_facts


@pytest.fixture(scope="module")
def hotel_policy():
    return learn_policy(["hotel_h"])


R5 = [C("in", ("r5",)), C("ro", ("r5",)), C("con", ("r5", "r4")), C("hPass", ("r4",))]


def test_hotel_h_policy_actions(hotel_policy):
    assert hotel_policy.actions(R5) == [C("gotoRHP", ("r5", "r4"))]
    ex = hotel_policy.explain(R5)
    assert ex["clause"].startswith("gotoRHP(") and ex["actions"] == ["gotoRHP(r5, r4)"]


def test_hotel_h_alternatives(hotel_policy):
    from relnav.loading import read_world
    from relnav.navigation.percept import true_view
    w = read_world("hotel_h")
    assert hotel_policy.alternatives(true_view(w, "r4")) == ["r2", "r6"]   # both stairs
    assert hotel_policy.alternatives(true_view(w, "r2")) == ["r1"]         # down to the hall
    assert hotel_policy.alternatives(true_view(w, "r5")) == ["r4"]


def test_policy_protocol(hotel_policy):
    from relnav.navigation.policy_api import Policy
    assert isinstance(hotel_policy, Policy)


def test_saved_policy_round_trip(hotel_policy, tmp_path):
    p = hotel_policy.save(tmp_path / "pol.pl")
    again = TreePolicy.from_file(p)
    assert again.actions(R5) == hotel_policy.actions(R5)


@pytest.mark.skipif(shutil.which("swipl") is None, reason="swipl not installed")
def test_policy_in_plain_swipl(hotel_policy, tmp_path):
    from relnav.loading import read_world
    from relnav.mdp.traces import local_interpretation
    p = hotel_policy.save(tmp_path / "pol.pl")
    w = read_world("hotel_h")
    states = [list(local_interpretation(w, x)) for x in sorted(w.labels) if x != "r1"]
    goal = (f"consult({term(str(p))}), forall(member(S, {term(states)}), "
            "(findall(A, policy_action(S, A), As), print(As), nl))")
    out = subprocess.run(["swipl", "-q", "-g", goal, "-t", "halt"], capture_output=True, text=True,
                         timeout=60)
    assert out.returncode == 0 and "Warning" not in out.stderr, out.stderr
    want = [term(hotel_policy.actions(s)).replace(" ", "") for s in states]
    assert [l.replace(" ", "") for l in out.stdout.split("\n") if l] == want


def test_leaf_binds_path_variables():
    pol = learn_policy(["hotel_h", "hotel_tall", "office_a"])
    text = pol.learner.compact()
    assert text.startswith("in(A),ro(A) ?")
    # the room leaf proposes every horizontal passage behind a door
    acts = pol.actions([C("in", ("x",)), C("ro", ("x",)), C("con", ("x", "h1")), C("hPass", ("h1",)),
                        C("con", ("x", "h2")), C("hPass", ("h2",))])
    assert acts == [C("gotoRHP", ("x", "h1")), C("gotoRHP", ("x", "h2"))]


def test_cli_learn_and_policy(tmp_path, capsys):
    import json
    from relnav.tilde.cli import main
    out = tmp_path / "p.pl"
    assert main(["learn", "hotel_h", "--out", str(out)]) == 0
    capsys.readouterr()
    assert main(["policy", "hotel_h", "--policy", str(out), "--at", "r4", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["alternatives"] == ["r2", "r6"] and d["clause"] and d["leaf"] >= 1


@pytest.mark.slow
def test_e1_report_is_measured(tmp_path):
    """E1's md and json state what the learned tree is, not fixed text."""
    import json
    from relnav.experiments import e1
    r = e1.run(tmp_path)
    md = (tmp_path / "e1.md").read_text()
    assert r["tree"].rstrip() in md and r["hotel_h_alone"]["tree"].rstrip() in md
    assert json.loads((tmp_path / "e1.json").read_text())["nodes"] == r["nodes"]
    f = r["facts"]
    impure = [x["leaf"] for x in f["impure_leaves"]]
    for line in r["tree"].splitlines():
        if "[" in line:
            leaf, cov = line.split("[")[1].split("]")[0], line.split("[")[2].split("]")[0]
            c, t = (float(x) for x in cov.split("/"))
            assert (leaf in impure) == (c < t)
    for k, v in r["comparison"].items():
        assert f"| {k} | {'yes' if v['trained_on'] else 'no'} | {v['places']} | {v['agree']} |" in md
    # every Fig. 2 leaf the tree lacks is explained by its number of training examples
    for c, n in f["missing_leaves"].items():
        assert f"`{c}` ({n} training examples)" in md


def test_decide_memo(hotel_policy, monkeypatch):
    """A repeated state is answered without a bridge call, with the same (fresh) answer."""
    pol = hotel_policy
    pol.memo = {}
    first = pol.decide(R5)
    calls = []
    orig = pol.engine.apply
    monkeypatch.setattr(pol.engine, "apply", lambda *a, **k: calls.append(a) or orig(*a, **k))
    again = pol.decide(list(R5))
    assert again == first and not calls
    again[1].append("mutated")
    assert pol.decide(R5) == first                  # callers cannot change the memo
    pol.memo = None
    assert pol.decide(R5) == first and calls


def _alternatives_from_facts(pol, view):
    acts = pol.decide(view_facts(view))[1]
    return sorted({str(a.args[-1]) for a in acts} & set(view.doors))


def test_view_text_is_the_text_of_view_facts(hotel_policy):
    """The executor's direct state writer agrees with the general one on a generated building."""
    from relnav.buildings.generator import generate_building
    from relnav.navigation import adjacency, true_view
    from relnav.navigation.treepolicy import view_text

    w = generate_building(300, seed=3)
    adj = adjacency(w)
    hotel_policy.memo = None
    try:
        for p in w.places:
            v = true_view(w, p, adj)
            assert view_text(v) == "[" + ", ".join(term(f) for f in view_facts(v)) + "]"
            assert hotel_policy.alternatives(v) == _alternatives_from_facts(hotel_policy, v)
    finally:
        hotel_policy.memo = {}


@settings(max_examples=40, deadline=None)
@given(st.lists(st.text(alphabet=st.characters(blacklist_categories=("Cs",)), min_size=1, max_size=6),
                min_size=2, max_size=5, unique=True),
       st.lists(st.sampled_from(["ro", "hPass", "vPass", "main", "eExit"]), min_size=5, max_size=5),
       st.booleans())
def test_view_text_quotes_any_place_name(hotel_policy, names, labels, floors):
    from relnav.navigation.percept import LocalView
    from relnav.navigation.treepolicy import view_text

    here, *doors = names
    v = LocalView(here, labels[0], {n: labels[i + 1] for i, n in enumerate(doors)},
                  {n: (i % 2, 1) for i, n in enumerate(names)} if floors else {})
    assert view_text(v) == "[" + ", ".join(term(f) for f in view_facts(v)) + "]"
    assert hotel_policy.alternatives(v) == _alternatives_from_facts(hotel_policy, v)


def test_policy_command_defaults_to_the_shipped_policy_and_names_a_goal_place(capsys):
    from relnav.cli import main

    assert main(["policy", "hotel_h", "--at", "r1"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("at r1 in hotel_h (a goal place: the run ends here):")
    assert main(["policy", "hotel_h", "--at", "r4"]) == 0
    assert "goal place" not in capsys.readouterr().out
