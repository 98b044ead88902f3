import copy
import tomllib
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
ARMS = ROOT / "design" / "arms"


@pytest.fixture
def paper_doc():
    """The paper arm's parsed TOML, to be broken by each test."""
    return copy.deepcopy(tomllib.loads((ARMS / "paper_2link.toml").read_text()))
