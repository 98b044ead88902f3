//! Lowering: the passes between a validated IR function and the statements printed for it.
//!
//! Input: a function's SSA instructions ([`Instr`], each temporary defined once, in an order in
//! which every read follows its definition). Output: the same computation as a list of [`Op`]s,
//! in that order too, and a work-array slot for each temporary. The passes run in this order,
//! one file each:
//!
//! 1. [`sincos`]: `sin(x)` and `cos(x)` of one temporary become one `sincos(x)`, and pairs of
//!    those whose angles can be computed first become one two-lane `sincos2`;
//! 2. [`fma`]: a product read only by one sum becomes one `mul_add`;
//! 3. [`outputs`]: each output element is written right after the op that computes it;
//! 4. [`slots`]: temporaries get the slots of a small work array (register allocation).
//!
//! [`op`] defines the lowered instruction, [`Op`], and what each reads and defines.
//!
//! No pass changes a value of a build without the `fma` target feature; printing the result
//! is [`crate::view`]'s job.

use crate::ir::Instr;

pub mod fma;
pub mod op;
pub mod outputs;
pub mod sincos;
pub mod slots;

pub use fma::fuse_mul_add;
pub use op::Op;
pub use outputs::store_early;
pub use sincos::{batch_sincos, fuse_sincos};
pub use slots::allocate_slots;

/// Passes 1 to 3 over one function's instructions, in order.
pub fn lower(instructions: &[Instr]) -> Vec<Op> {
    store_early(fuse_mul_add(batch_sincos(fuse_sincos(instructions))))
}
