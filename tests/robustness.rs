//! The simulated plant apart from the controller's model (`[plant]`) and the Monte Carlo sweep
//! over an uncertain plant (`[uncertainty]`).

use std::path::Path;

use hinfgen::arm::{Panda, Paper2link};
use hinfgen::payload::{self, Payload};
use hinfgen::plant::{FrictionParams, LinkValue, PayloadFile, Plant, PlantFile};
use hinfgen::robustness::{
    DistributionKind, Outcome, ParameterFile, SweepRuns, Uncertainty, UncertaintyFile, percentiles,
};
use hinfgen::study::worst::{WorstCase, WorstCaseFile, WorstMetric};
use hinfgen::study::{self, Study};
use hinfgen::{Arm, ParamSet};

fn study_file(name: &str) -> study::StudyFile {
    study::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("design/studies").join(name)).expect("study file")
}

/// The robustness study, cut to `samples` samples of the T_d case over `horizon` seconds, its
/// move shortened to the first half of them (a study's trajectory ends within its horizon).
fn robustness_study(samples: usize, horizon: f64) -> Study<2> {
    let mut f = study_file("paper_robustness.toml");
    f.horizon = horizon;
    f.trajectory.tf = horizon / 2.0;
    f.cases.retain(|c| c.name == "td");
    if let Some(u) = &mut f.uncertainty {
        u.samples = samples;
    }
    let ir = Path::new(env!("CARGO_MANIFEST_DIR")).join("design/ir");
    let design = study::read_design::<Paper2link, 2>(&ir).expect("the paper arm's IR");
    Study::new(f, "design/studies/paper_robustness.toml").expect("valid study").with_design(design)
}

fn uncertainty(s: &Study<2>) -> Uncertainty<2> {
    Uncertainty::new::<Paper2link>(s, s.file.uncertainty.as_ref().unwrap()).expect("valid [uncertainty]")
}

#[test]
fn a_planar_payload_is_a_heavier_last_link() {
    // The paper arm's links are point masses at their tips, so a point payload at the tip of
    // link 2 is link 2 with the masses added.
    let file = PlantFile {
        payload: Some(PayloadFile { mass: 2.0, com: vec![4.0, 0.0, 0.0], inertia: None }),
        ..Default::default()
    };
    let plant = Plant::new(&file, Paper2link::NOMINAL, 2).unwrap();
    let with = plant.simulated().unwrap();
    let set = PlantFile {
        set: [("mass".to_owned(), vec![LinkValue::Scalar(10.0), LinkValue::Scalar(12.0)])].into_iter().collect(),
        ..Default::default()
    };
    let heavier = Plant::new(&set, Paper2link::NOMINAL, 2).unwrap().params;
    assert_eq!(with, heavier);
    // Halfway along link 2 the payload moves the centre of mass and adds inertia about it.
    let mid = Payload { mass: 10.0, com: [2.0, 0.0, 0.0], inertia: [0.0, 0.0, 0.5, 0.0, 0.0, 0.0] };
    let p = payload::attach_to(&Paper2link::NOMINAL, 2, &mid).unwrap();
    assert_eq!(p.mass[1], 20.0);
    assert!((p.com[1] - 3.0).abs() < 1e-15);
    assert!((p.inertia[1] - (0.5 + 10.0 * 1.0 + 10.0 * 1.0)).abs() < 1e-13, "{}", p.inertia[1]);
    let off = Payload { com: [4.0, 0.1, 0.0], ..mid };
    let (field, message) = payload::attach_to(&Paper2link::NOMINAL, 2, &off).unwrap_err();
    assert_eq!(field, "payload.com");
    assert!(message.contains("[x, 0, 0]"), "{message}");
}

#[test]
fn a_spatial_payload_through_the_parameter_blocks_equals_attach() {
    let load = Payload { mass: 1.5, com: [0.01, -0.02, 0.1], inertia: [1e-3, 2e-3, 3e-3, 1e-4, 0.0, -1e-4] };
    let generic = payload::attach_to(&Panda::NOMINAL, 7, &load).unwrap();
    assert_eq!(generic, payload::attach(&Panda::NOMINAL, &load));
}

#[test]
fn set_then_scale_and_their_errors() {
    let file = PlantFile {
        set: [("length".to_owned(), vec![LinkValue::Scalar(3.0), LinkValue::Scalar(5.0)])].into_iter().collect(),
        scale: [("length".to_owned(), vec![2.0, 1.0])].into_iter().collect(),
        ..Default::default()
    };
    let p = Plant::new(&file, Paper2link::NOMINAL, 2).unwrap().params;
    assert_eq!(p.length, [6.0, 5.0]);
    let err = |file: PlantFile| {
        let e = Plant::new(&file, Paper2link::NOMINAL, 2).unwrap_err();
        format!("{}: {}", e.field, e.message)
    };
    let set = |name: &str, v: Vec<LinkValue>| PlantFile {
        set: [(name.to_owned(), v)].into_iter().collect(),
        ..Default::default()
    };
    assert_eq!(
        err(set("mass", vec![LinkValue::Scalar(1.0), LinkValue::Scalar(-1.0)])),
        "set.mass[1]: a mass must be in [1e-6, 1e6] [kg], got -1e0"
    );
    assert_eq!(
        err(set("mass", vec![LinkValue::Scalar(1.0), LinkValue::Vector(vec![1.0, 2.0])])),
        "set.mass[1]: mass has 1 number(s) per link, got 2"
    );
    assert_eq!(err(set("mass", vec![LinkValue::Scalar(1.0)])), "set.mass: must list 2 values (one per link), got 1");
    assert!(err(set("colour", vec![])).starts_with("set.colour: unknown parameter; this arm has mass, length"));
    let payload = |mass: f64, com: Vec<f64>| PlantFile {
        payload: Some(PayloadFile { mass, com, inertia: None }),
        ..Default::default()
    };
    assert_eq!(err(payload(0.0, vec![0.0; 3])), "payload.mass: must be finite and > 0 [kg], got 0");
    assert_eq!(err(payload(1.0, vec![0.0; 2])), "payload.com: must be 3 finite numbers [m], x, y, z");
    let friction = PlantFile {
        friction: Some(FrictionParams { fc: Some(vec![1.0, 0.0]), ..Default::default() }),
        ..Default::default()
    };
    assert_eq!(err(friction), "friction.fc: values must be finite and > 0");
    // A URDF arm's inertia must stay positive definite.
    let mut bad = vec![LinkValue::Vector(vec![1.0, 1.0, 1.0, 0.0, 0.0, 0.0]); 7];
    bad[3] = LinkValue::Vector(vec![1.0, 1.0, 1.0, 2.0, 0.0, 0.0]);
    let e = Plant::new(&set("inertia", bad), Panda::NOMINAL, 7).unwrap_err();
    assert_eq!((e.field.as_str(), e.message.as_str()), ("set.inertia[3]", "the inertia must be positive definite"));
}

#[test]
fn plant_friction_replaces_the_studys_parameters() {
    let mut f = study_file("paper.toml");
    f.plant = Some(PlantFile {
        friction: Some(FrictionParams { fc: Some(vec![9.0, 8.0]), ..Default::default() }),
        ..Default::default()
    });
    let s = Study::<2>::new(f, "design/studies/paper.toml").unwrap();
    let plant = s.plant::<Paper2link>().unwrap();
    let joints = s.plant_joints(&plant);
    assert_eq!([joints[0].fc, joints[1].fc], [9.0, 8.0]);
    assert_eq!(joints[0].sigma0, s.joints()[0].sigma0);
    // The runs see it: more Coulomb friction, larger error.
    let max_e = |s: &Study<2>| {
        let runs = s.run::<Paper2link>(|_| {}).unwrap();
        let r = runs.iter().find(|r| r.controller.name == "ctc" && r.case.name == "td_coulomb").unwrap();
        r.run.metrics.max_e[1]
    };
    let plain = Study::<2>::new(study_file("paper.toml"), "design/studies/paper.toml").unwrap();
    assert!(max_e(&s) > 1.1 * max_e(&plain), "{} {}", max_e(&s), max_e(&plain));
}

#[test]
fn draws_follow_their_distributions() {
    let s = robustness_study(1, 0.1);
    let mut file = s.file.uncertainty.clone().unwrap();
    file.parameters.push(ParameterFile {
        name: "friction.fc".into(),
        links: vec![2],
        distribution: DistributionKind::Normal,
        spread: 0.1,
    });
    let u = Uncertainty::new::<Paper2link>(&s, &file).unwrap();
    let count = <<Paper2link as Arm<2>>::Params as ParamSet>::NAMES.len();
    let n = 20_000;
    let draws: Vec<_> = (0..n).map(|k| u.draw(k, count)).collect();
    let payload: Vec<f64> = draws.iter().map(|d| d.payload[0]).collect();
    let mass2: Vec<f64> = draws.iter().map(|d| d.params[0][1]).collect();
    let fc2: Vec<f64> = draws.iter().map(|d| d.friction[3][1]).collect();
    assert!(payload.iter().all(|x| (0.5..=1.5).contains(x)));
    assert!(mass2.iter().all(|x| (0.8..=1.2).contains(x)));
    assert!(fc2.iter().all(|x| (0.7..=1.3).contains(x)));
    assert!(draws.iter().all(|d| d.friction[3][0] == 1.0 && d.params[1] == [1.0, 1.0]));
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    let sd = |v: &[f64]| (v.iter().map(|x| (x - mean(v)).powi(2)).sum::<f64>() / v.len() as f64).sqrt();
    // Sampling error of the mean and standard deviation over 20 000 draws is below 1e-3 here.
    assert!((mean(&payload) - 1.0).abs() < 5e-3 && (sd(&payload) - 0.5 / 3f64.sqrt()).abs() < 5e-3);
    assert!((mean(&fc2) - 1.0).abs() < 3e-3 && (sd(&fc2) - 0.1).abs() < 3e-3, "{} {}", mean(&fc2), sd(&fc2));
    // Sample k's draw depends only on the seed and k.
    assert_eq!(u.draw(17, count), draws[17]);
    assert_ne!(draws[17], draws[18]);
}

#[test]
fn a_sweep_is_the_same_on_one_thread_and_on_many() {
    let s = robustness_study(6, 0.3);
    let u = uncertainty(&s);
    let plant = s.plant::<Paper2link>().unwrap();
    let on = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        pool.install(|| u.run::<Paper2link>(&s, &plant, &|| {}))
    };
    let (one, many) = (on(1), on(3));
    assert_eq!(one.draws, many.draws);
    for (a, b) in one.runs.iter().zip(&many.runs) {
        assert_eq!(a.outcomes, b.outcomes);
    }
    assert_eq!(one.runs.len(), 4);
    assert_eq!(one.runs[0].outcomes.len(), 6);
}

#[test]
fn a_sample_at_unit_factors_is_the_study_run() {
    // A spread of 1e-12 leaves every factor at 1 to within 1e-12: the sweep's plant and the
    // study's runs must then agree to the same order.
    let mut s = robustness_study(2, 0.5);
    if let Some(u) = &mut s.file.uncertainty {
        u.parameters.iter_mut().for_each(|p| p.spread = 1e-12);
    }
    let sweep = uncertainty(&s).run::<Paper2link>(&s, &s.plant::<Paper2link>().unwrap(), &|| {});
    let runs = s.run::<Paper2link>(|_| {}).unwrap();
    for (r, m) in sweep.runs.iter().zip(&runs) {
        assert_eq!(r.controller.name, m.controller.name);
        let Outcome::Finished { max_e, .. } = &r.outcomes[0] else { panic!("{:?}", r.outcomes[0]) };
        for (j, (a, b)) in max_e.iter().zip(&m.run.metrics.max_e).enumerate() {
            let rel = (a - b).abs() / b;
            assert!(rel < 1e-9, "{} joint {}: {rel:e}", r.controller.name, j + 1);
        }
    }
}

#[test]
fn nearest_rank_percentiles_and_the_summary() {
    let mut v: Vec<f64> = (1..=10).rev().map(f64::from).collect();
    assert_eq!(percentiles(&mut v, &[10.0, 50.0, 90.0, 95.0, 100.0]), vec![1.0, 5.0, 9.0, 10.0, 10.0]);
    assert!(percentiles(&mut [], &[50.0])[0].is_nan());
    let s = robustness_study(1, 0.1);
    let finished = |e: f64, saturated: bool| Outcome::Finished { max_e: [e, 2.0 * e], l2_e: [e, e], saturated };
    let runs = SweepRuns::<2> {
        controller: s.file.controllers[0].clone(),
        case: s.file.cases[0].clone(),
        outcomes: vec![
            finished(1.0, false),
            finished(3.0, true),
            Outcome::Failed("diverged".into()),
            finished(2.0, false),
        ],
    };
    let sum = runs.summary();
    assert_eq!(sum.failed, 0.25);
    assert_eq!(sum.saturated, 0.25);
    assert_eq!((sum.worst, sum.worst_failure.as_deref()), (2, Some("diverged")));
    assert_eq!(sum.max_e[1], vec![4.0, 6.0, 6.0, 6.0, 6.0]);
    let ok = SweepRuns::<2> {
        outcomes: runs.outcomes.iter().filter(|o| matches!(o, Outcome::Finished { .. })).cloned().collect(),
        ..runs
    };
    assert_eq!(ok.summary().worst, 1);
}

#[test]
fn uncertainty_errors_name_the_field() {
    let s = robustness_study(1, 0.1);
    let base = s.file.uncertainty.clone().unwrap();
    let check = |edit: &dyn Fn(&mut UncertaintyFile), want: &str| {
        let mut f = base.clone();
        edit(&mut f);
        let e = Uncertainty::new::<Paper2link>(&s, &f).err().expect("an error").to_string();
        assert!(e.contains(want), "{e}\nwanted: {want}");
    };
    check(&|f| f.samples = 0, "uncertainty.samples: must be 1 to 1000000, got 0");
    check(
        &|f| f.controllers = vec!["pid".into()],
        "uncertainty.controllers: unknown name \"pid\"; the study has ctc, hinf",
    );
    check(&|f| f.cases = vec!["wind".into()], "uncertainty.cases: unknown name \"wind\"; the study has td");
    check(
        &|f| f.parameters[1].name = "colour".into(),
        "uncertainty.parameters[1].name: unknown parameter \"colour\"; allowed: mass, length, com, inertia, armature, payload.mass",
    );
    check(
        &|f| f.parameters[1].name = "friction.mu".into(),
        "uncertainty.parameters[1].name: unknown friction parameter; allowed: sigma0",
    );
    check(&|f| f.parameters[1].links = vec![3], "uncertainty.parameters[1].links: link 3 is not in 1..=2");
    check(&|f| f.parameters[0].links = vec![1], "uncertainty.parameters[0].links: a payload has no links");
    check(&|f| f.parameters[1].spread = 1.0, "uncertainty.parameters[1].spread: must be > 0 and < 1");
    check(
        &|f| {
            f.parameters[1].distribution = DistributionKind::Normal;
            f.parameters[1].spread = 0.4;
        },
        "uncertainty.parameters[1].spread: must be > 0 and < 1/3",
    );
    check(&|f| f.parameters.push(f.parameters[1].clone()), "uncertainty.parameters[2].name: mass is already uncertain");
    check(&|f| f.parameters.clear(), "uncertainty.parameters: must list at least one uncertain parameter");
    let mut no_payload = study_file("paper_robustness.toml");
    no_payload.plant = None;
    let s = Study::<2>::new(no_payload, "design/studies/paper_robustness.toml").unwrap();
    let e = Uncertainty::new::<Paper2link>(&s, &base).err().unwrap().to_string();
    assert!(e.contains("uncertainty.parameters[0].name: payload.mass needs a [plant.payload] table"), "{e}");
}

#[test]
fn metrics_without_samples_are_the_metrics_of_the_full_run() {
    let s = Study::<2>::new(study_file("paper.toml"), "design/studies/paper.toml").unwrap();
    let plant = s.plant::<Paper2link>().unwrap();
    let params = plant.simulated().unwrap();
    for c in &s.file.controllers {
        for case in &s.file.cases {
            let scenario = s.scenario::<Paper2link>(c, case, params, &s.plant_joints(&plant)).unwrap();
            let full = hinfgen::sim::simulate::<Paper2link, 2>(&scenario).unwrap();
            let (metrics, steps) = hinfgen::sim::simulate_metrics::<Paper2link, 2>(&scenario).unwrap();
            assert_eq!((metrics, steps), (full.metrics, full.steps), "{}/{}", c.name, case.name);
        }
    }
}

/// The shipped robustness study, full length, cut to the controllers and cases `pairs` names,
/// with `samples` samples.
fn shipped_robustness(controllers: &[&str], cases: &[&str], samples: usize) -> Study<2> {
    let mut f = study_file("paper_robustness.toml");
    let u = f.uncertainty.as_mut().unwrap();
    u.samples = samples;
    u.controllers = controllers.iter().map(|c| (*c).to_owned()).collect();
    u.cases = cases.iter().map(|c| (*c).to_owned()).collect();
    let ir = Path::new(env!("CARGO_MANIFEST_DIR")).join("design/ir");
    let design = study::read_design::<Paper2link, 2>(&ir).expect("the paper arm's IR");
    Study::new(f, "design/studies/paper_robustness.toml").expect("valid study").with_design(design)
}

fn worst_of(s: &Study<2>) -> Vec<WorstCase<2>> {
    let options = study::RunOptions { battery: false, ..Default::default() };
    study::run_study::<Paper2link, 2>(s, &options, &study::Quiet).expect("the study runs").worst
}

/// The shipped study's search (its budget below the sweep's 1000 samples) finds a plant worse
/// than the worst of the 1000 samples, on a corner of the box the sweep did not reach.
#[test]
fn the_search_beats_the_monte_carlo_maximum_in_fewer_simulations() {
    let file = study_file("paper_robustness.toml");
    let u = file.uncertainty.as_ref().unwrap();
    let w = u.worst_case.as_ref().expect("the shipped study searches the worst plant");
    assert_eq!(u.samples, 1000);
    assert!(w.budget < 1000.0, "{}", w.budget);
    // The pair whose worst corner the sweep misses most: computed torque knowing the nominal
    // payload, under T_d.
    let full = worst_of(&shipped_robustness(&["ctc_payload"], &["td"], 1000));
    let [found] = &full[..] else { panic!("{full:?}") };
    assert!(found.skipped.is_none(), "{:?}", found.skipped);
    assert!(found.simulations <= w.budget as usize && found.simulations < 1000, "{}", found.simulations);
    assert!(found.found > 1.05 * found.monte_carlo, "{} against {}", found.found, found.monte_carlo);
    assert!(matches!(found.outcome, Outcome::Finished { .. }));
    let corner = [0.5, 1.2, 0.8];
    assert!(found.factors.iter().zip(corner).all(|((_, x), c)| *x == c), "{:?}", found.factors);
    // The curve starts at the sweep's maximum, never falls, and ends at the plant found.
    assert_eq!(found.convergence[0], (0, found.monte_carlo));
    assert!(found.convergence.windows(2).all(|p| p[1].0 > p[0].0 && p[1].1 >= p[0].1));
    assert_eq!(found.convergence.last().map(|c| c.1), Some(found.found));
}

/// The search keeps to the box, and finds the same plant on one thread and on many.
#[test]
fn the_search_keeps_to_the_box_and_is_reproducible() {
    let mut s = robustness_study(4, 0.3);
    let u = s.file.uncertainty.as_mut().unwrap();
    u.worst_case = Some(WorstCaseFile { metric: WorstMetric::L2E, budget: 30.0 });
    u.controllers = vec!["hinf".into()];
    let on = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        pool.install(|| worst_of(&s))
    };
    let (one, many) = (on(1), on(3));
    assert_eq!(one.len(), 1);
    let (a, b) = (&one[0], &many[0]);
    assert_eq!((&a.factors, a.found, &a.convergence, &a.outcome), (&b.factors, b.found, &b.convergence, &b.outcome));
    assert!(a.simulations <= 30 && a.found >= a.monte_carlo);
    let Outcome::Finished { l2_e, .. } = &a.outcome else { panic!("{:?}", a.outcome) };
    assert_eq!(a.found, (l2_e[0] * l2_e[0] + l2_e[1] * l2_e[1]).sqrt());
    let bounds = [("payload.mass", 0.5, 1.5), ("mass[1]", 0.8, 1.2), ("mass[2]", 0.8, 1.2)];
    for ((name, x), (want, lo, hi)) in a.factors.iter().zip(bounds) {
        assert_eq!(name, want);
        assert!((lo..=hi).contains(x), "{name} = {x}");
    }
}

#[test]
fn worst_case_errors_name_the_field_and_what_is_allowed() {
    let s = robustness_study(1, 0.1);
    let base = s.file.uncertainty.clone().unwrap();
    let check = |edit: &dyn Fn(&mut UncertaintyFile), want: &str| {
        let mut f = base.clone();
        edit(&mut f);
        let e = Uncertainty::new::<Paper2link>(&s, &f).err().expect("an error").to_string();
        assert_eq!(e, format!("design/studies/paper_robustness.toml: {want}"));
    };
    let with = |budget: f64| Some(WorstCaseFile { metric: WorstMetric::MaxAbsE, budget });
    for (budget, shown) in [(0.0, "0"), (1.5, "1.5"), (-3.0, "-3"), (1e6, "1000000")] {
        check(
            &|f| f.worst_case = with(budget),
            &format!(
                "uncertainty.worst_case.budget: must be a whole number of simulations per controller and case, 1 to \
                 100000, got {shown}"
            ),
        );
    }
    check(
        &|f| {
            f.worst_case = with(10.0);
            f.samples = 0;
        },
        "uncertainty.samples: must be 1 to 1000000, got 0; worst_case starts from the sweep's worst sample, so it \
         needs the sweep",
    );
    // What the schema refuses, through the file: one line naming the line, the key and the names allowed.
    let parse = |table: &str| {
        let text =
            std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("design/studies/paper_robustness.toml"))
                .unwrap()
                .replace("worst_case = { metric = \"max_abs_e\", budget = 120 }", table);
        let path = std::env::temp_dir().join(format!("hinfgen-worst-{}.toml", std::process::id()));
        std::fs::write(&path, text).unwrap();
        let e = study::load(&path).err().map(|e| e.to_string()).unwrap_or_default();
        std::fs::remove_file(&path).unwrap();
        assert!(!e.contains('\n'), "{e}");
        e
    };
    let e = parse("worst_case = { metric = \"peak\", budget = 10 }");
    assert!(e.contains("unknown variant `peak`, expected one of `max_abs_e`, `l2_e`, `ratio`"), "{e}");
    assert!(e.contains("(in `worst_case = { metric = \"peak\", budget = 10 }`)"), "{e}");
    let e = parse("worst_case = { metric = \"ratio\" }");
    assert!(e.contains("missing field `budget`"), "{e}");
    let e = parse("worst_case = { metric = \"ratio\", budget = 10, seed = 1 }");
    assert!(e.contains("unknown field `seed`, expected `metric` or `budget`"), "{e}");
    let e = parse("worst_case = { metric = \"ratio\", budget = \"ten\" }");
    assert!(e.contains("invalid type: string \"ten\", expected f64"), "{e}");
}

/// The ratio is max |e| relative to the study plant's run; where that run tracks to round-off
/// (computed torque knowing the payload, without disturbance) the search says why it did not run.
#[test]
fn the_ratio_is_relative_to_the_study_plant_and_undefined_without_an_error() {
    let mut s = shipped_robustness(&["ctc_payload"], &["nominal", "td"], 2);
    s.file.uncertainty.as_mut().unwrap().worst_case = Some(WorstCaseFile { metric: WorstMetric::Ratio, budget: 8.0 });
    let s = Study::new(s.file.clone(), "design/studies/paper_robustness.toml").unwrap().with_design(
        study::read_design::<Paper2link, 2>(&Path::new(env!("CARGO_MANIFEST_DIR")).join("design/ir")).unwrap(),
    );
    let w = worst_of(&s);
    assert_eq!(w.len(), 2);
    assert!(w[0].skipped.as_deref().is_some_and(|m| m.contains("a ratio to it is undefined")), "{:?}", w[0].skipped);
    assert_eq!(w[0].simulations, 0);
    // Two samples and a swarm of 8: six seeded draws fill it, and no generation fits the rest.
    assert!(w[1].skipped.is_none() && w[1].found > 1.0 && w[1].simulations == 6, "{:?}", w[1]);
    let Outcome::Finished { max_e, .. } = &w[1].outcome else { panic!() };
    let runs = s.run::<Paper2link>(|_| {}).unwrap();
    let nominal = runs.iter().find(|r| r.controller.name == "ctc_payload" && r.case.name == "td").unwrap();
    let peak = |v: &[f64; 2]| v[0].max(v[1]);
    assert_eq!(w[1].found, peak(max_e) / peak(&nominal.run.metrics.max_e));
}
