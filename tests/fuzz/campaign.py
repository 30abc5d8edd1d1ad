"""Drawing cases with hypothesis, and the per-kind table of outcomes."""
from __future__ import annotations

from collections import Counter

from hypothesis import HealthCheck, Phase, given, seed as hseed, settings

from .cases import KINDS, reproducers
from .runner import Case, Result

COLUMNS = (("cases", None), ("success", "success"), ("clear", "clear"), ("traceback", "traceback"),
           ("crash", "crash"), ("hang", "hang"), ("unclear", "unclear"), ("stdout", "foreign"),
           ("output", "wrong"))


def draw_cases(n: int, *, seed: int = 0, kinds=None, with_reproducers: bool = True) -> list[Case]:
    """The issue's reproducers (of ``kinds``), then ``n`` cases spread evenly over ``kinds``
    (default: every kind), drawn reproducibly from ``seed``."""
    kinds = list(kinds or KINDS)
    out: list[Case] = [c for c in reproducers() if c.kind in kinds] if with_reproducers else []
    for i, kind in enumerate(kinds):
        k = n // len(kinds) + (1 if i < n % len(kinds) else 0)
        out += draw_kind(kind, k, seed=seed)
    return out


def draw_kind(kind: str, n: int, *, seed: int = 0) -> list[Case]:
    """``n`` cases of ``kind``.  Hypothesis stops early when a strategy's space is small or
    it sees repeats, so rounds with derived seeds top the list up to ``n``."""
    got: list[Case] = []
    rnd = 0
    while len(got) < n and rnd < 50:
        want = n - len(got)

        @hseed(seed * 1000 + rnd)
        @settings(max_examples=want, database=None, phases=[Phase.generate], deadline=None,
                  suppress_health_check=list(HealthCheck))
        @given(KINDS[kind]())
        def collect(case):
            got.append(case)

        collect()
        rnd += 1
    return got[:n]


def table(results: list[Result]) -> str:
    """Outcomes per input kind; "clear %" is the share of errors that are clear."""
    kinds = sorted({r.case.kind for r in results}, key=list(KINDS).index)
    rows = []
    for kind in kinds + ["all"]:
        c = Counter(r.outcome for r in results if kind == "all" or r.case.kind == kind)
        n = sum(c.values())
        errors = n - c["success"]
        rows.append([kind] + [str(n if key is None else c[key]) for _, key in COLUMNS]
                    + [f"{100.0 * c['clear'] / errors:.1f}%" if errors else "-"])
    head = ["kind"] + [name for name, _ in COLUMNS] + ["clear %"]
    widths = [max(len(x) for x in col) for col in zip(head, *rows)]
    fmt = lambda r: "  ".join(x.ljust(w) if i == 0 else x.rjust(w) for i, (x, w) in enumerate(zip(r, widths)))
    sep = "  ".join("-" * w for w in widths)
    return "\n".join([fmt(head), sep] + [fmt(r) for r in rows[:-1]] + [sep, fmt(rows[-1])])
