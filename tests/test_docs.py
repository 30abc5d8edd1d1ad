"""The README and every page of docs/ are executed, so the docs cannot drift.

Rules (also in docs/design.md, "Writing docs"):

* Blocks run in file order, all blocks of one file in one fresh temporary folder (a block
  can use a file an earlier block wrote), with the package's ``relnav``, ``python`` and
  ``swipl`` on ``PATH`` and the repository's root in ``$RELNAV_REPO``.
* ```` ```sh ```` blocks: every line is a shell command (``\\`` continues a line; ``#``
  starts a comment); each must exit 0, unless the line ends with ``# exit N``, then it must
  exit N.
* ```` ```python ```` blocks: executed with ``exec`` in one namespace per file, in the
  temporary folder; ``>>>`` blocks are run as doctests instead.
* ```` ```prolog ```` blocks with ``?- Goal.`` lines: the goals run in one ``swipl`` process
  in the temporary folder; each must succeed; a line after a goal of the form ``X = T.`` or
  ``X = T ;`` states the first answer's binding, which must match.  A ``prolog`` block
  without ``?-`` lines is a program listing (text).
* Any other block (output, tables, file contents) is text.  A block directly preceded by
  ``<!-- not-run: REASON -->`` is not run; the reason is reported.  A block preceded by
  ``<!-- file: NAME -->`` is written to ``NAME`` in the folder instead of being run.
"""
from __future__ import annotations

import doctest
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent
PAGES = [REPO / "README.md", *sorted((REPO / "docs").glob("*.md"))]
FENCE = re.compile(r"^(?P<indent>[ ]*)```(?P<lang>[\w+-]*)[^\n]*\n(?P<body>.*?)^(?P=indent)```[ ]*$",
                   re.S | re.M)
MARK = re.compile(r"<!--\s*(not-run|file):\s*(.*?)\s*-->\s*$")


def blocks(path: Path):
    """``(line, lang, body, mark, mark_arg)`` for every fenced block of a page."""
    text = path.read_text(encoding="utf-8")
    out = []
    for m in FENCE.finditer(text):
        before = text[:m.start()].rstrip("\n").splitlines()
        mark = MARK.search(before[-1]) if before else None
        line = text.count("\n", 0, m.start()) + 1
        body = "\n".join(l[len(m["indent"]):] for l in m["body"].splitlines())
        out.append((line, m["lang"], body, mark.group(1) if mark else None,
                    mark.group(2) if mark else None))
    return out


def _env() -> dict:
    env = dict(os.environ)
    bindir = str(Path(sys.executable).parent)
    env["PATH"] = bindir + os.pathsep + env.get("PATH", "")
    env["RELNAV_REPO"] = str(REPO)
    env.pop("PYTHONPATH", None)
    return env


def _sh_commands(body: str):
    joined = body.replace("\\\n", " ")
    for raw in joined.splitlines():
        want = 0
        m = re.search(r"#\s*exit\s+(\d+)\s*$", raw)
        if m:
            want = int(m.group(1))
        cmd = raw.split(" #")[0].strip() if not raw.lstrip().startswith("#") else ""
        if cmd:
            yield cmd, want


def _run_sh(body: str, cwd: Path, where: str) -> None:
    for cmd, want in _sh_commands(body):
        r = subprocess.run(["bash", "-c", cmd], cwd=cwd, env=_env(), capture_output=True,
                           text=True, timeout=900)
        assert r.returncode == want, (f"{where}: `{cmd}` exited {r.returncode}, expected {want}\n"
                                      f"stdout:\n{r.stdout[-3000:]}\nstderr:\n{r.stderr[-3000:]}")


def _run_python(body: str, cwd: Path, ns: dict, where: str) -> None:
    old = Path.cwd()
    os.chdir(cwd)
    try:
        if body.lstrip().startswith(">>>"):
            test = doctest.DocTestParser().get_doctest(body, ns, where, where, 0)
            runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
            runner.run(test, out=lambda s: None)
            res = runner.summarize(verbose=False)
            if res.failed:
                out: list[str] = []
                doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE).run(
                    doctest.DocTestParser().get_doctest(body, dict(ns), where, where, 0), out=out.append)
                pytest.fail(f"{where}: doctest failed\n" + "".join(out))
        else:
            exec(compile(body, where, "exec"), ns)
    finally:
        os.chdir(old)


_BINDING = re.compile(r"^([A-Z_]\w*)\s*=\s*(.+?)\s*[.;]?\s*$")


def _run_prolog(body: str, cwd: Path, where: str) -> None:
    goals: list[tuple[str, list[tuple[str, str]]]] = []
    for raw in body.splitlines():
        s = raw.strip()
        if s.startswith("?-"):
            goals.append((s[2:].strip().rstrip("."), []))
        elif goals and _BINDING.match(s):
            v, t = _BINDING.match(s).groups()
            goals[-1][1].append((v, t))
    if not goals:       # a program or file listing, not a query
        return
    # Each goal is read with its own variable names, so goals do not share variables.
    runner = cwd / ".docs_goals.pl"
    runner.write_text(
        ":- initialization(main, main).\n"
        "main :- forall(goal_text(I, S), run(I, S)).\n"
        "run(I, S) :- term_string(G, S, [variable_names(Vs)]),\n"
        "    (   catch(once(user:G), E, (print_message(error, E), halt(3)))\n"
        "    ->  forall(member(N=V, Vs), format('~d ~w=~W~n', [I, N, V, [quoted(true), spacing(next_argument)]]))\n"
        "    ;   format(user_error, 'goal ~d failed: ~s~n', [I, S]), halt(1) ).\n"
        + "".join(f"goal_text({i}, {_pl_string(g)}).\n" for i, (g, _) in enumerate(goals)),
        encoding="utf-8")
    r = subprocess.run(["swipl", str(runner)], cwd=cwd, env=_env(), capture_output=True,
                       text=True, timeout=300)
    runner.unlink()
    assert r.returncode == 0, f"{where}: swipl exited {r.returncode}\n{r.stdout}\n{r.stderr}"
    got: dict[tuple[int, str], str] = {}
    for line in r.stdout.splitlines():
        m = re.match(r"^(\d+) ([A-Z_]\w*)=(.*)$", line)
        if m:
            got[(int(m[1]), m[2])] = m[3]
    norm = lambda x: re.sub(r"\s+", "", x)
    for i, (_, binds) in enumerate(goals):
        for v, t in binds:
            assert norm(got.get((i, v), "<unbound>")) == norm(t), \
                f"{where}: goal {i} gives {v} = {got.get((i, v))}, the docs say {t}"


def _pl_string(s: str) -> str:
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _page_id(p: Path) -> str:
    return str(p.relative_to(REPO))


@pytest.mark.parametrize("page", PAGES, ids=_page_id)
def test_page_runs(page, tmp_path, request):
    ns: dict = {"__name__": "__docs__"}
    skipped = []
    for line, lang, body, mark, arg in blocks(page):
        where = f"{_page_id(page)}:{line}"
        if mark == "not-run":
            skipped.append(f"{where} ({arg})")
            continue
        if mark == "file":
            target = tmp_path / arg
            target.parent.mkdir(parents=True, exist_ok=True)
            target.write_text(body + "\n", encoding="utf-8")
            continue
        if lang in ("sh", "bash", "console"):
            _run_sh(body, tmp_path, where)
        elif lang == "python":
            _run_python(body, tmp_path, ns, where)
        elif lang == "prolog":
            _run_prolog(body, tmp_path, where)
    if skipped:
        request.node.user_properties.append(("not-run", skipped))


def test_every_not_run_block_gives_a_reason():
    for page in PAGES:
        for line, _, _, mark, arg in blocks(page):
            if mark == "not-run":
                assert arg, f"{_page_id(page)}:{line}: not-run without a reason"


def test_swipl_is_on_path():
    assert shutil.which("swipl"), "the docs' Prolog examples need swipl"
