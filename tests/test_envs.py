"""Gymnasium environments: the API checker, determinism, and relnav policies as agents."""
from __future__ import annotations

import numpy as np
import pytest

gym = pytest.importorskip("gymnasium")

from gymnasium.utils.env_checker import check_env  # noqa: E402

import relnav.envs  # noqa: E402,F401  (registers the ids)
from relnav.envs.agents import RelationalAgent, TRAgent  # noqa: E402
from relnav.errors import InputError  # noqa: E402


@pytest.mark.parametrize("env_id", relnav.envs.ENV_IDS)
def test_check_env_passes(env_id):
    env = gym.make(env_id, render_mode="ansi")
    check_env(env.unwrapped)
    env.reset(seed=1)
    assert isinstance(env.render(), str)


def test_make_with_module_prefix_imports_the_package():
    env = gym.make("relnav.envs:relnav/Navigate-v0", world="hotel_h")
    obs, info = env.reset(seed=0)
    assert info["place"] != "r1" and env.observation_space.contains(obs)


@pytest.mark.parametrize("env_id", relnav.envs.ENV_IDS)
def test_same_seed_same_episode(env_id):
    def episode(seed):
        env = gym.make(env_id)
        obs, _ = env.reset(seed=seed)
        env.action_space.seed(seed)
        out = [obs]
        for _ in range(30):
            obs, r, term, trunc, _ = env.step(env.action_space.sample())
            out.append((obs, r, term, trunc))
            if term or trunc:
                break
        return repr(out)

    assert episode(3) == episode(3)


def test_navigate_observation_is_the_local_view():
    env = gym.make("relnav/Navigate-v0", world="hotel_h", start="r5", max_doors=5).unwrapped
    obs, info = env.reset(seed=0)
    from relnav.world import LABELS

    assert info["place"] == "r5" and info["neighbours"] == ["r4"]
    assert LABELS[obs["label"]] == "ro"
    assert LABELS[obs["doors"][0]] == "hPass" and all(d == len(LABELS) for d in obs["doors"][1:])
    assert list(info["action_mask"]) == [1] + [0] * (env.max_doors - 1)
    obs, reward, term, trunc, info = env.step(0)
    assert info["place"] == "r4" and reward == -1.0 and not term
    # a slot without a door: the robot stays, the step counts
    obs, reward, term, trunc, info = env.step(env.max_doors - 1)
    assert info["invalid_action"] and info["place"] == "r4" and info["steps"] == 2


def test_navigate_terminates_on_the_goal():
    env = gym.make("relnav/Navigate-v0", world="hotel_h", start="r2").unwrapped
    _, info = env.reset(seed=0)
    k = info["neighbours"].index("r1")
    _, _, term, trunc, info = env.step(k)
    assert term and not trunc and info["place"] == "r1"


def test_navigate_rejects_bad_arguments():
    with pytest.raises(InputError, match="not a place"):
        gym.make("relnav/Navigate-v0", world="hotel_h", start="nowhere")
    env = gym.make("relnav/Navigate-v0", world="hotel_h").unwrapped
    env.reset(seed=0)
    with pytest.raises(InputError, match="outside"):
        env.step(99)


def test_relational_agent_reaches_the_goal():
    from relnav.navigation import LabelPreferencePolicy

    env = gym.make("relnav/Navigate-v0", world="e2_test")
    agent = RelationalAgent(LabelPreferencePolicy(), seed=0)
    reached = 0
    for ep in range(5):
        obs, info = env.reset(seed=ep)
        term = trunc = False
        while not (term or trunc):
            obs, _, term, trunc, info = env.step(agent(obs, info))
        reached += term
    assert reached >= 4


def test_tr_agent_grabs_the_bar():
    from relnav.sim.botworld import HAND_PROGRAM
    from relnav.tr.program import load_programs

    env = gym.make("relnav/Botworld-v0")
    progs = load_programs(HAND_PROGRAM)
    wins = 0
    with TRAgent(progs, "grab_bar", env.unwrapped.actions) as agent:
        for ep in range(3):
            obs, info = env.reset(seed=ep)
            term = trunc = False
            while not (term or trunc):
                obs, reward, term, trunc, info = env.step(agent(obs, info))
            wins += term
    assert wins == 3


def test_tr_agent_names_an_unknown_action():
    from relnav.tr.program import load_programs_text
    from relnav.errors import ModelError

    progs = load_programs_text("tr_program(p).\ntr_rule(p, 1, true, durative(fly)).\n")
    env = gym.make("relnav/Corner-v0")
    obs, info = env.reset(seed=0)
    with TRAgent(progs, "p", env.unwrapped.actions) as agent:
        with pytest.raises(ModelError, match="fly"):
            agent(obs, {"percepts": env.unwrapped.sim.percepts()})
