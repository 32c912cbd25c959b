//! The plotting helpers the chart views share: time charts, lines and axes, the end of the
//! time axis, decimation to the chart's resolution and bounds that always draw.

use ratatui::layout::Constraint;
use ratatui::style::Style;
use ratatui::text::Span;
use ratatui::widgets::{Axis, Chart, Dataset, GraphType, LegendPosition};

use std::ops::Add;

use crate::model::response::Response;
use crate::tui::theme::Theme;

/// A chart against time from 0 to `t_end` with the legend top right, shown only when it takes
/// at most 1/`legend_share` of the width and half the height.
pub fn time_chart<'a>(
    theme: &Theme,
    block: ratatui::widgets::Block<'a>,
    datasets: Vec<Dataset<'a>>,
    t_end: f64,
    y_bounds: [f64; 2],
    legend_share: u32,
) -> Chart<'a> {
    Chart::new(datasets)
        .block(block)
        .legend_position(Some(LegendPosition::TopRight))
        .hidden_legend_constraints((Constraint::Ratio(1, legend_share), Constraint::Ratio(1, 2)))
        .x_axis(axis(theme, Some("t (s)".to_string()), [0.0, t_end]))
        .y_axis(axis(theme, None, y_bounds))
        .style(Style::default())
}

/// A dataset drawn as a line.
pub fn line<'a>(
    marker: ratatui::symbols::Marker,
    style: Style,
    data: &'a [(f64, f64)],
) -> Dataset<'a> {
    Dataset::default()
        .marker(marker)
        .graph_type(GraphType::Line)
        .style(style)
        .data(data)
}

/// An axis over `bounds` with labels at both ends and in the middle.
pub fn axis(theme: &Theme, title: Option<String>, bounds: [f64; 2]) -> Axis<'static> {
    let [lo, hi] = bounds;
    let axis = Axis::default()
        .bounds(bounds)
        .labels([lo, (lo + hi) / 2.0, hi].map(|v| Span::raw(axis_label(v))))
        .style(theme.dim);
    match title {
        Some(title) => axis.title(Span::styled(title, theme.dim)),
        None => axis,
    }
}

/// The end of the time axis: half a second after the motion has settled (and after the rear
/// wheel has left the bump), or the whole run if it never settles. The flat tail adds nothing
/// to read and would squeeze the response into the left of the chart.
pub fn shown_until(response: &Response) -> f64 {
    let end = response
        .t_s
        .last()
        .copied()
        .unwrap_or(1.0)
        .max(f64::MIN_POSITIVE);
    let events = &response.events;
    match response.oscillation.settling_time_s {
        Some(settle) => (events.front_on_s + settle)
            .max(events.rear_off_s)
            .add(0.5)
            .min(end),
        None => end,
    }
}

/// Reduces a series to at most two points per column (its minimum and maximum, in time
/// order), so that no peak is lost however narrow the chart. Non-finite samples are skipped:
/// a NaN or infinity must never reach the chart.
pub fn decimate(t_s: &[f64], values: &[f64], columns: usize, t_end: f64) -> Vec<(f64, f64)> {
    let mut points = Vec::with_capacity(columns * 2 + 2);
    // The column being collected, with its lowest and highest (t, value).
    type Column = (usize, (f64, f64), (f64, f64));
    let mut current: Option<Column> = None;
    let flush = |points: &mut Vec<(f64, f64)>, (_, min, max): Column| {
        let (first, second) = if min.0 <= max.0 {
            (min, max)
        } else {
            (max, min)
        };
        points.push(first);
        if second != first {
            points.push(second);
        }
    };
    for (&t, &v) in t_s.iter().zip(values) {
        if !(t.is_finite() && v.is_finite()) {
            continue;
        }
        let column = ((t / t_end) * columns as f64)
            .floor()
            .clamp(0.0, columns as f64) as usize;
        match current.as_mut() {
            Some((c, min, max)) if *c == column => {
                if v < min.1 {
                    *min = (t, v);
                }
                if v > max.1 {
                    *max = (t, v);
                }
            }
            _ => {
                if let Some(done) = current.take() {
                    flush(&mut points, done);
                }
                current = Some((column, (t, v), (t, v)));
            }
        }
    }
    if let Some(done) = current {
        flush(&mut points, done);
    }
    points
}

/// The smallest and largest finite value (0, 0 for none).
pub fn finite_range(values: &[f64]) -> (f64, f64) {
    let (lo, hi) = values
        .iter()
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| {
            (lo.min(v), hi.max(v))
        });
    if lo <= hi { (lo, hi) } else { (0.0, 0.0) }
}

/// Bounds with a margin; a flat series gets a band around its value so that it still draws.
pub fn padded_bounds(lo: f64, hi: f64) -> [f64; 2] {
    let span = hi - lo;
    if span > f64::EPSILON * hi.abs().max(lo.abs()).max(1e-300) && span.is_finite() {
        [lo - 0.05 * span, hi + 0.05 * span]
    } else {
        let pad = (lo.abs() * 0.1).max(1e-3);
        [lo - pad, hi + pad]
    }
}

/// A compact axis label with three significant digits.
pub fn axis_label(value: f64) -> String {
    let magnitude = value.abs();
    let text = if magnitude == 0.0 {
        "0".to_string()
    } else if magnitude >= 100.0 {
        format!("{value:.0}")
    } else if magnitude >= 10.0 {
        format!("{value:.1}")
    } else if magnitude >= 1.0 {
        format!("{value:.2}")
    } else if magnitude >= 0.01 {
        format!("{value:.3}")
    } else {
        format!("{value:.1e}")
    };
    if text.starts_with("-0") && text.trim_start_matches(['-', '0', '.']).is_empty() {
        "0".to_string()
    } else {
        text
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::halfcar::Signal;

    fn finite(points: &[(f64, f64)]) -> bool {
        points.iter().all(|(x, y)| x.is_finite() && y.is_finite())
    }

    fn chart_points(response: &Response, signal: Signal, columns: usize) -> Vec<(f64, f64)> {
        decimate(
            &response.t_s,
            response.signal(signal),
            columns,
            *response.t_s.last().unwrap(),
        )
    }

    #[test]
    fn decimation_keeps_every_peak_and_drops_non_finite_samples() {
        let t: Vec<f64> = (0..10_000).map(|k| k as f64 * 1e-3).collect();
        let mut v: Vec<f64> = t.iter().map(|&t| (40.0 * t).sin()).collect();
        v[1234] = 7.0; // a one-sample spike
        v[2000] = f64::NAN;
        v[3000] = f64::INFINITY;
        let points = decimate(&t, &v, 50, 10.0);
        assert!(points.len() <= 100);
        assert!(points.iter().all(|(x, y)| x.is_finite() && y.is_finite()));
        assert!(points.iter().any(|&(_, y)| y == 7.0), "the spike survives");
        let min = points.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
        assert!(min < -0.999);
        assert!(points.windows(2).all(|w| w[0].0 <= w[1].0), "time order");
    }

    #[test]
    fn flat_series_get_a_visible_band() {
        let [lo, hi] = padded_bounds(0.0, 0.0);
        assert!(lo < 0.0 && hi > 0.0);
        let [lo, hi] = padded_bounds(5.0, 5.0);
        assert!(lo < 5.0 && hi > 5.0);
        let [lo, hi] = padded_bounds(-1.0, 2.0);
        assert!(lo < -1.0 && hi > 2.0);
    }

    #[test]
    fn chart_points_of_a_real_response_are_finite() {
        let scenario = crate::Scenario::new(
            crate::presets::vehicle("C").unwrap(),
            crate::Bump::PAPER_EXAMPLE,
            crate::ProfileMode::Exact,
            50.0,
        );
        let response = crate::simulate(&scenario).unwrap();
        for signal in [
            Signal::VerticalAcceleration,
            Signal::Pitch,
            Signal::FrontCompression,
            Signal::RearCompression,
        ] {
            let points = chart_points(&response, signal, 80);
            assert!(finite(&points) && !points.is_empty());
        }
        assert_eq!(axis_label(-0.0001), "-1.0e-4");
        assert_eq!(axis_label(2.169), "2.17");
    }
}
