//! The printer-coverage fixture, compiled, against the values CasADi computed for it: checks
//! the Rust spelling of every op (argument order included).

#[path = "fixtures/printer_coverage.rs"]
#[allow(clippy::approx_constant, clippy::assign_op_pattern)]
mod printer_coverage;

use serde::Deserialize;

#[derive(Deserialize)]
struct Refs {
    samples: Vec<Sample>,
}

#[derive(Deserialize)]
struct Sample {
    x: Vec<f64>,
    y: Vec<f64>,
    ops: Vec<f64>,
    yt: Vec<f64>,
    total: Vec<f64>,
}

/// Relative tolerance per element, against max(|expected|, 1).
const RTOL: f64 = 1e-14;

fn close(what: &str, got: &[f64], want: &[f64]) {
    assert_eq!(got.len(), want.len(), "{what}: length");
    for (i, (g, w)) in got.iter().zip(want).enumerate() {
        assert!((g - w).abs() <= RTOL * w.abs().max(1.0), "{what}[{i}]: got {g:e}, CasADi {w:e}");
    }
}

#[test]
fn every_op_matches_casadi() {
    let text = include_str!("fixtures/printer_coverage.reference.json");
    let refs: Refs = serde_json::from_str(text).expect("reference JSON");
    assert!(!refs.samples.is_empty());
    for s in &refs.samples {
        let x = [s.x[0], s.x[1], s.x[2]];
        // column-major [y00, y10, y01, y11] -> row-major
        let y = [[s.y[0], s.y[2]], [s.y[1], s.y[3]]];
        let (ops, yt, total) = printer_coverage::coverage(&x, &y);
        close("ops", &ops, &s.ops);
        close("yt", &[yt[0][0], yt[1][0], yt[0][1], yt[1][1]], &s.yt);
        close("total", &[total], &s.total);
    }
}
