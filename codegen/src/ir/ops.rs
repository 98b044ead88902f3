//! The instruction set of the IR: SSA instructions over numbered temporaries, with ops by their
//! stable IR names (design/ir.py maps CasADi's op codes onto these names).

/// Operations with one argument.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum UnaryOp {
    Neg,
    Sq,
    Twice,
    Inv,
    Sqrt,
    Sin,
    Cos,
    Tan,
    Asin,
    Acos,
    Atan,
    Exp,
    Log,
    Abs,
    Sinh,
    Cosh,
    Tanh,
    Copy,
}

/// Operations with two arguments.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum BinaryOp {
    Add,
    Sub,
    Mul,
    Div,
    Pow,
    Atan2,
    Min,
    Max,
    /// 1 if the first argument is at most the second, else 0 (CasADi's derivative of min and max).
    Le,
}

impl UnaryOp {
    /// Every unary op, in IR-name order of declaration.
    pub const ALL: [UnaryOp; 18] = [
        UnaryOp::Neg,
        UnaryOp::Sq,
        UnaryOp::Twice,
        UnaryOp::Inv,
        UnaryOp::Sqrt,
        UnaryOp::Sin,
        UnaryOp::Cos,
        UnaryOp::Tan,
        UnaryOp::Asin,
        UnaryOp::Acos,
        UnaryOp::Atan,
        UnaryOp::Exp,
        UnaryOp::Log,
        UnaryOp::Abs,
        UnaryOp::Sinh,
        UnaryOp::Cosh,
        UnaryOp::Tanh,
        UnaryOp::Copy,
    ];

    /// The stable IR name.
    pub fn name(self) -> &'static str {
        match self {
            UnaryOp::Neg => "neg",
            UnaryOp::Sq => "sq",
            UnaryOp::Twice => "twice",
            UnaryOp::Inv => "inv",
            UnaryOp::Sqrt => "sqrt",
            UnaryOp::Sin => "sin",
            UnaryOp::Cos => "cos",
            UnaryOp::Tan => "tan",
            UnaryOp::Asin => "asin",
            UnaryOp::Acos => "acos",
            UnaryOp::Atan => "atan",
            UnaryOp::Exp => "exp",
            UnaryOp::Log => "log",
            UnaryOp::Abs => "abs",
            UnaryOp::Sinh => "sinh",
            UnaryOp::Cosh => "cosh",
            UnaryOp::Tanh => "tanh",
            UnaryOp::Copy => "copy",
        }
    }
}

impl BinaryOp {
    /// Every binary op.
    pub const ALL: [BinaryOp; 9] = [
        BinaryOp::Add,
        BinaryOp::Sub,
        BinaryOp::Mul,
        BinaryOp::Div,
        BinaryOp::Pow,
        BinaryOp::Atan2,
        BinaryOp::Min,
        BinaryOp::Max,
        BinaryOp::Le,
    ];

    /// The stable IR name.
    pub fn name(self) -> &'static str {
        match self {
            BinaryOp::Add => "add",
            BinaryOp::Sub => "sub",
            BinaryOp::Mul => "mul",
            BinaryOp::Div => "div",
            BinaryOp::Pow => "pow",
            BinaryOp::Atan2 => "atan2",
            BinaryOp::Min => "min",
            BinaryOp::Max => "max",
            BinaryOp::Le => "le",
        }
    }
}

/// One SSA instruction. Temporaries are numbered; each is defined exactly once.
#[derive(Debug, Clone, PartialEq)]
pub enum Instr {
    /// `out = inputs[input][nz]` (column-major element index).
    Input {
        input: usize,
        nz: usize,
        out: usize,
    },
    /// `outputs[output][nz] = arg`.
    Output {
        output: usize,
        nz: usize,
        arg: usize,
    },
    /// `out = value`.
    Const {
        value: f64,
        out: usize,
    },
    Unary {
        op: UnaryOp,
        arg: usize,
        out: usize,
    },
    Binary {
        op: BinaryOp,
        lhs: usize,
        rhs: usize,
        out: usize,
    },
}
