//! The view structs: what the templates print, every field already decided and formatted.

/// One generated module (one arm, or one fixture).
#[derive(Debug, Clone)]
pub struct ModuleView {
    pub banner: Vec<String>,
    pub doc: Vec<String>,
    pub constants: Vec<ConstView>,
    pub functions: Vec<FnView>,
    /// How the functions reach [`math`](crate::render::MATH_TEMPLATE) and the shared types: an
    /// arm crate's attributes and its imports from the `base` crate, or the whole `math` module
    /// inline for a module that stands alone (a fixture).
    pub math: String,
    /// The arm's type and its `Arm` impl; absent for fixtures.
    pub arm: Option<ArmImplView>,
}

/// An arm's unit type, its `impl Arm<N>`, and its table of functions callable by name.
#[derive(Debug, Clone)]
pub struct ArmImplView {
    pub type_name: String,
    pub n: usize,
    /// The model's parameter struct.
    pub params_type: String,
    /// `NOMINAL`'s fields: (field, module constant).
    pub nominal: Vec<(String, String)>,
    /// The design struct's name and `DESIGN`'s fields (field, module constant); empty if none.
    pub design_type: String,
    pub design: Vec<(String, String)>,
    /// The trait's constants: (name, type); each is the module constant of its name.
    pub consts: Vec<(String, String)>,
    pub methods: Vec<ImplMethodView>,
    pub flat: Vec<FlatView>,
    /// The functions with several outputs, callable by name with their outputs concatenated.
    pub tuple_flat: Vec<FlatView>,
}

/// A trait method's impl: forwards to the module function.
#[derive(Debug, Clone)]
pub struct ImplMethodView {
    pub name: String,
    pub params: Vec<ParamView>,
    pub ret_ty: String,
    /// The module function's arguments.
    pub call_args: Vec<String>,
}

/// A function in the by-name table: flat column-major slices in, one flat output.
#[derive(Debug, Clone)]
pub struct FlatView {
    pub name: String,
    pub inputs: Vec<String>,
    pub input_lens: Vec<usize>,
    pub outputs: Vec<String>,
    pub output_len: usize,
    pub benchmark: bool,
    /// The typed call, with inputs loaded from `inputs[k]`.
    pub call: String,
    /// How the typed result `y` is stored into `out`.
    pub store: String,
    /// `Function::call_rows`: `None`, or `Some(closure)` storing the matrices row-major.
    pub call_rows: String,
}

/// The crate's controller design struct.
#[derive(Debug, Clone)]
pub struct DesignStructView {
    pub name: String,
    pub doc: String,
    pub fields: Vec<FieldView>,
}

/// The `Arm` trait and the crate's parameter and design structs.
#[derive(Debug, Clone)]
pub struct TraitView {
    /// The controller design struct, if the laws take one.
    pub design: Option<DesignStructView>,
    /// One parameter struct per arm model in the crate.
    pub param_structs: Vec<ParamStructView>,
    pub consts: Vec<TraitConstView>,
    pub methods: Vec<TraitMethodView>,
}

/// One constant of the trait.
#[derive(Debug, Clone)]
pub struct TraitConstView {
    pub doc: String,
    pub name: String,
    pub ty: String,
}

/// One model's parameter struct.
#[derive(Debug, Clone)]
pub struct ParamStructView {
    pub name: String,
    pub doc: String,
    pub fields: Vec<FieldView>,
}

/// A field of a parameter struct.
#[derive(Debug, Clone)]
pub struct FieldView {
    pub name: String,
    pub doc: String,
    pub ty: String,
    pub size: usize,
}

/// One trait method.
#[derive(Debug, Clone)]
pub struct TraitMethodView {
    pub doc: String,
    pub name: String,
    pub params: Vec<ParamView>,
    pub ret_ty: String,
}

/// A `pub const`.
#[derive(Debug, Clone)]
pub struct ConstView {
    pub doc: Vec<String>,
    pub name: String,
    pub ty: String,
    pub value: String,
}

/// One generated function.
#[derive(Debug, Clone)]
pub struct FnView {
    pub doc: Vec<String>,
    pub name: String,
    pub params: Vec<ParamView>,
    pub ret_ty: String,
    /// Inputs the function does not read; bound to `_` so the signature stays uniform.
    pub unused: Vec<String>,
    /// The work array and the output buffers.
    pub decls: Vec<String>,
    pub stmts: Vec<StmtView>,
    pub ret: String,
}

/// A function parameter.
#[derive(Debug, Clone)]
pub struct ParamView {
    pub name: String,
    pub ty: String,
}

/// `{lhs} = {expr};`
#[derive(Debug, Clone)]
pub struct StmtView {
    pub lhs: String,
    pub expr: String,
}

/// One arm as listed in lib.rs.
#[derive(Debug, Clone)]
pub struct ArmView {
    pub module: String,
    pub type_name: String,
    pub n: usize,
    /// `planar` or `spatial`.
    pub model: String,
    pub summary: String,
    /// The arm crate's package name (`hinfgen-generated-ur5`) and its library name
    /// (`hinfgen_generated_ur5`).
    pub package: String,
    pub lib: String,
    /// The library name of its `hinfgen` entry crate (`hinfgen_entry_ur5`).
    pub entry_lib: String,
}

/// An arm crate's `single` module: its functions printed in f32, and their by-name table.
#[derive(Debug, Clone)]
pub struct SingleView {
    pub banner: Vec<String>,
    pub doc: Vec<String>,
    /// The module's attributes and how it reaches the single-precision `math`.
    pub math: String,
    pub functions: Vec<FnView>,
    pub flat: Vec<FlatView>,
}
