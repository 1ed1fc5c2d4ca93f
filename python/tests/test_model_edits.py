"""Parameters read and set by name: re-validation, InputError on bad values, and edits
that change the result."""
import numpy as np
import pytest

import ankle_prestrain as ap


@pytest.fixture
def model(planar_xml):
    return ap.load_model(planar_xml)


@pytest.mark.parametrize("name, value", [("A", 0), ("A", -3), ("B", 0), ("B", float("nan")), ("slack_length", -1),
                                         ("slack_factor", 0), ("A", float("inf"))])
def test_bad_ligament_value_raises_and_keeps_the_model(model, name, value):
    before = model.to_xml()
    with pytest.raises(ap.InputError, match=r"planar_ankle\.xml:\d+: ligament 'ATF'"):
        setattr(model.ligaments["ATF"], name, value)
    assert model.to_xml() == before


@pytest.mark.parametrize("part, name, value, fragment", [
    ("contact", "radius", 30, "convex radius"),       # the ball larger than its socket
    ("contact", "nu", 0.5, "nu must lie in"),
    ("contact", "E", 0, "E [MPa] must be > 0"),
    ("load", "steps", 1, "load steps must be at least 2"),
    ("load", "moment_min", 6, "moment_min must not exceed moment_max"),
    ("load", "axis", (1, 0, 0), "planar joint takes a load axis along z only"),
    ("solver", "tolerance", 0, "solver tolerance must be > 0"),
])
def test_bad_values_elsewhere(model, part, name, value, fragment):
    target = {"contact": model.contacts["medial"].second, "load": model.load, "solver": model.solver}[part]
    before = model.to_xml()
    with pytest.raises(ap.InputError, match=r"planar_ankle\.xml:\d+: ") as caught:
        setattr(target, name, value)
    assert fragment in str(caught.value)
    assert model.to_xml() == before


def test_unknown_names_and_wrong_types(model):
    atf = model.ligaments["ATF"]
    with pytest.raises(AttributeError):
        atf.stiffness_typo = 3
    with pytest.raises(AttributeError):
        atf.stiffness_typo
    with pytest.raises(AttributeError):
        atf.slack_kind = "slack_length"
    with pytest.raises(TypeError):
        atf.A = "ten"
    with pytest.raises(TypeError):
        atf.origin = (1, 2)
    with pytest.raises(KeyError):
        model.ligaments["nope"]
    with pytest.raises(ValueError):  # a read value is a copy: it cannot be written
        atf.origin[0] = 1


def test_set_values_read_back(model):
    atf = model.ligaments["ATF"]
    atf.A = 12.5
    atf.slack_length = 17
    atf.insertion = (20, -10.5, 15)
    model.contacts["lateral"].first.centre = [0, -1.25, 10]
    model.load.steps = 11
    model.load.moment_max = 3
    assert (atf.A, atf.slack_length, atf.slack_kind) == (12.5, 17, "slack_length")
    assert list(atf.insertion) == [20, -10.5, 15]
    assert model.load.steps == 11
    xml = model.to_xml()
    assert 'A="12.5"' in xml and 'slack_length="17"' in xml and 'y="-1.25"' in xml and 'steps="11"' in xml
    again = ap.model_from_string(xml)
    assert again.ligaments["ATF"].insertion[1] == -10.5


def test_parameter_names_are_generic(model):
    atf = model.ligaments["ATF"]
    params = atf.parameters()
    assert {"A", "B", "slack_length", "slack_factor", "origin", "insertion"} <= set(params)
    assert "A" in dir(atf)


def test_edits_change_the_result_as_a_fresh_model_does(model):
    base = model.solve()
    atf = model.ligaments["ATF"]
    atf.slack_length = atf.slack_length * 0.98  # 2 % shortening
    edited = model.solve()
    assert not np.array_equal(base.dtheta_deg, edited.dtheta_deg)
    # the shortened ligament is strained at the new rest location (it was just slack before)
    assert base.rest["ATF_strain"] <= 1e-9 < edited.rest["ATF_strain"]
    fresh = ap.model_from_string(model.to_xml()).solve()
    for c in edited.columns:
        assert np.array_equal(np.asarray(edited[c]), np.asarray(fresh[c]), equal_nan=True) \
            if c not in ("solver", "reason", "last_path") else edited[c] == fresh[c], c
    # and a change of geometry and of the load
    model.contacts["medial"].second.radius = 20.5
    model.load.moment_max = 3
    again = model.solve()
    assert again.moment_Nm[-1] == 3
    assert not np.array_equal(again.dtheta_deg, edited.dtheta_deg)


def test_copy_is_independent(model):
    other = model.copy()
    other.ligaments["CF"].A = 20
    assert model.ligaments["CF"].A == 13 and other.ligaments["CF"].A == 20


def test_unread_responses_keep_their_model(model):
    # Model.solve() makes the per-step table when the Response is first read: a response
    # still unread when the model changes and is solved again keeps the model it was solved for.
    first = model.solve()
    model.ligaments["ATF"].A = 20
    second = model.solve()
    model.ligaments["ATF"].A = 10
    third = model.solve()
    assert np.array_equal(first.ATF_force_N, third.ATF_force_N, equal_nan=True)
    assert not np.array_equal(first.ATF_force_N, second.ATF_force_N, equal_nan=True)
    fresh = ap.load_model(model.source_file)
    fresh.ligaments["ATF"].A = 20
    assert np.array_equal(second.dtheta_deg, fresh.solve().dtheta_deg)


def test_other_laws_parameters_by_name(model):
    # A law of the registry the binding does not name: its parameters by their spec's names.
    xml = model.to_xml()
    start = xml.index('<ligament name="CF"')
    end = xml.index(">", start)
    blank = '<ligament name="CF" law="blankevoort" stiffness="300" slack_factor="1"'
    other = ap.model_from_string(xml[:start] + blank + xml[end:], "blankevoort.xml")
    lig = other.ligaments["CF"]
    assert lig.law == "blankevoort"
    assert lig.stiffness == 300 and lig.transition_strain == 0.06  # the spec's default
    assert {"stiffness", "transition_strain", "slack_factor", "slack_length", "reference_strain"} <= set(dir(lig))
    before = other.solve().dtheta_deg
    lig.stiffness = 600
    lig.reference_strain = 0.02
    assert lig.slack_kind == "reference_strain"
    assert lig.slack_length == pytest.approx(np.hypot(10, 26) / 1.02)  # CF's reference length, x-y plane
    assert not np.array_equal(before, other.solve().dtheta_deg)
    with pytest.raises(ap.InputError, match=r"blankevoort\.xml:\d+: ligament 'CF' stiffness \[N\] must be"):
        lig.stiffness = -1
    with pytest.raises(AttributeError):
        lig.A = 3  # not a parameter of blankevoort
    again = ap.model_from_string(other.to_xml())
    assert again.ligaments["CF"].stiffness == 600
