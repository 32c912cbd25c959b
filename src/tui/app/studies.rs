//! What the three study tabs (sweep, sensitivity, validation) share: the one analysis on
//! screen, and the peak the sweep and sensitivity tabs show.
//!
//! One analysis is kept at a time: a tab that comes back asks for its own again (unless the
//! one on screen is what it wants), so that the memory held does not grow with the tabs.

use crate::model::halfcar::Signal;
use crate::tui::app::{Effect, next};
use crate::tui::worker::{Analysis, AnalysisResult};

/// The analysis on screen and the peak shown.
#[derive(Debug)]
pub struct Studies {
    /// The peak the sweep and sensitivity tabs show (one choice for both).
    pub peak: Signal,
    /// The analysis on screen and what it was computed for.
    pub shown: Option<(Analysis, AnalysisResult)>,
}

impl Default for Studies {
    /// No analysis yet; the vertical acceleration's peak.
    fn default() -> Self {
        Studies {
            peak: Signal::VerticalAcceleration,
            shown: None,
        }
    }
}

impl Studies {
    /// What the analysis on screen was computed for.
    pub fn analysis(&self) -> Option<&Analysis> {
        self.shown.as_ref().map(|(analysis, _)| analysis)
    }

    /// Puts a computed analysis on screen in place of the previous one.
    pub fn show(&mut self, analysis: Analysis, result: AnalysisResult) {
        self.shown = Some((analysis, result));
    }

    /// Shows the next of the four peaks.
    pub fn next_peak(&mut self) -> Effect {
        self.peak = next(&Signal::ALL, self.peak);
        Effect::NONE
    }
}
