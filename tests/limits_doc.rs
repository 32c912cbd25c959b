//! The table of limits (in docs/limits.md, once the README's) is the code's: every parameter
//! range and bump bound it states is checked here against the constants the checks use.

use bumpsim::PARAMETERS;
use bumpsim::error::num;

/// The page of limits, docs/limits.md.
fn readme() -> String {
    std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/limits.md")).unwrap()
}

/// The README row for a vehicle parameter.
fn parameter_row(p: &bumpsim::Parameter) -> String {
    let unit = if p.unit.is_empty() { "–" } else { p.unit };
    format!(
        "| `{}` | {} | {} | {} | {unit} |",
        p.key,
        p.label,
        num(p.bound.min),
        num(p.bound.max)
    )
}

#[test]
fn the_readme_states_every_parameter_range_as_the_code_checks_it() {
    let readme = readme();
    for parameter in PARAMETERS {
        let row = parameter_row(parameter);
        assert!(readme.contains(&row), "docs/limits.md lacks the row\n{row}");
    }
}

#[test]
fn the_readme_states_the_bump_speed_and_sample_limits() {
    use bumpsim::model::discretization::MAX_EXPONENT_NORM;
    use bumpsim::model::road::MIN_RAMP_LENGTH_M;
    use bumpsim::model::road::{
        MAX_BUMP_HEIGHT_M, MAX_BUMP_LENGTH_M, MIN_BUMP_HEIGHT_M, MIN_BUMP_LENGTH_M,
    };
    use bumpsim::model::scenario::{MAX_SAMPLES, MAX_SPEED_KMH, MIN_TIME_STEP_S};
    let readme = readme();
    for fragment in [
        format!(
            "| bump height | {} m to {} m |",
            num(MIN_BUMP_HEIGHT_M),
            num(MAX_BUMP_HEIGHT_M)
        ),
        format!(
            "| bump length | {} m to {} m |",
            num(MIN_BUMP_LENGTH_M),
            num(MAX_BUMP_LENGTH_M)
        ),
        format!(
            "| flat-top ramp length | {} m to {} m |",
            num(MIN_RAMP_LENGTH_M),
            num(MAX_BUMP_LENGTH_M / 2.0)
        ),
        format!("| speed | above 0 to {} km/h |", num(MAX_SPEED_KMH)),
        format!(
            "| time step (`--time-step`) | {} ms to",
            num(MIN_TIME_STEP_S * 1e3)
        ),
        format!("| samples per run | at most {MAX_SAMPLES} |"),
        format!("at most {}", num(MAX_EXPONENT_NORM)),
        format!(
            "| file size | at most {} MiB |",
            bumpsim::files::MAX_FILE_BYTES / (1024 * 1024)
        ),
    ] {
        assert!(
            readme.contains(&fragment),
            "docs/limits.md lacks `{fragment}`"
        );
    }
}

#[test]
fn the_limits_page_states_the_suspension_ranges_as_the_code_checks_them() {
    use bumpsim::model::suspension::bounds;
    let page = readme();
    let range = |(lo, hi): (f64, f64)| format!("{} to {}", num(lo), num(hi));
    for (what, bound, unit) in [
        ("damper coefficients", bounds::DAMPING, " N·s/m"),
        ("knee", bounds::KNEE, ""),
        ("stop stiffness", bounds::STOP_STIFFNESS, " N/m"),
        ("exponent", bounds::EXPONENT, ""),
        ("Hunt–Crossley damping", bounds::STOP_DAMPING, " s/m"),
        ("strike\nforce", bounds::STRIKE_FORCE, " N"),
    ] {
        let text = format!("{what} {}{unit}", range(bound));
        let flat = page.replace('\n', " ");
        assert!(
            flat.contains(&text.replace('\n', " ")),
            "docs/limits.md lacks `{text}`"
        );
    }
    let (min, max) = bounds::TABLE_POINTS;
    assert!(page.contains(&format!("tables {min} to {max} points")));
}
