//! The lowering passes of the printer: which instructions become one `mul_add` or `sincos`, where
//! outputs are written, and that nothing else moves.

use hinfgen_codegen::ir::{BinaryOp, Instr, UnaryOp};
use hinfgen_codegen::lower::{Op, batch_sincos, fuse_mul_add, fuse_sincos};

fn input(k: usize) -> Instr {
    Instr::Input { input: 0, nz: k, out: k }
}

fn bin(op: BinaryOp, lhs: usize, rhs: usize, out: usize) -> Instr {
    Instr::Binary { op, lhs, rhs, out }
}

fn out(arg: usize) -> Instr {
    Instr::Output { output: 0, nz: 0, arg }
}

fn fused(instructions: &[Instr]) -> Vec<Op> {
    fuse_mul_add(fuse_sincos(instructions))
}

fn mul_add(a: usize, b: usize, c: usize, negate_product: bool, negate_addend: bool, out: usize) -> Op {
    Op::MulAdd { a, b, c, negate_product, negate_addend, out }
}

#[test]
fn a_product_read_once_by_a_sum_is_fused_into_it() {
    let ops = fused(&[input(0), input(1), input(2), bin(BinaryOp::Mul, 0, 1, 3), bin(BinaryOp::Add, 2, 3, 4), out(4)]);
    assert_eq!(ops[3], mul_add(0, 1, 2, false, false, 4));
    assert_eq!(ops.len(), 5, "the product is gone: {ops:?}");
}

#[test]
fn differences_keep_their_sign() {
    // c − a b: the product negated
    let ops = fused(&[input(0), input(1), input(2), bin(BinaryOp::Mul, 0, 1, 3), bin(BinaryOp::Sub, 2, 3, 4), out(4)]);
    assert_eq!(ops[3], mul_add(0, 1, 2, true, false, 4));
    // a b − c: the addend negated
    let ops = fused(&[input(0), input(1), input(2), bin(BinaryOp::Mul, 0, 1, 3), bin(BinaryOp::Sub, 3, 2, 4), out(4)]);
    assert_eq!(ops[3], mul_add(0, 1, 2, false, true, 4));
}

#[test]
fn a_square_is_a_product() {
    let sq = Instr::Unary { op: UnaryOp::Sq, arg: 0, out: 2 };
    let ops = fused(&[input(0), input(1), sq, bin(BinaryOp::Add, 2, 1, 3), out(3)]);
    assert_eq!(ops[2], mul_add(0, 0, 1, false, false, 3));
}

#[test]
fn a_product_read_twice_stays() {
    let instructions = [
        input(0),
        input(1),
        input(2),
        bin(BinaryOp::Mul, 0, 1, 3),
        bin(BinaryOp::Add, 2, 3, 4),
        bin(BinaryOp::Mul, 3, 4, 5),
        out(5),
    ];
    let ops = fused(&instructions);
    assert_eq!(ops, instructions.iter().cloned().map(Op::Ir).collect::<Vec<_>>());
}

#[test]
fn a_product_an_output_reads_stays() {
    let instructions = [input(0), input(1), bin(BinaryOp::Mul, 0, 1, 2), out(2)];
    assert_eq!(fused(&instructions), instructions.iter().cloned().map(Op::Ir).collect::<Vec<_>>());
}

#[test]
fn of_two_products_the_later_is_fused() {
    let instructions = [
        input(0),
        input(1),
        bin(BinaryOp::Mul, 0, 1, 2),
        bin(BinaryOp::Mul, 1, 1, 3),
        bin(BinaryOp::Add, 2, 3, 4),
        out(4),
    ];
    let ops = fused(&instructions);
    assert_eq!(ops[2], Op::Ir(bin(BinaryOp::Mul, 0, 1, 2)));
    assert_eq!(ops[3], mul_add(1, 1, 2, false, false, 4));
    assert_eq!(ops.len(), 5);
    // the same with the operands of the sum swapped
    let swapped = [
        input(0),
        input(1),
        bin(BinaryOp::Mul, 0, 1, 2),
        bin(BinaryOp::Mul, 1, 1, 3),
        bin(BinaryOp::Sub, 3, 2, 4),
        out(4),
    ];
    assert_eq!(fused(&swapped)[3], mul_add(1, 1, 2, false, true, 4));
}

#[test]
fn other_readers_of_a_product_are_not_sums() {
    // a product read once by a division is left alone
    let instructions = [input(0), input(1), bin(BinaryOp::Mul, 0, 1, 2), bin(BinaryOp::Div, 2, 1, 3), out(3)];
    assert_eq!(fused(&instructions), instructions.iter().cloned().map(Op::Ir).collect::<Vec<_>>());
}

#[test]
fn sin_and_cos_of_one_angle_are_one_sincos() {
    let instructions = [
        input(0),
        Instr::Unary { op: UnaryOp::Sin, arg: 0, out: 1 },
        Instr::Unary { op: UnaryOp::Cos, arg: 0, out: 2 },
        bin(BinaryOp::Add, 1, 2, 3),
        out(3),
    ];
    let ops = fuse_sincos(&instructions);
    assert_eq!(ops[1], Op::SinCos { arg: 0, sin_out: 1, cos_out: 2 });
    assert_eq!(ops.len(), 4);
}

fn sin(arg: usize, out: usize) -> Instr {
    Instr::Unary { op: UnaryOp::Sin, arg, out }
}

fn cos(arg: usize, out: usize) -> Instr {
    Instr::Unary { op: UnaryOp::Cos, arg, out }
}

#[test]
fn angles_known_up_front_are_paired_and_an_odd_last_stays_single() {
    // three angles: q0, q1 and q0 + q2; their sin/cos read later, in between other work
    let instructions = [
        input(0),
        sin(0, 10),
        cos(0, 11),
        bin(BinaryOp::Mul, 10, 11, 12),
        input(1),
        sin(1, 13),
        cos(1, 14),
        input(2),
        bin(BinaryOp::Add, 0, 2, 15),
        sin(15, 16),
        cos(15, 17),
        bin(BinaryOp::Mul, 13, 16, 18),
        bin(BinaryOp::Div, 18, 17, 19),
        bin(BinaryOp::Div, 12, 14, 20),
        bin(BinaryOp::Div, 19, 20, 21),
        out(21),
    ];
    let ops = batch_sincos(fuse_sincos(&instructions));
    // the angles' cones first, in order, then the pair and the single one
    assert_eq!(ops[..4], [input(0), input(1), input(2), bin(BinaryOp::Add, 0, 2, 15)].map(Op::Ir));
    assert_eq!(ops[4], Op::SinCos2 { args: [0, 1], sin_out: [10, 13], cos_out: [11, 14] });
    assert_eq!(ops[5], Op::SinCos { arg: 15, sin_out: 16, cos_out: 17 });
    assert_eq!(ops.len(), instructions.len() - 4, "three sin/cos pairs fused, two of them paired: {ops:?}");
}

#[test]
fn an_angle_computed_from_a_sine_is_not_moved() {
    let instructions = [
        input(0),
        sin(0, 1),
        cos(0, 2),
        bin(BinaryOp::Add, 1, 2, 3), // an angle built from trigonometric values
        sin(3, 4),
        cos(3, 5),
        bin(BinaryOp::Mul, 4, 5, 6),
        out(6),
    ];
    let fused = fuse_sincos(&instructions);
    assert_eq!(batch_sincos(fused.clone()), fused, "only one angle qualifies: nothing to pair");
}

#[test]
fn an_output_is_written_right_after_its_value() {
    use hinfgen_codegen::lower::store_early;
    let first = Instr::Output { output: 0, nz: 0, arg: 2 };
    let second = Instr::Output { output: 0, nz: 1, arg: 3 };
    let ops = store_early(
        [input(0), input(1), bin(BinaryOp::Mul, 0, 1, 2), bin(BinaryOp::Add, 0, 2, 3), second.clone(), first.clone()]
            .into_iter()
            .map(Op::Ir)
            .collect(),
    );
    let order: Vec<Op> = [input(0), input(1), bin(BinaryOp::Mul, 0, 1, 2), first, bin(BinaryOp::Add, 0, 2, 3), second]
        .into_iter()
        .map(Op::Ir)
        .collect();
    assert_eq!(ops, order);
}
