//! A study file into its report folder: the whole of `hinfgen study`, as one library call, so
//! that the CLI and the Python binding (`hinfgen.run_study`) write the same folder through the
//! same code.

use std::path::Path;

use hinfgen_sim::Arm;
use hinfgen_sim::dispatch::ArmVisitor;
use hinfgen_study::{self as study, Progress, RunOptions, Study};

use crate::{Entry, output};

/// Run the study file `file`, for its arm among `arms`, with the designs of the IR folder `ir`
/// and write its report folder `out` (report.md, figures, CSV), replaced as a whole. Returns the summary lines the
/// CLI prints (one per run, the battery's worst ratio, the report's path); the error is the
/// CLI's one-line message, without its `error: ` prefix.
pub fn run_study_to_folder(
    arms: &[&Entry],
    file: &Path,
    ir: &Path,
    out: &Path,
    options: &RunOptions,
    progress: &dyn Progress,
) -> Result<Vec<String>, String> {
    let f = study::load(file).map_err(|e| e.to_string())?;
    let arm = f.arm.clone();
    let path = file.display().to_string();
    let job = StudyJob { ir, file: f, path: path.clone(), out, options, progress };
    match crate::find(arms, &arm) {
        Some(e) => (e.study)(job),
        None => Err(format!("{path}: arm: unknown arm {arm:?}; generated arms are {}", crate::names(arms))),
    }
}

/// A study to run for one arm (see [`run_study_to_folder`]).
pub struct StudyJob<'a> {
    ir: &'a Path,
    file: study::StudyFile,
    path: String,
    out: &'a Path,
    options: &'a RunOptions,
    progress: &'a dyn Progress,
}

impl ArmVisitor for StudyJob<'_> {
    type Output = Result<Vec<String>, String>;
    fn visit<A: Arm<N>, const N: usize>(self) -> Self::Output {
        let design = study::read_design::<A, N>(self.ir).map_err(|e| e.to_string())?;
        let s = Study::<N>::new(self.file, &self.path).map_err(|e| e.to_string())?.with_design(design);
        output::check_out(self.out)?;
        let results = study::run_study::<A, N>(&s, self.options, self.progress).map_err(|e| e.to_string())?;
        output::write_folder(self.out, |dir| hinfgen_report::write_study::<A, N>(&s, &results, dir))?;
        let mut lines = Vec::new();
        if let Some(sweep) = &results.sweep {
            for r in &sweep.runs {
                let sum = r.summary();
                let p95: Vec<String> = sum.max_e.iter().map(|v| format!("{:.3e}", v[2])).collect();
                lines.push(format!(
                    "{:>14} {:>18}: p95 max|e| [{}], failed {:.1} %, saturated {:.1} %",
                    r.controller.name,
                    r.case.name,
                    p95.join(", "),
                    100.0 * sum.failed,
                    100.0 * sum.saturated
                ));
            }
        }
        for r in &results.runs {
            lines.push(format!("{:>14} {:>18}: {}", r.controller.name, r.case.name, study::rounded(&r.run.metrics, 4)));
        }
        let worst = results.battery.iter().max_by(|a, b| (a.ratio / a.gamma).total_cmp(&(b.ratio / b.gamma)));
        if let Some(worst) = worst {
            lines.push(format!(
                "battery: worst ratio/γ* = {:.3} ({}, {})",
                worst.ratio / worst.gamma,
                worst.law,
                worst.signal
            ));
        }
        lines.push(format!("wrote {}", self.out.join("report.md").display()));
        Ok(lines)
    }
}

/// The study job of arm `A`, for its [`Entry`].
pub(crate) fn visit_study<A: Arm<N>, const N: usize>(job: StudyJob<'_>) -> Result<Vec<String>, String> {
    job.visit::<A, N>()
}
