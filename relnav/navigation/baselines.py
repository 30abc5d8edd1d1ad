"""Baselines of the paper's §IV-C: optimal path, uninformed LRTA*, random walk.

* :func:`optimal_path` -- the full map is known: a shortest path (door count)
  from the start to the nearest goal place (networkx BFS; ties broken by
  networkx' deterministic order).
* :func:`lrta_star` -- uninformed LRTA* with maximal lookahead in Koenig's
  exploration setting (Koenig, Tovey & Smirnov, "Performance bounds for
  planning in unknown terrain", AIJ 2003; Koenig 2001 "Minimax real-time
  heuristic search"): the map is unknown, all heuristic values are zero
  ("uninformed"), and the lookahead covers the whole known map.  With these
  settings LRTA* coincides with *greedy mapping*: the robot always moves
  along a shortest known path to the closest unvisited place it knows of
  (a frontier place: seen through a door, never entered).  Ties between
  equally close frontier places are broken uniformly by a seeded numpy
  ``Generator``.  Labels are not used except to notice the goal when the
  robot enters it (uninformed: a goal seen behind a door is not preferred).
  Every place entered counts as a step and is perceived on the way.
* :func:`random_walk` -- each step moves to a uniformly drawn neighbour.

All return :class:`~relnav.navigation.executor.NavResult`; ``reached`` is
false when the step limit is hit or (LRTA*) every reachable place has been
visited without finding the goal.

:func:`lrta_star_runs` and :func:`random_walk_runs` give the ``(steps, reached)`` of
many such runs (one start and seed each) at once, as numpy arrays: every numpy step
advances all unfinished runs, and the numbers are those of one call per run (the same
draws from the same streams; ``relnav compare`` uses them).
"""
from __future__ import annotations

import numpy as np

from ..seeding import SeedLike, make_rngs
from ..world import World
from .executor import Decision, LazyTrace, NavResult, check_run_args
from .percept import adjacency, bfs_distances, indexed, shared_view, world_cache


def optimal_path(world: World, start: str | None = None) -> NavResult:
    """Shortest path with the full map from ``start`` to the nearest goal place.

    ``reached`` is false (and ``path == [start]``) when no goal is reachable.  One
    breadth-first search from the goals serves every start of a world (the tree is
    kept while the world lives); it visits the goals and the neighbours in the order
    networkx' ``multi_source_dijkstra`` on :meth:`World.graph` does, so the path is
    the one that function returns.
    """
    start, _ = check_run_args(world, start, 0)
    return _optimal_core(world, start)


def _goal_tree(world: World) -> dict[str, str | None]:
    """Parent of every place on a shortest path towards the goals (goals: ``None``)."""
    c = world_cache(world)
    tree = c.get("goal_tree")
    if tree is None:
        g = world.graph()
        adj = g.adj
        tree = {}
        queue = []
        for s in set(world.goals()):  # the source order of networkx' multi-source search
            tree[s] = None
            queue.append(s)
        i = 0
        while i < len(queue):
            v = queue[i]
            i += 1
            for u in adj[v]:
                if u not in tree:
                    tree[u] = v
                    queue.append(u)
        c["goal_tree"] = tree
    return tree


def _optimal_core(world: World, start: str) -> NavResult:
    tree = _goal_tree(world)
    if start not in tree:
        return NavResult(steps=0, path=[start], reached=False, method="optimal")
    path = [start]
    while tree[path[-1]] is not None:
        path.append(tree[path[-1]])  # type: ignore[arg-type]
    return NavResult(steps=len(path) - 1, path=path, reached=True, method="optimal")


def optimal_steps(world: World) -> dict[str, int]:
    """Door-count distance to the nearest goal of every place that can reach one."""
    return bfs_distances(adjacency(world), world.goals())


def lrta_star(world: World, start: str | None = None, *, seed: SeedLike = None,
              max_steps: int | None = None, on_enter=None) -> NavResult:
    """Uninformed LRTA* with maximal lookahead (greedy mapping); see the module docstring.

    ``on_enter(here, there)`` is called before every place entered (as in
    :func:`~relnav.navigation.executor.navigate`)."""
    start, max_steps = check_run_args(world, start, max_steps)
    (rng,) = make_rngs(seed, 1)
    return _lrta_core(world, start, rng, max_steps, on_enter)


def _lrta_core(world: World, start: str, rng: np.random.Generator, max_steps: int,
               on_enter=None) -> NavResult:
    # Integer ids in name order, so "neighbours in sorted order" is the order of nbr[u].
    # Every place expanded by the search is a visited one (a frontier place reached by
    # the search is a target, and the search stops at the first layer holding one), and
    # the doors of a visited place are all known: the known map needs no graph of its own.
    ix = indexed(world)
    names, nbr, goal = ix.names, ix.nbr, ix.goal
    n = len(names)
    visited = bytearray(n)
    frontier = bytearray(n)
    n_front = 0
    cur = ix.index[start]
    path = [cur]

    def enter(p: int) -> None:
        nonlocal n_front
        visited[p] = 1
        if frontier[p]:
            frontier[p] = 0
            n_front -= 1
        for q in nbr[p]:
            if not visited[q] and not frontier[q]:
                frontier[q] = 1
                n_front += 1

    draws = _Draws(rng, 256)
    below = draws.below
    log: list[tuple] = []         # (here, closest, target, first, last): path[first:last] entered
    append = log.append
    enter(cur)
    steps = 0
    while steps < max_steps and not goal[cur]:
        here = cur
        if not n_front:
            append((here, None, None, 0, 0))
            break
        nb = nbr[here]
        closest = [q for q in nb if frontier[q]]
        if closest:
            target = closest[below(len(closest))] if len(closest) > 1 else closest[0]
            route = (target,)
        else:
            parent = {here: -1}
            layer = [here]
            while layer and not closest:
                nxt = []
                for u in layer:
                    for v in nbr[u]:
                        if v in parent:
                            continue
                        parent[v] = u
                        nxt.append(v)
                        if frontier[v]:
                            closest.append(v)
                layer = nxt
            target = closest[below(len(closest))] if len(closest) > 1 else closest[0]
            back = [target]
            while parent[back[-1]] != here:
                back.append(parent[back[-1]])
            route = back[::-1]
        first = len(path)
        for p in route:
            if steps >= max_steps or goal[cur]:
                break
            if on_enter is not None:
                on_enter(names[cur], names[p])
            path.append(p)
            steps += 1
            cur = p
            if not visited[p]:  # enter p: the places behind its doors become frontier
                enter(p)
        append((here, closest, target, first, len(path)))

    def build() -> list[Decision]:
        out = []
        for here, closest, target, first, last in log:
            view = shared_view(world, here, ix)
            if closest is None:
                out.append(Decision(names[here], view, (), None, "exhausted"))
            else:
                out.append(Decision(names[here], view, tuple([names[c] for c in closest]), names[target], "lrta",
                                    route=tuple([names[q] for q in path[first:last]])))
        return out

    return NavResult(steps=steps, path=[names[p] for p in path], reached=bool(goal[cur]),
                     trace=LazyTrace(build), method="lrta*")


def random_walk(world: World, start: str | None = None, *, seed: SeedLike = None,
                max_steps: int | None = None) -> NavResult:
    """Move to a uniformly drawn neighbour until a goal place or the step limit.

    The draw of a step with ``k`` neighbours is ``Generator.integers(k)`` of the run's
    Generator (none when ``k == 1``), computed from the bit generator's raw 64-bit
    output in bulk exactly as numpy does it (two 32-bit halves per word, low half
    first; Lemire's multiply-and-reject), so the walk is the one of one
    ``integers`` call per step, without the cost of a call per step.
    """
    start, max_steps = check_run_args(world, start, max_steps)
    (rng,) = make_rngs(seed, 1)
    ix = indexed(world)
    nbr, goal = ix.nbr, ix.goal
    cur = ix.index[start]
    path = [cur]
    bits = rng.bit_generator
    halves: list[int] = []
    i = 0
    steps = 0
    while not goal[cur] and steps < max_steps:
        nb = nbr[cur]
        k = len(nb)
        if k == 0:
            break
        if k == 1:
            cur = nb[0]
        else:
            if i >= len(halves):
                halves, i = _halves(bits, min(4096, max_steps - steps + 1)), 0
            m = halves[i] * k
            i += 1
            if (m & 0xFFFFFFFF) < k:  # Lemire's rejection (probability below k / 2**32)
                threshold = (0x100000000 - k) % k
                while (m & 0xFFFFFFFF) < threshold:
                    if i >= len(halves):
                        halves, i = _halves(bits, 64), 0
                    m = halves[i] * k
                    i += 1
            cur = nb[m >> 32]
        path.append(cur)
        steps += 1
    names = ix.names
    return NavResult(steps=steps, path=[names[p] for p in path], reached=bool(goal[cur]), method="random")


class _Draws:
    """``Generator.integers(k)`` of one Generator, draw after draw, from its raw bits in bulk
    (see :func:`random_walk`); the Generator itself must not be used meanwhile."""

    __slots__ = ("bits", "halves", "i", "chunk")

    def __init__(self, rng: np.random.Generator, chunk: int):
        self.bits, self.halves, self.i, self.chunk = rng.bit_generator, [], 0, chunk

    def _next(self) -> int:
        if self.i >= len(self.halves):
            self.halves, self.i = _halves(self.bits, self.chunk), 0
        self.i += 1
        return self.halves[self.i - 1]

    def below(self, k: int) -> int:
        if k == 1:
            return 0
        m = self._next() * k
        if (m & 0xFFFFFFFF) < k:
            threshold = (0x100000000 - k) % k
            while (m & 0xFFFFFFFF) < threshold:
                m = self._next() * k
        return m >> 32


def _halves(bits, n: int) -> list[int]:
    """The next ``2 n`` 32-bit outputs of ``bits`` (low half of each raw word first)."""
    raw = bits.random_raw(n)
    out = np.empty(2 * n, dtype=np.uint64)
    out[0::2] = raw & np.uint64(0xFFFFFFFF)
    out[1::2] = raw >> np.uint64(32)
    return out.tolist()


# -- many runs at once ---------------------------------------------------------------------------
#: Below this many unfinished runs, :func:`lrta_star_runs` and :func:`random_walk_runs` finish
#: them one by one (a numpy step over a handful of runs costs more than a Python step).
_TAIL = 24
#: (run, place) cells of one batch of :func:`lrta_star_runs` (its state: 10 bytes a cell).
_BATCH_CELLS = 1 << 22


def _padded(nbr, n: int, unique: bool = False) -> np.ndarray:
    """Neighbour lists as an ``int64[n + 1, width]`` matrix padded with ``n``, a sentinel
    place with no doors (row ``n`` is all sentinel)."""
    rows = [tuple(dict.fromkeys(nb)) if unique else nb for nb in nbr]
    width = max(1, max((len(r) for r in rows), default=1))
    out = np.full((n + 1, width), n, dtype=np.int64)
    for i, r in enumerate(rows):
        out[i, :len(r)] = r
    return out


def _run_arrays(world: World) -> tuple:
    """``(indexed, padded neighbours, padded unique neighbours, degrees, goal mask)`` of
    ``world``, computed once per world (goal mask and degrees have the sentinel appended)."""
    c = world_cache(world)
    got = c.get("run_arrays")
    if got is None:
        ix = indexed(world)
        n = len(ix.names)
        deg = np.array([len(nb) for nb in ix.nbr] + [0], dtype=np.int64)
        goal = np.zeros(n + 1, dtype=bool)
        goal[:n] = np.frombuffer(bytes(ix.goal), dtype=np.uint8).astype(bool)
        got = c["run_arrays"] = (ix, _padded(ix.nbr, n), _padded(ix.nbr, n, unique=True), deg, goal)
    return got


class _BitRows:
    """One run's ``Generator.integers(k)`` stream per row (see :func:`random_walk`): the 32-bit
    halves of each row's bit generator, buffered ``2 * chunk`` at a time."""

    def __init__(self, rngs: list, chunk: int):
        self.bits = [r.bit_generator for r in rngs]
        self.chunk = chunk
        self.buf = np.empty((len(rngs), 2 * chunk), dtype=np.uint64)
        for i, b in enumerate(self.bits):
            self.buf[i] = _halves_array(b, chunk)
        self.ptr = np.zeros(len(rngs), dtype=np.int64)

    def _refill(self, rows: np.ndarray) -> None:
        for i in rows.tolist():
            self.buf[i] = _halves_array(self.bits[i], self.chunk)
        self.ptr[rows] = 0

    def next(self, rows: np.ndarray) -> np.ndarray:
        """The next half of every row in ``rows`` (distinct rows)."""
        full = rows[self.ptr[rows] >= self.buf.shape[1]]
        if len(full):
            self._refill(full)
        p = self.ptr[rows]
        self.ptr[rows] = p + 1
        return self.buf[rows, p]

    def below(self, rows: np.ndarray, k: np.ndarray) -> np.ndarray:
        """``Generator.integers(k)`` for every row (``k >= 2``), as :meth:`_Draws.below`."""
        m = self.next(rows) * k.astype(np.uint64)
        low = m & np.uint64(0xFFFFFFFF)
        rare = np.flatnonzero(low < k.astype(np.uint64))
        for j in rare.tolist():  # Lemire's rejection: probability below k / 2**32
            kk = int(k[j])
            mm = int(m[j])
            threshold = (0x100000000 - kk) % kk
            while (mm & 0xFFFFFFFF) < threshold:
                mm = int(self.next(rows[j:j + 1])[0]) * kk
            m[j] = mm
        return (m >> np.uint64(32)).astype(np.int64)

    def draws(self, row: int) -> "_Draws":
        """The rest of row ``row``'s stream as a :class:`_Draws` (for finishing a run alone)."""
        d = _Draws.__new__(_Draws)
        d.bits, d.chunk = self.bits[row], 256
        d.halves, d.i = self.buf[row].tolist(), int(self.ptr[row])
        return d


def _halves_array(bits, n: int) -> np.ndarray:
    raw = bits.random_raw(n)
    out = np.empty(2 * n, dtype=np.uint64)
    out[0::2] = raw & np.uint64(0xFFFFFFFF)
    out[1::2] = raw >> np.uint64(32)
    return out


def _seed_rngs(seeds) -> list:
    return [make_rngs(s, 1)[0] for s in seeds]


def _checked_runs(world: World, starts, seeds, max_steps):
    if len(starts) != len(seeds):
        raise ValueError(f"{len(starts)} starts but {len(seeds)} seeds")
    checked = [check_run_args(world, s, max_steps) for s in starts]
    limit = checked[0][1] if checked else 0
    return [s for s, _ in checked], limit


def random_walk_runs(world: World, starts, seeds, *, max_steps: int | None = None
                     ) -> tuple[np.ndarray, np.ndarray]:
    """``(steps, reached)`` of ``random_walk(world, starts[i], seed=seeds[i], max_steps)`` for
    every ``i``: the same numbers, computed for all runs at once (one numpy step moves every
    unfinished walk; the last few walks finish one by one)."""
    starts, max_steps = _checked_runs(world, starts, seeds, max_steps)
    ix, pad, _, deg, goal = _run_arrays(world)
    R = len(starts)
    steps = np.zeros(R, dtype=np.int64)
    cur = np.array([ix.index[s] for s in starts], dtype=np.int64)
    bits = _BitRows(_seed_rngs(seeds), 256)
    act = np.flatnonzero(~goal[cur] & (deg[cur] > 0) & (max_steps > 0))
    while len(act) > _TAIL:
        here = cur[act]
        k = deg[here]
        nxt = pad[here, 0]
        many = np.flatnonzero(k > 1)
        if len(many):
            rows = act[many]
            nxt[many] = pad[here[many], bits.below(rows, k[many])]
        cur[act] = nxt
        steps[act] += 1
        keep = ~goal[nxt] & (steps[act] < max_steps) & (deg[nxt] > 0)
        act = act[keep]
    nbr, g = ix.nbr, ix.goal
    for r in act.tolist():
        d = bits.draws(r)
        c, s = int(cur[r]), int(steps[r])
        while not g[c] and s < max_steps:
            nb = nbr[c]
            if not nb:
                break
            c = nb[d.below(len(nb))] if len(nb) > 1 else nb[0]
            s += 1
        cur[r], steps[r] = c, s
    return steps, goal[cur]


def lrta_star_runs(world: World, starts, seeds, *, max_steps: int | None = None
                   ) -> tuple[np.ndarray, np.ndarray]:
    """``(steps, reached)`` of ``lrta_star(world, starts[i], seed=seeds[i], max_steps)`` for
    every ``i``: the same numbers (the same known maps, ties and draws), computed for many runs
    at once on ``(runs, places)`` boolean arrays.

    Every numpy step advances each unfinished run by one unit of work: a move to a frontier
    place behind one of its doors, or one layer of its breadth-first search for the closest
    frontier places (the layer kept in discovery order, so the tie is drawn among the same
    places in the same order as :func:`lrta_star`).  Only the route's length is needed: a route
    runs through visited places, none of them a goal, to the frontier place at its end.
    """
    starts, max_steps = _checked_runs(world, starts, seeds, max_steps)
    ix = _run_arrays(world)[0]
    n = len(ix.names)
    steps = np.zeros(len(starts), dtype=np.int64)
    reached = np.zeros(len(starts), dtype=bool)
    per = max(1, _BATCH_CELLS // (n + 1))
    for lo in range(0, len(starts), per):
        hi = min(len(starts), lo + per)
        s, r = _lrta_batch(world, [ix.index[p] for p in starts[lo:hi]], list(seeds[lo:hi]), max_steps)
        steps[lo:hi], reached[lo:hi] = s, r
    return steps, reached


def _lrta_batch(world: World, starts: list[int], seeds: list, max_steps: int):
    ix, pad, upad, deg, goal = _run_arrays(world)
    n = len(ix.names)
    N1 = n + 1                                # places and the sentinel; cell of (run r, place p): r * N1 + p
    R = len(starts)
    visited = np.zeros(R * N1, dtype=bool)
    visited[n::N1] = True                     # the sentinel is never frontier
    frontier = np.zeros(R * N1, dtype=bool)
    n_front = np.zeros(R, dtype=np.int64)
    cur = np.array(starts, dtype=np.int64)
    steps = np.zeros(R, dtype=np.int64)
    reached = goal[cur].copy()
    bits = _BitRows(_seed_rngs(seeds), 64)
    seen = np.full(R * N1, -1, dtype=np.int32)     # cell -> id of the search that reached it
    search_id = np.zeros(R, dtype=np.int32)
    began = np.zeros(R, dtype=np.int64)            # the iteration a run's search began in
    searching = np.zeros(R, dtype=bool)
    first_at = np.full(R * N1, np.iinfo(np.int32).max, dtype=np.int32)  # scratch for dedup
    hit = np.zeros(R, dtype=bool)                  # scratch: the runs whose search ended

    def enter(rows, places):
        cells = rows * N1 + places
        visited[cells] = True
        n_front[rows] -= frontier[cells]
        frontier[cells] = False
        nb = (rows * N1)[:, None] + upad[places]
        new = ~(visited[nb] | frontier[nb])
        frontier[nb[new]] = True
        n_front[rows] += new.sum(1)

    def pick(rows, k):
        out = np.zeros(len(rows), dtype=np.int64)
        many = np.flatnonzero(k > 1)
        if len(many):
            out[many] = bits.below(rows[many], k[many])
        return out

    def arrive(rows, places, length):
        """Runs ``rows`` travel ``length`` doors to frontier places ``places``; the unfinished."""
        room = max_steps - steps[rows]
        fits = length <= room
        steps[rows] += np.minimum(length, room)
        ok_rows, ok_places = rows[fits], places[fits]
        enter(ok_rows, ok_places)
        cur[ok_rows] = ok_places
        g = goal[ok_places]
        reached[ok_rows] = g
        return ok_rows[~g & (steps[ok_rows] < max_steps)]

    enter(np.arange(R), cur)
    deciding = np.flatnonzero(~reached) if max_steps > 0 else np.zeros(0, dtype=np.int64)
    # the layers of the runs' searches: flat (row, place) arrays, each row's part in discovery order
    lay_row = np.zeros(0, dtype=np.int64)
    lay_place = np.zeros(0, dtype=np.int64)
    n_searching = 0
    it = 0
    width = pad.shape[1]
    while len(deciding) + n_searching > _TAIL:
        it += 1
        nxt_deciding = []
        if len(deciding):
            rows = deciding[n_front[deciding] > 0]     # no frontier left: exhausted, not reached
            nb = pad[cur[rows]]
            F = frontier[(rows * N1)[:, None] + nb]
            cnt = F.sum(1)
            direct = cnt > 0
            dr = rows[direct]
            if len(dr):
                j = pick(dr, cnt[direct])
                col = (F[direct].cumsum(1) > j[:, None]).argmax(1)
                nxt_deciding.append(arrive(dr, nb[direct][np.arange(len(dr)), col], 1))
            sr = rows[~direct]
            if len(sr):                                # a search from here starts
                search_id[sr] += 1
                seen[sr * N1 + cur[sr]] = search_id[sr]
                began[sr] = it - 1
                searching[sr] = True
                n_searching += len(sr)
                lay_row = np.concatenate([lay_row, sr])
                lay_place = np.concatenate([lay_place, cur[sr]])
        if len(lay_row):
            cand = pad[lay_place].ravel()
            crow = np.repeat(lay_row, width)
            cell = crow * N1 + cand
            fresh = (seen[cell] != search_id[crow]) & (cand != n)
            cell, crow, cand = cell[fresh], crow[fresh], cand[fresh]
            # keep each place's first discovery (the order of the layer is the search's order)
            pos = np.arange(len(cell), dtype=np.int32)
            np.minimum.at(first_at, cell, pos)
            keep = first_at[cell] == pos
            first_at[cell] = np.iinfo(np.int32).max
            cell, crow, cand = cell[keep], crow[keep], cand[keep]
            seen[cell] = search_id[crow]
            isf = frontier[cell]
            if isf.any():
                frow, fplace = crow[isf], cand[isf]
                order = np.argsort(frow, kind="stable")
                frow, fplace = frow[order], fplace[order]
                found, at, k = np.unique(frow, return_index=True, return_counts=True)
                j = pick(found, k)
                nxt_deciding.append(arrive(found, fplace[at + j], it - began[found]))
                searching[found] = False
                n_searching -= len(found)
                hit[found] = True
                still = ~hit[crow]
                hit[found] = False
                crow, cand = crow[still], cand[still]
            lay_row, lay_place = crow, cand
        deciding = np.concatenate(nxt_deciding) if nxt_deciding else np.zeros(0, dtype=np.int64)
    # the last few runs, one by one, from where they are (a search in progress starts again)
    nbr, gl = ix.nbr, ix.goal
    for r in np.concatenate([deciding, np.flatnonzero(searching)]).tolist():
        steps[r], reached[r] = _lrta_finish(nbr, gl, visited[r * N1:r * N1 + n], frontier[r * N1:r * N1 + n],
                                            int(n_front[r]), int(cur[r]), int(steps[r]), max_steps,
                                            bits.draws(r))
    return steps, reached


def _lrta_finish(nbr, goal, visited_row, frontier_row, n_front: int, cur: int, steps: int,
                 max_steps: int, draws: "_Draws") -> tuple[int, bool]:
    """:func:`_lrta_core`'s loop, steps and goal only, from a run's state (a search in
    progress starts again from ``cur``: the same search)."""
    visited = bytearray(visited_row.tobytes())
    frontier = bytearray(frontier_row.tobytes())
    below = draws.below
    while steps < max_steps and not goal[cur]:
        if not n_front:
            break
        here = cur
        closest = [q for q in nbr[here] if frontier[q]]
        length = 1
        if not closest:
            seen = {here}
            layer = [here]
            while layer and not closest:
                nxt = []
                for u in layer:
                    for v in nbr[u]:
                        if v in seen:
                            continue
                        seen.add(v)
                        nxt.append(v)
                        if frontier[v]:
                            closest.append(v)
                layer = nxt
                length += 1
            length -= 1
        target = closest[below(len(closest))] if len(closest) > 1 else closest[0]
        if steps + length > max_steps:
            return max_steps, False
        steps += length
        cur = target
        visited[cur] = 1
        frontier[cur] = 0
        n_front -= 1
        for q in nbr[cur]:
            if not visited[q] and not frontier[q]:
                frontier[q] = 1
                n_front += 1
    return steps, bool(goal[cur])
