"""The op counts of the joint-space functions in the URDF's frames and in the modified
Denavit–Hartenberg frames of design/spatial/mdh.py, after CSE, per chain.

    python -m tools.mdh_ops              # every chain of `CHAINS` and the PUMA 560, a Markdown table
    python -m tools.mdh_ops ur5 puma560  # some of them

The chains: the shipped URDF arms, test robots of tools/pinocchio_check.py and chains of
example-robot-data's robots (installed with the `pin` wheel's data) cut between the URDF's root
and a tip link, every joint off that path locked at 0; and `puma560`, a chain built from the
published standard DH table and link parameters of the PUMA 560 (Corke's `mdl_puma560`).
"""

from __future__ import annotations

import argparse
import math
import tempfile
from pathlib import Path
from types import SimpleNamespace
from typing import Any

import casadi as ca

from design import config, dynamics, spatial
from design.spatial.chain import inertia_entries
from design.spatial.joints import REVOLUTE
from design.ssa import ops_after_cse

from . import pinocchio_check, records

ROOT = Path(__file__).resolve().parent.parent
# chains of example-robot-data's robots, cut between the URDF's root and a tip link
CHAINS = [*pinocchio_check.CUT_CHAINS, *pinocchio_check.OP_COUNT_ONLY]
SHIPPED = ("ur5", "panda", "so101")
TEST_ROBOTS = ("kinova", "xarm7", "z1", "talos_left_arm", "panda_finger")
FUNCTIONS = (
    "inverse_dynamics",
    "mass_matrix",
    "forward_dynamics",
    "coriolis_vector",
    "gravity",
    "coriolis_matrix",
    "id_derivatives",
)


def puma560() -> spatial.Chain:
    """The PUMA 560 of Corke's `mdl_puma560` (standard DH; Armstrong, Khatib and Burdick 1986,
    and Corke and Armstrong-Hélouvry 1994): per link θ_i = q_i, d_i, a_i, α_i, its mass, centre
    of mass r_i and inertia (Ixx, Iyy, Izz, about the centre of mass) in DH frame i.

    Standard DH puts frame i at link i's far end, D_i = D_{i−1} Rot_z(q_i) Trans_z(d_i)
    Trans_x(a_i) Rot_x(α_i). The chain's joint frame of body i is J_i = D_{i−1} Rot_z(q_i), so
    that joint i + 1 sits at K_i = Trans((a_i, 0, d_i)) Rot_x(α_i) in J_i, and body i's centre of
    mass and inertia in J_i are t_i + E_i r_i and E_i I_i E_iᵀ for K_i = (E_i, t_i)."""
    h = 0.5 * math.pi
    dh = [  # d, a, α, m, r, (Ixx, Iyy, Izz)
        (0.0, 0.0, h, 0.0, (0.0, 0.0, 0.0), (0.0, 0.35, 0.0)),
        (0.0, 0.4318, 0.0, 17.4, (-0.3638, 0.006, 0.2275), (0.13, 0.524, 0.539)),
        (0.15005, 0.0203, -h, 4.8, (-0.0203, -0.0141, 0.070), (0.066, 0.086, 0.0125)),
        (0.4318, 0.0, h, 0.82, (0.0, 0.019, 0.0), (1.8e-3, 1.3e-3, 1.8e-3)),
        (0.0, 0.0, -h, 0.34, (0.0, 0.0, 0.0), (0.3e-3, 0.4e-3, 0.3e-3)),
        (0.0, 0.0, 0.0, 0.09, (0.0, 0.0, 0.032), (0.15e-3, 0.15e-3, 0.04e-3)),
    ]

    def rot_x(alpha: float) -> tuple[tuple[float, float, float], ...]:
        c, s = {h: (0.0, 1.0), -h: (0.0, -1.0), 0.0: (1.0, 0.0)}[alpha]
        return ((1.0, 0.0, 0.0), (0.0, c, -s), (0.0, s, c))

    joints = []
    placement: tuple[tuple[tuple[float, float, float], ...], tuple[float, float, float]]
    placement = (((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)), (0.0, 0.0, 0.0))
    for i, (d, a, alpha, m, r, inertia) in enumerate(dh):
        e, t = rot_x(alpha), (a, 0.0, d)
        com = tuple(t[x] + sum(e[x][y] * r[y] for y in range(3)) for x in range(3))
        # E diag(I) Eᵀ
        tensor = [[sum(e[x][k] * inertia[k] * e[y][k] for k in range(3)) + 0.0 for y in range(3)] for x in range(3)]
        joints.append(
            spatial.Joint(
                name=f"joint{i + 1}",
                link=f"link{i + 1}",
                type=REVOLUTE,
                axis=(0.0, 0.0, 1.0),
                rotation=placement[0],
                translation=placement[1],
                mass=m,
                com=(com[0] + 0.0, com[1] + 0.0, com[2] + 0.0),
                inertia=inertia_entries(tensor),
                lower=None,
                upper=None,
                velocity=None,
                effort=None,
                damping=0.0,
                friction=0.0,
            )
        )
        placement = (e, t)
    return spatial.Chain("puma560 (standard DH)", "base", "link6", tuple(joints), (), 0, "")


def chain_of(name: str) -> tuple[spatial.Chain, tuple[float, float, float]]:
    """A chain by name, and gravity in its base frame [m/s²]."""
    if name == "puma560":
        return puma560(), (0.0, 0.0, -9.81)
    if name in SHIPPED:
        cfg = config.load(ROOT / "design" / "arms" / f"{name}.toml")
    else:
        with tempfile.TemporaryDirectory() as tmp:
            cfg = config.load(pinocchio_check.arm_file(Path(tmp), name))
    assert cfg.chain is not None
    return cfg.chain, cfg.gravity_vector


def counts(chain: spatial.Chain, gravity: tuple[float, float, float], force: str) -> dict[str, int]:
    """Each function's op count after CSE in one framing (the cheapest of its derivations, as
    design/functions.py ships it)."""
    n = len(chain.joints)
    q, qd, qdd, tau = (ca.SX.sym(s, n) for s in ("q", "qd", "qdd", "tau"))
    cfg: Any = SimpleNamespace(chain=chain, gravity_vector=gravity)
    dyn = dynamics.urdf_arm(cfg, spatial.nominal(chain), [0.0] * n, q, qd, qdd, tau, force=force)
    xs = [q, qd, qdd, tau]
    out = {
        "inverse_dynamics": ops_after_cse(xs, [dyn.inverse_dynamics]),
        "mass_matrix": ops_after_cse(xs, [dyn.mass_matrix]),
        "coriolis_vector": ops_after_cse(xs, [dyn.coriolis_vector]),
        "gravity": ops_after_cse(xs, [dyn.gravity]),
    }
    for name in ("forward_dynamics", "coriolis_matrix"):
        out[name] = min(ops_after_cse(xs, [e]) for e, _ in dyn.alternatives[name].values())
    zero = ca.SX.zeros(n, 1)
    out["id_derivatives"] = min(
        ops_after_cse(xs, [dq, ca.substitute(dqd, qdd, zero)]) for dq, dqd, _ in dyn.id_derivatives.values()
    )
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("chains", nargs="*", help="chain names (default: all, and the table goes into docs/mdh.md)")
    args = ap.parse_args(argv)
    names = args.chains or [*SHIPPED, *TEST_ROBOTS, *CHAINS, "puma560"]
    cols = " | ".join(FUNCTIONS)
    rows = [f"| chain | n | {cols} | chosen |", "|---" * (len(FUNCTIONS) + 3) + "|"]
    print("\n".join(rows))
    for name in names:
        chain, g = chain_of(name)
        u, m = counts(chain, g, "urdf"), counts(chain, g, "mdh")
        cells = " | ".join(f"{u[f]} → {m[f]}" for f in FUNCTIONS)
        _, _, _, fr = dynamics.framing(chain, spatial.nominal(chain), g)
        assert fr is not None
        rows.append(f"| {name} | {len(chain.joints)} | {cells} | {fr.chosen} |")
        print(rows[-1], flush=True)
    if not args.chains:
        intro = (
            f"CasADi {ca.__version__}. Operations after CSE of each joint-space function, the chain in "  # type: ignore[attr-defined]
            "the URDF's joint frames → in the modified Denavit–Hartenberg frames of design/spatial/mdh.py; "
            "`chosen` is the framing design/ takes for the chain's nominal model (the one that makes inverse "
            "dynamics and M cheaper together; the URDF's on a tie)."
        )
        records.write(records.DOCS / "mdh.md", "mdh", "make mdh-table", "\n".join([intro, "", *rows]))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
