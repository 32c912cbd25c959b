//! The simulation tab and the responses on screen: the scenarios and responses of the vehicles
//! shown (the selected one last), what they mean for tyres and comfort, and what the lower
//! charts show. The peaks pane and the status line read them too.

use crate::model::assess::Assessment;
use crate::model::contact::Wheel;
use crate::model::response::Response;
use crate::model::scenario::Scenario;
use crate::tui::app::Effect;
use crate::tui::keys::Action;

/// The responses on screen and the simulation tab's choices.
#[derive(Debug, Default)]
pub struct Simulation {
    /// The scenarios and responses on screen: the marked vehicles in list order, then the
    /// selected one (drawn last, so on top).
    pub shown: Vec<(Scenario, Response)>,
    /// With enveloping on, the bump's own profile under the selected vehicle's front and rear
    /// wheel, on the time axis of its response (whose road is the effective profile).
    pub raw_road: Option<(Vec<f64>, Vec<f64>)>,
    /// The tyre loads, safety and comfort of each response on screen, in the same order.
    pub assessments: Vec<Assessment>,
    /// The lower charts show the tyre loads instead of the compressions.
    pub show_loads: bool,
    /// The time cursor (s), when shown: the charts draw it and a readout gives every signal
    /// at it.
    pub cursor_s: Option<f64>,
}

/// Every value on screen at one instant of the selected vehicle's response: the four
/// signals, the tyre loads and the road under each wheel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Readout {
    /// The sample's time (s), the one nearest the cursor.
    pub t_s: f64,
    /// Vertical acceleration (m/s²), pitch (deg), front and rear compression (m).
    pub signals: [f64; 4],
    /// Front and rear tyre load as multiples of their static loads.
    pub load_ratio: [f64; 2],
    /// The road height under the front and rear wheel (m), as the tyre sees it.
    pub road_m: [f64; 2],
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
        Some(settle) => ((events.front_on_s + settle).max(events.rear_off_s) + 0.5).min(end),
        None => end,
    }
}

impl Simulation {
    /// The selected vehicle's scenario and response on screen (the last one shown).
    pub fn selected(&self) -> Option<&(Scenario, Response)> {
        self.shown.last()
    }

    /// The selected vehicle's assessment (the last one shown).
    pub fn selected_assessment(&self) -> Option<&Assessment> {
        self.assessments.last()
    }

    /// Puts the simulator's newest responses on screen, in the order of their scenarios.
    pub fn show(
        &mut self,
        scenarios: Vec<Scenario>,
        responses: Vec<Response>,
        assessments: Vec<Assessment>,
    ) {
        self.shown = scenarios.into_iter().zip(responses).collect();
        self.assessments = assessments;
        self.raw_road = self
            .shown
            .last()
            .filter(|(scenario, _)| scenario.enveloping)
            .and_then(|(scenario, response)| scenario.raw_road_at(&response.t_s).ok());
    }

    /// The end of the time axis the charts share: the latest of the responses on screen.
    pub fn t_end(&self) -> f64 {
        self.shown
            .iter()
            .map(|(_, r)| shown_until(r))
            .fold(f64::MIN_POSITIVE, f64::max)
    }

    /// The cursor on the time axis, kept within it (the axis shrinks when a new response
    /// settles sooner).
    pub fn cursor(&self) -> Option<f64> {
        self.cursor_s.map(|t| t.clamp(0.0, self.t_end()))
    }

    /// The selected vehicle's values at the cursor, when it is shown.
    pub fn readout(&self) -> Option<Readout> {
        let t = self.cursor()?;
        let (_, response) = self.selected()?;
        let assessment = self.selected_assessment()?;
        let n = response.t_s.len();
        if n == 0 {
            return None;
        }
        // The sample nearest the cursor.
        let after = response.t_s.partition_point(|&s| s < t).min(n - 1);
        let i = if after > 0 && (t - response.t_s[after - 1]) < (response.t_s[after] - t) {
            after - 1
        } else {
            after
        };
        let at = |series: &[f64]| series.get(i).copied().unwrap_or(f64::NAN);
        let ratio = |loads: &[f64], wheel| {
            let static_n = assessment.safety.wheel(wheel).static_load_n;
            at(loads) / static_n
        };
        Some(Readout {
            t_s: response.t_s[i],
            signals: crate::model::halfcar::Signal::ALL.map(|s| at(response.signal(s))),
            load_ratio: [
                ratio(&assessment.front_tyre_load_n, Wheel::Front),
                ratio(&assessment.rear_tyre_load_n, Wheel::Rear),
            ],
            road_m: [at(&response.road_front_m), at(&response.road_rear_m)],
        })
    }

    /// Applies an action of the simulation tab's scope.
    pub fn handle(&mut self, action: Action) -> Effect {
        let t_end = self.t_end();
        let step = match action {
            Action::ToggleLoads => {
                self.show_loads = !self.show_loads;
                return Effect::NONE;
            }
            Action::HideTimeCursor => {
                self.cursor_s = None;
                return Effect::NONE;
            }
            Action::TimeLater => t_end / 50.0,
            Action::TimeEarlier => -t_end / 50.0,
            Action::TimeLaterFine => t_end / 500.0,
            Action::TimeEarlierFine => -t_end / 500.0,
            _ => return Effect::NONE,
        };
        // The first press shows the cursor where the selected vehicle's acceleration peaks,
        // the instant most worth reading; later presses move it.
        self.cursor_s = Some(match self.cursor() {
            Some(t) => (t + step).clamp(0.0, t_end),
            None => self
                .selected()
                .map_or(0.0, |(_, r)| r.peaks.vertical_acceleration.time_s)
                .clamp(0.0, t_end),
        });
        Effect::NONE
    }
}
