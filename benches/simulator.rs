//! The simulator's speed: one paper run (H∞, T_d + LuGre, 1 s at the default step) and the
//! paper's study of 10 runs of 1 s (both controllers of the paper on its five cases), and a
//! Monte Carlo robustness sweep of 200 plants.

use std::hint::black_box;
use std::path::Path;

use criterion::{Criterion, criterion_group, criterion_main};
use hinfgen::robustness::Uncertainty;
use hinfgen::sim::simulate;
use hinfgen::study::{self, Study};

type Paper = hinfgen::arm::Paper2link;

fn paper_study() -> Study<2> {
    let mut f = study::load(Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/design/studies/paper.toml"))).unwrap();
    f.horizon = 1.0;
    f.controllers.retain(|c| c.name != "hinf_designed"); // the paper's two controllers: 10 runs
    Study::new(f, "paper.toml").unwrap()
}

fn robustness_study(samples: usize) -> Study<2> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/design/studies/paper_robustness.toml");
    let mut f = study::load(Path::new(path)).unwrap();
    f.horizon = 1.0;
    f.controllers.retain(|c| c.name == "hinf_designed");
    f.cases.retain(|c| c.name == "td");
    f.uncertainty.as_mut().unwrap().samples = samples;
    Study::new(f, "paper_robustness.toml").unwrap()
}

fn bench(c: &mut Criterion) {
    let s = paper_study();
    let hinf = s.file.controllers.iter().find(|c| c.name == "hinf").unwrap().clone();
    let lugre = s.file.cases.iter().find(|c| c.name == "td_lugre").unwrap().clone();
    let plant = s.plant::<Paper>().unwrap();
    let params = plant.simulated().unwrap();
    let scenario =
        s.scenario::<Paper>(&hinf, &lugre, params, &s.plant_joints(&plant)).expect("the paper study's scenario");
    let mut g = c.benchmark_group("simulator");
    g.sample_size(20);
    g.bench_function("paper_run_1s_rk4_h1e-4", |b| {
        b.iter(|| simulate::<Paper, 2>(black_box(&scenario)).unwrap().steps);
    });
    g.sample_size(10);
    g.bench_function("paper_study_10_runs_1s", |b| b.iter(|| black_box(&s).run::<Paper>(|_| {}).unwrap().len()));
    // The robustness sweep: 200 plants of design/studies/paper_robustness.toml, one 1-s run each
    // (H∞ at r = 1e-6 under T_d), on every core.
    let sweep = robustness_study(200);
    let plan = Uncertainty::new::<Paper>(&sweep, sweep.file.uncertainty.as_ref().unwrap()).unwrap();
    let plant = sweep.plant::<Paper>().unwrap();
    g.bench_function("robustness_sweep_200_plants_1s", |b| {
        b.iter(|| plan.run::<Paper>(black_box(&sweep), &plant, &|| {}).runs.len());
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
