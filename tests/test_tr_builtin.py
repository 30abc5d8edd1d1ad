"""Built-in T-R programs and models by name; a program run in the wrong world is refused."""
import pytest

from relnav.errors import InputError
from relnav.tr.builtin import MODELS, PROGRAMS, check_actions, model_path, program_path, primitive_actions
from relnav.tr.program import load_programs


@pytest.mark.parametrize("name", sorted(PROGRAMS))
def test_every_builtin_program_loads_and_fits_its_world(name):
    from relnav.sim.botworld import ACTIONS as BOT
    from relnav.sim.corner import ACTIONS as CORNER

    ps = load_programs(program_path(name))
    check_actions(ps, {"botworld": BOT, "corner": CORNER}[PROGRAMS[name].world], PROGRAMS[name].world)


def test_models_and_paths_resolve(tmp_path):
    assert model_path("botworld") == MODELS["botworld"].path and MODELS["botworld"].path.exists()
    f = tmp_path / "p.pl"
    f.write_text("tr_program(p).\ntr_rule(p, 1, true, nil).\n")
    assert program_path(f) == f
    with pytest.raises(InputError, match="built-in: botworld_tr, corner_tr"):
        program_path(tmp_path / "nosuch.pl")
    with pytest.raises(InputError, match="directory"):
        program_path(tmp_path)


def test_wrong_world_is_named_with_file_and_rule():
    from relnav.sim.corner import ACTIONS

    ps = load_programs(program_path("botworld_tr"))
    assert primitive_actions(ps) == {"grab", "move", "turn_ccw", "turn_cw"}
    with pytest.raises(InputError, match=r"botworld_tr\.pl:\d+: action 'grab' of rule 2 is not an action of world 'corner'"):
        check_actions(ps, ACTIONS, "corner")
