"""The facts design/ shares with codegen (design/facts.toml): the IR schema version, the naming
rules of the generated crate and the type-name spelling. codegen embeds the same file, so each
fact is written once for both languages."""

from __future__ import annotations

import re
import tomllib
from importlib import resources
from typing import Any

_FACTS: dict[str, Any] = tomllib.loads(resources.files(__package__).joinpath("facts.toml").read_text(encoding="utf-8"))

SCHEMA_VERSION: int = _FACTS["schema_version"]
IDENTIFIER: str = _FACTS["names"]["identifier"]
NAME_PATTERN = re.compile(f"^{IDENTIFIER}$")
RUST_KEYWORDS = frozenset(_FACTS["names"]["rust_keywords"])
RESERVED_MODULES = frozenset(_FACTS["names"]["reserved_modules"])
PARAMS_TYPES: dict[str, str] = {model: t["name"] for model, t in _FACTS["params_types"].items()}
DESIGN_TYPE: str = _FACTS["design"]["name"]
DESIGN_PORTS: tuple[str, ...] = tuple(_FACTS["design"]["ports"])
RESERVED_TYPES = (
    frozenset(_FACTS["names"]["reserved_types"]) | frozenset(PARAMS_TYPES.values()) | frozenset([DESIGN_TYPE])
)
# (name, type name) pairs that both languages' type-name spelling is tested against.
TYPE_NAME_CASES: list[tuple[str, str]] = [(c["name"], c["type"]) for c in _FACTS["type_name"]]
IDENTIFIER_CASES: list[tuple[str, bool]] = [(c["name"], c["valid"]) for c in _FACTS["identifier_case"]]


def type_name(name: str) -> str:
    """The arm's Rust type name: `paper_2link` -> `Paper2link` (the cases in facts.toml)."""
    return "".join(part[:1].upper() + part[1:] for part in name.split("_") if part)
