//! Register allocation. Input: the lowered [`Op`]s of one function. Output: a work-array slot for
//! every temporary and the array's length ([`allocate_slots`]).

use std::collections::{BTreeMap, BTreeSet};

use super::op::{Op, defines, reads};

/// Work-array slots for the SSA temporaries: a linear scan that frees a temporary's slot after
/// its last read and hands out the lowest free slot, so the work array stays small (LLVM keeps
/// it in registers) and the output does not depend on how CasADi numbered its work vector.
pub fn allocate_slots(instructions: &[Op]) -> (BTreeMap<usize, usize>, usize) {
    let mut last_use: BTreeMap<usize, usize> = BTreeMap::new();
    for (k, instr) in instructions.iter().enumerate() {
        for t in reads(instr) {
            last_use.insert(t, k);
        }
    }
    let mut slot_of = BTreeMap::new();
    let mut free: BTreeSet<usize> = BTreeSet::new();
    let mut len = 0;
    for (k, instr) in instructions.iter().enumerate() {
        for t in reads(instr) {
            if last_use.get(&t) == Some(&k) {
                free.insert(slot_of[&t]);
            }
        }
        let outs = defines(instr);
        let mut never_read = Vec::new();
        for out in outs {
            let slot = free.pop_first().unwrap_or_else(|| {
                len += 1;
                len - 1
            });
            slot_of.insert(out, slot);
            if !last_use.contains_key(&out) {
                never_read.push(slot);
            }
        }
        free.extend(never_read); // after all outputs of this op have their own slot
    }
    (slot_of, len)
}
