"""Every class of bad arm description gets its own case, and each asserts the message."""

import math
import subprocess
import sys

import pytest

from design import config, facts
from design.config import ConfigError

from .conftest import ARMS, ROOT

SRC = "design/arms/paper_2link.toml"


def err(doc) -> str:
    with pytest.raises(ConfigError) as e:
        config.parse(doc, SRC)
    msg = str(e.value)
    assert msg.startswith(SRC + ": "), msg
    assert "\n" not in msg
    return msg


def test_shipped_arms_parse():
    paths = sorted(ARMS.glob("*.toml"))
    assert paths, f"no arm files under {ARMS}"
    for path in paths:
        cfg = config.load(path)
        assert cfg.n >= 2 and cfg.name == path.stem


def test_paper_arm_values(paper_doc):
    cfg = config.parse(paper_doc, SRC)
    assert cfg.n == 2 and cfg.angles == "absolute" and cfg.gravity.reference == "up"
    assert all(lk.com == lk.length == 4.0 and lk.inertia == 0.0 and lk.mass == 10.0 for lk in cfg.links)
    assert cfg.controller.r == 1.0 and (cfg.controller.w == config.np.eye(4)).all()


def test_missing_key(paper_doc):
    del paper_doc["links"][0]["mass"]
    assert err(paper_doc) == f"{SRC}: links[0].mass: missing required key"


def test_missing_table(paper_doc):
    del paper_doc["controller"]
    assert err(paper_doc) == f"{SRC}: controller: missing required key"


def test_unknown_key(paper_doc):
    paper_doc["links"][1]["colour"] = "red"
    assert (
        err(paper_doc)
        == f"{SRC}: links[1].colour: unknown key; allowed keys are armature, com, effort, inertia, length, mass"
    )


def test_planar_armature(paper_doc):
    paper_doc["links"][1]["armature"] = 0.5
    assert config.parse(paper_doc, SRC).armature == [0.0, 0.5]
    paper_doc["links"][1]["armature"] = -1.0
    assert err(paper_doc) == f"{SRC}: links[1].armature: must be in [0, 1e+06] [kg m^2], got -1.0"


def test_unknown_top_level_key(paper_doc):
    paper_doc["payload"] = 1.0
    assert "payload: unknown key; allowed keys are angles, controller, gravity, hinf, links, name" in err(paper_doc)


def test_wrong_type(paper_doc):
    paper_doc["links"][0]["length"] = "four"
    assert err(paper_doc) == f"{SRC}: links[0].length: must be a number [m], got a string"


def test_boolean_is_not_a_number(paper_doc):
    paper_doc["controller"]["r"] = True
    assert "controller.r: must be a number [-], got a boolean" in err(paper_doc)


@pytest.mark.parametrize("value", [0.0, -1.0])
def test_mass_not_positive(paper_doc, value):
    paper_doc["links"][1]["mass"] = value
    assert err(paper_doc) == f"{SRC}: links[1].mass: must be in [1e-06, 1e+06] [kg], got {value!r}"


@pytest.mark.parametrize("value", [0.0, -4.0])
def test_length_not_positive(paper_doc, value):
    paper_doc["links"][0]["length"] = value
    assert err(paper_doc) == f"{SRC}: links[0].length: must be in [0.0001, 1000] [m], got {value!r}"


def test_negative_inertia(paper_doc):
    paper_doc["links"][0]["inertia"] = -0.1
    assert err(paper_doc) == f"{SRC}: links[0].inertia: must be 0 or in [1e-15, 1e+06] [kg m^2], got -0.1"


@pytest.mark.parametrize(
    ("field", "value", "allowed"),
    [
        ("mass", 1e300, "in [1e-06, 1e+06] [kg]"),
        ("mass", 1e-300, "in [1e-06, 1e+06] [kg]"),
        ("length", 1e300, "in [0.0001, 1000] [m]"),
        ("length", 1e-300, "in [0.0001, 1000] [m]"),
        ("com", 1e-300, "0 or in [0.0001, 1000] [m]"),
        ("inertia", 1e300, "0 or in [1e-15, 1e+06] [kg m^2]"),
        ("inertia", 1e-300, "0 or in [1e-15, 1e+06] [kg m^2]"),
    ],
)
def test_link_value_out_of_its_working_range(paper_doc, field, value, allowed):
    """One value far out of range names its field, its value and the range, not a group of
    fields after the derivation overflows or meets a singular M(q)."""
    paper_doc["links"][1][field] = value
    assert err(paper_doc) == f"{SRC}: links[1].{field}: must be {allowed}, got {value!r}"


@pytest.mark.parametrize(
    ("field", "value", "message"),
    [
        ("kp", 1e300, "controller.kp: eigenvalues must be in [1e-06, 1e+12] [1/s^2], got 1e+300"),
        ("kp", 1e-300, "controller.kp: eigenvalues must be in [1e-06, 1e+12] [1/s^2], got 1e-300"),
        ("kv", 1e300, "controller.kv: eigenvalues must be in [1e-06, 1e+06] [1/s], got 1e+300"),
        ("q", 1e300, "controller.q: eigenvalues must be in [1e-09, 1e+12] [-], got 1e+300"),
        ("w", 1e300, "controller.w: entries must be in [0, 1e+06] [-] in magnitude, got 1e+300"),
        ("r", 1e300, "controller.r: must be in [1e-12, 1e+12] [-], got 1e+300"),
        ("r", 1e-300, "controller.r: must be in [1e-12, 1e+12] [-], got 1e-300"),
    ],
)
def test_controller_value_out_of_its_working_range(paper_doc, field, value, message):
    paper_doc["controller"][field] = value
    assert err(paper_doc) == f"{SRC}: {message}"


def test_gravity_out_of_its_working_range(paper_doc):
    paper_doc["gravity"]["magnitude"] = 1e300
    assert err(paper_doc) == f"{SRC}: gravity.magnitude: must be in [0, 1000] [m/s^2], got 1e+300"


@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf])
def test_not_finite(paper_doc, value):
    paper_doc["links"][0]["mass"] = value
    assert err(paper_doc) == f"{SRC}: links[0].mass: must be finite [kg], got {value}"


def test_no_links(paper_doc):
    paper_doc["links"] = []
    assert err(paper_doc) == f"{SRC}: links: must list at least one link (n >= 1), got none"


def test_bad_angle_convention(paper_doc):
    paper_doc["angles"] = "polar"
    assert err(paper_doc) == f"{SRC}: angles: must be one of 'absolute', 'relative', got 'polar'"


def test_bad_reference(paper_doc):
    paper_doc["gravity"]["reference"] = "sideways"
    assert "gravity.reference: must be one of 'up', 'down', 'horizontal', got 'sideways'" in err(paper_doc)


def test_name_must_match_file(paper_doc):
    paper_doc["name"] = "other_arm"
    assert err(paper_doc) == f"{SRC}: name: must equal the file name stem 'paper_2link', got 'other_arm'"


def test_name_must_be_identifier(paper_doc):
    paper_doc["name"] = "Paper-Arm"
    assert "name: must be a lower-case identifier" in err(paper_doc)


def test_gain_not_positive_definite(paper_doc):
    paper_doc["controller"]["kp"] = [100.0, -1.0]
    assert err(paper_doc) == (f"{SRC}: controller.kp: must be symmetric positive definite; smallest eigenvalue is -1")


def test_gain_not_symmetric(paper_doc):
    paper_doc["controller"]["kv"] = [[20.0, 1.0], [0.0, 20.0]]
    assert err(paper_doc) == f"{SRC}: controller.kv: must be symmetric positive definite; it is not symmetric"


def test_gain_wrong_shape(paper_doc):
    paper_doc["controller"]["kp"] = [1.0, 2.0, 3.0]
    assert err(paper_doc) == (
        f"{SRC}: controller.kp: must be a number, a list of 2 numbers (diagonal) or 2 rows of 2 numbers; "
        "got a list of 3"
    )


def test_q_not_positive_definite(paper_doc):
    paper_doc["controller"]["q"] = [100.0, 100.0, 100.0, 0.0]
    assert err(paper_doc) == f"{SRC}: controller.q: must be symmetric positive definite; smallest eigenvalue is 0"


def test_q_minus_wtw_not_positive_definite(paper_doc):
    paper_doc["controller"]["w"] = 10.0
    assert err(paper_doc) == (
        f"{SRC}: controller.q, controller.w: Q - W^T W must be positive definite for the H-infinity certificate; "
        "smallest eigenvalue is 0"
    )


@pytest.mark.parametrize("value", [0.0, -1.0])
def test_r_not_positive(paper_doc, value):
    paper_doc["controller"]["r"] = value
    assert err(paper_doc) == f"{SRC}: controller.r: must be in [1e-12, 1e+12] [-], got {value!r}"


def test_unreadable_and_invalid_files(tmp_path):
    with pytest.raises(ConfigError, match="nope.toml: cannot read file"):
        config.load(tmp_path / "nope.toml")
    bad = tmp_path / "bad.toml"
    bad.write_text("name = \n")
    with pytest.raises(ConfigError, match=r"bad.toml: not valid TOML"):
        config.load(bad)


@pytest.mark.parametrize("name", ["fn", "self", "type", "yield"])
def test_rust_keywords_are_refused(paper_doc, name):
    paper_doc["name"] = name
    with pytest.raises(ConfigError) as e:
        config.parse(paper_doc, f"{name}.toml")
    assert str(e.value) == f"{name}.toml: name: {name!r} is a Rust keyword; the name becomes a Rust module"


@pytest.mark.parametrize("name", ["lib", "flat", "core", "libm"])
def test_crate_module_names_are_refused(paper_doc, name):
    paper_doc["name"] = name
    with pytest.raises(ConfigError) as e:
        config.parse(paper_doc, f"{name}.toml")
    assert f"{name}.toml: name: {name!r} is reserved by the generated crate" in str(e.value)


@pytest.mark.parametrize("name", ["arm", "planar_params", "spatial_params", "param_set", "function"])
def test_crate_type_names_are_refused(paper_doc, name):
    paper_doc["name"] = name
    with pytest.raises(ConfigError) as e:
        config.parse(paper_doc, f"{name}.toml")
    assert f"becomes the type {config.type_name(name)}, which the generated crate uses" in str(e.value)


@pytest.mark.parametrize(("name", "expected"), facts.TYPE_NAME_CASES)
def test_type_name_spelling_follows_the_shared_cases(name, expected):
    """design/facts.toml's spelling cases, which codegen's names.rs is tested against too."""
    assert config.type_name(name) == expected


@pytest.mark.parametrize(("name", "valid"), facts.IDENTIFIER_CASES)
def test_identifier_rule_follows_the_shared_cases(name, valid):
    assert bool(config.NAME_PATTERN.match(name)) == valid


def test_every_reserved_name_is_refused(paper_doc):
    """Each reserved module and parameter-struct name of facts.toml is refused by name."""
    for name in sorted(facts.RESERVED_MODULES):
        paper_doc["name"] = name
        with pytest.raises(ConfigError, match="is reserved by the generated crate"):
            config.parse(paper_doc, f"{name}.toml")
    assert {"PlanarParams", "SpatialParams"} <= facts.RESERVED_TYPES


def test_arm_file_must_end_in_toml(tmp_path):
    path = tmp_path / "paper_2link.txt"
    path.write_text((ARMS / "paper_2link.toml").read_text())
    with pytest.raises(ConfigError) as e:
        config.load(path)
    assert str(e.value) == f"{path}: arm files are named <name>.toml, where <name> is the arm's name"


def test_arm_file_not_utf8(tmp_path):
    path = tmp_path / "paper_2link.toml"
    path.write_bytes(b'name = "paper\xff"\n')
    with pytest.raises(ConfigError) as e:
        config.load(path)
    assert str(e.value) == f"{path}: not valid UTF-8 at byte offset 13"


def test_integer_too_large_for_a_float(paper_doc):
    paper_doc["links"][0]["mass"] = 10**400
    assert err(paper_doc) == f"{SRC}: links[0].mass: must be a finite number [kg], got an integer of 401 digits"


def test_duplicated_key_is_quoted(tmp_path):
    path = tmp_path / "paper_2link.toml"
    text = (ARMS / "paper_2link.toml").read_text().replace("mass = 10.0", "mass = 10.0\nmass = 11.0", 1)
    path.write_text(text)
    with pytest.raises(ConfigError) as e:
        config.load(path)
    assert str(e.value).startswith(f"{path}: not valid TOML: ")
    assert "(at line 12, column 12): `mass = 11.0" in str(e.value), str(e.value)


def test_com_beyond_the_link_is_allowed(paper_doc):
    # A centre of mass past the next joint is physical (a tool or counterweight overhang); the
    # derivation and its checks hold for it, so it is accepted, not silently clipped.
    paper_doc["links"][1]["com"] = 5.0
    cfg = config.parse(paper_doc, SRC)
    assert cfg.links[1].com == 5.0 > cfg.links[1].length


def test_effort_limits(paper_doc):
    paper_doc["links"][0]["effort"] = 2000.0
    cfg = config.parse(paper_doc, SRC)
    assert cfg.links[0].effort == 2000.0 and cfg.links[1].effort is None
    paper_doc["links"][1]["effort"] = 0.0
    assert err(paper_doc) == f"{SRC}: links[1].effort: must be in [1e-06, 1e+09] [N m or N], got 0.0"


def test_too_many_links_is_refused_before_any_work(tmp_path):
    """A 40-link arm (it reached 13 GB in ca.cse before the limit): one line naming the field and
    the limit, at once, and nothing written."""
    from tools import arms

    path = arms.write(arms.random_arm(config.MAX_LINKS + 16, 3), tmp_path, "too long")
    out = tmp_path / "ir"
    r = subprocess.run(
        [sys.executable, "-m", "design", "build", str(path), "--out", str(out)],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    assert r.returncode == 1
    assert r.stderr.splitlines() == [
        f"error: {path}: links: at most {config.MAX_LINKS} links are supported, got {config.MAX_LINKS + 16}"
    ]
    assert not out.exists()
    path = arms.write(arms.random_arm(config.MAX_LINKS, 3), tmp_path, "longest")
    assert config.load(path).n == config.MAX_LINKS


@pytest.mark.parametrize(("kp", "kv"), [(1e12, 1e-6), (1e-6, 1e6)])
def test_gains_whose_error_modes_are_too_far_apart(paper_doc, kp, kv):
    """K_p and K_v each in range whose error dynamics are far under- or overdamped name both
    gains and the change that fixes them."""
    paper_doc["controller"]["kp"], paper_doc["controller"]["kv"] = kp, kv
    message = err(paper_doc)
    assert message.startswith(f"{SRC}: controller.kp, controller.kv: the error dynamics"), message
    assert message.endswith("bring K_v nearer 2 √K_p (critical damping)"), message


@pytest.mark.parametrize(
    ("changes", "joint"),
    [
        # The second link's mass sits on its joint: joint 2 moves no inertia at all.
        ({1: {"com": 0.0}}, 2),
        # Each value in range, together 26 orders of magnitude apart.
        ({0: {"mass": 1e6, "length": 1000.0}, 1: {"mass": 1e-6, "length": 1e-4}}, 2),
    ],
)
def test_mass_matrix_singular_to_working_precision_names_the_link(paper_doc, changes, joint):
    """A combination of link values whose M(q) is singular in double precision names the joint,
    the fields of its link and the change that fixes it."""
    from design import functions

    for i, values in changes.items():
        paper_doc["links"][i].update(values)
    cfg = config.parse(paper_doc, SRC)
    with pytest.raises(ConfigError) as e:
        functions.build(cfg)
    k = joint - 1
    message = str(e.value)
    assert message.startswith(
        f"{SRC}: links[{k}].mass, links[{k}].com, links[{k}].inertia: M(q) is singular to double precision "
        f"along joint {joint}"
    ), message
    assert f"raise links[{k}]'s mass, com or inertia" in message, message
