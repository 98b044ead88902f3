"""`make test-docs`: the README's claims about the interface hold, and the tree points nowhere else.

Checks, each failing with one line per problem:

- every `make <verb>` the README names is a target of the Makefile;
- every `hinfgen <subcommand>` it names exists, and every `--flag` on such a command line, or in
  the section about the command line, is a flag of that subcommand (or of some subcommand);
- every TOML block it marks `<!-- readme-check: arm -->` is a valid arm file (`design.config.load`);
- the blocks it marks `<!-- readme-check: study -->` form a valid study file, the first one whole
  and each later one appended to it, which `hinfgen study` runs to its report;
- every C or C++ block it marks `<!-- readme-check: c -->` or `<!-- readme-check: cpp -->` compiles
  (gcc -std=c11, g++ -std=c++17, -Wall -Wextra -Werror -pedantic) against `ffi/include`, links the
  static library of the C ABI and runs with exit status 0;
- every Python block it marks `<!-- readme-check: python -->` runs in the repository with this
  interpreter (the venv's, with the extension `hinfgen`);
- no tracked file names the notes folder beside the repository (a clone has none), and no tracked file but
  CHANGELOG.md cites an issue by number.

Usage: python -m tools.readme_check [--hinfgen target/release/hinfgen] [--ffi-lib target/release/libhinfgen_ffi.a]
"""

from __future__ import annotations

import argparse
import re
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
README = ROOT / "README.md"
CLI_SECTION = "## The command line"
MARK = re.compile(r"<!-- readme-check: ([a-z ]+) -->\n```toml\n(.*?)```", re.S)
PROGRAM = re.compile(r"<!-- readme-check: (c|cpp) -->\n```(?:c|cpp)\n(.*?)```", re.S)
COMPILERS = {
    "c": ["gcc", "-std=c11", "-x", "c"],
    "cpp": ["g++", "-std=c++17", "-x", "c++"],
}
PYTHON_MARK = re.compile(r"<!-- readme-check: python -->\n```python\n(.*?)```", re.S)
FLAG = re.compile(r"(?<![\w-])--([a-z][a-z0-9-]*)")
MAKE_VERB = re.compile(r"\bmake ([a-z][a-z0-9-]*)\b")
HINFGEN_SUB = re.compile(r"\bhinfgen ([a-z][a-z0-9-]*)")


def make_targets() -> set[str]:
    """The targets the Makefile defines (`name:` at the start of a line, and the .PHONY list)."""
    text = (ROOT / "Makefile").read_text(encoding="utf-8")
    targets = set(re.findall(r"^([a-z][a-z0-9-]*)\s*:(?!=)", text, re.M))
    for phony in re.findall(r"^\.PHONY:((?:.*\\\n)*.*)$", text, re.M):
        targets.update(t for t in phony.replace("\\\n", " ").split() if re.fullmatch(r"[a-z][a-z0-9-]*", t))
    return targets


def help_text(hinfgen: Path, *args: str) -> str:
    out = subprocess.run([str(hinfgen), *args, "--help"], capture_output=True, text=True, check=False)
    if out.returncode != 0:
        return ""
    return out.stdout


def subcommands(hinfgen: Path) -> dict[str, set[str]]:
    """Each subcommand of `hinfgen --help` -> the long flags its own `--help` lists."""
    text = help_text(hinfgen)
    names = re.findall(r"^  ([a-z][a-z0-9-]*)\s{2,}", text.split("Commands:", 1)[-1].split("Options:", 1)[0], re.M)
    return {n: set(FLAG.findall(help_text(hinfgen, n))) for n in names if n != "help"}


def code(text: str) -> str:
    """The README's code: fenced blocks and inline code spans, one per line."""
    fenced = re.findall(r"^```[a-z]*\n(.*?)^```", text, re.S | re.M)
    prose = re.sub(r"^```[a-z]*\n.*?^```", "", text, flags=re.S | re.M)
    return "\n".join([*fenced, *re.findall(r"`([^`\n]+)`", prose)])


def check_make(text: str) -> list[str]:
    targets = make_targets()
    return [
        f"README.md: `make {verb}`: no such make target"
        for verb in sorted(set(MAKE_VERB.findall(code(text))))
        if verb not in targets
    ]


def check_cli(text: str, hinfgen: Path) -> list[str]:
    subs = subcommands(hinfgen)
    if not subs:
        return [f"{hinfgen}: cannot list its subcommands (build it first: `make build`)"]
    every_flag = set().union(*subs.values())
    problems = []
    snippets = code(text)
    for sub in sorted(set(HINFGEN_SUB.findall(snippets))):
        if sub not in subs:
            problems.append(f"README.md: `hinfgen {sub}`: no such subcommand; hinfgen has {', '.join(sorted(subs))}")
    for line in snippets.splitlines():
        m = HINFGEN_SUB.search(line)
        if m and m.group(1) in subs:
            cmd = line[m.start() :].split("#", 1)[0]
            for flag in FLAG.findall(cmd):
                if flag not in subs[m.group(1)]:
                    problems.append(f"README.md: `hinfgen {m.group(1)} --{flag}`: no such flag")
    section = text.split(CLI_SECTION, 1)[-1].split("\n## ", 1)[0] if CLI_SECTION in text else ""
    for flag in sorted(set(FLAG.findall(section))):
        if flag not in every_flag:
            problems.append(f"README.md: {CLI_SECTION[3:]}: `--{flag}` is a flag of no hinfgen subcommand")
    return problems


def check_arm_blocks(blocks: list[tuple[str, str]], tmp: Path) -> list[str]:
    from design import config

    problems = []
    for kinds, body in blocks:
        if "arm" not in kinds.split():
            continue
        name = re.search(r'^name = "([a-z0-9_]+)"', body, re.M)
        if not name:
            problems.append("README.md: an arm-file example has no `name`")
            continue
        folder = tmp / "arms"
        folder.mkdir(exist_ok=True)
        if not (folder / "urdf").exists():
            (folder / "urdf").symlink_to(ROOT / "design" / "arms" / "urdf")
        path = folder / f"{name.group(1)}.toml"
        path.write_text(body, encoding="utf-8")
        try:
            config.load(path)
        except config.ConfigError as e:
            problems.append(f"README.md: the arm-file example {name.group(1)!r} is not valid: {e}")
    return problems


def check_study_blocks(blocks: list[tuple[str, str]], tmp: Path, hinfgen: Path) -> list[str]:
    bodies = [body for kinds, body in blocks if "study" in kinds.split()]
    if not bodies:
        return ["README.md: no study-file example marked <!-- readme-check: study -->"]
    study = tmp / "study.toml"
    study.write_text("\n".join(bodies), encoding="utf-8")
    notes = re.search(r'^notes = "([^"]+)"', bodies[0], re.M)
    if notes:
        (tmp / notes.group(1)).write_text("", encoding="utf-8")
    out = subprocess.run(
        [str(hinfgen), "study", str(study), "--out", str(tmp / "report"), "--samples", "2"],
        capture_output=True,
        text=True,
        check=False,
    )
    if out.returncode != 0:
        last = (out.stderr.strip().splitlines() or ["(no message)"])[-1]
        return [f"README.md: the study-file examples do not run as one study: {last}"]
    return []


def check_programs(text: str, tmp: Path, lib: Path) -> list[str]:
    programs = PROGRAM.findall(text)
    if programs and not lib.exists():
        return [f"{lib}: missing (build it first: `make ffi`)"]
    problems = []
    for k, (lang, body) in enumerate(programs):
        source = tmp / f"example{k}.{lang}"
        source.write_text(body, encoding="utf-8")
        exe = tmp / f"example{k}"
        flags = ["-O1", "-Wall", "-Wextra", "-Werror", "-pedantic", f"-I{ROOT / 'ffi' / 'include'}"]
        build = subprocess.run(
            [*COMPILERS[lang], *flags, str(source), "-x", "none", str(lib), "-lm", "-lpthread", "-ldl", "-o", str(exe)],
            capture_output=True,
            text=True,
            check=False,
        )
        if build.returncode != 0:
            first = (build.stderr.strip().splitlines() or ["(no message)"])[0]
            problems.append(f"README.md: the {lang} example {k + 1} does not compile: {first}")
            continue
        run = subprocess.run([str(exe)], capture_output=True, text=True, check=False)
        if run.returncode != 0:
            problems.append(f"README.md: the {lang} example {k + 1} exits with {run.returncode}")
    return problems


def check_python_blocks(text: str) -> list[str]:
    """Each marked Python example runs to its end, from the repository's root."""
    problems = []
    for k, body in enumerate(PYTHON_MARK.findall(text), 1):
        out = subprocess.run([sys.executable, "-c", body], capture_output=True, text=True, check=False, cwd=ROOT)
        if out.returncode != 0:
            last = (out.stderr.strip().splitlines() or ["(no message)"])[-1]
            problems.append(f"README.md: Python example {k} does not run: {last}")
    return problems


def check_tree() -> list[str]:
    files = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True, check=True).stdout.split()
    problems = []
    outside = re.compile(r"\.\./" + "shared" + r"\b")  # spelled in parts, so this file does not match itself
    issue = re.compile(r"\b[Ii]ssues? #?\d+\b")
    for name in files:
        path = ROOT / name
        if not path.is_file() or path.is_symlink():
            continue
        try:
            text = path.read_text(encoding="utf-8")
        except (UnicodeDecodeError, OSError):
            continue
        for k, line in enumerate(text.splitlines(), 1):
            if outside.search(line):
                problems.append(f"{name}:{k}: points to a folder outside the repository: {line.strip()[:80]}")
            if name != "CHANGELOG.md" and issue.search(line):
                problems.append(
                    f"{name}:{k}: cites an issue by number (history belongs in git log): {line.strip()[:80]}"
                )
    return problems


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--hinfgen", type=Path, default=ROOT / "target" / "release" / "hinfgen")
    ap.add_argument("--ffi-lib", type=Path, default=ROOT / "target" / "release" / "libhinfgen_ffi.a")
    args = ap.parse_args()
    text = README.read_text(encoding="utf-8")
    blocks = MARK.findall(text)
    with tempfile.TemporaryDirectory() as d:
        tmp = Path(d)
        problems = [
            *check_make(text),
            *check_cli(text, args.hinfgen),
            *check_arm_blocks(blocks, tmp),
            *check_study_blocks(blocks, tmp, args.hinfgen),
            *check_programs(text, tmp, args.ffi_lib),
            *check_python_blocks(text),
            *check_tree(),
        ]
    for p in problems:
        print(f"error: {p}", file=sys.stderr)
    if problems:
        return 1
    examples = len(blocks) + len(PROGRAM.findall(text)) + len(PYTHON_MARK.findall(text))
    print(f"readme check: {examples} examples, every make verb, subcommand and flag the README names exist")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
