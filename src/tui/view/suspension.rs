//! What the non-linear suspension adds to the simulation view (see
//! [`crate::tui::app::suspension`]): where a bump stop pushes, marked along its travel on the
//! compression chart with its peak force in the legend, and the stops' and dampers' figures
//! for the peaks pane.

use crate::model::forces::{AxleForces, StopRecord, SuspensionForces};
use crate::model::halfcar::Signal;
use crate::model::response::Response;
use crate::model::scenario::Scenario;
use crate::model::studies::sensitivity::WornDamper;

/// A bump stop struck on a compression chart: its travel (m), the stretches it pushed
/// (drawn along the travel) and the legend's name with the peak force.
pub struct StopMarks {
    /// The axle's bump travel, where the stop is first touched (m).
    pub travel_m: f64,
    /// One two-point line per contact, at the travel.
    pub stretches: Vec<[(f64, f64); 2]>,
    /// `bump stop 12.3 kN`.
    pub name: String,
}

impl StopMarks {
    /// The chart's title with the peak stop force: `Front compression (m) · stop 37.5 kN`,
    /// or the force first when that is longer than `width`.
    pub fn title(&self, title: &str, width: usize) -> String {
        let force = self.name.trim_start_matches("bump ");
        let full = format!("{title} · {force}");
        if full.chars().count() <= width {
            full
        } else {
            format!("{force} · {title}")
        }
    }
}

/// The bump stop of the chart's axle when the non-linear run touched it.
pub fn stop_marks(scenario: &Scenario, response: &Response, signal: Signal) -> Option<StopMarks> {
    let forces = response.forces.as_ref()?;
    match signal {
        Signal::FrontCompression => {
            stop_marks_of(&forces.front, scenario.vehicle.front.bump_travel_m)
        }
        Signal::RearCompression => stop_marks_of(&forces.rear, scenario.vehicle.rear.bump_travel_m),
        _ => None,
    }
}

/// The marks of one suspension's bump stop (an axle of the half-car, a wheel of the full
/// vehicle) at its travel (m), when the non-linear run touched it.
pub fn stop_marks_of(axle: &AxleForces, travel_m: f64) -> Option<StopMarks> {
    let stop = &axle.bump_stop;
    if stop.contacts.is_empty() || !stop.peak_force.value.is_finite() {
        return None;
    }
    Some(StopMarks {
        travel_m,
        stretches: stop
            .contacts
            .iter()
            .filter(|s| s.start_s.is_finite() && s.end_s.is_finite())
            .map(|s| [(s.start_s, travel_m), (s.end_s, travel_m)])
            .collect(),
        name: format!("bump stop {}", kilonewtons(stop.peak_force.value)),
    })
}

fn kilonewtons(n: f64) -> String {
    if n >= 10e3 {
        format!("{:.1} kN", n / 1e3)
    } else {
        format!("{:.2} kN", n / 1e3)
    }
}

/// One stop's figures: `F bump 12.3 kN 31 ms 45 J`, true when past its strike force; or
/// `None` when it was never touched.
fn stop_line(letter: &str, name: &str, stop: &StopRecord) -> Option<(String, bool)> {
    if stop.contacts.is_empty() {
        return None;
    }
    Some((
        format!(
            "{letter} {name} {} {:.0} ms {:.0} J",
            kilonewtons(stop.peak_force.value),
            stop.contact_s * 1e3,
            stop.energy_absorbed_j
        ),
        stop.struck(),
    ))
}

/// The peaks pane's lines for a non-linear run: each stop touched (peak force, time in
/// contact, energy taken in; true when struck past its strike force), then each damper's
/// peak force; the stops first, since they are what the non-linear model is for.
pub fn peak_lines(forces: &SuspensionForces) -> Vec<(String, bool)> {
    let axles: [(&str, &AxleForces); 2] = [("F", &forces.front), ("R", &forces.rear)];
    let mut lines = Vec::new();
    for (letter, axle) in axles {
        lines.extend(stop_line(letter, "bump", &axle.bump_stop));
        lines.extend(stop_line(letter, "reb.", &axle.rebound_stop));
    }
    if lines.is_empty() {
        lines.push(("no stop touched".to_string(), false));
    }
    lines.push((
        format!(
            "damper F {} R {}",
            kilonewtons(forces.front.damper.peak_force_n()),
            kilonewtons(forces.rear.damper.peak_force_n())
        ),
        false,
    ));
    lines
}

/// The sensitivity view's line on worn dampers: the change of the shown peak, and with the
/// non-linear suspension the bump stops' peak forces new → worn
/// (`worn dampers (−40 %): +8.1 %; stop F 37.5 → 52.0 kN, R 20.4 → 31.2 kN`).
pub fn worn_line(worn: &WornDamper, signal: Signal) -> String {
    let mut text = format!(
        "worn dampers (−{:.0} %): {:+.1} %",
        (1.0 - worn.damping_factor) * 100.0,
        worn.change_pct[signal as usize]
    );
    if let Some([new, old]) = worn.bump_stop_force_n {
        let axle = |i: usize| {
            let kn = |n: f64| (n / 1e3 * 10.0).round() / 10.0;
            format!("{:.1} → {:.1} kN", kn(new[i]), kn(old[i]))
        };
        text.push_str(&format!("; stop F {}, R {}", axle(0), axle(1)));
    }
    text
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::suspension::SuspensionModel;
    use crate::{Bump, ProfileMode, simulate};

    #[test]
    fn a_struck_stop_is_marked_on_its_chart_and_listed_with_the_damper() {
        let mut s = Scenario::new(
            crate::presets::vehicle("D").unwrap(),
            Bump::Circular {
                length_m: 0.9,
                height_m: 0.1,
            },
            ProfileMode::Exact,
            30.0,
        );
        assert!(stop_marks(&s, &simulate(&s).unwrap(), Signal::FrontCompression).is_none());
        s.suspension = SuspensionModel::Nonlinear;
        let r = simulate(&s).unwrap();
        let marks = stop_marks(&s, &r, Signal::FrontCompression).expect("the front stop");
        assert_eq!(marks.travel_m, s.vehicle.front.bump_travel_m);
        assert!(!marks.stretches.is_empty());
        assert!(marks.name.starts_with("bump stop ") && marks.name.ends_with(" kN"));
        assert!(stop_marks(&s, &r, Signal::VerticalAcceleration).is_none());
        let force = marks.name.trim_start_matches("bump ");
        assert_eq!(marks.title("Front", 80), format!("Front · {force}"));
        assert_eq!(marks.title("Front", 5), format!("{force} · Front"));
        let worn = WornDamper {
            damping_factor: 0.6,
            change_pct: [8.1, 0.0, 0.0, 0.0],
            bump_stop_force_n: Some([[37_500.0, 20_400.0], [52_000.0, 31_240.0]]),
        };
        assert_eq!(
            worn_line(&worn, Signal::VerticalAcceleration),
            "worn dampers (−40 %): +8.1 %; stop F 37.5 → 52.0 kN, R 20.4 → 31.2 kN"
        );
        let lines = peak_lines(r.forces.as_ref().unwrap());
        assert!(lines[0].0.starts_with("F bump "), "{lines:?}");
        assert!(
            lines.last().unwrap().0.starts_with("damper F "),
            "{lines:?}"
        );
    }
}
