"""`make test-layers`: the layers of ARCHITECTURE.md are the layers of the code.

ARCHITECTURE.md's table between the `layers` markers lists every crate of the workspace with the
crates it may depend on and the external crates it must not use. A row whose name holds `<arm>`
stands for one crate per arm (`hinfgen-generated-<arm>`); `<arm>` in its allowed crates is the
same arm, and in another row's allowed crates any arm. This check holds each crate's
Cargo.toml against that table, and reads the module graph of every Rust crate and of the
`design` and `tools` Python packages for import circles. Each problem is one line; the exit
status is 1 when there is any.
"""

from __future__ import annotations

import re
import sys
import tomllib
from collections.abc import Iterable
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
TABLE = re.compile(r"<!-- layers:start -->\n(.*?)<!-- layers:end -->", re.S)


def table() -> dict[str, tuple[str, set[str], set[str]]]:
    """Crate name -> (folder, the workspace crates it may depend on, external crates it must not use)."""
    text = (ROOT / "ARCHITECTURE.md").read_text(encoding="utf-8")
    m = TABLE.search(text)
    if not m:
        raise SystemExit(
            "error: ARCHITECTURE.md: no layers table between <!-- layers:start --> and <!-- layers:end -->"
        )
    out = {}
    for line in m.group(1).splitlines():
        cells = [c.strip().strip("`") for c in line.strip().strip("|").split("|")]
        if len(cells) != 5 or cells[0] in ("crate", "") or set(cells[0]) <= {"-"}:
            continue
        name, folder, _job, may, never = cells

        def names(cell: str) -> set[str]:
            return {x.strip(" `") for x in cell.split(",") if x.strip(" `–-")}

        out[name] = (folder, names(may), names(never))
    return out


ARM = "<arm>"


def workspace_members() -> list[Path]:
    """The workspace's members and, as cargo counts them, the crates inside the tree they name by
    path (the generated crates of each arm), each once."""
    ws = tomllib.loads((ROOT / "Cargo.toml").read_text(encoding="utf-8"))["workspace"]["members"]
    todo = [(ROOT / m).resolve() for m in ws]
    seen: list[Path] = []
    while todo:
        folder = todo.pop(0)
        if folder in seen or not (folder / "Cargo.toml").is_file():
            continue
        seen.append(folder)
        manifest = tomllib.loads((folder / "Cargo.toml").read_text(encoding="utf-8"))
        for spec in manifest.get("dependencies", {}).values():
            if isinstance(spec, dict) and "path" in spec:
                dep = (folder / spec["path"]).resolve()
                if dep.is_relative_to(ROOT) and not dep.is_relative_to(ROOT / "target"):
                    todo.append(dep)
    return seen


def arm_regex(pattern: str) -> re.Pattern[str]:
    """`pattern` (a crate name holding `<arm>`) as a regex whose group 1 is the arm."""
    head, tail = pattern.split(ARM, 1)
    return re.compile(re.escape(head) + "([a-z][a-z0-9_]*)" + re.escape(tail))


def row_of(name: str, layers: dict[str, tuple[str, set[str], set[str]]]) -> tuple[str, str | None] | None:
    """The table row crate `name` falls under, and the arm a per-arm row matched (else None)."""
    if name in layers:
        return name, None
    for row in layers:
        m = arm_regex(row).fullmatch(name) if ARM in row else None
        if m:
            return row, m.group(1)
    return None


def admits(dep: str, may: set[str], arm: str | None) -> bool:
    """Whether `may` (a row's allowed crates, for arm `arm`) admits the workspace crate `dep`."""
    for pattern in may:
        if ARM not in pattern:
            if dep == pattern:
                return True
            continue
        if arm is not None and dep == pattern.replace(ARM, arm):
            return True
        if arm is None and arm_regex(pattern).fullmatch(dep):
            return True
    return False


def check_crates(layers: dict[str, tuple[str, set[str], set[str]]]) -> list[str]:
    problems = []
    seen = set()
    for folder in workspace_members():
        manifest = tomllib.loads((folder / "Cargo.toml").read_text(encoding="utf-8"))
        name = manifest["package"]["name"]
        where = (folder / "Cargo.toml").relative_to(ROOT)
        row = row_of(name, layers)
        if row is None:
            problems.append(f"{where}: crate {name} is not in ARCHITECTURE.md's layers table")
            continue
        seen.add(row[0])
        _, may, never = layers[row[0]]
        deps = manifest.get("dependencies", {})
        for dep, spec in deps.items():
            local = isinstance(spec, dict) and "path" in spec
            if local and not admits(dep, may, row[1]):
                allowed = ", ".join(sorted(may)) or "no workspace crate"
                problems.append(f"{where}: depends on {dep}; ARCHITECTURE.md allows {allowed}")
            if dep in never:
                problems.append(f"{where}: depends on {dep}, which ARCHITECTURE.md says {name} must not use")
    for name in sorted(set(layers) - seen):
        problems.append(f"ARCHITECTURE.md: layers table lists {name}, which is no member of the workspace")
    return problems


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components of more than one node (Tarjan), each sorted."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on: set[str] = set()
    out: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in sorted(graph.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def rust_modules(src: Path) -> dict[str, Path]:
    """Module path ("a::b") -> file, for every module file under a crate's src/."""
    mods = {}
    for f in sorted(src.rglob("*.rs")):
        rel = f.relative_to(src).with_suffix("")
        parts = list(rel.parts)
        if parts[-1] == "mod":
            parts = parts[:-1]
        if parts in (["lib"], ["main"]) or (parts and parts[0] == "bin"):
            continue
        mods["::".join(parts)] = f
    return mods


def rust_graph(src: Path) -> dict[str, set[str]]:
    mods = rust_modules(src)
    graph: dict[str, set[str]] = {m: set() for m in mods}
    for m, f in mods.items():
        text = re.sub(r"//[^\n]*", "", f.read_text(encoding="utf-8"))
        refs = re.findall(r"\bcrate::((?:[a-z_][a-z0-9_]*::)*[a-z_][a-z0-9_]*)", text)
        parent = m.rsplit("::", 1)[0] if "::" in m else ""
        refs += [
            (parent + "::" if parent else "") + r for r in re.findall(r"\bsuper::([a-z_][a-z0-9_]*)", text) if parent
        ]
        for r in refs:
            parts = r.split("::")
            target = next(
                ("::".join(parts[:k]) for k in range(len(parts), 0, -1) if "::".join(parts[:k]) in mods), None
            )
            if target and target != m and not m.startswith(target + "::"):
                graph[m].add(target)
    return graph


def python_graph(package: Path) -> dict[str, set[str]]:
    name = package.name
    files = {
        ".".join(f.relative_to(package.parent).with_suffix("").parts).removesuffix(".__init__"): f
        for f in sorted(package.rglob("*.py"))
        if "tests" not in f.relative_to(package).parts
    }
    graph: dict[str, set[str]] = {m: set() for m in files}
    for m, f in files.items():
        is_pkg = f.name == "__init__.py"
        base = m if is_pkg else m.rsplit(".", 1)[0]
        for dots, mod, names in re.findall(
            r"^\s*from (\.*)([a-zA-Z0-9_.]*) import ([^\n(]+|\([^)]*\))", f.read_text(encoding="utf-8"), re.M
        ):
            if dots:
                anchor = base.rsplit(".", len(dots) - 1)[0] if len(dots) > 1 else base
                target = f"{anchor}.{mod}" if mod else anchor
            elif mod == name or mod.startswith(name + "."):
                target = mod
            else:
                continue
            candidates: Iterable[str] = [target]
            if not mod or target in files and files[target].name == "__init__.py":
                candidates = [f"{target}.{n.strip().split(' as ')[0]}" for n in names.strip("()").split(",")] + [target]
            for c in candidates:
                if c in files and c != m:
                    graph[m].add(c)
                    break
    return graph


def check_circles() -> list[str]:
    problems = []
    for folder in workspace_members():
        for c in cycles(rust_graph(folder / "src")):
            problems.append(f"{folder.relative_to(ROOT) / 'src'}: import circle: {' <-> '.join(c)}")
    for package in (ROOT / "design", ROOT / "tools"):
        graph = python_graph(package)
        # A package's __init__ that only re-exports its modules is its face, not an import.
        for c in cycles(
            {m: {t for t in ts if not (ROOT / t.replace(".", "/") / "__init__.py").exists()} for m, ts in graph.items()}
        ):
            problems.append(f"{package.relative_to(ROOT)}: import circle: {' <-> '.join(c)}")
    return problems


def main() -> int:
    problems = [*check_crates(table()), *check_circles()]
    for p in problems:
        print(f"error: {p}", file=sys.stderr)
    if problems:
        return 1
    print("layers: every crate depends only on what ARCHITECTURE.md allows; no import circle in Rust or Python")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
