//! The `hinfgen` command line: run the paper's study, single runs, and model evaluations, over
//! every arm compiled in (each arm's commands are compiled in its own crate of `runtime/entries`).

fn main() -> std::process::ExitCode {
    hinfgen_cli::main(hinfgen_entries::ARMS)
}
