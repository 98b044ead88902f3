//! Rendering: view structs through askama templates, then prettyplease at the edge.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use askama::Template;

use crate::commit;
use crate::interface::{self, Interface};
use crate::ir::{self, Ir, IrError};
use crate::view::{self, ArmView, ModuleView, TraitView};

/// The generation stamp of the crate: `sha256sum` lines of every other file it renders.
pub const STAMP: &str = "SHA256SUMS";

/// The templates as the banners name them.
pub const MODULE_TEMPLATE: &str = "codegen/templates/module.rs";
pub const LIB_TEMPLATE: &str = "codegen/templates/lib.rs";
pub const MANIFEST_TEMPLATE: &str = "codegen/templates/Cargo.toml";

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
    interface: &'a TraitView,
}

#[derive(Template)]
#[template(path = "arms_macro.rs", escape = "none")]
struct ArmsMacroTemplate<'a> {
    arms: &'a [ArmView],
}

#[derive(Template)]
#[template(path = "Cargo.toml", escape = "none")]
struct ManifestTemplate<'a> {
    banner: &'a [String],
    crate_name: &'a str,
    standalone: bool,
    arms: &'a [ArmView],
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
pub fn render_module(
    ir: &Ir,
    interface: Option<&Interface>,
    display_path: &str,
    regenerate: &str,
) -> Result<String, RenderError> {
    let view = view::module_view(ir, interface, display_path, regenerate, MODULE_TEMPLATE);
    let what = display_path.to_owned();
    let src = ModuleTemplate { view: &view }
        .render()
        .map_err(|source| RenderError::Template { what: what.clone(), source })?;
    format_rust(&what, &src)
}

/// One module on its own: an arm's (with its `Arm` impl) or a fixture's.
pub fn render_standalone_module(ir: &Ir, display_path: &str, regenerate: &str) -> Result<String, RenderError> {
    let iface = match &ir.arm {
        Some(_) => {
            Some(interface::of(ir).map_err(|message| RenderError::Interface { path: ir.path.clone(), message })?)
        }
        None => None,
    };
    render_module(ir, iface.as_ref(), display_path, regenerate)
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

/// The whole generated crate, as paths relative to its root → contents.
pub fn render_crate(ir_dir: &Path, spec: &CrateSpec) -> Result<BTreeMap<PathBuf, String>, RenderError> {
    let display_dir = spec.display_dir.as_str();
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
        let type_name = view::camel_case(&arm.name);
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
        files.insert(
            PathBuf::from(format!("src/{}.rs", arm.name)),
            render_module(&ir, Some(&iface), &display, &spec.regenerate)?,
        );
        arms.push(ArmView {
            module: arm.name.clone(),
            type_name: view::camel_case(&arm.name),
            n: arm.n,
            model: arm.model.name().to_owned(),
            summary: match arm.model {
                ir::Model::Planar => {
                    format!("Arm `{}` ({} planar links, {} angles).", arm.name, arm.n, arm.angles.name())
                }
                ir::Model::Spatial => format!("Arm `{}` ({} joints, from a URDF).", arm.name, arm.n),
            },
        });
    }
    let methods = first.map(|(_, i)| i.methods).unwrap_or_default();
    let trait_view = view::trait_view(&methods, models.values().map(|(_, i)| i));
    let banner = vec![
        format!("Generated by hinfgen-codegen from the IR in `{display_dir}` with the template `{LIB_TEMPLATE}`."),
        format!("Do not edit by hand: run `{}`.", spec.regenerate),
    ];
    let lib = LibTemplate { banner: &banner, arms: &arms, arm_dir: &spec.arm_dir, interface: &trait_view }
        .render()
        .map_err(|source| RenderError::Template { what: "lib.rs".to_owned(), source })?;
    // prettyplease prints macro_rules bodies as raw token streams; the macro's template is
    // already laid out as rustfmt would, so it is checked to parse and appended as rendered.
    let arms_macro = ArmsMacroTemplate { arms: &arms }
        .render()
        .map_err(|source| RenderError::Template { what: "lib.rs".to_owned(), source })?;
    syn::parse_file(&arms_macro).map_err(|source| RenderError::Format { what: "lib.rs".to_owned(), source })?;
    let lib = format_rust("lib.rs", &lib)? + "\n" + arms_macro.trim_end() + "\n";
    files.insert(PathBuf::from("src/lib.rs"), lib);
    let manifest_banner = vec![
        format!("Generated by hinfgen-codegen with the template `{MANIFEST_TEMPLATE}`."),
        format!("Do not edit by hand: run `{}`.", spec.regenerate),
    ];
    let manifest = ManifestTemplate {
        banner: &manifest_banner,
        crate_name: &spec.crate_name,
        standalone: spec.standalone,
        arms: &arms,
    }
    .render()
    .map_err(|source| RenderError::Template { what: "Cargo.toml".to_owned(), source })?;
    files.insert(PathBuf::from("Cargo.toml"), manifest + "\n");
    files.insert(PathBuf::from(STAMP), commit::stamp(&files));
    Ok(files)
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

/// Generated files under `out` that differ from `files`, are missing, or are stale `src/*.rs`.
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

fn stale_modules(out: &Path, files: &BTreeMap<PathBuf, String>) -> Vec<PathBuf> {
    let Ok(entries) = std::fs::read_dir(out.join("src")) else { return Vec::new() };
    let mut stale: Vec<PathBuf> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "rs"))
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
