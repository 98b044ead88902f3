//! Choosing a generated arm by name at run time.

use crate::arm::Arm;

/// Something to do with an arm whose type is known only at run time.
pub trait ArmVisitor {
    /// What the visit returns.
    type Output;
    /// Do the work for arm `A` with `N` joints, now known at compile time.
    fn visit<A: Arm<N>, const N: usize>(self) -> Self::Output;
}

/// Call `v.visit::<A, N>()` for the arm called `name`; `None` if there is no such arm.
pub fn with_arm<V: ArmVisitor>(name: &str, v: V) -> Option<V::Output> {
    macro_rules! try_arm {
        ($module:ident, $ty:ident, $n:literal) => {
            if name == stringify!($module) {
                return Some(v.visit::<crate::arm::$ty, $n>());
            }
        };
    }
    hinfgen_generated::for_each_arm!(try_arm);
    None
}

/// Names of all generated arms.
pub fn arm_names() -> &'static [&'static str] {
    hinfgen_generated::ARMS
}
