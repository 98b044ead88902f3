//! `hinfgen-codegen --ir design/ir --out generated [--check]`

use std::path::PathBuf;
use std::process::ExitCode;

use clap::Parser;
use hinfgen_codegen::{commit, ffi, render};

/// Render hinfgen's design IR into the generated Rust crate.
#[derive(Parser)]
#[command(version, about)]
struct Cli {
    /// Directory holding the IR files (<arm>.json).
    #[arg(long, default_value = "design/ir")]
    ir: PathBuf,
    /// Root of the generated crate.
    #[arg(long, default_value = "generated")]
    out: PathBuf,
    /// Compare with the files on disk instead of writing; exit 1 if any differ.
    #[arg(long)]
    check: bool,
    /// Package name of the generated crate.
    #[arg(long, default_value = "hinfgen-generated")]
    crate_name: String,
    /// Where the arm files live (for the crate docs).
    #[arg(long, default_value = "design/arms")]
    arm_dir: String,
    /// Write a manifest that stands alone instead of inheriting hinfgen's workspace fields.
    #[arg(long)]
    standalone: bool,
    /// The command the banners name for regenerating the output.
    #[arg(long, default_value = "make generate")]
    regenerate: String,
    /// Also render the C ABI crate (src/), its C header and C++ wrapper (include/) into this
    /// directory; with --check, compare them too.
    #[arg(long, value_name = "DIR")]
    ffi_out: Option<PathBuf>,
    /// Render just this one IR file (for example a test fixture) to standard output.
    #[arg(long, value_name = "IR_FILE", conflicts_with = "check")]
    module: Option<PathBuf>,
    /// Also render the `hinfgen` entry crates, one per arm, into this folder (the project's is
    /// `runtime/entries`, beside `runtime/cli`).
    #[arg(long, value_name = "DIR", conflicts_with = "module")]
    entries: Option<PathBuf>,
    /// With --module: write the module's reviewable sections (as the snapshots cut it) into this
    /// directory as <module>__<section>.rs instead of printing it.
    #[arg(long, value_name = "DIR", requires = "module")]
    sections: Option<PathBuf>,
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    if let Some(path) = &cli.module {
        let display = path.to_string_lossy();
        let written =
            hinfgen_codegen::ir::load(path).map_err(render::RenderError::from).and_then(|ir| match &cli.sections {
                None => render::render_standalone_module(&ir, &display, &cli.regenerate).map(|code| print!("{code}")),
                Some(dir) => render::review_sections(&ir, &display, &cli.regenerate).and_then(|sections| {
                    let name = ir.module_name();
                    let files: std::collections::BTreeMap<_, _> = sections
                        .into_iter()
                        .map(|(section, text)| (PathBuf::from(format!("{name}__{section}.rs")), text))
                        .collect();
                    render::write_crate(dir, &files).map(|_| ())
                }),
            });
        return match written {
            Ok(()) => ExitCode::SUCCESS,
            Err(e) => {
                eprintln!("error: {e}");
                ExitCode::FAILURE
            }
        };
    }
    let display = cli.ir.to_string_lossy().trim_end_matches('/').to_owned();
    let spec = render::CrateSpec {
        crate_name: cli.crate_name.clone(),
        display_dir: display,
        arm_dir: cli.arm_dir.clone(),
        standalone: cli.standalone,
        regenerate: cli.regenerate.clone(),
    };
    // An interrupted commit of the IR (design/commit.py's protocol) is completed before it is
    // read; --check only reports it.
    if cli.check && commit::pending(&cli.ir) {
        eprintln!(
            "error: {}: holds an interrupted commit ({}); run `make` to complete it",
            cli.ir.display(),
            cli.ir.join(commit::STAGING).display()
        );
        return ExitCode::FAILURE;
    }
    if !cli.check {
        match commit::recover(&cli.ir) {
            Ok(true) => eprintln!("note: completed an interrupted commit in {}", cli.ir.display()),
            Ok(false) => {}
            Err(e) => {
                eprintln!("error: {e}");
                return ExitCode::FAILURE;
            }
        }
    }
    let to_generated = cli.entries.as_ref().map(|e| relative(e, &cli.out));
    let rendered = render::render_sets(&cli.ir, &spec, to_generated.as_deref()).and_then(|(files, entry_files)| {
        let ffi_files = match &cli.ffi_out {
            Some(_) => Some(ffi::render_ffi(&cli.ir, &cli.regenerate)?),
            None => None,
        };
        Ok((files, entry_files, ffi_files))
    });
    let (files, entry_files, ffi_files) = match rendered {
        Ok(files) => files,
        Err(e) => {
            eprintln!("error: {e}");
            eprintln!("note: nothing under {} was changed", cli.out.display());
            return ExitCode::FAILURE;
        }
    };
    // The generated crate, and the entries' and the FFI sets when asked for: (directory, files).
    let sets: Vec<(&PathBuf, &std::collections::BTreeMap<PathBuf, String>)> = std::iter::once((&cli.out, &files))
        .chain(cli.entries.as_ref().zip(entry_files.as_ref()))
        .chain(cli.ffi_out.as_ref().zip(ffi_files.as_ref()))
        .collect();
    if cli.check {
        let mut diffs = Vec::new();
        for (out, files) in &sets {
            diffs.extend(render::differences(out, files));
            if out.join(render::STAMP).is_file() {
                diffs.extend(commit::stamp_problems(out, render::STAMP));
            }
            if commit::pending(out) {
                diffs.push(format!("{} holds an interrupted commit", out.join(commit::STAGING).display()));
            }
        }
        if diffs.is_empty() {
            return ExitCode::SUCCESS;
        }
        for d in &diffs {
            eprintln!("stale: {d}");
        }
        let dirs: Vec<String> = sets.iter().map(|(out, _)| out.display().to_string()).collect();
        eprintln!(
            "error: {} out of date with the IR; run `{}` and commit the result",
            if dirs.len() == 1 { format!("{} is", dirs[0]) } else { format!("{} are", dirs.join(" or ")) },
            cli.regenerate
        );
        return ExitCode::FAILURE;
    }
    for (out, files) in &sets {
        match render::write_crate(out, files) {
            Ok(written) if written.is_empty() => println!("{}: up to date", out.display()),
            Ok(written) => written.iter().for_each(|path| println!("wrote {}", path.display())),
            Err(e) => {
                eprintln!("error: {e}");
                return ExitCode::FAILURE;
            }
        }
    }
    ExitCode::SUCCESS
}

/// The path from folder `from` to folder `to`, both given from the same place (`runtime/entries`
/// and `generated` give `../../generated`).
fn relative(from: &std::path::Path, to: &std::path::Path) -> String {
    use std::path::Component;
    let parts = |p: &std::path::Path| -> Vec<String> {
        p.components()
            .filter(|c| !matches!(c, Component::CurDir))
            .map(|c| c.as_os_str().to_string_lossy().into_owned())
            .collect()
    };
    let (from, to) = (parts(from), parts(to));
    let common = from.iter().zip(&to).take_while(|(a, b)| a == b).count();
    let mut out: Vec<String> = vec!["..".to_owned(); from.len() - common];
    out.extend(to[common..].iter().cloned());
    out.join("/")
}
