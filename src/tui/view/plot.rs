//! The plotting helpers the chart views share: time charts, lines and axes, the end of the
//! time axis, decimation to the chart's resolution and bounds that always draw.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::symbols::Marker;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Axis, Block, Chart, Clear, Dataset, GraphType, Paragraph};

use crate::tui::theme::Theme;

/// An axis with round tick values: a 1-2-5 step (0.1, 0.2, 0.5, 1, 2, …) that gives at most
/// the number of ticks asked for, and bounds widened to the ticks either side of the data, so
/// that every label is a round number and sits where its value is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NiceAxis {
    /// The first tick (the lower bound).
    pub lo: f64,
    /// The last tick (the upper bound).
    pub hi: f64,
    /// The spacing of the ticks.
    pub step: f64,
}

impl NiceAxis {
    /// The axis over at least `lo`..`hi` with at most `max_ticks` (at least 2) ticks. A flat
    /// or empty range gets a band around its value, so that it still draws.
    pub fn new(lo: f64, hi: f64, max_ticks: usize) -> NiceAxis {
        NiceAxis::first(lo, hi, |axis| axis.ticks().len() <= max_ticks.max(2))
    }

    /// The horizontal axis over at least `lo`..`hi` whose labels fit a graph `width` columns
    /// wide (a chart gives each of n labels `width / n - 1` columns), at most 8 ticks.
    pub fn fitting(lo: f64, hi: f64, width: u16) -> NiceAxis {
        NiceAxis::first(lo, hi, |axis| {
            let n = axis.ticks().len();
            let longest = axis.labels().iter().map(|l| l.chars().count()).max();
            n <= 8 && (n * (longest.unwrap_or(0) + 1)) as u16 <= width
        })
    }

    /// The axis of the finest 1-2-5 step that `fits`, or of two ticks when none does.
    fn first(lo: f64, hi: f64, fits: impl Fn(&NiceAxis) -> bool) -> NiceAxis {
        let (lo, hi) = if lo.is_finite() && hi.is_finite() && lo <= hi {
            (lo, hi)
        } else {
            (0.0, 0.0)
        };
        let [lo, hi] = if hi - lo > f64::EPSILON * hi.abs().max(lo.abs()).max(1e-300) {
            [lo, hi]
        } else {
            padded_bounds(lo, hi)
        };
        // From a step of a hundredth of the range up: the first that fits is the finest.
        let magnitude = 10f64.powf(((hi - lo) / 100.0).log10().floor());
        for power in 0..6 {
            for factor in [1.0, 2.0, 5.0] {
                let step = factor * magnitude * 10f64.powi(power);
                let axis = NiceAxis {
                    lo: (lo / step + 1e-9).floor() * step,
                    hi: (hi / step - 1e-9).ceil() * step,
                    step,
                };
                if fits(&axis) {
                    return axis;
                }
            }
        }
        NiceAxis {
            lo,
            hi,
            step: hi - lo,
        }
    }

    /// The bounds for the chart.
    pub fn bounds(&self) -> [f64; 2] {
        [self.lo, self.hi]
    }

    /// The tick values from the lower bound to the upper one.
    pub fn ticks(&self) -> Vec<f64> {
        let count = ((self.hi - self.lo) / self.step).round() as usize;
        (0..=count)
            .map(|i| self.lo + i as f64 * self.step)
            .collect()
    }

    /// The tick labels, with as many decimals as the step needs and no `-0`.
    pub fn labels(&self) -> Vec<String> {
        let decimals = (-self.step.log10() - 1e-9).ceil().clamp(0.0, 9.0) as usize;
        self.ticks()
            .into_iter()
            .map(|v| {
                let text = format!("{v:.decimals$}");
                if text.trim_start_matches(['-', '0', '.']).is_empty() {
                    "0".to_string()
                } else {
                    text
                }
            })
            .collect()
    }

    /// The axis widget with blank labels as wide as the real ones: the chart keeps their room
    /// and [`draw_chart`] writes them on the rows of their values.
    pub fn reserved_axis(&self, theme: &Theme) -> Axis<'static> {
        Axis::default()
            .bounds(self.bounds())
            .labels(
                self.labels()
                    .into_iter()
                    .map(|l| Span::raw(" ".repeat(l.chars().count()))),
            )
            .style(theme.dim)
    }

    /// The axis widget.
    pub fn axis(&self, theme: &Theme, title: Option<String>) -> Axis<'static> {
        let axis = Axis::default()
            .bounds(self.bounds())
            .labels(self.labels().into_iter().map(Span::raw))
            .style(theme.dim);
        match title {
            Some(title) => axis.title(Span::styled(title, theme.dim)),
            None => axis,
        }
    }
}

/// Most ticks the vertical axis of a chart `area` high has room for (a label a row): the
/// graph's rows, which are the area's less its two borders, the horizontal axis and that
/// axis's labels. With one more, two ticks fall on one row (ratatui drew the later label over
/// the earlier: `-5` over `-10` read `-50`; [`draw_chart`] keeps the first).
pub fn y_ticks(area: Rect) -> usize {
    usize::from(area.height.saturating_sub(4)).clamp(2, 7)
}

/// The width of the graph in a chart `area` wide: its borders, the vertical axis and its
/// labels (about five characters) take the rest.
pub fn graph_width(area: Rect) -> u16 {
    area.width.saturating_sub(8)
}

/// Where a bordered chart in `area` with axes `x` and `y` draws its curves (ratatui's chart
/// layout, for axes with labels and the horizontal axis' labels aligned left).
pub fn plot_rect(area: Rect, x: &NiceAxis, y: &NiceAxis) -> Rect {
    let inner = Rect::new(
        area.x.saturating_add(1),
        area.y.saturating_add(1),
        area.width.saturating_sub(2),
        area.height.saturating_sub(2),
    );
    if inner.width == 0 || inner.height == 0 {
        return Rect::new(inner.x, inner.y, 0, 0);
    }
    let mut bottom = inner.bottom() - 1;
    // The horizontal axis' labels, then the axis, each take the bottom row when there is one.
    if bottom > inner.top() {
        bottom -= 1;
    }
    let widest_y = y
        .labels()
        .iter()
        .map(|l| l.chars().count())
        .max()
        .unwrap_or(0) as u16;
    // The first label of the time axis starts under the vertical axis, its last character
    // in the axis' column.
    let first_x = x
        .labels()
        .first()
        .map_or(0, |l| l.chars().count() as u16)
        .saturating_sub(1);
    let mut left = inner.left() + widest_y.max(first_x).min(inner.width / 3);
    if bottom > inner.top() {
        bottom -= 1;
    }
    if left + 1 < inner.right() {
        left += 1;
    }
    Rect::new(
        left,
        inner.top(),
        inner.right().saturating_sub(left),
        bottom - inner.top() + 1,
    )
}

/// How many rows of dots a cell holds for `marker` (the chart's vertical resolution per row).
fn dots_per_row(marker: Marker) -> u16 {
    match marker {
        Marker::Braille | Marker::Octant => 4,
        Marker::Sextant => 3,
        Marker::HalfBlock | Marker::Quadrant => 2,
        _ => 1,
    }
}

/// The row of a chart's plot (`plot`, from [`plot_rect`]) where a curve drawn with `marker` over
/// the vertical axis `y` passes through the value `v`: the row of the dot ratatui's canvas
/// paints for it (`round((hi − v)·(rows·dots − 1)/(hi − lo))`, then the dot's cell).
fn row_of(plot: Rect, y: &NiceAxis, marker: Marker, v: f64) -> Option<u16> {
    let dots = dots_per_row(marker);
    let resolution = f64::from(plot.height) * f64::from(dots);
    let span = y.hi - y.lo;
    // A tick summed as `lo + i·step` may pass a bound by a rounding (0.4000000000000001 on
    // an axis to 0.4): it is still that bound's tick.
    let slack = 1e-9 * span;
    if plot.height == 0
        || span.is_nan()
        || span <= 0.0
        || !(y.lo - slack..=y.hi + slack).contains(&v)
    {
        return None;
    }
    let v = v.clamp(y.lo, y.hi);
    let dot = ((y.hi - v) * (resolution - 1.0) / span).round() as u16;
    Some(plot.top() + (dot / dots).min(plot.height - 1))
}

/// Renders `chart` (its vertical axis [`NiceAxis::reserved_axis`] of `y`) into `area` and
/// writes `y`'s labels where the chart draws their values. Ratatui spaces a vertical axis'
/// labels evenly over the rows (label `i` of `n` on row `i·(rows − 1)/(n − 1)`, rounded down),
/// which on a chart of a few rows puts a label up to a row away from its value, and two labels
/// on one row when there are more labels than rows; each label here is on the row of the dot
/// the curve's marker paints for its value.
pub fn draw_chart(
    frame: &mut Frame,
    theme: &Theme,
    chart: Chart<'_>,
    area: Rect,
    x: &NiceAxis,
    y: &NiceAxis,
) {
    frame.render_widget(chart, area);
    let plot = plot_rect(area, x, y);
    let left = area.x.saturating_add(1);
    let width = plot.left().saturating_sub(left).saturating_sub(1);
    if width == 0 {
        return;
    }
    let mut taken: Vec<u16> = Vec::new();
    for (value, label) in y.ticks().into_iter().zip(y.labels()) {
        let Some(row) = row_of(plot, y, theme.marker, value) else {
            continue;
        };
        // Never two labels on one row (a chart of fewer rows than ticks keeps the first).
        if taken.contains(&row) {
            continue;
        }
        taken.push(row);
        frame.render_widget(
            Paragraph::new(Span::styled(label, theme.dim)),
            Rect::new(left, row, width, 1),
        );
    }
}

/// A chart against time over `x` with the vertical axis `y`, without a legend of its own (see
/// [`render_legend`]); render it with [`draw_chart`], which writes the vertical axis' labels.
pub fn time_chart<'a>(
    theme: &Theme,
    block: ratatui::widgets::Block<'a>,
    datasets: Vec<Dataset<'a>>,
    x: &NiceAxis,
    y: &NiceAxis,
) -> Chart<'a> {
    Chart::new(datasets)
        .block(block)
        .legend_position(None)
        .x_axis(x.axis(theme, Some("t (s)".to_string())))
        .y_axis(y.reserved_axis(theme))
        .style(Style::default())
}

/// One entry of a chart's legend: the symbol its curve is drawn with, its name and style.
pub struct LegendEntry {
    /// The curve's symbol (the marker's character, or a line for braille).
    pub symbol: &'static str,
    /// The name.
    pub name: String,
    /// The curve's style.
    pub style: Style,
}

/// The character a marker draws with, as a legend shows it.
pub fn marker_symbol(marker: Marker) -> &'static str {
    match marker {
        Marker::Custom(c) => match c {
            '*' => "*",
            '.' => ".",
            'o' => "o",
            '+' => "+",
            'x' => "x",
            '#' => "#",
            '%' => "%",
            '@' => "@",
            '=' => "=",
            _ => "~",
        },
        Marker::Dot => "•",
        _ => "━",
    }
}

/// Draws a legend in the top right corner of a chart's `area` (its block included), over a
/// cleared box so that no curve shows through it; not drawn when it would take more than
/// `1/share` of the chart's width or half its height.
pub fn render_legend(
    frame: &mut Frame,
    theme: &Theme,
    area: Rect,
    entries: &[LegendEntry],
    share: u16,
) {
    if entries.is_empty() {
        return;
    }
    let inner = Rect {
        x: area.x + 1,
        y: area.y + 1,
        width: area.width.saturating_sub(2),
        height: area.height.saturating_sub(2),
    };
    let width = entries
        .iter()
        .map(|e| e.name.chars().count() + 2)
        .max()
        .unwrap_or(0) as u16
        + 2;
    let height = entries.len() as u16 + 2;
    if width > inner.width / share.max(1) || height > inner.height / 2 {
        return;
    }
    let legend = Rect {
        x: inner.right() - width,
        y: inner.y,
        width,
        height,
    };
    let lines: Vec<Line> = entries
        .iter()
        .map(|e| {
            Line::from(vec![
                Span::styled(e.symbol, e.style),
                Span::raw(" "),
                Span::styled(e.name.clone(), e.style),
            ])
        })
        .collect();
    frame.render_widget(Clear, legend);
    frame.render_widget(
        Paragraph::new(lines).block(Block::bordered().border_style(theme.border)),
        legend,
    );
}

/// A dataset drawn as a line.
pub fn line<'a>(marker: Marker, style: Style, data: &'a [(f64, f64)]) -> Dataset<'a> {
    Dataset::default()
        .marker(marker)
        .graph_type(GraphType::Line)
        .style(style)
        .data(data)
}

pub use crate::tui::app::simulation::shown_until;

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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::halfcar::Signal;
    use crate::model::response::Response;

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
    }

    /// Every label of the vertical axis is on the row where a horizontal line at its value is
    /// drawn, for charts from 4 to 12 rows of graph, in braille and in the ASCII fallback.
    #[test]
    fn each_vertical_label_is_on_the_row_of_its_value() {
        use ratatui::Terminal;
        use ratatui::backend::TestBackend;
        use ratatui::widgets::Borders;
        for ascii in [false, true] {
            let theme = Theme::new(true, ascii);
            // The second range's last tick, summed as −0.2 + 6·0.1, passes its bound 0.4 by
            // a rounding.
            for (height, (lo, hi)) in (8..=16u16)
                .map(|h| (h, (-2.38, 2.18)))
                .chain([(11, (-0.15, 0.35))])
            {
                let area = Rect::new(0, 0, 40, height);
                let x = NiceAxis::fitting(0.0, 3.0, graph_width(area));
                let y = NiceAxis::new(lo, hi, y_ticks(area));
                for (value, label) in y.ticks().into_iter().zip(y.labels()) {
                    let data = [(0.0, value.min(y.hi)), (3.0, value.min(y.hi))];
                    let chart = time_chart(
                        &theme,
                        Block::default().borders(Borders::ALL),
                        vec![line(theme.marker, Style::default(), &data)],
                        &x,
                        &y,
                    );
                    let mut terminal = Terminal::new(TestBackend::new(40, height)).unwrap();
                    terminal
                        .draw(|frame| draw_chart(frame, &theme, chart, area, &x, &y))
                        .unwrap();
                    let buffer = terminal.backend().buffer().clone();
                    let plot = plot_rect(area, &x, &y);
                    let row_text = |row: u16| -> String {
                        (area.x + 1..plot.left() - 1)
                            .map(|c| buffer[(c, row)].symbol().to_string())
                            .collect()
                    };
                    let drawn: Vec<u16> = (plot.top()..plot.bottom())
                        .filter(|&row| {
                            // The middle of the line, clear of the axis and its title.
                            let c = plot.left() + plot.width / 2;
                            buffer[(c, row)].symbol() != " "
                        })
                        .collect();
                    assert_eq!(drawn.len(), 1, "{height} rows, {label}: {drawn:?}");
                    assert_eq!(
                        row_text(drawn[0]).trim(),
                        label,
                        "{height} rows, ascii {ascii}: the line at {value} is on row {}",
                        drawn[0]
                    );
                }
            }
        }
    }

    #[test]
    fn axes_have_round_ticks_around_the_data() {
        let a = NiceAxis::new(-2.38, 2.18, 5);
        assert_eq!((a.lo, a.hi, a.step), (-4.0, 4.0, 2.0));
        assert_eq!(a.labels(), ["-4", "-2", "0", "2", "4"]);
        let b = NiceAxis::new(-0.056, 0.066, 5);
        assert!((b.step - 0.05).abs() < 1e-15, "{b:?}");
        assert_eq!(b.labels(), ["-0.10", "-0.05", "0", "0.05", "0.10"]);
        let t = NiceAxis::new(0.0, 2.25, 6);
        assert_eq!(t.labels(), ["0", "0.5", "1.0", "1.5", "2.0", "2.5"]);
        // Labels of three characters need four columns each.
        assert_eq!(
            NiceAxis::fitting(0.0, 2.25, 24).labels(),
            ["0", "0.5", "1.0", "1.5", "2.0", "2.5"]
        );
        assert_eq!(
            NiceAxis::fitting(0.0, 2.25, 18).labels(),
            ["0", "1", "2", "3"]
        );
        for (lo, hi, n) in [
            (0.0, 0.0, 3),
            (5.0, 5.0, 2),
            (-1e-4, 3e-3, 4),
            (1e3, 1e5, 6),
        ] {
            let axis = NiceAxis::new(lo, hi, n);
            assert!(
                axis.lo <= lo && axis.hi >= hi && axis.lo < axis.hi,
                "{axis:?}"
            );
            assert!(axis.ticks().len() <= n.max(2), "{axis:?}");
            // Every tick a 1, 2 or 5 times a power of ten.
            let mantissa = axis.step / 10f64.powf(axis.step.log10().floor());
            assert!(
                [1.0, 2.0, 5.0].iter().any(|m| (m - mantissa).abs() < 1e-9),
                "{axis:?}"
            );
        }
    }
}
