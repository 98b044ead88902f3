"""The layers check finds circles and reads the layers table."""

from __future__ import annotations

from pathlib import Path

from tools import layers


def test_cycles_finds_a_loop_and_not_a_chain() -> None:
    assert layers.cycles({"a": {"b"}, "b": {"c"}, "c": set()}) == []
    assert layers.cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]


def test_rust_graph_reads_crate_paths(tmp_path: Path) -> None:
    src = tmp_path / "src"
    src.mkdir()
    (src / "lib.rs").write_text("mod a;\nmod b;\n")
    (src / "a.rs").write_text("use crate::b::thing;\n")
    (src / "b.rs").write_text("// crate::a in a comment is no import\npub fn thing() {}\n")
    assert layers.rust_graph(src) == {"a": {"b"}, "b": set()}
    (src / "b.rs").write_text("use crate::a;\npub fn thing() {}\n")
    assert layers.cycles(layers.rust_graph(src)) == [["a", "b"]]


def test_the_shipped_table_names_every_crate() -> None:
    table = layers.table()
    assert {"hinfgen-sim", "hinfgen-study", "hinfgen-report", "hinfgen"} <= set(table)
    assert "serde" in table["hinfgen-sim"][2]
    assert layers.check_crates(table) == []
