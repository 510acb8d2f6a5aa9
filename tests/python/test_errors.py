"""Bad input raises ocmb.InputError with the command line's located message
('file:line:column: error: …'); a wrong keyword or type raises TypeError; no
input crashes the interpreter."""
import pathlib

import pytest

from conftest import UW, run_cli

INVALID = sorted(p for p in pathlib.Path("mechanisms/invalid").iterdir() if p.suffix in (".yaml", ".json"))


def test_the_invalid_corpus_is_there():
    assert len(INVALID) >= 25


@pytest.mark.parametrize("path", INVALID, ids=lambda p: p.name)
def test_every_invalid_file_raises_input_error_with_the_cli_message(ocmb, path):
    expected = path.with_suffix(".expected").read_text().strip()
    with pytest.raises(ocmb.InputError) as e:
        ocmb.analyze(ocmb.load(str(path)))  # some files load and fail at the fault set
    assert str(e.value) == expected


def test_a_bad_file_gives_line_and_column(ocmb):
    with pytest.raises(ocmb.InputError) as e:
        ocmb.load("mechanisms/invalid/unknown_key.yaml")
    assert str(e.value).startswith("mechanisms/invalid/unknown_key.yaml:3:3: error: unknown key 'strust'")
    code, _, err = run_cli("analyze", "mechanisms/invalid/unknown_key.yaml", check=False)
    assert code == 2 and err.strip() == str(e.value)


def test_loads_locates_errors_in_the_given_name(ocmb):
    with pytest.raises(ocmb.InputError, match=r"^bad\.yaml:3:1: error: unknown key 'foo' in the file"):
        ocmb.loads("ocmb: 1\nname: x\nfoo: 1\n", name="bad.yaml")
    with pytest.raises(ocmb.InputError, match=r"^<string>:1:\d+: error: "):
        ocmb.loads("{", json=True)


def test_a_bad_fault_name_lists_the_valid_names_as_the_cli_does(ocmb, uw):
    with pytest.raises(ocmb.InputError) as e:
        ocmb.analyze(uw, faults=["strut9-top"])
    message = str(e.value)
    assert message.startswith("ocmb.analyze: error: fault 'strut9-top': no chain 'strut9'; valid chains: ")
    code, _, err = run_cli("analyze", UW, "--fail", "strut9-top", check=False)
    assert code == 2
    assert err.strip().endswith(message.split("error: ", 1)[1])  # the CLI's words after its location


def test_contradictions_unknown_scenarios_and_options_raise_input_error(ocmb, uw):
    with pytest.raises(ocmb.InputError, match=r"^ocmb\.analyze: error: the faults .*contradict"):
        ocmb.analyze(uw, faults=["strut4:lost", "strut4-top"])
    with pytest.raises(ocmb.InputError, match=r"no scenario 'top5-stuck'; valid scenarios: top4-stuck"):
        ocmb.analyze(uw, scenarios=["top5-stuck"])
    with pytest.raises(ocmb.InputError, match=r"method 'exact' is not one of: fast, dense"):
        ocmb.analyze(uw, method="exact")
    with pytest.raises(ocmb.InputError, match=r"rank_tol 0.5 is outside"):
        ocmb.analyze(uw, rank_tol=0.5)
    with pytest.raises(ocmb.InputError, match=r"cannot|no such|not found|does not exist"):
        ocmb.load("mechanisms/no_such_file.yaml")


def test_input_error_is_a_value_error(ocmb):
    assert issubclass(ocmb.InputError, ValueError)


def test_wrong_keywords_and_types_raise_type_error(ocmb, uw):
    with pytest.raises(TypeError):
        ocmb.analyze(uw, fault=["strut4-top"])
    with pytest.raises(TypeError):
        ocmb.analyze(uw, faults=[4])
    with pytest.raises(TypeError):
        ocmb.analyze(uw, faults=4)
    with pytest.raises(TypeError):
        ocmb.analyze("mechanisms/uw_hexapod.yaml")
    with pytest.raises(TypeError):
        ocmb.load(path=UW, json=True)


def _described(doc, signature_first):
    """A docstring that says more than pybind11's generated signature line."""
    lines = [l for l in (doc or "").strip().splitlines() if l.strip()]
    return len(lines) > (1 if signature_first else 0)


def test_everything_public_has_a_docstring(ocmb):
    missing = []
    assert _described(ocmb.__doc__, False)
    for name in dir(ocmb):
        obj = getattr(ocmb, name)
        if name.startswith("_") or not callable(obj):
            continue
        if isinstance(obj, type):
            if not _described(obj.__doc__, False):
                missing.append(name)
            for attr, value in vars(obj).items():
                if attr.startswith("_") and attr != "__init__":
                    continue
                if attr == "__init__" and (value.__doc__ or "").startswith("Initialize self"):
                    continue  # no constructor: made by ocmb functions only
                if isinstance(value, property):
                    ok = _described(value.__doc__, False)
                else:
                    ok = _described(getattr(value, "__doc__", None), True)
                if not ok:
                    missing.append(f"{name}.{attr}")
        elif not _described(obj.__doc__, True):
            missing.append(name)
    assert missing == []


def test_loader_warnings_are_user_warnings_and_kept(ocmb):
    with open("mechanisms/planar_five_bar.yaml") as f:
        text = f.read().replace("{name: a, type: revolute, axis: [0, 0, 1]", "{name: a, type: revolute, axis: [0, 0, 1.0000001]")
    with pytest.warns(UserWarning, match=r"^five_bar\.yaml:\d+:\d+: warning: .* has norm 1\.0000001; normalised"):
        m = ocmb.loads(text, name="five_bar.yaml")
    assert len(m.warnings) == 1 and m.warnings[0].startswith("five_bar.yaml:")


def test_a_simulator_model_says_how_to_read_it(ocmb):
    # The module has no importer (docs/import.md): it says so, and what to load instead.
    with pytest.raises(ocmb.InputError, match=r"^tests/data/import/stewart\.sdf: error: reading SDFormat .* needs the "
                                              r"importer, .* or load the YAML that 'ocmb import' writes$"):
        ocmb.load("tests/data/import/stewart.sdf")
