"""URDF arms: the shipped copies, the chain selection and every bad input as one line naming the
file and the joint or link."""

import filecmp
import re
from pathlib import Path

import pytest

from design import config
from design.config import ConfigError

URDF_DIR = Path(__file__).resolve().parents[1] / "arms" / "urdf"
UR5 = (URDF_DIR / "ur5_robot.urdf").read_text()


def test_shipped_urdfs_are_the_packages_copies():
    import cmeel  # type: ignore[import-not-found]  # example-robot-data installs under cmeel.prefix

    robots = Path(cmeel.__file__).resolve().parent.parent / "cmeel.prefix" / "share" / "example-robot-data" / "robots"
    pairs = {
        "ur5_robot.urdf": "ur_description/urdf/ur5_robot.urdf",
        "ur10_robot.urdf": "ur_description/urdf/ur10_robot.urdf",
        "panda.urdf": "panda_description/urdf/panda.urdf",
        "xarm7.urdf": "xarm_description/urdf/xarm7.urdf",
        "z1.urdf": "z1_description/urdf/z1.urdf",
        "talos_left_arm.urdf": "talos_data/robots/talos_left_arm.urdf",
        "double_pendulum.urdf": "double_pendulum_description/urdf/double_pendulum.urdf",
        "kinova.urdf": "kinova_description/robots/kinova.urdf",
        "so101.urdf": "so_arm_description/urdf/so101.urdf",
    }
    for ours, theirs in pairs.items():
        assert filecmp.cmp(URDF_DIR / ours, robots / theirs, shallow=False), ours


def arm(tmp_path, urdf_text=None, extra="", urdf_name="robot.urdf"):
    if urdf_text is not None:
        (tmp_path / urdf_name).write_text(urdf_text)
    path = tmp_path / "bot.toml"
    path.write_text(f'name = "bot"\nurdf = "{urdf_name}"\n{extra}\n[controller]\nkp = 100.0\nkv = 20.0\nq = 50.0\n')
    return path


def error(path):
    with pytest.raises(ConfigError) as e:
        config.load(path)
    message = str(e.value)
    assert "\n" not in message
    return message


def test_the_ur5_chain(tmp_path):
    cfg = config.load(arm(tmp_path, UR5))
    assert cfg.model == "spatial" and cfg.n == 6
    assert [j.name for j in cfg.chain.joints][0] == "shoulder_pan_joint"
    assert cfg.efforts == [150.0, 150.0, 150.0, 28.0, 28.0, 28.0]
    assert cfg.raw["urdf_sha256"]


def test_missing_file(tmp_path):
    m = error(arm(tmp_path, None, urdf_name="nope.urdf"))
    assert "bot.toml: urdf:" in m and "nope.urdf: no such URDF file" in m


def test_not_xml(tmp_path):
    m = error(arm(tmp_path, "this is not xml"))
    assert "robot.urdf: not a URDF robot" in m


def test_missing_inertial(tmp_path):
    text = re.sub(r'(<link name="forearm_link">).*?</inertial>', r"\1", UR5, count=1, flags=re.S)
    m = error(arm(tmp_path, text))
    assert "robot.urdf: link 'forearm_link'" in m and "no mass" in m


def test_inertia_not_positive_definite(tmp_path):
    start = UR5.index('<link name="forearm_link">')
    i = UR5.index('ixx="', start)
    text = UR5[:i] + 'ixx="-1.0" ' + UR5[i:].split(" ", 1)[1]
    m = error(arm(tmp_path, text))
    assert "link 'forearm_link'" in m and "not positive definite" in m


def test_unreachable_tip_link(tmp_path):
    m = error(arm(tmp_path, UR5, 'tip_link = "gripper"'))
    assert "robot.urdf: tip_link: no link 'gripper'" in m


def test_unsupported_joint_type(tmp_path):
    text = UR5.replace('<joint name="elbow_joint" type="revolute">', '<joint name="elbow_joint" type="floating">')
    m = error(arm(tmp_path, text))
    assert "robot.urdf: joint 'elbow_joint' is floating" in m


def test_locked_joint_that_does_not_exist(tmp_path):
    m = error(arm(tmp_path, UR5, "[locked_joints]\nthumb = 0.1"))
    assert "robot.urdf: locked_joints.thumb: no such moving joint" in m


def test_branching_tree_names_the_link(tmp_path):
    panda = (URDF_DIR / "panda.urdf").read_text()
    m = error(arm(tmp_path, panda))
    assert "link 'panda_hand' branches into joints 'panda_finger_joint1', 'panda_finger_joint2'" in m


def test_continuous_and_prismatic_joints(tmp_path):
    kinova = config.load(arm(tmp_path, (URDF_DIR / "kinova.urdf").read_text()))
    assert [j.continuous for j in kinova.chain.joints] == [True, False, False, True, False, True]
    assert kinova.limits[0] is None  # a continuous joint has no position limits
    finger = config.load(
        arm(tmp_path, (URDF_DIR / "panda.urdf").read_text(), "[locked_joints]\npanda_finger_joint2 = 0.02")
    )
    assert finger.n == 8 and finger.chain.joints[-1].kind == "prismatic"
    assert finger.limits[-1] == (0.0, 0.04)


def test_gravity_must_be_a_vector(tmp_path):
    m = error(arm(tmp_path, UR5, "gravity = 9.81"))
    assert "bot.toml: gravity: must be a list of 3 numbers" in m


def _inertial(text: str, link: str, attribute: str, value: str) -> str:
    """The URDF `text` with one attribute of `link`'s <inertial> replaced."""
    start = text.index(f'<link name="{link}">')
    i = text.index(f'{attribute}="', text.index("<inertial>", start))
    j = text.index('"', i + len(attribute) + 2)
    return text[:i] + f'{attribute}="{value}"' + text[j + 1 :]


@pytest.mark.parametrize(
    ("attribute", "value", "field", "allowed"),
    [
        ("value", "1e300", "<inertial><mass>", "must be in [1e-06, 1e+06] [kg], got 1e+300"),
        ("value", "1e-300", "<inertial><mass>", "must be in [1e-06, 1e+06] [kg], got 1e-300"),
        ("ixx", "1e300", "<inertial><inertia>", "its eigenvalues must be 0 or in [1e-15, 1e+06] [kg m^2]"),
    ],
)
def test_urdf_value_out_of_its_working_range(tmp_path, attribute, value, field, allowed):
    """A URDF value far out of range names the link, the element and the range."""
    m = error(arm(tmp_path, _inertial(UR5, "forearm_link", attribute, value)))
    assert "robot.urdf: link 'forearm_link' (moved by joint 'elbow_joint')" in m, m
    assert f"{field}: {allowed}" in m, m


def test_urdf_link_that_moves_almost_no_inertia_is_named(tmp_path):
    """Each value in range, M(q) singular to working precision: the message names the link and
    the joint, and says what to change."""
    from design import functions

    light = _inertial(UR5, "wrist_3_link", "value", "1e-6")
    for attribute in ("ixx", "iyy", "izz"):
        light = _inertial(light, "wrist_3_link", attribute, "1e-15")
    cfg = config.load(arm(tmp_path, light))
    with pytest.raises(ConfigError) as e:
        functions.build(cfg)
    m = str(e.value)
    assert "link 'wrist_3_link' (moved by joint 'wrist_3_joint')" in m and "singular to double precision" in m, m
    assert "give the link more mass or inertia about the joint axis" in m, m


PANDA = URDF_DIR / "panda.urdf"
SO101 = URDF_DIR / "so101.urdf"


def test_a_locked_value_outside_the_joints_range_names_the_joint(tmp_path):
    extra = (
        f'urdf = "{PANDA}"\ntip_link = "panda_hand"\n'
        "[locked_joints]\npanda_finger_joint1 = 0.02\npanda_finger_joint2 = 0.5"
    )
    path = tmp_path / "bot.toml"
    path.write_text(f'name = "bot"\n{extra}\n[controller]\nkp = 100.0\nkv = 20.0\nq = 50.0\n')
    m = error(path)
    assert "locked_joints.panda_finger_joint2" in m and "0.5" in m and "[0.0, 0.04]" in m, m


def so101_arm(tmp_path, extra):
    path = tmp_path / "bot.toml"
    path.write_text(f'name = "bot"\nurdf = "{SO101}"\n{extra}\n[controller]\nkp = 100.0\nkv = 20.0\nq = 50.0\n')
    return path


def test_lock_off_chain_locks_the_joints_off_the_path_at_zero(tmp_path):
    cfg = config.load(so101_arm(tmp_path, 'tip_link = "gripper_link"\nlock_off_chain = true'))
    assert [j.name for j in cfg.chain.joints] == [
        "shoulder_pan",
        "shoulder_lift",
        "elbow_flex",
        "wrist_flex",
        "wrist_roll",
    ]
    assert cfg.chain.locked == (("gripper", 0.0),) and cfg.chain.off_chain == ("gripper",)
    # without it the gripper branches off the chain, as before
    m = error(so101_arm(tmp_path, 'tip_link = "gripper_link"'))
    assert "'gripper'" in m and "branch off the chain" in m, m
    # a value in locked_joints wins over the neutral 0
    cfg = config.load(
        so101_arm(tmp_path, 'tip_link = "gripper_link"\nlock_off_chain = true\n[locked_joints]\ngripper = 1.0')
    )
    assert cfg.chain.locked == (("gripper", 1.0),) and cfg.chain.off_chain == ()


def test_lock_off_chain_needs_a_tip_and_a_boolean(tmp_path):
    assert "lock_off_chain: needs tip_link" in error(so101_arm(tmp_path, "lock_off_chain = true"))
    assert "lock_off_chain: must be true or false" in error(so101_arm(tmp_path, 'lock_off_chain = "yes"'))


def test_the_design_report_lists_what_was_locked():
    from design import functions, report

    cfg = config.load(Path(__file__).resolve().parents[1] / "arms" / "so101.toml")
    text = report.render(functions.build(cfg))
    assert "locked joints: gripper = 0" in text
    assert "`lock_off_chain` locked the joints off the chain at 0: gripper" in text
    assert "| armature |" in text


@pytest.mark.parametrize(
    ("extra", "needle"),
    [
        ("armature = [0.1, 0.2]", "armature: must list 5 values, one per moving joint"),
        ("armature = { elbow = 0.1 }", "armature.elbow: not a moving joint of the chain"),
        ("armature = { elbow_flex = -0.1 }", "armature.elbow_flex: must be >= 0"),
        ("armature = 0.1", "armature: must be a table of joint = value"),
        ("effort = { elbow_flex = 0.0 }", "effort.elbow_flex: must be > 0"),
    ],
)
def test_bad_armature_and_effort_name_the_field(tmp_path, extra, needle):
    m = error(so101_arm(tmp_path, f'tip_link = "gripper_link"\nlock_off_chain = true\n{extra}'))
    assert needle in m, m


def test_armature_and_effort_per_joint(tmp_path):
    cfg = config.load(
        so101_arm(
            tmp_path,
            'tip_link = "gripper_link"\nlock_off_chain = true\narmature = { elbow_flex = 0.25 }\n'
            "effort = { wrist_roll = 3.0 }",
        )
    )
    assert cfg.armature == [0.0, 0.0, 0.25, 0.0, 0.0]
    assert cfg.efforts == [10.0, 10.0, 10.0, 10.0, 3.0]
