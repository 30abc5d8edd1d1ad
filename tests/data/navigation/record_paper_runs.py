"""Record the §IV-A executor's runs (paths) from the unchanged code, as a pin."""
import gzip, json, sys
from relnav.loading import builtin_worlds, read_world
from relnav.navigation import AllNeighboursPolicy, LabelPreferencePolicy, navigate
from relnav.navigation.treepolicy import TreePolicy

class NoAdvice:
    def alternatives(self, view):
        return []

POLICIES = {"label-preference": LabelPreferencePolicy(), "all-neighbours": AllNeighboursPolicy(),
            "no-advice": NoAdvice(), "learned-e2": TreePolicy.from_file("tests/data/navigation/e2_policy.pl")}
out = []
for wn in builtin_worlds():
    w = read_world(wn)
    goals = set(w.goals())
    starts = [p for p in w.places if p not in goals][:6]
    for pn, pol in POLICIES.items():
        for s in starts:
            for seed in (0, 1, 7):
                for noise, strategy in ((0.0, 1), (0.3, 0), (0.3, 1), (1.0, 1)):
                    r = navigate(w, pol, s, seed=seed, noise=noise, strategy=strategy)
                    out.append({"world": wn, "policy": pn, "start": s, "seed": seed, "noise": noise,
                                "strategy": strategy, "steps": r.steps, "reached": r.reached,
                                "path": " ".join(r.path), "inconsistencies": r.inconsistencies,
                                "reasons": " ".join(d.reason for d in r.trace)})
with gzip.open(sys.argv[1], "wt", encoding="utf-8") as f:
    json.dump(out, f, separators=(",", ":"))
print(len(out))
