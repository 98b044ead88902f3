//! Drawing a [`Figure`] into SVG and PNG with plotters: panels on a grid and one legend.

use std::path::Path;

use plotters::prelude::*;

use crate::doc::{Figure, trim};

const COLOURS: [RGBColor; 8] = [
    RGBColor(0, 0, 0),
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(140, 86, 75),
    RGBColor(23, 190, 207),
];

/// Width of the legend column [px].
const LEGEND_WIDTH: u32 = 300;
/// Size of one panel [px].
const PANEL: (u32, u32) = (640, 300);

/// A tick label for `v` on an axis spanning [lo, hi]: plain decimals with as many digits as the
/// tick spacing needs when the axis's magnitude is ordinary (1e-3 to 1e5), clean scientific
/// notation otherwise, and "0" for values that are round-off next to the span.
#[must_use]
pub fn tick_label(v: f64, lo: f64, hi: f64) -> String {
    let span = (hi - lo).abs();
    let mag = lo.abs().max(hi.abs());
    if mag == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    if v.abs() <= 1e-9 * span.max(f64::MIN_POSITIVE) {
        return "0".to_owned();
    }
    // Plotters puts about ten ticks on an axis; one more digit than their spacing needs
    // covers its 2-, 2.5- and 5-steps.
    let spacing = if span > 0.0 { span / 10.0 } else { mag };
    let digits = |scale: f64| ((-(spacing / scale).log10()).ceil() + 1.0).clamp(0.0, 15.0) as usize;
    if (1e-3..1e5).contains(&mag) {
        trim(format!("{v:.*}", digits(1.0)))
    } else {
        let exponent = mag.log10().floor() as i32;
        let scale = 10f64.powi(exponent);
        format!("{}e{exponent}", trim(format!("{:.*}", digits(scale).min(6), v / scale)))
    }
}

fn draw<DB: DrawingBackend>(root: &DrawingArea<DB, plotters::coord::Shift>, fig: &Figure) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let e = |err: DrawingAreaErrorKind<DB::ErrorType>| err.to_string();
    root.fill(&WHITE).map_err(e)?;
    let root = root.titled(&fig.title, ("sans-serif", 22)).map_err(e)?;
    let (width, _) = root.dim_in_pixel();
    let (grid, legend) = root.split_horizontally(width.saturating_sub(LEGEND_WIDTH));
    // One colour per label over the whole figure, in order of first appearance.
    let mut labels: Vec<(&str, bool)> = Vec::new();
    for p in &fig.panels {
        // References first: they take the first colour, black.
        let lines = p.references.iter().map(|s| (s, true)).chain(p.series.iter().map(|s| (s, false)));
        for (s, dashed) in lines {
            if !labels.iter().any(|(l, _)| *l == s.label) {
                labels.push((&s.label, dashed));
            }
        }
    }
    let colour = |label: &str| COLOURS[labels.iter().position(|(l, _)| *l == label).unwrap_or(0) % COLOURS.len()];
    let columns = fig.columns.max(1);
    let rows = fig.panels.len().div_ceil(columns);
    let areas = grid.split_evenly((rows, columns));
    for (area, panel) in areas.iter().zip(&fig.panels) {
        let (mut x0, mut x1, mut y0, mut y1) = (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY);
        for s in panel.series.iter().chain(&panel.references) {
            for &(a, b) in &s.points {
                x0 = x0.min(a);
                x1 = x1.max(a);
                y0 = y0.min(b);
                y1 = y1.max(b);
            }
        }
        if !(x0.is_finite() && x1.is_finite()) {
            (x0, x1) = (0.0, 1.0);
        }
        if !(y0.is_finite() && y1.is_finite()) {
            (y0, y1) = (0.0, 0.0);
        }
        if x1 <= x0 {
            x1 = x0 + 1.0;
        }
        // A flat line (u = 0 under computed torque) gets a unit-sized band around it.
        let pad = if y1 > y0 { 0.05 * (y1 - y0) } else { y0.abs().max(1.0) * 0.5 };
        let (ylo, yhi) = (y0 - pad, y1 + pad);
        let mut chart = ChartBuilder::on(area)
            .caption(&panel.title, ("sans-serif", 16))
            .margin(8)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d(x0..x1, ylo..yhi)
            .map_err(e)?;
        chart
            .configure_mesh()
            .x_desc(panel.x.as_str())
            .y_desc(panel.y.as_str())
            .x_labels(8)
            .y_labels(8)
            .x_label_formatter(&|v| tick_label(*v, x0, x1))
            .y_label_formatter(&|v| tick_label(*v, ylo, yhi))
            .draw()
            .map_err(e)?;
        for s in &panel.series {
            let c = colour(&s.label);
            chart.draw_series(LineSeries::new(s.points.iter().copied(), c.stroke_width(2))).map_err(e)?;
        }
        // The dashed references last, so that the measured curves do not hide them.
        for s in &panel.references {
            let c = colour(&s.label);
            chart.draw_series(DashedLineSeries::new(s.points.iter().copied(), 10, 6, c.stroke_width(3))).map_err(e)?;
        }
    }
    // The legend, beside the panels so that it covers no curve.
    for (k, (label, dashed)) in labels.iter().enumerate() {
        let y = 40 + 24 * k as i32;
        let c = colour(label);
        let style = c.stroke_width(if *dashed { 3 } else { 2 });
        if *dashed {
            legend.draw(&PathElement::new(vec![(10, y), (20, y)], style)).map_err(e)?;
            legend.draw(&PathElement::new(vec![(26, y), (36, y)], style)).map_err(e)?;
        } else {
            legend.draw(&PathElement::new(vec![(10, y), (36, y)], style)).map_err(e)?;
        }
        legend.draw(&Text::new((*label).to_owned(), (44, y - 8), ("sans-serif", 15))).map_err(e)?;
    }
    root.present().map_err(e)?;
    Ok(())
}

fn figure_size(fig: &Figure) -> (u32, u32) {
    let columns = fig.columns.max(1) as u32;
    let rows = fig.panels.len().div_ceil(fig.columns.max(1)) as u32;
    (PANEL.0 * columns + LEGEND_WIDTH, PANEL.1 * rows.max(1) + 40)
}

/// Write `<stem>.svg` and `<stem>.png` under `dir`.
pub fn draw_figure(dir: &Path, fig: &Figure) -> Result<(), String> {
    let size = figure_size(fig);
    let svg = dir.join(format!("{}.svg", fig.stem));
    draw(&SVGBackend::new(&svg, size).into_drawing_area(), fig).map_err(|m| format!("{}: {m}", svg.display()))?;
    let png = dir.join(format!("{}.png", fig.stem));
    draw(&BitMapBackend::new(&png, size).into_drawing_area(), fig).map_err(|m| format!("{}: {m}", png.display()))
}
