//! The functions every arm module must provide, with their port names and shapes.
//!
//! The hand-written `Arm` trait in the `hinfgen` crate is implemented for every generated arm
//! through `for_each_arm!`; checking the interface here turns a mismatch into a codegen error
//! that names the IR file, instead of a compile error in generated code.

use crate::ir::Ir;

/// (function, inputs, output) with shapes given as multiples of n: `V` = n-vector, `M` = n x n,
/// `S` = scalar.
const INTERFACE: &[(&str, &[&str], char)] = &[
    ("mass_matrix", &["q"], 'M'),
    ("coriolis_matrix", &["q", "qd"], 'M'),
    ("coriolis_vector", &["q", "qd"], 'V'),
    ("gravity", &["q"], 'V'),
    ("inverse_dynamics", &["q", "qd", "qdd"], 'V'),
    ("forward_dynamics", &["q", "qd", "tau"], 'V'),
    ("kinetic_energy", &["q", "qd"], 'S'),
    ("potential_energy", &["q"], 'S'),
];

const CONTROLLERS: &[(&str, &[&str])] = &[
    ("computed_torque", &["q", "qd", "q_ref", "qd_ref", "qdd_ref"]),
    ("hinf_auxiliary", &["q", "e", "ed"]),
    ("hinf_torque", &["q", "qd", "q_ref", "qd_ref", "qdd_ref"]),
];

const PARAMS: &[&str] = &["mass", "length", "com", "inertia"];

fn shape(kind: char, n: usize) -> [usize; 2] {
    match kind {
        'M' => [n, n],
        'S' => [1, 1],
        _ => [n, 1],
    }
}

fn expect(ir: &Ir, name: &str, inputs: &[&str], output: [usize; 2], n: usize) -> Result<(), String> {
    let f = ir.function(name).ok_or_else(|| format!("function {name} is missing"))?;
    let got: Vec<(&str, [usize; 2])> = f.inputs.iter().map(|p| (p.name.as_str(), p.shape)).collect();
    let want: Vec<(&str, [usize; 2])> = inputs.iter().map(|i| (*i, [n, 1])).collect();
    if got != want {
        return Err(format!("function {name} must take inputs {want:?}, has {got:?}"));
    }
    if f.outputs.len() != 1 || f.outputs[0].shape != output {
        return Err(format!("function {name} must have one output of shape {output:?}"));
    }
    Ok(())
}

/// Check that an arm IR provides the whole interface.
pub fn check(ir: &Ir) -> Result<(), String> {
    let n = ir.arm.as_ref().map_or(0, |a| a.n);
    for (name, inputs, kind) in INTERFACE {
        expect(ir, name, inputs, shape(*kind, n), n)?;
        let with_params: Vec<&str> = inputs.iter().chain(PARAMS).copied().collect();
        expect(ir, &format!("{name}_param"), &with_params, shape(*kind, n), n)?;
    }
    for (name, inputs) in CONTROLLERS {
        expect(ir, name, inputs, [n, 1], n)?;
    }
    Ok(())
}
