//! Work to do with an arm whose type is known only at run time. A program that links the arms
//! (the `hinfgen` CLI's per-arm entries, the tests) calls [`ArmVisitor::visit`] with the arm's
//! type once it has chosen the arm by name.

use crate::arm::Arm;

/// Something to do with an arm whose type is known only at run time.
pub trait ArmVisitor {
    /// What the visit returns.
    type Output;
    /// Do the work for arm `A` with `N` joints, now known at compile time.
    fn visit<A: Arm<N>, const N: usize>(self) -> Self::Output;
}
