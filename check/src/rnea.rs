//! A recursive Newton–Euler inverse dynamics for planar revolute chains: an independent check of
//! the symbolic derivation (tests/rnea.rs), and the O(n) algorithm the generated straight-line
//! code is measured against (bench/, the scaling study).
//!
//! With absolute link angles θ (θ = q, or θ = cumulative sums of q for relative angles), the
//! point at distance d along link i has acceleration a_i + d (θ̈_i u'_i − θ̇_i² u_i), where
//! u_i = (sin(θ_i + φ), cos(θ_i + φ)) points along the link (y up), u'_i = du_i/dθ_i and a_i is
//! the acceleration of joint i. Gravity is a base acceleration (0, g). The generalised force of
//! θ_j is Q_j = I_j θ̈_j + c_j m_j (a_cj · u'_j) + l_j (u'_j · f_{j+1}), where
//! f_{j+1} = Σ_{k>j} m_k a_ck sums the links beyond j, and for relative angles τ_i = Σ_{j≥i} Q_j.
//! Each joint's armature a_i (a drive's reflected rotor inertia) adds a_i q̈_i to τ_i.

use hinfgen_generated::PlanarParams;

/// A planar chain's kinematic conventions and parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Chain<const N: usize> {
    /// Whether q are relative joint angles (θ = cumulative sums of q) rather than absolute θ = q.
    pub relative_angles: bool,
    /// Height of a point at distance d along a link at angle θ is d cos(θ + angle_offset).
    pub angle_offset: f64,
    /// [m/s²]
    pub gravity: f64,
    /// The links' physical parameters.
    pub params: PlanarParams<N>,
}

impl<const N: usize> Chain<N> {
    /// τ = M(q) q̈ + C(q, q̇) q̇ + G(q) in O(N): one forward and one backward pass.
    pub fn inverse_dynamics(&self, q: &[f64; N], qd: &[f64; N], qdd: &[f64; N]) -> [f64; N] {
        let p = &self.params;
        let (mut th, mut w, mut al) = (0.0, 0.0, 0.0);
        let mut up = [(0.0, 0.0); N];
        let mut ac = [(0.0, 0.0); N];
        let mut alpha = [0.0; N];
        let mut a = (0.0, self.gravity);
        for i in 0..N {
            if self.relative_angles {
                th += q[i];
                w += qd[i];
                al += qdd[i];
            } else {
                (th, w, al) = (q[i], qd[i], qdd[i]);
            }
            let (s, c) = (th + self.angle_offset).sin_cos();
            up[i] = (c, -s); // d/dθ of u = (s, c)
            let t = (al * c - w * w * s, -al * s - w * w * c); // θ̈ u' − θ̇² u
            ac[i] = (a.0 + p.com[i] * t.0, a.1 + p.com[i] * t.1);
            a = (a.0 + p.length[i] * t.0, a.1 + p.length[i] * t.1);
            alpha[i] = al;
        }
        let mut f = (0.0, 0.0);
        let mut tau = [0.0; N];
        let mut acc = 0.0;
        for i in (0..N).rev() {
            let (ux, uy) = up[i];
            let m = (p.mass[i] * ac[i].0, p.mass[i] * ac[i].1);
            let qi = p.inertia[i] * alpha[i] + p.com[i] * (ux * m.0 + uy * m.1) + p.length[i] * (ux * f.0 + uy * f.1);
            f = (f.0 + m.0, f.1 + m.1);
            tau[i] = if self.relative_angles {
                acc += qi;
                acc
            } else {
                qi
            };
        }
        for i in 0..N {
            tau[i] += p.armature[i] * qdd[i];
        }
        tau
    }
}
