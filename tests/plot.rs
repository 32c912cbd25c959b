//! The SVG figures, parsed as XML: axes with their units, one path per curve, a legend entry per
//! curve, and the verdict in the caption.

use bumpsim::model::studies::run::{Run, RunOutcome};
use bumpsim::model::studies::sweep::{SweepPoint, SweepVariable};
use bumpsim::plot::figures::{self, Crossing};
use bumpsim::plot::{Figure, render_svg};
use bumpsim::{Bump, ProfileMode, Scenario, Simulator, presets};

fn outcome(vehicle: &str, length_m: f64, height_m: f64, kmh: f64) -> RunOutcome {
    let scenario = Scenario::new(
        presets::vehicle(vehicle).unwrap(),
        Bump::Circular { length_m, height_m },
        ProfileMode::Exact,
        kmh,
    );
    Run {
        scenario,
        lowpass_hz: None,
    }
    .run(&mut Simulator::new())
    .unwrap()
}

/// What a test reads from a figure's SVG.
struct Parsed {
    texts: Vec<String>,
    /// The point count of every polyline.
    polylines: Vec<usize>,
}

fn parse(figure: &Figure) -> Parsed {
    let svg = render_svg(figure).unwrap();
    let document = roxmltree::Document::parse(&svg).expect("the SVG is well-formed XML");
    let root = document.root_element();
    assert_eq!(root.tag_name().name(), "svg");
    let texts = root
        .descendants()
        .filter(|n| n.has_tag_name("text"))
        .map(|n| n.text().unwrap_or_default().trim().to_string())
        .collect();
    let polylines = root
        .descendants()
        .filter(|n| n.has_tag_name("polyline"))
        .map(|n| {
            n.attribute("points")
                .unwrap_or_default()
                .split_whitespace()
                .count()
        })
        .collect();
    Parsed { texts, polylines }
}

impl Parsed {
    fn has(&self, text: &str) -> bool {
        self.texts.iter().any(|t| t == text)
    }

    fn has_starting(&self, text: &str) -> bool {
        self.texts.iter().any(|t| t.starts_with(text))
    }

    /// Polylines of more than two points: the curves (legend keys, marks and axes have two).
    fn curves(&self) -> usize {
        self.polylines.iter().filter(|&&n| n > 2).count()
    }
}

#[test]
fn a_run_figure_has_four_signals_the_road_under_each_axes_legend_and_verdict() {
    let o = outcome("C", 4.0, 0.06, 50.0);
    let figure = figures::run_figure(&o);
    let svg = parse(&figure);
    for label in [
        "time (s)",
        "vertical acceleration (m/s²)",
        "pitch, nose down (deg)",
        "front compression (mm)",
        "rear compression (mm)",
        "road (mm)",
        "road under the front wheel",
        "road under the rear wheel",
        "C over circular 4 m × 0.06 m (R 33.363 m, α 3.437°), exact profile at 50 km/h",
        "verdict: both wheels stay on the road and both suspensions within their travel",
    ] {
        assert!(svg.has(label), "no text `{label}` in {:?}", svg.texts);
    }
    // One path per curve: four signals; under them the road, both wheels under the
    // acceleration and the pitch, its own wheel under each compression.
    assert_eq!(svg.curves(), 4 + 2 + 2 + 1 + 1);
    // The legend names the peak.
    let peak = o.response.peaks.vertical_acceleration.value;
    assert!(
        svg.has_starting(&format!("C (peak {:.3}", peak)),
        "{:?}",
        svg.texts
    );
}

#[test]
fn a_run_that_lifts_a_wheel_says_so_in_the_caption() {
    let figure = figures::run_figure(&outcome("D", 0.9, 0.1, 30.0));
    let svg = parse(&figure);
    let verdict = svg
        .texts
        .iter()
        .position(|t| t.starts_with("verdict:"))
        .expect("a verdict");
    let lines = &svg.texts[verdict..];
    assert!(lines[0].contains("bump stop struck"), "{lines:?}");
    assert!(
        lines.iter().any(|l| l.contains("rear wheel off the road")),
        "{lines:?}"
    );
}

#[test]
fn a_compare_figure_has_one_curve_per_vehicle_and_signal() {
    let outcomes: Vec<RunOutcome> = ["A", "C", "D", "E"]
        .iter()
        .map(|v| outcome(v, 4.0, 0.06, 50.0))
        .collect();
    let runs: Vec<_> = outcomes
        .iter()
        .map(|o| (&o.scenario, &o.response, &o.assessment))
        .collect();
    let svg = parse(&figures::compare_figure(&runs));
    assert_eq!(
        svg.curves(),
        4 * 4 + 4,
        "four vehicles × four signals, a road in each"
    );
    for v in ["A", "C", "D", "E"] {
        assert!(svg.has_starting(&format!("{v}: ")), "caption for {v}");
        assert!(svg.has_starting(&format!("{v} (peak ")), "legend for {v}");
    }
}

#[test]
fn a_sweep_figure_marks_the_crossings() {
    let mut simulator = Simulator::new();
    let points: Vec<SweepPoint> = (2..=8)
        .map(|k| {
            let kmh = 5.0 * k as f64;
            let s = Scenario::new(
                presets::vehicle("D").unwrap(),
                Bump::Circular {
                    length_m: 0.9,
                    height_m: 0.1,
                },
                ProfileMode::Exact,
                kmh,
            );
            let response = simulator.simulate(&s).unwrap();
            let assessment = simulator.assess(&s.vehicle, &response);
            SweepPoint {
                value: kmh,
                peaks: response.peaks,
                verdict: bumpsim::model::studies::sweep::Verdict::of(&assessment),
            }
        })
        .collect();
    let crossings = [Crossing {
        vehicle: "D".into(),
        what: "rear wheel leaves the road".into(),
        value: 20.0,
    }];
    let svg = parse(&figures::sweep_figure(
        "sweep",
        SweepVariable::Speed,
        &[("D".to_string(), points)],
        &crossings,
    ));
    assert!(svg.has("speed (km/h)"));
    assert!(svg.has("D: rear wheel leaves the road from 20 km/h"));
    assert_eq!(
        svg.texts
            .iter()
            .filter(|t| *t == "D: rear wheel leaves the road")
            .count(),
        4,
        "the crossing is marked on each of the four panels"
    );
    assert_eq!(svg.curves(), 4);
}

#[test]
fn text_that_needs_escaping_stays_well_formed() {
    let mut figure = figures::run_figure(&outcome("C", 4.0, 0.06, 50.0));
    figure.title = "a < b & \"c\" > d".to_string();
    let svg = parse(&figure);
    assert!(svg.has("a < b & \"c\" > d"));
}

#[test]
fn the_figure_in_the_docs_is_the_one_bumpsim_draws() {
    // `bumpsim run --vehicle D --bump paper-10x90 --speed 30 --plot docs/figures/run-d-10x90-30.svg`
    let scenario = Scenario::new(
        presets::vehicle("D").unwrap(),
        bumpsim::bumps::bump_preset("paper-10x90").unwrap().bump,
        ProfileMode::Exact,
        30.0,
    );
    let outcome = Run {
        scenario,
        lowpass_hz: None,
    }
    .run(&mut Simulator::new())
    .unwrap();
    let drawn = render_svg(&figures::run_figure(&outcome)).unwrap();
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/figures/run-d-10x90-30.svg");
    if std::env::var_os("UPDATE_DOCS").is_some() && std::env::var_os("CI").is_none() {
        std::fs::write(&path, &drawn).unwrap();
    }
    let committed = std::fs::read_to_string(&path).unwrap();
    assert!(
        committed == drawn,
        "docs/figures/run-d-10x90-30.svg is stale: rerun with UPDATE_DOCS=1"
    );
}
