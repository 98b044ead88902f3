"""Command line of design/: `python -m design build design/arms/*.toml [--out DIR] [--check]`.

For each arm it writes DIR/<name>.json (the IR), DIR/<name>.reference.json (CasADi evaluations
for the cross-check tests), DIR/<name>.report.md and DIR/<name>.sha256 (the set's generation
stamp). Everything is computed before anything is written, and the files go in as one set
(commit.py), so a failing, interrupted or orphaned run leaves DIR as it was.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
import warnings
from pathlib import Path
from typing import Any

import numpy as np

from . import commit, config, functions, guard, hinf, ir, measured, progress, reference, report, ssa


def render(
    path: Path, with_reference: bool = True, samples: int = reference.SAMPLES, show_progress: bool = False
) -> tuple[dict[str, str], dict[str, Any]]:
    """The files for one arm, by name, and a summary for the console."""
    t0 = time.perf_counter()
    cfg = config.load(path)
    if show_progress:
        progress.start(cfg.name)
    design = functions.build(cfg)
    doc = ir.build_ir(design, source=path.as_posix())
    derive_s = time.perf_counter() - t0
    files = {
        f"{cfg.name}.json": ir.dumps(doc),
        f"{cfg.name}.report.md": report.render(design) + "\n" + measured.current(doc),
    }
    if with_reference:
        files[f"{cfg.name}.reference.json"] = ir.dumps(reference.evaluations(design, samples))
    summary = {
        "name": cfg.name,
        "n": cfg.n,
        "derive_s": derive_s,
        "p": design.p,
        "functions": doc["functions"],
        "certificate": doc["certificate"],
    }
    return files, summary


def check_type_names(arms: list[Path], out: Path) -> None:
    """Arms whose names meet after CamelCase conversion (`paper2link` beside `paper_2link`) would
    give two modules one type name; refuse before anything is derived or written."""
    owners: dict[str, str] = {}
    existing = [p.stem for p in sorted(out.glob("*.json")) if not p.name.endswith(".reference.json")]
    for name, where in [*((stem, f"{out / stem}.json") for stem in existing), *((p.stem, str(p)) for p in arms)]:
        key = config.type_name(name)
        first = owners.setdefault(key, where)
        if first != where and Path(first).stem != name:
            raise config.ConfigError(
                f"{where}: name: {name!r} and {Path(first).stem!r} ({first}) both become the type {key}"
            )


def check_sources(arms: list[Path], out: Path) -> None:
    """An arm's IR in `out` belongs to the arm file it was derived from (its `source`). Deriving
    another file of the same name into `out` would silently replace that arm's IR, reference
    values and design report; refuse it before anything is derived or written."""
    for path in arms:
        existing = out / f"{path.stem}.json"
        try:
            source = json.loads(existing.read_text(encoding="utf-8"))["source"]
        except (OSError, UnicodeDecodeError, json.JSONDecodeError, KeyError, TypeError):
            continue  # no IR of that name, or one too broken to claim a source: nothing to protect
        if not isinstance(source, str) or Path(source).resolve() == path.resolve():
            continue
        raise config.ConfigError(
            f"{path}: name: {existing} is the IR of {source}; deriving this file would replace that arm's IR, "
            "reference values and design report. Give it another name, build it into another --out, "
            "or pass --replace"
        )


def write_atomically(out: Path, files: dict[str, str]) -> None:
    """Write `files` into `out` as one set (see commit.py): a kill or a failure leaves the old set or the new."""
    commit.commit(out, files, before_commit=guard.check)


def with_stamps(files: dict[str, str], names: list[str]) -> dict[str, str]:
    """The files with each arm's generation stamp `<arm>.sha256` over its own files."""
    out = dict(files)
    for name in names:
        own = {f: t for f, t in files.items() if f.split(".", 1)[0] == name}
        out[f"{name}.sha256"] = commit.stamp(own)
    return out


def stopped(err: BaseException, out: Path) -> int:
    """Report an interrupt (or an orphaned run) that stopped the build; its exit status."""
    stop = guard.interrupted(err)
    print(f"error: {stop}; nothing was written to {out}", file=sys.stderr)
    return stop.status


def report_stale(out: Path, files: dict[str, str], fix: str) -> int:
    """Exit status of a --check: 1, naming every stale file and the fix, if any differs."""
    stale = [
        n
        for n, text in sorted(files.items())
        if not (out / n).exists() or (out / n).read_text(encoding="utf-8") != text
    ]
    for n in stale:
        print(f"stale: {out / n} differs from what the arm files derive", file=sys.stderr)
    for n in sorted(files):
        if n.endswith(".sha256") and (out / n).is_file():
            for problem in commit.stamp_problems(out, n):
                print(f"stale: {problem}", file=sys.stderr)
    if commit.pending(out):
        stale.append(commit.STAGING)
        print(
            f"stale: {out / commit.STAGING} holds an interrupted commit, which the next write completes",
            file=sys.stderr,
        )
    if stale:
        print(f"error: {out} is out of date; run `{fix}` and commit the result", file=sys.stderr)
        return 1
    return 0


def print_summary(s: dict[str, Any]) -> None:
    timing = "" if s["derive_s"] is None else f", derived and exported in {s['derive_s']:.2f} s"
    print(f"{s['name']}: n = {s['n']}{timing}")
    with np.printoptions(precision=6, suppress=True, linewidth=120):
        print("  P =\n" + "\n".join("    " + line for line in str(s["p"]).splitlines()))
    c = s.get("certificate")
    if c:
        print(
            f"  beta* = {c['beta_star']:.6g}, gamma* = {c['gamma_star']:.6g} (r = {c['r']:.6g}), "
            f"gamma_ctc* = {c['gamma_ctc_star']:.6g}; beta* attained at q = {c['maximiser']}"
        )
    print(f"  {'function':<26}{'ops':>8}  breakdown")
    for f in s["functions"]:
        breakdown = ", ".join(f"{k} {v}" for k, v in f["op_counts"].items())
        print(f"  {f['name']:<26}{f['op_count']:>8}  {breakdown}")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m design")
    sub = parser.add_subparsers(dest="command", required=True)
    b = sub.add_parser("build", help="derive arms and write their IR")
    b.add_argument("arms", nargs="+", type=Path, help="arm description files (TOML)")
    b.add_argument("--out", type=Path, default=Path("design/ir"), help="directory for the IR files")
    b.add_argument("--check", action="store_true", help="compare with the files in --out instead of writing")
    b.add_argument("--quiet", action="store_true", help="print nothing but errors")
    b.add_argument(
        "--replace",
        action="store_true",
        help="allow an arm file to replace the IR in --out that another file of the same name derived",
    )
    b.add_argument(
        "--no-reference",
        action="store_true",
        help="skip the CasADi reference evaluations (the benchmark arms are checked against CasADi's C)",
    )
    b.add_argument("--samples", type=int, default=reference.SAMPLES, help="states per function in the reference")
    s = sub.add_parser("summary", help="print P and the op counts recorded in an IR file")
    s.add_argument("ir_file", type=Path)
    fx = sub.add_parser("fixture", help="write the printer-coverage IR fixture for codegen's tests")
    fx.add_argument("--out", type=Path, default=Path("codegen/tests/fixtures"))
    args = parser.parse_args(argv)

    if args.command == "summary":
        if commit.pending(args.ir_file.parent):
            print(
                f"error: {args.ir_file.parent}: holds an interrupted commit ({commit.STAGING}/); run `make design` "
                "to complete it",
                file=sys.stderr,
            )
            return 1
        try:
            doc = json.loads(args.ir_file.read_text(encoding="utf-8"))
            doc["arm"]["name"], doc["constants"]["p"], doc["functions"]  # noqa: B018 (the keys summary reads)
        except (OSError, UnicodeDecodeError, json.JSONDecodeError, KeyError, TypeError) as err:
            print(
                f"error: {args.ir_file}: not a readable IR file ({type(err).__name__}: {err}); run `make design`",
                file=sys.stderr,
            )
            return 1
        print_summary(
            {
                "name": doc["arm"]["name"],
                "n": doc["arm"]["n"],
                "derive_s": None,
                "p": np.array(doc["constants"]["p"]),
                "functions": doc["functions"],
                "certificate": doc.get("certificate"),
            }
        )
        return 0
    if args.command == "fixture":
        from . import fixtures

        doc, refs = fixtures.coverage_ir()
        write_atomically(
            args.out, {"printer_coverage.json": ir.dumps(doc), "printer_coverage.reference.json": ir.dumps(refs)}
        )
        return 0

    guard.install()
    # A numeric warning (an overflow, a division by zero) means the arm's numbers left the range
    # the derivation handles: it becomes the one-line error below instead of a wall of text.
    warnings.simplefilter("error", RuntimeWarning)
    all_files: dict[str, str] = {}
    names: list[str] = []
    try:
        check_type_names(args.arms, args.out)
        if not (args.check or args.replace):
            check_sources(args.arms, args.out)
        for path in args.arms:
            try:
                files, summary = render(
                    path, with_reference=not args.no_reference, samples=args.samples, show_progress=not args.quiet
                )
            except ssa.IRError as err:  # from the graph, which does not know the file
                raise config.ConfigError(
                    f"{path}: links, controller: {err} (are the masses and gains in range?)"
                ) from None
            except np.linalg.LinAlgError as err:
                raise config.ConfigError(
                    f"{path}: links: the mass matrix M(q) is singular in double precision at some configuration "
                    f"({err}); are the masses, lengths and inertias in range?"
                ) from None
            except (FloatingPointError, RuntimeWarning) as err:
                raise config.ConfigError(
                    f"{path}: links, controller: {err} (are the masses and gains in range?)"
                ) from None
            except ArithmeticError as err:
                raise config.ConfigError(f"{path}: controller.kp, controller.kv, controller.q: {err}") from None
            clash = set(files) & set(all_files)
            if clash:
                raise config.ConfigError(f"{path}: name: another arm file already uses this name ({sorted(clash)[0]})")
            all_files.update(files)
            names.append(summary["name"])
            guard.check()
            if not args.quiet:
                print_summary(summary)
    except (config.ConfigError, hinf.DesignError, ssa.IRError, ArithmeticError) as err:
        print(f"error: {err}", file=sys.stderr)
        return 1
    except (KeyboardInterrupt, guard.Interrupted) as err:
        return stopped(err, args.out)

    all_files = with_stamps(all_files, names)
    if args.check:
        return report_stale(args.out, all_files, "make design")
    try:
        write_atomically(args.out, all_files)
    except (KeyboardInterrupt, guard.Interrupted) as err:
        return stopped(err, args.out)
    except commit.CommitError as err:
        print(f"error: {args.out}: cannot write the IR: {err.strerror}", file=sys.stderr)
        return 1
    except OSError as err:
        print(f"error: {args.out}: cannot write the IR: {err.strerror or err}; nothing was changed", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
