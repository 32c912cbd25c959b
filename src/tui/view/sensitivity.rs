//! The sensitivity view: for the selected vehicle and scenario, the change of one peak when
//! each input moves by −step and +step, as horizontal bars sorted by influence.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::Paragraph;

use crate::format::trim_float;
use crate::tui::app::{Sensitivity, Studies};
use crate::tui::theme::Theme;
use crate::tui::view::pane;
use crate::tui::worker::{Analysis, AnalysisResult};

/// Draws the bars.
pub fn render(
    frame: &mut Frame,
    sensitivity: &Sensitivity,
    studies: &Studies,
    theme: &Theme,
    area: Rect,
) {
    let step = trim_float(sensitivity.step * 100.0);
    let title = format!(
        "Sensitivity of {} (±{step} % of each input)",
        studies.peak.peak_label()
    );
    let title = if title.chars().count() + 4 <= usize::from(area.width) {
        title
    } else {
        format!("Sensitivity of {} (±{step} %)", studies.peak.short_label())
    };
    let block = pane(theme, &title, false);
    let inner = block.inner(area);
    let Some((
        Analysis::Sensitivity {
            scenario,
            step: shown_step,
        },
        AnalysisResult::Sensitivity(analysis),
    )) = &studies.shown
    else {
        frame.render_widget(
            Paragraph::new(Line::styled("computing…", theme.dim)).block(block),
            area,
        );
        return;
    };
    let signal = studies.peak;
    let base = analysis.base_peaks[signal as usize];
    let mut lines = vec![
        Line::styled(
            format!(
                "{}: base {} {}; change in % at −{step} % and +{step} %",
                crate::format::printable(&scenario.vehicle.name),
                trim_float((base * 1e4).round() / 1e4),
                signal.unit(),
                step = trim_float(shown_step * 100.0)
            ),
            theme.dim,
        ),
        // What worn dampers do (see `view::suspension`).
        Line::styled(
            super::suspension::worn_line(&analysis.worn_damper, signal),
            theme.dim,
        ),
    ];
    let rows = analysis.sorted_by(signal);
    let largest = rows
        .first()
        .map_or(0.0, |r| r.influence(signal))
        .max(f64::MIN_POSITIVE);
    let width = usize::from(inner.width);
    // Room for the longest label ("rear suspension stiffness") before the bars.
    let label_width = width.saturating_sub(22).clamp(12, 27);
    let bar_room = width.saturating_sub(label_width + 16).max(1);
    let cell = |value: Option<f64>| value.map_or("     –".to_string(), |v| format!("{v:>+6.2}"));
    for row in rows
        .iter()
        .take(usize::from(inner.height).saturating_sub(lines.len()))
    {
        let i = signal as usize;
        let (minus, plus) = (row.minus_pct.map(|c| c[i]), row.plus_pct.map(|c| c[i]));
        let label: String = row.label.chars().take(label_width - 1).collect();
        let influence = row.influence(signal);
        let bar_len = ((influence / largest) * bar_room as f64).round() as usize;
        // The bar's colour says whether raising the input raises the peak.
        let rising = plus.unwrap_or(0.0) >= 0.0 && minus.unwrap_or(0.0) <= 0.0;
        let style = if rising {
            theme.signals[1]
        } else {
            theme.signals[3]
        };
        let bar = if theme.ascii { "#" } else { "█" }.repeat(bar_len);
        lines.push(Line::from(vec![
            Span::raw(format!("{label:<label_width$}")),
            Span::raw(format!("{} {} ", cell(minus), cell(plus))),
            Span::styled(bar, style),
        ]));
    }
    frame.render_widget(Paragraph::new(lines).block(block), area);
}
