//! The figure of `bumpsim map`: one metric over the grid of two inputs as coloured cells, the
//! cells where a wheel leaves the road or a stop is struck crossed, the combinations the shape
//! does not allow left grey, and the region that is comfortable and safe outlined.

use plotters::prelude::*;

use super::{CAPTION_CHARS, TITLE_PX, WIDTH_PX, draw_error, wrapped};
use crate::error::Result;
use crate::format::trim_float;

/// A value in 4 significant digits, for the key and the caption.
fn short(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return trim_float(v);
    }
    let digits = (3 - v.abs().log10().floor() as i32).clamp(0, 8) as usize;
    trim_float(format!("{v:.digits$}").parse().unwrap_or(v))
}
use crate::model::studies::map::{Map, MapAxis, MapMetric};

/// Height of the grid panel (px).
const PANEL_PX: u32 = 620;
/// Width of the colour key at the right (px).
const KEY_PX: u32 = 110;

/// A colour from dark blue (0) through teal and green to yellow (1): perceptually ordered and
/// readable in grey, after the viridis map.
fn colour(t: f64) -> RGBColor {
    const STOPS: [(f64, (u8, u8, u8)); 5] = [
        (0.0, (68, 1, 84)),
        (0.25, (59, 82, 139)),
        (0.5, (33, 145, 140)),
        (0.75, (94, 201, 98)),
        (1.0, (253, 231, 37)),
    ];
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let i = STOPS.iter().position(|(s, _)| *s >= t).unwrap_or(4).max(1);
    let (a, ca) = STOPS[i - 1];
    let (b, cb) = STOPS[i];
    let u = if b > a { (t - a) / (b - a) } else { 0.0 };
    let mix = |x: u8, y: u8| (f64::from(x) + (f64::from(y) - f64::from(x)) * u).round() as u8;
    RGBColor(mix(ca.0, cb.0), mix(ca.1, cb.1), mix(ca.2, cb.2))
}

/// The cell edges of an axis: halfway between values, half a step beyond the ends.
fn edges(axis: &MapAxis) -> Vec<f64> {
    let v = &axis.values;
    if v.len() == 1 {
        let half = (v[0].abs() * 0.05).max(1e-3);
        return vec![v[0] - half, v[0] + half];
    }
    let mut e = Vec::with_capacity(v.len() + 1);
    e.push(v[0] - (v[1] - v[0]) / 2.0);
    for w in v.windows(2) {
        e.push((w[0] + w[1]) / 2.0);
    }
    let n = v.len();
    e.push(v[n - 1] + (v[n - 1] - v[n - 2]) / 2.0);
    e
}

fn axis_label(axis: &MapAxis) -> String {
    format!("{} ({})", axis.input.name(), axis.input.unit())
}

/// The heat map of `metric` as an SVG document; `feasible` (one flag per cell, as
/// [`Map::cells`]) is outlined, and `criterion` says in the caption what it means.
pub fn heatmap_svg(
    title: &str,
    map: &Map,
    metric: MapMetric,
    feasible: &[Vec<bool>],
    criterion: &str,
) -> Result<String> {
    let values = map.values(metric);
    let (lo, hi) = map.range(metric).unwrap_or((0.0, 1.0));
    let span = if hi > lo { hi - lo } else { 1.0 };
    let title_lines = wrapped(&[title.to_string()], 80);
    let caption = wrapped(
        &[format!(
            "colour: {} from {} (dark) to {} (yellow); × a wheel off the road or a stop struck; grey: not a valid bump; black outline: {criterion}",
            metric.label(),
            short(lo),
            short(hi)
        )],
        CAPTION_CHARS,
    );
    let caption_px = 20 * caption.len() as u32 + 10;
    let height = TITLE_PX * title_lines.len() as u32 + PANEL_PX + caption_px;
    let (xe, ye) = (edges(&map.x), edges(&map.y));
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (WIDTH_PX, height)).into_drawing_area();
        root.fill(&WHITE).map_err(draw_error)?;
        let (top, rest) = root.split_vertically(TITLE_PX * title_lines.len() as u32);
        for (i, line) in title_lines.iter().enumerate() {
            top.draw(&Text::new(
                line.clone(),
                (12, 10 + TITLE_PX as i32 * i as i32),
                ("sans-serif", 20).into_font().color(&BLACK),
            ))
            .map_err(draw_error)?;
        }
        let (panel, bottom) = rest.split_vertically(PANEL_PX);
        let (grid_area, key_area) = panel.split_horizontally(WIDTH_PX - KEY_PX);
        let mut chart = ChartBuilder::on(&grid_area)
            .margin(10)
            .x_label_area_size(45)
            .y_label_area_size(75)
            .build_cartesian_2d(xe[0]..xe[xe.len() - 1], ye[0]..ye[ye.len() - 1])
            .map_err(draw_error)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc(axis_label(&map.x))
            .y_desc(axis_label(&map.y))
            .label_style(("sans-serif", 13))
            .axis_desc_style(("sans-serif", 14))
            .draw()
            .map_err(draw_error)?;
        for (j, row) in map.cells.iter().enumerate() {
            for (i, cell) in row.iter().enumerate() {
                let corners = [(xe[i], ye[j]), (xe[i + 1], ye[j + 1])];
                let fill = match values[j][i] {
                    Some(v) => colour((v - lo) / span).filled(),
                    None => RGBColor(220, 220, 220).filled(),
                };
                chart
                    .draw_series(std::iter::once(Rectangle::new(corners, fill)))
                    .map_err(draw_error)?;
                if let Some(c) = cell
                    && !c.safe
                {
                    let (cx, cy) = ((xe[i] + xe[i + 1]) / 2.0, (ye[j] + ye[j + 1]) / 2.0);
                    chart
                        .draw_series(std::iter::once(Text::new(
                            "×",
                            (cx, cy),
                            ("sans-serif", 14).into_font().color(&WHITE),
                        )))
                        .map_err(draw_error)?;
                }
            }
        }
        // The outline: every cell edge between a feasible cell and one that is not (or the
        // grid's border).
        let is = |j: isize, i: isize| -> bool {
            j >= 0
                && i >= 0
                && feasible
                    .get(j as usize)
                    .and_then(|r| r.get(i as usize))
                    .copied()
                    .unwrap_or(false)
        };
        let mut segments = Vec::new();
        for j in 0..map.cells.len() as isize {
            for i in 0..map.cells[j as usize].len() as isize {
                if !is(j, i) {
                    continue;
                }
                let (x0, x1) = (xe[i as usize], xe[i as usize + 1]);
                let (y0, y1) = (ye[j as usize], ye[j as usize + 1]);
                if !is(j, i - 1) {
                    segments.push([(x0, y0), (x0, y1)]);
                }
                if !is(j, i + 1) {
                    segments.push([(x1, y0), (x1, y1)]);
                }
                if !is(j - 1, i) {
                    segments.push([(x0, y0), (x1, y0)]);
                }
                if !is(j + 1, i) {
                    segments.push([(x0, y1), (x1, y1)]);
                }
            }
        }
        chart
            .draw_series(
                segments
                    .into_iter()
                    .map(|s| PathElement::new(s.to_vec(), BLACK.stroke_width(3))),
            )
            .map_err(draw_error)?;
        // The colour key: a bar from the smallest value (bottom) to the largest (top).
        let steps = 40;
        let (kx0, kx1) = (20, 45);
        let (ky0, ky1) = (30i32, PANEL_PX as i32 - 60);
        for s in 0..steps {
            let t = f64::from(s) / f64::from(steps - 1);
            let y_top = ky1 - ((f64::from(ky1 - ky0) * f64::from(s + 1)) / f64::from(steps)) as i32;
            let y_bottom = ky1 - ((f64::from(ky1 - ky0) * f64::from(s)) / f64::from(steps)) as i32;
            key_area
                .draw(&Rectangle::new(
                    [(kx0, y_top), (kx1, y_bottom)],
                    colour(t).filled(),
                ))
                .map_err(draw_error)?;
        }
        for (text, y) in [(short(hi), ky0), (short(lo), ky1 - 12)] {
            key_area
                .draw(&Text::new(
                    text,
                    (kx1 + 5, y),
                    ("sans-serif", 13).into_font().color(&BLACK),
                ))
                .map_err(draw_error)?;
        }
        for (i, line) in caption.iter().enumerate() {
            bottom
                .draw(&Text::new(
                    line.clone(),
                    (12, 4 + 20 * i as i32),
                    ("sans-serif", 15).into_font().color(&BLACK),
                ))
                .map_err(draw_error)?;
        }
        root.present().map_err(draw_error)?;
    }
    Ok(svg)
}
