//! The simulation tab and the responses on screen: the scenarios and responses of the vehicles
//! shown (the selected one last), what they mean for tyres and comfort, and what the lower
//! charts show. The peaks pane and the status line read them too.

use crate::model::assess::Assessment;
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

    /// Applies an action of the simulation tab's scope.
    pub fn handle(&mut self, action: Action) -> Effect {
        if action == Action::ToggleLoads {
            self.show_loads = !self.show_loads;
        }
        Effect::NONE
    }
}
