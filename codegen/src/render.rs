//! Rendering: view structs through askama templates, then prettyplease at the edge.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use askama::Template;

use crate::commit;
use crate::interface::{self, Interface};
use crate::ir::{self, Ir, IrError};
use crate::names;
use crate::view::{self, ArmView, ModuleView, TraitView};

/// The generation stamp of the crate: `sha256sum` lines of every other file it renders.
pub const STAMP: &str = "SHA256SUMS";

/// The templates as the banners name them.
pub const MODULE_TEMPLATE: &str = "codegen/templates/module.rs";
pub const LIB_TEMPLATE: &str = "codegen/templates/lib.rs";
pub const BASE_TEMPLATE: &str = "codegen/templates/base.rs";
pub const MANIFEST_TEMPLATE: &str = "codegen/templates/Cargo.toml";
pub const MATH_TEMPLATE: &str = "codegen/templates/math.rs";
pub const BUILD_TEMPLATE: &str = "codegen/templates/build.rs";
pub const ENTRY_TEMPLATE: &str = "codegen/templates/entry.rs";
pub const ENTRIES_TEMPLATE: &str = "codegen/templates/entries.rs";

/// The package of arm `module`'s entry crate, the `hinfgen` commands compiled for that arm.
fn entry_package(module: &str) -> String {
    format!("hinfgen-entry-{module}")
}

/// Everything that can go wrong between IR and files.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    #[error(transparent)]
    Ir(#[from] IrError),
    #[error("{path}: {message}")]
    Interface { path: PathBuf, message: String },
    #[error("{what}: template failed: {source}")]
    Template { what: String, source: askama::Error },
    #[error("{what}: the rendered code does not parse as Rust ({source}); this is a codegen bug")]
    Format { what: String, source: syn::Error },
    #[error("{path}: {source}")]
    Io { path: PathBuf, source: std::io::Error },
    #[error("{dir}: no IR files (*.json) found; run `make design` first")]
    NoIr { dir: PathBuf },
    #[error(transparent)]
    Commit(#[from] commit::CommitError),
}

#[derive(Template)]
#[template(path = "module.rs", escape = "none")]
struct ModuleTemplate<'a> {
    view: &'a ModuleView,
}

#[derive(Template)]
#[template(path = "lib.rs", escape = "none")]
struct LibTemplate<'a> {
    banner: &'a [String],
    arms: &'a [ArmView],
    arm_dir: &'a str,
    base_lib: &'a str,
}

#[derive(Template)]
#[template(path = "base.rs", escape = "none")]
struct BaseTemplate<'a> {
    banner: &'a [String],
    arm_dir: &'a str,
    interface: &'a TraitView,
}

#[derive(Template)]
#[template(path = "math.rs", escape = "none")]
struct MathTemplate<'a> {
    banner: &'a [String],
}

#[derive(Template)]
#[template(path = "arms_macro.rs", escape = "none")]
struct ArmsMacroTemplate<'a> {
    arms: &'a [ArmView],
}

#[derive(Template)]
#[template(path = "entry.rs", escape = "none")]
struct EntryTemplate<'a> {
    banner: &'a [String],
    arm: &'a ArmView,
}

#[derive(Template)]
#[template(path = "entries.rs", escape = "none")]
struct EntriesTemplate<'a> {
    banner: &'a [String],
    arms: &'a [ArmView],
}

#[derive(Template)]
#[template(path = "build.rs", escape = "none")]
struct BuildTemplate<'a> {
    banner: &'a [String],
    regenerate: &'a str,
    package: &'a str,
}

/// Every crate's manifest: the facade's (with the arms as optional dependencies behind their
/// features), `base`'s and each arm's.
#[derive(Template)]
#[template(path = "Cargo.toml", escape = "none")]
struct ManifestTemplate<'a> {
    banner: &'a [String],
    package: &'a str,
    description: &'a str,
    standalone: bool,
    /// The shared build script, relative to the crate; empty for the facade's own `build.rs`.
    build_script: &'a str,
    arms: &'a [ArmView],
    path_deps: &'a [(String, String)],
    libm: bool,
}

/// Parse and pretty-print Rust source, drop trailing white space, and separate top-level
/// items by one blank line (prettyplease leaves none).
pub fn format_rust(what: &str, src: &str) -> Result<String, RenderError> {
    let file = syn::parse_file(src).map_err(|source| RenderError::Format { what: what.to_owned(), source })?;
    let pretty = prettyplease::unparse(&file);
    let mut out = String::with_capacity(pretty.len() + pretty.len() / 16);
    let mut prev_ends_item = false;
    for line in pretty.lines().map(str::trim_end) {
        let top_level = !line.is_empty() && !line.starts_with(char::is_whitespace);
        let starts_item = top_level && !line.starts_with("//!") && !line.starts_with('}') && !line.starts_with(']');
        if starts_item && prev_ends_item {
            out.push('\n');
        }
        // An item ends at a top-level line closing it, or at an inner-attribute/doc header.
        let is_doc_or_attr = line.starts_with("///") || line.starts_with("#[");
        prev_ends_item = top_level && !is_doc_or_attr;
        out.push_str(line);
        out.push('\n');
    }
    Ok(out)
}

/// One module's source. `display_path` is the IR file as the banner names it, `regenerate` the
/// command the banner tells a reader to run; `interface` (for arms) adds the `Arm` impl.
///
/// The functions call the generated crate's `math` module; a fixture, which stands alone, gets
/// its own copy inline.
pub fn render_module(
    ir: &Ir,
    interface: Option<&Interface>,
    display_path: &str,
    regenerate: &str,
    base_lib: &str,
) -> Result<String, RenderError> {
    let math = if let (Some(_), Some(iface)) = (&ir.arm, interface) {
        arm_crate_prelude(iface, base_lib)
    } else {
        // a fixture calls only some of the module's functions
        format!("#[allow(dead_code)]\nmod math {{\n{}\n}}", math_source(regenerate)?)
    };
    let view = view::module_view(ir, interface, display_path, regenerate, MODULE_TEMPLATE, math);
    let what = display_path.to_owned();
    let src = ModuleTemplate { view: &view }
        .render()
        .map_err(|source| RenderError::Template { what: what.clone(), source })?;
    format_rust(&what, &src)
}

/// The top of an arm crate's `lib.rs`: its attributes, and the shared items of `base` it names
/// as `crate::…`, imported at the root.
fn arm_crate_prelude(iface: &Interface, base_lib: &str) -> String {
    let params = iface.model.params_type();
    let design = crate::names::facts().design.name.clone();
    format!(
        "#![no_std]\n\
         #![deny(unsafe_code)]\n\
         // The generated code is reviewed through snapshots, not written by hand: these style lints\n\
         // would only ask for different spellings of the same arithmetic.\n\
         #![allow(clippy::approx_constant, clippy::assign_op_pattern, clippy::too_many_arguments, clippy::unreadable_literal)]\n\
         use {base_lib}::math;\n\
         use {base_lib}::{{flat, Arm, Function, {design}, {params}}};"
    )
}

/// The `math` module: the inlined sincos and the multiply–add the generated functions call.
fn math_source(regenerate: &str) -> Result<String, RenderError> {
    let banner = vec![
        format!("Generated by hinfgen-codegen with the template `{MATH_TEMPLATE}`."),
        format!("Do not edit by hand: run `{regenerate}`."),
    ];
    MathTemplate { banner: &banner }
        .render()
        .map_err(|source| RenderError::Template { what: "math.rs".to_owned(), source })
}

/// One module on its own: an arm crate's `lib.rs` (with its `Arm` impl), as the project's
/// generated set holds it, or a fixture's.
pub fn render_standalone_module(ir: &Ir, display_path: &str, regenerate: &str) -> Result<String, RenderError> {
    let iface = match &ir.arm {
        Some(_) => {
            Some(interface::of(ir).map_err(|message| RenderError::Interface { path: ir.path.clone(), message })?)
        }
        None => None,
    };
    render_module(ir, iface.as_ref(), display_path, regenerate, &CrateSpec::main().base_lib())
}

/// IR files in `dir`: every `*.json` except `*.reference.json`, sorted by name.
pub fn ir_files(dir: &Path) -> Result<Vec<PathBuf>, RenderError> {
    let entries = std::fs::read_dir(dir).map_err(|source| RenderError::Io { path: dir.to_owned(), source })?;
    let mut files = Vec::new();
    for entry in entries {
        let path = entry.map_err(|source| RenderError::Io { path: dir.to_owned(), source })?.path();
        let name = path.file_name().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
        if name.ends_with(".json") && !name.ends_with(".reference.json") && !name.starts_with('.') {
            files.push(path);
        }
    }
    files.sort();
    if files.is_empty() {
        return Err(RenderError::NoIr { dir: dir.to_owned() });
    }
    Ok(files)
}

/// What the generated crate is called and where its arms come from.
#[derive(Debug, Clone)]
pub struct CrateSpec {
    /// The package name, e.g. `hinfgen-generated`.
    pub crate_name: String,
    /// How banners name the IR directory, e.g. `design/ir`, so that the output does not depend on
    /// the directory codegen was started from.
    pub display_dir: String,
    /// Where the arm files live, for the crate docs, e.g. `design/arms`.
    pub arm_dir: String,
    /// Whether the manifest stands alone (outside hinfgen's workspace, e.g. the benchmark arms).
    pub standalone: bool,
    /// The command the banners tell a reader to run, e.g. `make generate`.
    pub regenerate: String,
}

impl CrateSpec {
    /// The package of the crate the arms share.
    pub fn base_package(&self) -> String {
        format!("{}-base", self.crate_name)
    }

    /// Its library name, as Rust code names it.
    pub fn base_lib(&self) -> String {
        self.base_package().replace('-', "_")
    }

    /// The package of arm `module`'s crate.
    pub fn arm_package(&self, module: &str) -> String {
        format!("{}-{module}", self.crate_name)
    }

    /// The project's main generated crate.
    pub fn main() -> Self {
        CrateSpec {
            crate_name: "hinfgen-generated".to_owned(),
            display_dir: "design/ir".to_owned(),
            arm_dir: "design/arms".to_owned(),
            standalone: false,
            regenerate: "make generate".to_owned(),
        }
    }
}

/// The whole generated set, as paths relative to its root → contents: the facade crate at the
/// root (`Cargo.toml`, `src/lib.rs`, the shared `build.rs`), the crate the arms share
/// (`base/`), one crate per arm (`arms/<arm>/`), and the stamp `SHA256SUMS`.
pub fn render_crate(ir_dir: &Path, spec: &CrateSpec) -> Result<BTreeMap<PathBuf, String>, RenderError> {
    render_sets(ir_dir, spec, None).map(|(files, _)| files)
}

/// The generated set ([`render_crate`]) and, with `entries` (the path from the entries' set to
/// the generated set's root), the set of `hinfgen` entry crates: a facade (`Cargo.toml`,
/// `src/lib.rs`, listing every arm's entry) and one crate per arm (`arms/<arm>/`) that compiles
/// the `hinfgen-cli` commands for that arm. The entries' set lies beside `runtime/cli`, whose
/// crate it names as `../cli`.
#[allow(clippy::type_complexity)]
pub fn render_sets(
    ir_dir: &Path,
    spec: &CrateSpec,
    entries: Option<&str>,
) -> Result<(BTreeMap<PathBuf, String>, Option<BTreeMap<PathBuf, String>>), RenderError> {
    let display_dir = spec.display_dir.as_str();
    let base_lib = spec.base_lib();
    let mut files = BTreeMap::new();
    let mut arms = Vec::new();
    let mut first: Option<(PathBuf, Interface)> = None;
    // The first arm of each model: its parameters are the model's parameter struct.
    let mut models: BTreeMap<ir::Model, (PathBuf, Interface)> = BTreeMap::new();
    for path in ir_files(ir_dir)? {
        let fail = |message: String| RenderError::Interface { path: path.clone(), message };
        let stamp = path.with_extension("sha256");
        if stamp.is_file() {
            let stamp_name = stamp.file_name().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
            if let Some(problem) = commit::stamp_problems(ir_dir, &stamp_name).into_iter().next() {
                return Err(fail(format!("the arm's IR set is not whole: {problem}; run `make design`")));
            }
        }
        let ir = ir::load(&path)?;
        let arm = ir
            .arm
            .as_ref()
            .ok_or_else(|| fail("has no `arm` section; only arm IR belongs in the IR directory".to_owned()))?;
        let file_name = path.file_name().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
        if file_name != format!("{}.json", arm.name) {
            return Err(fail(format!("arm {:?} must be stored as {}.json", arm.name, arm.name)));
        }
        let type_name = names::camel_case(&arm.name);
        if let Some(other) = arms.iter().find(|a: &&ArmView| a.type_name == type_name) {
            return Err(fail(format!(
                "arm {:?} and arm {:?} both become the type {type_name}",
                arm.name, other.module
            )));
        }
        let iface = interface::of(&ir).map_err(fail)?;
        for (first_path, f) in first.iter().chain(models.get(&iface.model)) {
            interface::same(f, &iface).map_err(|m| fail(format!("{m} (compared with {})", first_path.display())))?;
        }
        if first.is_none() {
            first = Some((path.clone(), iface.clone()));
        }
        models.entry(iface.model).or_insert_with(|| (path.clone(), iface.clone()));
        let display = format!("{display_dir}/{file_name}");
        let package = spec.arm_package(&arm.name);
        let summary = match arm.model {
            ir::Model::Planar => format!("Arm `{}` ({} planar links, {} angles).", arm.name, arm.n, arm.angles.name()),
            ir::Model::Spatial => format!("Arm `{}` ({} joints, from a URDF).", arm.name, arm.n),
        };
        let crate_dir = format!("arms/{}", arm.name);
        files.insert(
            PathBuf::from(format!("{crate_dir}/src/lib.rs")),
            render_module(&ir, Some(&iface), &display, &spec.regenerate, &base_lib)?,
        );
        let description =
            format!("Generated dynamics and H-infinity tracking controllers of hinfgen's arm {} (no_std)", arm.name);
        files.insert(
            PathBuf::from(format!("{crate_dir}/Cargo.toml")),
            manifest(
                spec,
                &package,
                &description,
                "../../build.rs",
                &[],
                &[(spec.base_package(), "../../base".to_owned())],
                false,
            )?,
        );
        arms.push(ArmView {
            module: arm.name.clone(),
            type_name: names::camel_case(&arm.name),
            n: arm.n,
            model: arm.model.name().to_owned(),
            summary,
            lib: package.replace('-', "_"),
            entry_lib: entry_package(&arm.name).replace('-', "_"),
            package,
        });
    }
    let (consts, methods, design) = first.map(|(_, i)| (i.consts, i.methods, i.design)).unwrap_or_default();
    let trait_view = view::trait_view(&consts, &methods, Some(&design), models.values().map(|(_, i)| i));
    let banner = |template: &str| {
        vec![
            format!("Generated by hinfgen-codegen from the IR in `{display_dir}` with the template `{template}`."),
            format!("Do not edit by hand: run `{}`.", spec.regenerate),
        ]
    };
    let base = BaseTemplate { banner: &banner(BASE_TEMPLATE), arm_dir: &spec.arm_dir, interface: &trait_view }
        .render()
        .map_err(|source| RenderError::Template { what: "base/src/lib.rs".to_owned(), source })?;
    files.insert(PathBuf::from("base/src/lib.rs"), format_rust("base/src/lib.rs", &base)?);
    files.insert(PathBuf::from("base/src/math.rs"), format_rust("math.rs", &math_source(&spec.regenerate)?)?);
    let base_description =
        "What hinfgen's generated arms share: the Arm trait, parameter and design structs, math (no_std)";
    files.insert(
        PathBuf::from("base/Cargo.toml"),
        manifest(spec, &spec.base_package(), base_description, "../build.rs", &[], &[], true)?,
    );
    let lib = LibTemplate { banner: &banner(LIB_TEMPLATE), arms: &arms, arm_dir: &spec.arm_dir, base_lib: &base_lib }
        .render()
        .map_err(|source| RenderError::Template { what: "src/lib.rs".to_owned(), source })?;
    // prettyplease prints macro_rules bodies as raw token streams; the macro's template is
    // already laid out as rustfmt would, so it is checked to parse and appended as rendered.
    let arms_macro = ArmsMacroTemplate { arms: &arms }
        .render()
        .map_err(|source| RenderError::Template { what: "src/lib.rs".to_owned(), source })?;
    syn::parse_file(&arms_macro).map_err(|source| RenderError::Format { what: "src/lib.rs".to_owned(), source })?;
    let lib = format_rust("src/lib.rs", &lib)? + "\n" + arms_macro.trim_end() + "\n";
    files.insert(PathBuf::from("src/lib.rs"), lib);
    let build_banner = vec![
        format!("Generated by hinfgen-codegen with the template `{BUILD_TEMPLATE}`."),
        format!("Do not edit by hand: run `{}`.", spec.regenerate),
    ];
    let build = BuildTemplate { banner: &build_banner, regenerate: &spec.regenerate, package: &spec.crate_name }
        .render()
        .map_err(|source| RenderError::Template { what: "build.rs".to_owned(), source })?;
    files.insert(PathBuf::from("build.rs"), format_rust("build.rs", &build)?);
    let description = "Generated dynamics and H-infinity tracking controllers of hinfgen's arms (no_std)";
    let deps = [(spec.base_package(), "base".to_owned())];
    files.insert(PathBuf::from("Cargo.toml"), manifest(spec, &spec.crate_name, description, "", &arms, &deps, false)?);
    files.insert(PathBuf::from(STAMP), commit::stamp(&files));
    let entry_set = entries.map(|generated| render_entries(spec, &arms, generated, display_dir)).transpose()?;
    Ok((files, entry_set))
}

/// The entries' set of [`render_sets`].
fn render_entries(
    spec: &CrateSpec,
    arms: &[ArmView],
    generated: &str,
    display_dir: &str,
) -> Result<BTreeMap<PathBuf, String>, RenderError> {
    let banner = |template: &str| {
        vec![
            format!("Generated by hinfgen-codegen from the IR in `{display_dir}` with the template `{template}`."),
            format!("Do not edit by hand: run `{}`.", spec.regenerate),
        ]
    };
    let generated = generated.trim_end_matches('/');
    let mut files = BTreeMap::new();
    let mut deps = Vec::new();
    for a in arms {
        let package = entry_package(&a.module);
        let dir = format!("arms/{}", a.module);
        let lib = EntryTemplate { banner: &banner(ENTRY_TEMPLATE), arm: a }
            .render()
            .map_err(|source| RenderError::Template { what: format!("{dir}/src/lib.rs"), source })?;
        files.insert(PathBuf::from(format!("{dir}/src/lib.rs")), format_rust(&dir, &lib)?);
        let arm_deps = [
            ("hinfgen-cli".to_owned(), "../../../cli".to_owned()),
            (a.package.clone(), format!("../../{generated}/arms/{}", a.module)),
        ];
        let description = format!("The hinfgen commands compiled for arm {}", a.module);
        files.insert(
            PathBuf::from(format!("{dir}/Cargo.toml")),
            manifest(spec, &package, &description, "", &[], &arm_deps, false)?,
        );
        deps.push((package, dir));
    }
    let lib = EntriesTemplate { banner: &banner(ENTRIES_TEMPLATE), arms }
        .render()
        .map_err(|source| RenderError::Template { what: "src/lib.rs".to_owned(), source })?;
    files.insert(PathBuf::from("src/lib.rs"), format_rust("src/lib.rs", &lib)?);
    deps.push(("hinfgen-cli".to_owned(), "../cli".to_owned()));
    let description = "Every arm's hinfgen commands, each compiled in the arm's own crate";
    files.insert(PathBuf::from("Cargo.toml"), manifest(spec, "hinfgen-entries", description, "", &[], &deps, false)?);
    files.insert(PathBuf::from(STAMP), commit::stamp(&files));
    Ok(files)
}

/// One crate's `Cargo.toml`.
fn manifest(
    spec: &CrateSpec,
    package: &str,
    description: &str,
    build_script: &str,
    arms: &[ArmView],
    path_deps: &[(String, String)],
    libm: bool,
) -> Result<String, RenderError> {
    let banner = vec![
        format!("Generated by hinfgen-codegen with the template `{MANIFEST_TEMPLATE}`."),
        format!("Do not edit by hand: run `{}`.", spec.regenerate),
    ];
    let text = ManifestTemplate {
        banner: &banner,
        package,
        description,
        standalone: spec.standalone,
        build_script,
        arms,
        path_deps,
        libm,
    }
    .render()
    .map_err(|source| RenderError::Template { what: format!("{package}'s Cargo.toml"), source })?;
    Ok(text.trim_end().to_owned() + "\n")
}

/// A rendered module cut into its reviewable sections, in order: `constants` (the banner, docs
/// and constants), one section per function by its name, and `arm_impl` (the arm's type, its
/// `Arm` impl and its table of functions), each as it appears in the module.
pub fn module_sections(code: &str) -> Vec<(String, String)> {
    let lines: Vec<&str> = code.lines().collect();
    let mut sections = Vec::new();
    let mut start = 0;
    let mut k = 0;
    while k < lines.len() {
        let Some(rest) = lines[k].strip_prefix("pub fn ") else {
            k += 1;
            continue;
        };
        let name: String = rest.chars().take_while(|c| c.is_ascii_alphanumeric() || *c == '_').collect();
        let mut doc_start = k;
        while doc_start > start && (lines[doc_start - 1].starts_with("///") || lines[doc_start - 1].starts_with("#[")) {
            doc_start -= 1;
        }
        let before = lines[start..doc_start].join("\n");
        if !before.trim().is_empty() {
            let key = if sections.is_empty() { "constants" } else { "between" };
            sections.push((key.to_owned(), before.trim().to_owned() + "\n"));
        }
        let end = (k..lines.len()).find(|&e| lines[e] == "}").unwrap_or(lines.len() - 1);
        sections.push((name, lines[doc_start..=end].join("\n") + "\n"));
        start = end + 1;
        k = end + 1;
    }
    let tail = lines[start.min(lines.len())..].join("\n");
    if !tail.trim().is_empty() {
        let key = if sections.is_empty() { "constants" } else { "arm_impl" };
        sections.push((key.to_owned(), tail.trim().to_owned() + "\n"));
    }
    sections
}

/// Generated files under `out` that differ from `files`, are missing, or are stale (see [`stale_modules`]).
pub fn differences(out: &Path, files: &BTreeMap<PathBuf, String>) -> Vec<String> {
    let mut diffs = Vec::new();
    for (rel, text) in files {
        match std::fs::read_to_string(out.join(rel)) {
            Ok(existing) if &existing == text => {}
            Ok(_) => diffs.push(format!("{} differs from what the IR renders to", out.join(rel).display())),
            Err(_) => diffs.push(format!("{} is missing", out.join(rel).display())),
        }
    }
    for stale in stale_modules(out, files) {
        diffs.push(format!("{} is not rendered from any IR file", stale.display()));
    }
    diffs
}

/// Files under the set's folders (`src/`, `base/`, `arms/`) that `files` does not hold: the
/// modules and crates of arms that are gone, and files of an older layout.
fn stale_modules(out: &Path, files: &BTreeMap<PathBuf, String>) -> Vec<PathBuf> {
    fn walk(dir: &Path, found: &mut Vec<PathBuf>) {
        let Ok(entries) = std::fs::read_dir(dir) else { return };
        for entry in entries.filter_map(Result::ok) {
            let path = entry.path();
            if path.is_dir() {
                walk(&path, found);
            } else {
                found.push(path);
            }
        }
    }
    let mut found = Vec::new();
    for folder in ["src", "base", "arms"] {
        walk(&out.join(folder), &mut found);
    }
    let mut stale: Vec<PathBuf> = found
        .into_iter()
        .filter(|p| p.strip_prefix(out).map(|rel| !files.contains_key(rel)).unwrap_or(false))
        .collect();
    stale.sort();
    stale
}

/// Write the crate as one set (see [`crate::commit`]): the changed files and the removal of
/// stale modules go in together, or not at all. Unchanged files are not rewritten, so that cargo
/// does not rebuild for them. Returns the files written.
pub fn write_crate(out: &Path, files: &BTreeMap<PathBuf, String>) -> Result<Vec<PathBuf>, RenderError> {
    let changed: BTreeMap<PathBuf, String> = files
        .iter()
        .filter(|(rel, text)| std::fs::read_to_string(out.join(rel)).map_or(true, |existing| &existing != *text))
        .map(|(rel, text)| (rel.clone(), text.clone()))
        .collect();
    let stale: Vec<PathBuf> =
        stale_modules(out, files).into_iter().filter_map(|p| p.strip_prefix(out).ok().map(Path::to_path_buf)).collect();
    if changed.is_empty() && stale.is_empty() && !commit::pending(out) {
        return Ok(Vec::new());
    }
    commit::commit(out, &changed, &stale)?;
    Ok(changed.keys().map(|rel| out.join(rel)).collect())
}
