//! The report's document model: tables, figures of panels of series, extra sections, and the
//! number format every section uses. No drawing here ([`crate::plot`]) and no markdown.

/// A labelled line.
#[derive(Debug, Clone)]
pub struct Series {
    /// Legend entry; series with the same label share a colour across a figure's panels.
    pub label: String,
    /// (x, y) points in plot order.
    pub points: Vec<(f64, f64)>,
}

impl Series {
    /// A line from its label and points.
    #[must_use]
    pub fn line(label: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Series { label: label.into(), points }
    }
}

/// One plot of a [`Figure`].
#[derive(Debug, Clone)]
pub struct Panel {
    /// Title above the plot.
    pub title: String,
    /// x-axis label.
    pub x: String,
    /// y-axis label.
    pub y: String,
    /// The lines.
    pub series: Vec<Series>,
    /// References (q_ref), drawn dashed, thicker and on top of `series`, so that a curve that
    /// tracks them does not hide them.
    pub references: Vec<Series>,
}

/// A figure: panels on a grid, one legend for all of them beside the grid.
#[derive(Debug, Clone)]
pub struct Figure {
    /// File stem under figures/.
    pub stem: String,
    /// Caption, also the figure's entry in the report's list.
    pub title: String,
    /// Panels per row.
    pub columns: usize,
    /// The panels, row by row.
    pub panels: Vec<Panel>,
}

/// An extra report section (the extension point of [`crate::write_with`]): for example the Monte Carlo
/// robustness section, with its percentile tables per controller and joint, its figure and the
/// worst sample.
#[derive(Debug, Clone)]
pub struct Section {
    /// Heading.
    pub title: String,
    /// Body, markdown, before the tables.
    pub markdown: String,
    /// Tables after the body, rendered like the report's own.
    pub tables: Vec<Table>,
    /// Figures the report draws into figures/ and lists with the others.
    pub figures: Vec<Figure>,
    /// Values the section adds to the notes' placeholders (`sweep.…` of the robustness section).
    pub values: Vec<(String, f64)>,
}

/// A markdown table: header cells and rows of cells, already formatted.
#[derive(Debug, Clone)]
pub struct Table {
    /// Header cells.
    pub head: Vec<String>,
    /// Rows of cells, each as long as `head`.
    pub rows: Vec<Vec<String>>,
}

/// "1.500" → "1.5", "2.000" → "2"; "-0" → "0".
pub(crate) fn trim(s: String) -> String {
    let s = if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.').to_owned() } else { s };
    if s == "-0" { "0".to_owned() } else { s }
}

/// A value in the report's text and tables: 4 significant digits, plain decimals from 0.01 to
/// 1e5, scientific otherwise.
#[must_use]
pub fn num(x: f64) -> String {
    if x == 0.0 {
        return "0".to_owned();
    }
    if !x.is_finite() {
        return format!("{x}");
    }
    let a = x.abs();
    if (0.01..1e5).contains(&a) {
        let decimals = (3 - a.log10().floor() as i32).max(0) as usize;
        trim(format!("{x:.decimals$}"))
    } else {
        let text = format!("{x:.3e}");
        let (mantissa, exponent) = text.split_once('e').unwrap_or((&text, "0"));
        format!("{}e{exponent}", trim(mantissa.to_owned()))
    }
}

/// "(a, b, c)" with [`num`].
pub(crate) fn tuple(v: &[f64]) -> String {
    format!("({})", v.iter().map(|x| num(*x)).collect::<Vec<_>>().join(", "))
}

/// How the report names joint `j` (from 0) of arm `A` after its number: " name" for a URDF
/// arm's joint, nothing for a joint the arm only numbers (see
/// [`hinfgen_sim::arm::joint_names`]).
pub(crate) fn joint_name<A: hinfgen_sim::Arm<N>, const N: usize>(j: usize) -> String {
    hinfgen_sim::arm::joint_names::<A, N>()[j].map_or(String::new(), |n| format!(" {n}"))
}

/// "joint 1", or "joint 1 (shoulder_pan_joint)" for a URDF arm's joint; `j` counts from 0.
pub(crate) fn joint_title<A: hinfgen_sim::Arm<N>, const N: usize>(j: usize) -> String {
    match hinfgen_sim::arm::joint_names::<A, N>()[j] {
        Some(n) => format!("joint {} ({n})", j + 1),
        None => format!("joint {}", j + 1),
    }
}
