//! Figures a report can take as they are: SVG drawn with the plotters crate.
//!
//! A [`Figure`] is a title, panels stacked one above the other on a common x axis, and a
//! caption (the verdict). Each [`Panel`] has its own y axis with its unit, its curves, a legend,
//! optionally the road height under the wheels on a second y axis at the right, vertical marks
//! (a wheel meeting the bump, a speed where a check fails) and horizontal limits. The builders
//! in [`figures`] make the figure of each command from the same results its table prints.
//!
//! The SVG backend writes text as `<text>` elements, so nothing here needs a font file or the
//! system's font configuration; the viewer draws the text in its own sans-serif font.

pub mod figures;
pub mod heatmap;

use plotters::prelude::*;

use crate::error::{Error, Result};

/// One curve.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// The legend's text.
    pub label: String,
    /// The points (x, y); points with a non-finite coordinate are left out.
    pub points: Vec<(f64, f64)>,
    /// Drawn as separate dots rather than a line (measurements).
    pub dots: bool,
}

impl Series {
    /// A line through `points`.
    pub fn line(label: impl Into<String>, points: Vec<(f64, f64)>) -> Series {
        Series {
            label: label.into(),
            points,
            dots: false,
        }
    }
}

/// A vertical line at one x, with its label (a wheel event, a crossing speed).
#[derive(Debug, Clone, PartialEq)]
pub struct Mark {
    /// Where (x).
    pub x: f64,
    /// What happens there.
    pub label: String,
}

/// A horizontal line at one y, with its label (a limit).
#[derive(Debug, Clone, PartialEq)]
pub struct Level {
    /// Where (y).
    pub y: f64,
    /// What it is.
    pub label: String,
}

/// One chart of a figure.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Panel {
    /// Above the chart.
    pub title: String,
    /// The y axis, with its unit: `vertical acceleration (m/s²)`.
    pub y_label: String,
    /// The curves, one colour each.
    pub series: Vec<Series>,
    /// Curves on the second y axis (at the right), drawn thin and grey: the road.
    pub secondary: Vec<Series>,
    /// The second y axis, with its unit: `road (mm)`.
    pub secondary_label: String,
    /// Vertical marks.
    pub marks: Vec<Mark>,
    /// Horizontal limits.
    pub levels: Vec<Level>,
}

/// A whole figure.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Figure {
    /// On top.
    pub title: String,
    /// The x axis, with its unit: `time (s)`.
    pub x_label: String,
    /// The panels, top to bottom.
    pub panels: Vec<Panel>,
    /// Lines under the panels: the verdict.
    pub caption: Vec<String>,
}

/// Width of a figure (px).
pub const WIDTH_PX: u32 = 960;
/// Height of each panel (px).
pub const PANEL_HEIGHT_PX: u32 = 260;
pub(crate) const TITLE_PX: u32 = 40;
const CAPTION_LINE_PX: u32 = 20;

/// Curve colours, told apart in print and by colour-blind readers (Okabe–Ito).
const PALETTE: [RGBColor; 10] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
    RGBColor(0, 0, 0),
    RGBColor(120, 60, 150),
    RGBColor(140, 90, 40),
    RGBColor(100, 100, 100),
];
const ROAD: RGBColor = RGBColor(150, 150, 150);
const MARK: RGBColor = RGBColor(120, 120, 120);
const LIMIT: RGBColor = RGBColor(200, 0, 0);

fn finite(points: &[(f64, f64)]) -> impl Iterator<Item = (f64, f64)> + '_ {
    points
        .iter()
        .copied()
        .filter(|(x, y)| x.is_finite() && y.is_finite())
}

/// Curves drawn with more points than this are thinned to it.
const MAX_DRAWN_POINTS: usize = 2 * WIDTH_PX as usize;

/// The points of a curve as drawn: all of them when there are few, else in each of
/// `MAX_DRAWN_POINTS / 4` stretches of equal count the first, the lowest, the highest and the
/// last point, in order, so that no peak is lost at the figure's resolution (and a run of
/// 10⁵ samples does not make a file of megabytes).
fn drawn(points: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let points: Vec<(f64, f64)> = finite(points).collect();
    if points.len() <= MAX_DRAWN_POINTS {
        return points;
    }
    let buckets = MAX_DRAWN_POINTS / 4;
    let size = points.len().div_ceil(buckets);
    let mut out = Vec::with_capacity(MAX_DRAWN_POINTS);
    for chunk in points.chunks(size) {
        let (mut lo, mut hi) = (0, 0);
        for (i, p) in chunk.iter().enumerate() {
            if p.1 < chunk[lo].1 {
                lo = i;
            }
            if p.1 > chunk[hi].1 {
                hi = i;
            }
        }
        let mut keep = [0, lo, hi, chunk.len() - 1];
        keep.sort_unstable();
        for (j, &i) in keep.iter().enumerate() {
            if j == 0 || i != keep[j - 1] {
                out.push(chunk[i]);
            }
        }
    }
    out
}

/// The range of some values with a margin of 5 % each side; a single value or none gets a
/// range of its own.
fn padded(values: impl Iterator<Item = f64>) -> std::ops::Range<f64> {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if !(lo.is_finite() && hi.is_finite()) {
        return 0.0..1.0;
    }
    let span = hi - lo;
    if span <= f64::EPSILON * hi.abs().max(1.0) {
        let half = (hi.abs() * 0.05).max(1e-9);
        return lo - half..hi + half;
    }
    lo - 0.05 * span..hi + 0.05 * span
}

pub(crate) fn draw_error(e: impl std::fmt::Display) -> Error {
    Error::numerical(format!("cannot draw the figure: {e}"))
}

/// Characters of caption on one line of a figure [`WIDTH_PX`] wide.
pub(crate) const CAPTION_CHARS: usize = 115;
/// Characters of title on one line.
const TITLE_CHARS: usize = 85;

/// Lines broken at spaces to at most `width` characters, continuations indented.
pub(crate) fn wrapped(lines: &[String], width: usize) -> Vec<String> {
    let mut out = Vec::new();
    for line in lines {
        let mut current = String::new();
        for word in line.split(' ') {
            if !current.is_empty() && current.chars().count() + 1 + word.chars().count() > width {
                out.push(std::mem::take(&mut current));
                current.push_str("    ");
            } else if !current.is_empty() && !current.ends_with("    ") {
                current.push(' ');
            }
            current.push_str(word);
        }
        out.push(current);
    }
    out
}

/// The figure as an SVG document.
pub fn render_svg(figure: &Figure) -> Result<String> {
    let panels = figure.panels.len().max(1) as u32;
    let caption = wrapped(&figure.caption, CAPTION_CHARS);
    let title = wrapped(std::slice::from_ref(&figure.title), TITLE_CHARS);
    let caption_px = CAPTION_LINE_PX * caption.len() as u32 + 10;
    let height = TITLE_PX * title.len() as u32 + PANEL_HEIGHT_PX * panels + caption_px;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (WIDTH_PX, height)).into_drawing_area();
        root.fill(&WHITE).map_err(draw_error)?;
        let (top, rest) = root.split_vertically(TITLE_PX * title.len() as u32);
        for (i, line) in title.iter().enumerate() {
            top.draw(&Text::new(
                line.clone(),
                (12, 10 + TITLE_PX as i32 * i as i32),
                ("sans-serif", 20).into_font().color(&BLACK),
            ))
            .map_err(draw_error)?;
        }
        let (charts, bottom) = rest.split_vertically(PANEL_HEIGHT_PX * panels);
        let areas = charts.split_evenly((panels as usize, 1));
        let x_range = padded(
            figure
                .panels
                .iter()
                .flat_map(|p| p.series.iter().chain(&p.secondary))
                .flat_map(|s| finite(&s.points).map(|(x, _)| x))
                .chain(
                    figure
                        .panels
                        .iter()
                        .flat_map(|p| p.marks.iter().map(|m| m.x)),
                ),
        );
        for (area, panel) in areas.iter().zip(&figure.panels) {
            draw_panel(area, panel, &figure.x_label, x_range.clone())?;
        }
        for (i, line) in caption.iter().enumerate() {
            bottom
                .draw(&Text::new(
                    line.clone(),
                    (12, 4 + CAPTION_LINE_PX as i32 * i as i32),
                    ("sans-serif", 15).into_font().color(&BLACK),
                ))
                .map_err(draw_error)?;
        }
        root.present().map_err(draw_error)?;
    }
    Ok(svg)
}

fn draw_panel(
    area: &DrawingArea<SVGBackend, plotters::coord::Shift>,
    panel: &Panel,
    x_label: &str,
    x_range: std::ops::Range<f64>,
) -> Result<()> {
    let y_range = padded(
        panel
            .series
            .iter()
            .flat_map(|s| finite(&s.points).map(|(_, y)| y))
            .chain(panel.levels.iter().map(|l| l.y)),
    );
    let road = !panel.secondary.is_empty();
    let mut builder = ChartBuilder::on(area);
    builder
        .margin(8)
        .caption(panel.title.as_str(), ("sans-serif", 16))
        .x_label_area_size(38)
        .y_label_area_size(70);
    if road {
        builder.right_y_label_area_size(60);
    }
    let secondary_range = padded(
        panel
            .secondary
            .iter()
            .flat_map(|s| finite(&s.points).map(|(_, y)| y))
            .chain(std::iter::once(0.0)),
    );
    let mut chart = builder
        .build_cartesian_2d(x_range.clone(), y_range.clone())
        .map_err(draw_error)?
        .set_secondary_coord(x_range, secondary_range);
    chart
        .configure_mesh()
        .x_desc(x_label)
        .y_desc(panel.y_label.as_str())
        .light_line_style(WHITE.mix(0.0))
        .label_style(("sans-serif", 13))
        .axis_desc_style(("sans-serif", 14))
        .draw()
        .map_err(draw_error)?;
    if road {
        chart
            .configure_secondary_axes()
            .y_desc(panel.secondary_label.as_str())
            .label_style(("sans-serif", 13))
            .axis_desc_style(("sans-serif", 14))
            .draw()
            .map_err(draw_error)?;
    }
    for (i, series) in panel.secondary.iter().enumerate() {
        let style = ShapeStyle {
            color: ROAD.mix(if i == 0 { 0.9 } else { 0.5 }),
            filled: false,
            stroke_width: 1,
        };
        chart
            .draw_secondary_series(LineSeries::new(drawn(&series.points), style))
            .map_err(draw_error)?
            .label(series.label.as_str())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], style));
    }
    for (i, series) in panel.series.iter().enumerate() {
        let color = PALETTE[i % PALETTE.len()];
        if series.dots {
            chart
                .draw_series(finite(&series.points).map(|p| Circle::new(p, 4, color.filled())))
                .map_err(draw_error)?
                .label(series.label.as_str())
                .legend(move |(x, y)| Circle::new((x + 10, y), 4, color.filled()));
        } else {
            chart
                .draw_series(LineSeries::new(
                    drawn(&series.points),
                    color.stroke_width(2),
                ))
                .map_err(draw_error)?
                .label(series.label.as_str())
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
                });
        }
    }
    let (y0, y1) = (y_range.start, y_range.end);
    for (i, mark) in panel.marks.iter().enumerate() {
        if !mark.x.is_finite() {
            continue;
        }
        chart
            .draw_series(std::iter::once(PathElement::new(
                vec![(mark.x, y0), (mark.x, y1)],
                MARK.stroke_width(1),
            )))
            .map_err(draw_error)?;
        chart
            .draw_series(std::iter::once(Text::new(
                mark.label.clone(),
                // Staggered, so that the labels of marks close together stay legible.
                (mark.x, y1 - (y1 - y0) * 0.07 * (i % 4) as f64),
                ("sans-serif", 12).into_font().color(&MARK),
            )))
            .map_err(draw_error)?;
    }
    for level in &panel.levels {
        if !level.y.is_finite() {
            continue;
        }
        let (x0, x1) = (chart.x_range().start, chart.x_range().end);
        chart
            .draw_series(std::iter::once(PathElement::new(
                vec![(x0, level.y), (x1, level.y)],
                LIMIT.stroke_width(1),
            )))
            .map_err(draw_error)?
            .label(level.label.as_str())
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], LIMIT.stroke_width(1)));
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK.mix(0.4))
        .label_font(("sans-serif", 13))
        .draw()
        .map_err(draw_error)?;
    Ok(())
}

/// Writes a figure to `path` (through [`crate::files::save`], replacing a file of that name:
/// the user named it).
pub fn save_svg(figure: &Figure, path: &std::path::Path) -> Result<std::path::PathBuf> {
    save_svg_text(&render_svg(figure)?, path)
}

/// Writes an SVG document already drawn to `path`, as [`save_svg`] does.
pub fn save_svg_text(svg: &str, path: &std::path::Path) -> Result<std::path::PathBuf> {
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => std::path::Path::new("."),
    };
    let name = path
        .file_name()
        .and_then(|n| n.to_str())
        .ok_or_else(|| Error::input("plot", format!("`{}` is not a file name", path.display())))?;
    match crate::files::save(dir, name, svg, crate::files::IfExists::Replace)? {
        crate::files::Saved::Written(p) | crate::files::Saved::Exists(p) => Ok(p),
    }
}
