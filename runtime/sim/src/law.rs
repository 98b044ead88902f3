//! The control laws: the one place that knows each law's label, certified bound γ*, weight and
//! command. The simulator, the study, the report, the analysis and the CLI ask a [`Law`]; none
//! of them matches on its variants.
//!
//! Both laws are the generated functions of the [`Arm`] trait, run with a [`ControllerDesign`]
//! (the gains are runtime arguments): computed torque is eq. (7) of "Tracking control of robots
//! using Global H∞ robust control", and the H∞ law is eq. (9), computed torque plus the
//! generated auxiliary input u at the law's weight r (docs/hinf.md derives it). A design whose
//! model knows a payload runs the same two laws on the arm's `_param` functions with the payload
//! attached: τ_ctc = ID(q, q̇, q̈_ref + K_v ė + K_p e) and u = (1/r) M(q)⁻¹ (P₂₁ e + P₂₂ ė).
//! A law computes its command in a [`Precision`]: the generated f64 functions, or the arm
//! crate's single-precision ones ([`Arm::SINGLE`]), the code a microcontroller runs.

use crate::arm::{Arm, Design};
use crate::controller::ControllerDesign;
use crate::trajectory::Reference;

/// The arithmetic a controller computes its command in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Precision {
    /// The arm's generated f64 functions.
    #[default]
    F64,
    /// The arm crate's single-precision functions ([`Arm::SINGLE`], its module `single`), as a
    /// microcontroller runs them: the inputs rounded once to f32, every operation in f32, the
    /// torque widened exactly to f64 for the plant.
    F32,
}

impl Precision {
    /// Its name in study files and reports: "f64", "f32".
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Precision::F64 => "f64",
            Precision::F32 => "f32",
        }
    }

    /// Why arm `A` cannot run `law` in this precision with design `d`; `None` if it can. The
    /// single-precision laws are the arm's own model's: a design with a known payload runs in
    /// f64 only, and the arm crate must be compiled with its cargo feature `f32`.
    #[must_use]
    pub fn unavailable<A: Arm<N>, const N: usize>(self, law: Law, d: &ControllerDesign<N>) -> Option<String> {
        match self {
            Precision::F64 => None,
            Precision::F32 if d.payload.is_some() => Some(
                "f32 runs the arm's generated single-precision laws, on the arm's own model; a controller with a \
                 known payload runs in f64 only"
                    .to_owned(),
            ),
            Precision::F32 => law.single_names().iter().find(|name| single::<A, N>(name).is_none()).map(|name| {
                format!(
                    "f32: this program is compiled without arm {}'s single-precision `{name}` (its arm crate's cargo \
                     feature `f32`)",
                    A::NAME
                )
            }),
        }
    }
}

/// Arm `A`'s single-precision function `name`, if its crate is compiled with them.
fn single<A: Arm<N>, const N: usize>(name: &str) -> Option<&'static crate::arm::Function> {
    A::SINGLE.iter().find(|f| f.name == name)
}

/// Calls the single-precision function `name` of arm `A` at (q, q̇, q_ref, q̇_ref, q̈_ref, e, ė)
/// with design `g` at weight `r`, each input as its flat column-major port; the output widened.
#[allow(clippy::too_many_arguments)]
fn call_single<A: Arm<N>, const N: usize>(
    name: &str,
    g: &Design<N>,
    r: f64,
    q: &[f64; N],
    qd: &[f64; N],
    reference: &Reference<N>,
    e: &[f64; N],
    ed: &[f64; N],
) -> [f64; N] {
    let f = single::<A, N>(name)
        .unwrap_or_else(|| panic!("arm {} is compiled without its single-precision `{name}`", A::NAME));
    let columns = |m: &[[f64; N]; N]| -> Vec<f64> { (0..N * N).map(|k| m[k % N][k / N]).collect() };
    let (kp, kv, p21, p22) = (columns(&g.kp), columns(&g.kv), columns(&g.p21), columns(&g.p22));
    let weight = [r];
    let inputs: Vec<&[f64]> = f
        .inputs
        .iter()
        .map(|port| match *port {
            "q" => q.as_slice(),
            "qd" => qd.as_slice(),
            "q_ref" => reference.q.as_slice(),
            "qd_ref" => reference.qd.as_slice(),
            "qdd_ref" => reference.qdd.as_slice(),
            "e" => e.as_slice(),
            "ed" => ed.as_slice(),
            "kp" => kp.as_slice(),
            "kv" => kv.as_slice(),
            "p21" => p21.as_slice(),
            "p22" => p22.as_slice(),
            "r" => weight.as_slice(),
            other => panic!("{}'s single-precision `{name}` takes an input `{other}` no law gives", A::NAME),
        })
        .collect();
    let mut out = [0.0; N];
    (f.call)(&inputs, &mut out);
    out
}

/// Which control law drives the plant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Law {
    /// Eq. (7) alone (u = 0).
    ComputedTorque,
    /// Eq. (9) with control weight `r`; the design's own r is the designed law, a larger r
    /// weakens u.
    Hinf {
        /// Control weight r (> 0).
        r: f64,
    },
}

/// What a law commands at a state: the torque before saturation and its auxiliary part.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Command<const N: usize> {
    /// The commanded torque τ = τ_ctc + u [N m], not yet saturated.
    pub tau: [f64; N],
    /// The auxiliary input u [N m]; zero for computed torque.
    pub u: [f64; N],
}

/// The Jacobian of a closed loop's plant acceleration and applied torque with respect to the
/// state (see [`Law::closed_loop_jacobian`]); each block n × n, rows.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClosedLoopJacobian<const N: usize> {
    /// ∂q̈/∂q of the closed loop (through the law and the plant).
    pub dqdd_dq: [[f64; N]; N],
    /// ∂q̈/∂q̇ of the closed loop.
    pub dqdd_dqd: [[f64; N]; N],
    /// ∂q̈/∂τ_ext: the plant's M_p⁻¹.
    pub dqdd_dtau: [[f64; N]; N],
    /// ∂τ/∂q of the applied (saturated) torque.
    pub dtau_dq: [[f64; N]; N],
    /// ∂τ/∂q̇ of the applied torque.
    pub dtau_dqd: [[f64; N]; N],
}

impl Law {
    /// The laws the empirical H∞ battery checks: computed torque, then the H∞ law at each r.
    #[must_use]
    pub fn battery(rs: &[f64]) -> Vec<Law> {
        core::iter::once(Law::ComputedTorque).chain(rs.iter().map(|&r| Law::Hinf { r })).collect()
    }

    /// The law's name in reports and on the console: "computed torque", "H∞, r = 1e-6".
    #[must_use]
    pub fn label(self) -> String {
        match self {
            Law::ComputedTorque => "computed torque".to_owned(),
            Law::Hinf { r } => format!("H∞, r = {r:e}"),
        }
    }

    /// The certified bound γ* of design `d` under this law on the nominal plant: ‖z‖₂ ≤ γ* ‖w‖₂.
    #[must_use]
    pub fn certified_gamma<const N: usize>(self, d: &ControllerDesign<N>) -> f64 {
        match self {
            Law::ComputedTorque => d.gamma_ctc_star(),
            Law::Hinf { r } => d.gamma_star_at(r),
        }
    }

    /// The control weight r of a law with an auxiliary input; `None` for computed torque.
    #[must_use]
    pub fn control_weight(self) -> Option<f64> {
        match self {
            Law::ComputedTorque => None,
            Law::Hinf { r } => Some(r),
        }
    }

    /// Whether the law has an auxiliary input u (the report plots and compares it).
    #[must_use]
    pub fn has_auxiliary(self) -> bool {
        self.control_weight().is_some()
    }

    /// The weight r of u in the performance output z = [W x; √r u]: the law's own r, the
    /// design's r for computed torque (whose u is zero).
    #[must_use]
    pub fn weight<const N: usize>(self, d: &ControllerDesign<N>) -> f64 {
        self.control_weight().unwrap_or(d.r())
    }

    /// The auxiliary input u of this law at (q, e, ė): the generated `hinf_auxiliary` with the
    /// design's P at the law's r; zero for computed torque.
    #[must_use]
    pub fn auxiliary<A: Arm<N>, const N: usize>(
        self,
        d: &ControllerDesign<N>,
        q: &[f64; N],
        e: &[f64; N],
        ed: &[f64; N],
    ) -> [f64; N] {
        match self {
            Law::ComputedTorque => [0.0; N],
            Law::Hinf { r } => match d.payload {
                None => A::hinf_auxiliary(q, e, ed, &d.at_weight(r)),
                Some(_) => {
                    let g = &d.gains;
                    let y: [f64; N] = core::array::from_fn(|i| {
                        (0..N).map(|j| g.p21[i][j] * e[j] + g.p22[i][j] * ed[j]).sum::<f64>() / r
                    });
                    solve_spd(&d.mass_matrix::<A>(q), &y)
                }
            },
        }
    }

    /// The command of design `d` at state (q, q̇) for reference `r`: computed torque, plus u
    /// for the H∞ law.
    #[must_use]
    pub fn command<A: Arm<N>, const N: usize>(
        self,
        d: &ControllerDesign<N>,
        r: &Reference<N>,
        q: &[f64; N],
        qd: &[f64; N],
    ) -> Command<N> {
        let tau_ctc = match d.payload {
            None => A::computed_torque(q, qd, &r.q, &r.qd, &r.qdd, &d.gains),
            Some(_) => {
                let g = &d.gains;
                let qdd: [f64; N] = core::array::from_fn(|i| {
                    r.qdd[i]
                        + (0..N).map(|j| g.kv[i][j] * (r.qd[j] - qd[j]) + g.kp[i][j] * (r.q[j] - q[j])).sum::<f64>()
                });
                d.inverse_dynamics::<A>(q, qd, &qdd)
            }
        };
        match self {
            Law::ComputedTorque => Command { tau: tau_ctc, u: [0.0; N] },
            Law::Hinf { .. } => {
                let e: [f64; N] = core::array::from_fn(|i| r.q[i] - q[i]);
                let ed: [f64; N] = core::array::from_fn(|i| r.qd[i] - qd[i]);
                let u = self.auxiliary::<A, N>(d, q, &e, &ed);
                Command { tau: core::array::from_fn(|i| tau_ctc[i] + u[i]), u }
            }
        }
    }

    /// The names of the generated functions this law's command calls: its torque, and the
    /// auxiliary input u of the H∞ law.
    #[must_use]
    pub fn single_names(self) -> &'static [&'static str] {
        match self {
            Law::ComputedTorque => &["computed_torque"],
            Law::Hinf { .. } => &["hinf_torque", "hinf_auxiliary"],
        }
    }

    /// The command of design `d` at state (q, q̇) for reference `r`, computed in `precision`:
    /// [`Law::command`] in f64; in f32 the arm's single-precision `computed_torque` or
    /// `hinf_torque` (and `hinf_auxiliary` for u), as a microcontroller computes it. Panics in f32
    /// where [`Precision::unavailable`] says why it cannot run.
    #[must_use]
    pub fn command_in<A: Arm<N>, const N: usize>(
        self,
        precision: Precision,
        d: &ControllerDesign<N>,
        r: &Reference<N>,
        q: &[f64; N],
        qd: &[f64; N],
    ) -> Command<N> {
        if precision == Precision::F64 {
            return self.command::<A, N>(d, r, q, qd);
        }
        assert!(d.payload.is_none(), "the single-precision laws run on the arm's own model only");
        let e: [f64; N] = core::array::from_fn(|i| r.q[i] - q[i]);
        let ed: [f64; N] = core::array::from_fn(|i| r.qd[i] - qd[i]);
        let call = |name: &str, weight: f64| call_single::<A, N>(name, &d.gains, weight, q, qd, r, &e, &ed);
        match self {
            Law::ComputedTorque => Command { tau: call("computed_torque", d.r()), u: [0.0; N] },
            Law::Hinf { r: weight } => Command { tau: call("hinf_torque", weight), u: call("hinf_auxiliary", weight) },
        }
    }

    /// The closed loop in one generated call: the plant's q̈ under this law's command, saturated
    /// at ±`effort`, plus `tau_ext` (stops minus friction and disturbances), and the command.
    /// The arm's `closed_loop_*` function computes the law on the arm's model and the plant's
    /// forward dynamics with `plant`'s parameters in one graph, so the sines, cosines and
    /// kinematics they share are computed once. `None` where the controller's model is not the
    /// arm's (a known payload): then the law and the plant are called apart.
    #[must_use]
    #[allow(clippy::too_many_arguments)]
    pub fn closed_loop<A: Arm<N>, const N: usize>(
        self,
        d: &ControllerDesign<N>,
        r: &Reference<N>,
        q: &[f64; N],
        qd: &[f64; N],
        tau_ext: &[f64; N],
        effort: &[f64; N],
        plant: &A::Params,
    ) -> Option<([f64; N], Command<N>)> {
        if d.payload.is_some() {
            return None;
        }
        let (qdd, tau, u) = match self {
            Law::ComputedTorque => {
                A::closed_loop_computed_torque(q, qd, &r.q, &r.qd, &r.qdd, tau_ext, effort, &d.gains, plant)
            }
            Law::Hinf { r: weight } => {
                A::closed_loop_hinf_torque(q, qd, &r.q, &r.qd, &r.qdd, tau_ext, effort, &d.at_weight(weight), plant)
            }
        };
        Some((qdd, Command { tau, u }))
    }

    /// The Jacobian of the closed loop of [`Law::closed_loop`] with respect to the state, from the
    /// arm's generated `closed_loop_*_jacobian` (CasADi's derivative of the fused graph): ∂q̈/∂q,
    /// ∂q̈/∂q̇ (through the law and the plant), ∂q̈/∂τ_ext = M_p⁻¹, and the saturated torque's
    /// ∂τ/∂q, ∂τ/∂q̇. `None` where the controller's model is not the arm's (a known payload).
    #[must_use]
    #[allow(clippy::too_many_arguments)]
    pub fn closed_loop_jacobian<A: Arm<N>, const N: usize>(
        self,
        d: &ControllerDesign<N>,
        r: &Reference<N>,
        q: &[f64; N],
        qd: &[f64; N],
        tau_ext: &[f64; N],
        effort: &[f64; N],
        plant: &A::Params,
    ) -> Option<ClosedLoopJacobian<N>> {
        if d.payload.is_some() {
            return None;
        }
        let (dqdd_dq, dqdd_dqd, dqdd_dtau, dtau_dq, dtau_dqd) = match self {
            Law::ComputedTorque => {
                A::closed_loop_computed_torque_jacobian(q, qd, &r.q, &r.qd, &r.qdd, tau_ext, effort, &d.gains, plant)
            }
            Law::Hinf { r: weight } => A::closed_loop_hinf_torque_jacobian(
                q,
                qd,
                &r.q,
                &r.qd,
                &r.qdd,
                tau_ext,
                effort,
                &d.at_weight(weight),
                plant,
            ),
        };
        Some(ClosedLoopJacobian { dqdd_dq, dqdd_dqd, dqdd_dtau, dtau_dq, dtau_dqd })
    }

    /// Why a loop under this law diverged at RK4 step `h`, when the law's own stiffness is the
    /// likely cause; `None` for computed torque.
    #[must_use]
    pub fn stiffness_hint(self, h: f64) -> Option<String> {
        self.control_weight().map(|r| {
            format!(
                "the H∞ loop is too stiff for h = {h} s at r = {r:e} (its fastest rate grows like (1/r) M(q)^-2 P22): \
                 reduce the step or increase r"
            )
        })
    }
}

/// x with M x = y for a symmetric positive definite M, by Cholesky, without allocation.
#[allow(clippy::needless_range_loop)]
fn solve_spd<const N: usize>(m: &[[f64; N]; N], y: &[f64; N]) -> [f64; N] {
    let mut l = [[0.0; N]; N];
    for i in 0..N {
        for j in 0..=i {
            let s = m[i][j] - (0..j).map(|k| l[i][k] * l[j][k]).sum::<f64>();
            l[i][j] = if i == j { s.sqrt() } else { s / l[j][j] };
        }
    }
    let mut z = [0.0; N];
    for i in 0..N {
        z[i] = (y[i] - (0..i).map(|k| l[i][k] * z[k]).sum::<f64>()) / l[i][i];
    }
    let mut x = [0.0; N];
    for i in (0..N).rev() {
        x[i] = (z[i] - (i + 1..N).map(|k| l[k][i] * x[k]).sum::<f64>()) / l[i][i];
    }
    x
}
