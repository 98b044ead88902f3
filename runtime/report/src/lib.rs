//! hinfgen-report: the study report. report.md, rendered by askama from `templates/report.md`
//! over the typed [`ReportView`], the figures (SVG and PNG, via plotters) and the CSV time series
//! of every run.
//!
//! Every number in the report is computed from the runs, the battery and the arm's generated
//! functions (`hinfgen_sim::analysis`); nothing in this crate is particular to one arm or paper.
//! Commentary particular to a study lives in the notes file its study file names
//! (`notes = "paper.notes.md"`, relative to the study file), which the report includes as its
//! "Notes" section.
//!
//! # Placeholders in notes
//!
//! A notes file is markdown. `{{key}}` is replaced by a computed value, `{{a / b}}` by the ratio
//! of two; an unknown key, or an unclosed `{{`, is an error naming the notes file, the line and
//! the key, and nothing is written. A key the study defines but this run did not compute (the
//! battery's under `--no-battery`) prints as "–". Values print with 4 significant digits (plain decimals from
//! 0.01 to 1e5, scientific otherwise). Keys (joints `j` count from 1):
//!
//! - `<controller>.<case>.max_e<j>`, `.l2_e<j>`, `.norm<j>` (discrete norm), `.e_end<j>` (|e| at
//!   the horizon), `.peak_tau<j>`, `.peak_u<j>`, `.ratio` (‖z‖/‖w‖, runs with w ≠ 0),
//!   `.aux_ratio` (‖u‖/‖M(K_p e + K_v ė)‖, H∞ runs), `.peak_friction<j>` (friction cases);
//! - `<controller>.<case>.f32_max_e_diff`, `.f32_rms_e_diff` (max |e| and RMS ‖e‖ of a
//!   `precision = "f32"` controller less its f64 twin's [rad]), `.f32_max_dq`, `.f32_max_dtau`
//!   (the largest ‖q_f32 − q_f64‖∞ [rad] and ‖τ_f32 − τ_f64‖∞ [N m] at the same time);
//! - `<controller>.steady_e<j>` (equilibrium error at q_f under T_d), `.slowest_pole`,
//!   `.slowest_time` (−1/Re of the slowest pole [s]), `.fastest_pole`, `.r` (H∞ controllers);
//! - `certificate.<k>.gamma`, `.worst_ratio`, `.margin`, `.u_share_pct`, `.frozen_gain`,
//!   `.tightness` for the k-th law of the battery table (0: computed torque, then each
//!   `battery.r` in order);
//! - `mass.eig_min`, `mass.eig_max` (eigenvalues of M(q) along the reference);
//! - `friction.fc<j>`, `friction.sigma0<j>`, `friction.fc_over_sigma0<j>`, `stroke<j>`
//!   (max − min of q_ref [rad]);
//! - `study.horizon`, `study.step`, `study.norm_sampling`;
//! - with an `[uncertainty]` sweep, per swept controller and case:
//!   `sweep.<controller>.<case>.max_e<j>.<p>` and `.l2_e<j>.<p>` with `<p>` one of p50, p90, p95,
//!   p99, max (the robustness section's percentiles), `.failed_pct`, `.saturated_pct`;
//! - with a `worst_case` search, per swept controller and case: `worst.<controller>.<case>.found`
//!   (the worst plant's metric), `.monte_carlo` (the sweep's maximum of it), `.found_at` and
//!   `.simulations` (the simulations run when the best was reached, and in all).
//!
//! # Sections
//!
//! Each section of report.md is one file of [`sections`], in the order of [`sections::list`];
//! `templates/report.md` loops over them. Modules, each importing only those listed before it,
//! `hinfgen-sim` and `hinfgen-study`: [`doc`] (the document model and number format), [`plot`],
//! [`notes`], `figures`, [`part`] (what a section reads and gives), [`sections`].
//!
//! # Extension point
//!
//! [`write_with`] takes extra [`Section`]s (a title, markdown and [`Figure`]s that the report
//! draws), rendered after the built-in sections and before the notes; [`write`] is `write_with`
//! with none.

pub mod doc;
mod figures;
pub mod notes;
pub mod part;
pub mod plot;
pub mod sections;

use std::path::Path;

use askama::Template;

use hinfgen_sim::{Arm, Sample, simulate};
use hinfgen_study::{BatteryResult, RunResult, Study, StudyResults};

pub use doc::{Figure, Panel, Section, Series, Table, num};
pub use notes::{Values, notes_path, resolve_notes};
use part::{Block, Input, Part};
pub use plot::{draw_figure, tick_label};

/// A figure's entry in the report's list.
pub struct FigureLink {
    /// File stem under figures/.
    pub stem: String,
    /// Caption.
    pub title: String,
}

/// Everything report.md shows, computed and formatted: the template only loops and inserts.
#[derive(Template)]
#[template(path = "report.md", escape = "none")]
pub struct ReportView {
    /// The study file.
    pub study: String,
    /// The arm.
    pub arm: String,
    /// The sections, in order.
    pub parts: Vec<Part>,
    /// Every figure.
    pub figures: Vec<FigureLink>,
}

/// Write the whole report into `out`.
pub fn write<A: Arm<N>, const N: usize>(
    study: &Study<N>,
    runs: &[RunResult<N>],
    battery: &[BatteryResult],
    out: &Path,
) -> Result<(), String> {
    write_with::<A, N>(study, runs, battery, Vec::new(), out)
}

/// Write the report of [`hinfgen_study::run_study`]'s results into `out`: the runs, the battery
/// and, when it ran, the Monte Carlo robustness section.
pub fn write_study<A: Arm<N>, const N: usize>(
    study: &Study<N>,
    results: &StudyResults<N>,
    out: &Path,
) -> Result<(), String> {
    render::<A, N>(study, &results.runs, &results.battery, results.sweep.as_ref(), &results.worst, Vec::new(), out)
}

/// [`write`] with extra sections after the built-in ones: their markdown goes into report.md and
/// their figures into figures/. Everything is computed and rendered before the first file is
/// written, so a bad notes file writes nothing.
pub fn write_with<A: Arm<N>, const N: usize>(
    study: &Study<N>,
    runs: &[RunResult<N>],
    battery: &[BatteryResult],
    sections: Vec<Section>,
    out: &Path,
) -> Result<(), String> {
    render::<A, N>(study, runs, battery, None, &[], sections, out)
}

/// Compute every section, render report.md, then write it, the CSV and the figures.
fn render<A: Arm<N>, const N: usize>(
    study: &Study<N>,
    runs: &[RunResult<N>],
    battery: &[BatteryResult],
    sweep: Option<&hinfgen_study::sweep::Sweep<N>>,
    worst: &[hinfgen_study::worst::WorstCase<N>],
    extra: Vec<Section>,
    out: &Path,
) -> Result<(), String> {
    if runs.is_empty() {
        return Err(format!("{}: no runs to report", study.path));
    }
    // The simulated plant's parameters and friction, as the study's runs use them.
    let (plant, joints) = study.simulated::<A>().map_err(|e| e.to_string())?;
    let input = Input::<A, N> { study, runs, battery, sweep, worst, extra, plant, joints };
    let mut values = Values::new();
    let mut parts = Vec::new();
    for section in sections::list::<A, N>() {
        parts.extend(section(&input, &mut values)?);
    }
    let figures: Vec<Figure> = parts.iter_mut().flat_map(|p| std::mem::take(&mut p.figures)).collect();
    let view = ReportView {
        study: study.path.clone(),
        arm: study.file.arm.clone(),
        parts,
        figures: figures.iter().map(|f| FigureLink { stem: f.stem.clone(), title: f.title.clone() }).collect(),
    };
    let rendered = view.render().map_err(|e| format!("report template: {e}"))?;
    // Sections the study leaves out leave their blank lines behind: one blank line between blocks.
    let mut md = String::with_capacity(rendered.len());
    let mut blank = false;
    for line in rendered.lines() {
        let empty = line.trim().is_empty();
        if !(empty && blank) {
            md.push_str(line);
            md.push('\n');
        }
        blank = empty;
    }

    let io = |e: std::io::Error, p: &Path| format!("{}: {e}", p.display());
    let csv_dir = out.join("csv");
    let fig_dir = out.join("figures");
    for d in [out, &csv_dir, &fig_dir] {
        std::fs::create_dir_all(d).map_err(|e| io(e, d))?;
    }
    write_csv::<A, N>(study, runs, &csv_dir)?;
    for f in &figures {
        draw_figure(&fig_dir, f)?;
    }
    let p = out.join("report.md");
    std::fs::write(&p, md).map_err(|e| io(e, &p))
}

/// The CSV time series of every run, one file `<controller>_<case>.csv` each, into `dir`.
fn write_csv<A: Arm<N>, const N: usize>(study: &Study<N>, runs: &[RunResult<N>], csv_dir: &Path) -> Result<(), String> {
    let io = |e: std::io::Error, p: &Path| format!("{}: {e}", p.display());
    for r in runs {
        let p = csv_dir.join(format!("{}_{}.csv", r.controller.name, r.case.name));
        let mut f = std::io::BufWriter::new(std::fs::File::create(&p).map_err(|e| io(e, &p))?);
        // One row per norm-sampling period keeps the files readable (1 kHz for the paper study).
        let every = (study.file.norm_sampling / study.file.step).round().max(1.0) as usize;
        let rows: Vec<Sample<N>> = r.run.samples.iter().step_by(every).copied().collect();
        simulate::write_csv(&rows, &hinfgen_sim::arm::joint_names::<A, N>(), &mut f).map_err(|e| io(e, &p))?;
    }
    Ok(())
}

/// The runs' CSV time series (csv/) and figures (figures/) into `out`, without a report: what
/// `hinfgen run --sample` and `--worst` write for the plants they run again.
pub fn write_runs<A: Arm<N>, const N: usize>(
    study: &Study<N>,
    runs: &[RunResult<N>],
    out: &Path,
) -> Result<(), String> {
    if runs.is_empty() {
        return Err(format!("{}: no runs to write", study.path));
    }
    let io = |e: std::io::Error, p: &Path| format!("{}: {e}", p.display());
    let (csv_dir, fig_dir) = (out.join("csv"), out.join("figures"));
    for d in [out, &csv_dir, &fig_dir] {
        std::fs::create_dir_all(d).map_err(|e| io(e, d))?;
    }
    write_csv::<A, N>(study, runs, &csv_dir)?;
    for f in &figures::runs::<A, N>(study, runs) {
        draw_figure(&fig_dir, f)?;
    }
    Ok(())
}
