"""``relnav plot WORLD [--policy P] [--start S] [--method M ...] [--seed S] --out F.png|.svg``."""
from __future__ import annotations

from ..errors import InputError


def cmd_plot(args) -> int:
    from ..loading import read_world
    from ..navigation.executor import check_run_args
    from .draw import FORMATS, plot_world
    from .runs import run_methods

    world = read_world(args.world)
    if not str(args.out).lower().endswith(FORMATS):
        raise InputError(f"--out must end in {' or '.join(FORMATS)}", path=args.out)
    methods = args.method or ["optimal", "policy", "lrta"]
    if args.method is None and args.start is None and world.start is None:
        methods = ["none"]          # an imported building: no start/1, and no start was asked for
        print(f"the building only: world {world.name!r} declares no start/1 "
              f"(--start PLACE draws the paths from PLACE)")
    paths = {}
    if methods != ["none"]:
        start, _ = check_run_args(world, args.start, args.max_steps)
        policy = None
        if "policy" in methods:
            from ..navigation.runs import load_policy_file

            spec = args.policy
            if spec is None:
                from ..policies import default_policy_path

                spec = default_policy_path()
                print(f"policy: the shipped default policy ({spec.name})")
            policy = load_policy_file(spec)
        runs = run_methods(world, [m for m in methods if m != "none"], start, policy=policy,
                           seed=args.seed, executor=args.executor, max_steps=args.max_steps)
        for m, res in runs.items():
            label = m if m != "policy" or not args.executor else f"policy ({args.executor})"
            paths[label] = res.path
            print(f"{m}: {res.steps} steps, {'reached the goal' if res.reached else 'did NOT reach the goal'}")
    out = plot_world(world, args.out, paths, title=args.title)
    print(f"wrote {out}")
    return 0


def add_parsers(sub) -> None:
    """Register ``plot`` on an argparse subparsers object."""
    p = sub.add_parser("plot", help="draw a building (floors side by side) and the paths of methods",
                       description="Draw WORLD: floors side by side, places coloured by label, doors, "
                                   "the goal, and the path of each method with its step numbers.")
    p.add_argument("world", metavar="WORLD", help="built-in world name or world file")
    p.add_argument("--policy", help="learned policy file or builtin:label-preference for --method policy "
                                    "(default: the shipped default policy)")
    p.add_argument("--start", help="start place (default: the world's start/1; without either, "
                                   "the building is drawn without paths)")
    p.add_argument("--method", action="append", choices=("optimal", "policy", "lrta", "random", "none"),
                   help="a method whose path is drawn; repeat for several (default: optimal, policy "
                        "and lrta; none: the building only)")
    p.add_argument("--executor", choices=("bounded", "paper"), default=None,
                   help="executor of the policy: bounded or paper (default: bounded)")
    p.add_argument("--seed", type=int, default=0, help="seed of the runs (default 0)")
    p.add_argument("--max-steps", type=int, default=None, help="step limit (default 10 x places)")
    p.add_argument("--title", default=None, help="figure title (default: the world's name)")
    p.add_argument("--out", required=True, help="picture to write: .png or .svg")
    p.set_defaults(func=cmd_plot)
