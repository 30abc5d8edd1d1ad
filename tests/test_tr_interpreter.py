"""T-R interpreter semantics on scripted worlds (Nilsson §IV-A)."""
import pytest

from relnav.errors import InputError, ModelError, RunLimitError
from relnav.prolog_text import Compound
from relnav.tr.interpreter import Interpreter
from relnav.tr.program import load_programs_text

bridge = pytest.importorskip("relnav.bridge")


class Scripted:
    """Percepts are a function of the tick and of the actions executed so far."""

    def __init__(self, percepts, ballistic_ticks=None):
        self.fn = percepts
        self.t = 0
        self.log = []
        self.ballistic_ticks = ballistic_ticks or {}
        self._left = None

    def percepts(self):
        return self.fn(self.t, self.log)

    def execute(self, action):
        self.log.append(str(action) if not isinstance(action, Compound) else
                        f"{action.name}({','.join(map(str, action.args))})")
        self.t += 1
        name = action if isinstance(action, str) else action.name
        if name in self.ballistic_ticks:
            if self._left is None:
                self._left = self.ballistic_ticks[name]
            self._left -= 1
            if self._left > 0:
                return False
            self._left = None
        return True


def interp(text, **kw):
    return Interpreter(load_programs_text(text), **kw)


def test_durative_action_interrupted_by_higher_rule():
    it = interp("""
        tr_program(p).
        tr_rule(p, 1, goal, nil).
        tr_rule(p, 2, high, durative(a)).
        tr_rule(p, 3, true, durative(b)).""")
    w = Scripted(lambda t, log: {"high": t >= 3, "goal": t >= 5})
    run = it.run(w, "p")
    assert run.status == "goal"
    assert w.log == ["b", "b", "b", "a", "a"]
    assert run.rules == [3, 3, 3, 2, 2]


def test_ballistic_action_runs_to_completion():
    it = interp("""
        tr_program(p).
        tr_rule(p, 1, goal, nil).
        tr_rule(p, 2, high, durative(a)).
        tr_rule(p, 3, true, ballistic(g)).""")
    w = Scripted(lambda t, log: {"high": t >= 1, "goal": t >= 5}, ballistic_ticks={"g": 3})
    run = it.run(w, "p")
    assert w.log == ["g", "g", "g", "a", "a"]
    assert [t.evaluated for t in run.ticks] == [True, False, False, True, True]
    assert run.rules == [3, 3, 3, 2, 2]


def test_nested_program_caller_takes_control_back():
    it = interp("""
        tr_program(top). tr_program(sub).
        tr_rule(top, 1, done, nil).
        tr_rule(top, 2, alarm, durative(flee)).
        tr_rule(top, 3, true, call(sub)).
        tr_rule(sub, 1, subgoal, nil).
        tr_rule(sub, 2, true, durative(work)).""")
    w = Scripted(lambda t, log: {"alarm": 2 <= t < 4, "done": t >= 6})
    run = it.run(w, "top")
    assert w.log == ["work", "work", "flee", "flee", "work", "work"]
    assert run.paths[0] == (("top", 3), ("sub", 2))
    assert run.paths[2] == (("top", 2),)


def test_subprogram_goal_idles_until_caller_moves_on():
    it = interp("""
        tr_program(top). tr_program(sub).
        tr_rule(top, 1, done, nil).
        tr_rule(top, 2, true, call(sub)).
        tr_rule(sub, 1, subgoal, nil).
        tr_rule(sub, 2, true, durative(work)).""")
    w = Scripted(lambda t, log: {"subgoal": t >= 1, "done": t >= 3})
    run = it.run(w, "top")
    assert w.log == ["work", "nil", "nil"]
    assert run.status == "goal"


def test_variables_bound_at_call_flow_into_actions_and_calls():
    it = interp("""
        tr_program(deliver(X)). tr_program(goto(Y)).
        tr_rule(deliver(X), 1, (holding(X), at(X)), nil).
        tr_rule(deliver(X), 2, (holding(X), target(X, P)), call(goto(P))).
        tr_rule(deliver(X), 3, true, durative(pick(X))).
        tr_rule(goto(Y), 1, at(Y), nil).
        tr_rule(goto(Y), 2, true, durative(move_to(Y))).""")

    def percepts(t, log):
        facts = [Compound("target", ("b", "b"))]
        if "pick(b)" in log:
            facts.append(Compound("holding", ("b",)))
        if "move_to(b)" in log:
            facts.append(Compound("at", ("b",)))
        return facts

    w = Scripted(percepts)
    run = it.run(w, Compound("deliver", ("b",)))
    assert w.log == ["pick(b)", "move_to(b)"]
    assert run.paths[1] == (("deliver(b)", 2), ("goto(b)", 2))


def test_no_true_rule_is_an_error_with_the_partial_run():
    it = interp("tr_program(p). tr_rule(p, 1, goal, nil). tr_rule(p, 2, busy, durative(a)).")
    w = Scripted(lambda t, log: {"busy": t < 2})
    with pytest.raises(ModelError, match="no rule of p"):
        it.run(w, "p")
    run = it.run(Scripted(lambda t, log: {"busy": t < 2}), "p", raise_on_error=False)
    assert run.status == "no_rule" and run.rules == [2, 2]


def test_call_cycle_is_an_error():
    it = interp("""tr_program(p). tr_program(q).
        tr_rule(p, 1, true, call(q)). tr_rule(q, 1, true, call(p)).""")
    with pytest.raises(ModelError, match="cycle"):
        it.run(Scripted(lambda t, log: {}), "p")


def test_step_limit_is_a_run_limit_error():
    it = interp("tr_program(p). tr_rule(p, 1, goal, nil). tr_rule(p, 2, true, durative(a)).")
    with pytest.raises(RunLimitError) as exc:
        it.run(Scripted(lambda t, log: {}), "p", max_ticks=7)
    assert len(exc.value.run.ticks) == 7


def test_confirm_k_ignores_a_one_tick_glitch():
    text = """tr_program(p). tr_rule(p, 1, goal, nil).
        tr_rule(p, 2, blocked, durative(turn)). tr_rule(p, 3, true, durative(fwd))."""
    glitch = lambda t, log: {"blocked": t in (2,), "goal": t >= 6}
    w1 = Scripted(glitch)
    interp(text).run(w1, "p")
    assert w1.log == ["fwd", "fwd", "turn", "fwd", "fwd", "fwd"]
    w3 = Scripted(glitch)
    interp(text, confirm=3).run(w3, "p")
    assert w3.log == ["fwd"] * 6


def test_program_file_errors_name_the_line():
    with pytest.raises(InputError, match=r"<text>:2:.*undeclared program q/0"):
        load_programs_text("tr_program(p).\ntr_rule(p, 1, true, call(q)).")
    with pytest.raises(InputError, match=r":1:.*action must be"):
        load_programs_text("tr_rule(p, 1, true, jump).")
    with pytest.raises(InputError, match="variable"):
        load_programs_text("tr_program(p).\ntr_rule(p, 1, X, nil).")
    with pytest.raises(InputError):
        load_programs_text(":- halt.\ntr_program(p).")


def test_numeric_percepts_and_arithmetic_conditions():
    it = interp("""tr_program(p).
        tr_rule(p, 1, (val(d, D), D < 0.5), nil).
        tr_rule(p, 2, true, durative(fwd)).""")
    w = Scripted(lambda t, log: {"d": 2.0 - 0.5 * t})
    run = it.run(w, "p")
    assert w.log == ["fwd"] * 4


def test_every_program_on_the_stack_is_re_evaluated_each_tick():
    """A middle program of a 3-level stack takes control back from its callee."""
    it = interp("""
        tr_program(top). tr_program(mid(X)). tr_program(low(Y)).
        tr_rule(top, 1, done, nil).
        tr_rule(top, 2, true, call(mid(a))).
        tr_rule(mid(X), 1, urgent, durative(fix(X))).
        tr_rule(mid(X), 2, true, call(low(X))).
        tr_rule(low(Y), 1, true, durative(work(Y))).""")
    w = Scripted(lambda t, log: {"urgent": t == 1, "done": t >= 3})
    run = it.run(w, "top")
    assert w.log == ["work(a)", "fix(a)", "work(a)"]
    assert run.paths == [(("top", 2), ("mid(a)", 2), ("low(a)", 1)),
                         (("top", 2), ("mid(a)", 1)),
                         (("top", 2), ("mid(a)", 2), ("low(a)", 1))]


def test_defined_predicates_and_aggregates_in_conditions():
    it = interp("""
        tr_program(p).
        tr_rule(p, 1, (aggregate_all(count, seen(_), N), N >= 2), nil).
        tr_rule(p, 2, near(X), durative(go(X))).
        tr_rule(p, 3, true, durative(look)).
        tr_define(near(X), (seen(X), dist(X, D), D < 1.0)).""")
    def percepts(t, log):
        facts = [Compound("seen", ("a",)), Compound("dist", ("a", 0.5))]
        if "look" in log or t > 0:
            facts.append(Compound("seen", ("b",)))
        return facts
    w = Scripted(percepts)
    run = it.run(w, "p")
    assert w.log == ["go(a)"] and run.status == "goal"
    with pytest.raises(InputError, match="unknown aggregate"):
        load_programs_text("tr_program(p).\ntr_rule(p, 1, aggregate_all(avg(X), q(X), _), nil).")
    with pytest.raises(InputError, match="cannot redefine"):
        load_programs_text("tr_program(p).\ntr_define(member(X, Y), true).")


def test_bad_confirm_is_an_input_error_and_the_interpreter_is_a_context_manager():
    text = """
        tr_program(p).
        tr_rule(p, 1, done, nil).
        tr_rule(p, 2, true, durative(go))."""
    with pytest.raises(InputError, match="confirm"):
        interp(text, confirm=0)
    with interp(text) as it:
        run = it.run(Scripted(lambda t, log: {"done": t >= 2}), "p", max_ticks=10)
        assert run.status == "goal"
    closed = []
    it = interp(text)
    close = it.close
    it.close = lambda: (closed.append(True), close())
    with pytest.raises(ZeroDivisionError):
        with it:
            1 / 0
    assert closed == [True]
