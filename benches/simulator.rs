//! The simulator's speed: one paper run (H∞, T_d + LuGre, 1 s at the default step) and the
//! paper's study of 10 runs of 1 s (both controllers of the paper on its five cases).

use std::hint::black_box;
use std::path::Path;

use criterion::{Criterion, criterion_group, criterion_main};
use hinfgen::sim::simulate;
use hinfgen::study::{self, Study};

type Paper = hinfgen::arm::Paper2link;

fn paper_study() -> Study<2> {
    let mut f = study::load(Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/design/studies/paper.toml"))).unwrap();
    f.horizon = 1.0;
    f.controllers.retain(|c| c.name != "hinf_designed"); // the paper's two controllers: 10 runs
    Study::new(f, "paper.toml").unwrap()
}

fn bench(c: &mut Criterion) {
    let s = paper_study();
    let hinf = s.file.controllers.iter().find(|c| c.name == "hinf").unwrap().clone();
    let lugre = s.file.cases.iter().find(|c| c.name == "td_lugre").unwrap().clone();
    let scenario = s.scenario::<Paper>(&hinf, &lugre, s.plant::<Paper>().unwrap());
    let mut g = c.benchmark_group("simulator");
    g.sample_size(20);
    g.bench_function("paper_run_1s_rk4_h1e-4", |b| {
        b.iter(|| simulate::<Paper, 2>(black_box(&scenario)).unwrap().steps);
    });
    g.sample_size(10);
    g.bench_function("paper_study_10_runs_1s", |b| b.iter(|| black_box(&s).run::<Paper>(|_| {}).unwrap().len()));
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
