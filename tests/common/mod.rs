//! Helpers shared by the tests: run the binary, read its output, check a refusal; the
//! non-linear suspension section the integrator tests drive; the terminal UI's harness
//! ([`tui::Harness`]).
// Each test crate uses the helpers it needs.
#![allow(dead_code)]

pub mod tui;

use assert_cmd::Command;
use serde_json::Value;

/// The `bumpsim` binary built for the tests.
pub fn bumpsim() -> Command {
    Command::cargo_bin("bumpsim").unwrap()
}

/// Standard output of a run that must succeed.
pub fn stdout_of(args: &[&str]) -> String {
    let output = bumpsim().args(args).output().unwrap();
    assert!(
        output.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    String::from_utf8(output.stdout).unwrap()
}

/// The JSON document a run that must succeed prints.
pub fn json_of(args: &[&str]) -> Value {
    serde_json::from_str(&stdout_of(args)).unwrap()
}

/// Exit status, standard output and standard error of a run, whatever its outcome.
pub fn outcome(args: &[&str]) -> (Option<i32>, String, String) {
    let out = bumpsim().args(args).output().unwrap();
    (
        out.status.code(),
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}

/// The JSON a `check` or `design` prints whatever its verdict (exit status 0 or 1), and that
/// status.
pub fn verdict_json(args: &[&str]) -> (Value, i32) {
    let output = bumpsim().args(args).output().unwrap();
    let code = output.status.code().unwrap();
    assert!(
        code == 0 || code == 1,
        "{args:?}: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    (serde_json::from_slice(&output.stdout).unwrap(), code)
}

/// A run that takes longer than this has stopped making progress (a hang detector, not a
/// speed target): the test fails instead of stalling the suite.
pub const HANG_GUARD: std::time::Duration = std::time::Duration::from_secs(30);

/// Runs bumpsim with bad input: exit status 2, nothing on stdout, one line on stderr that
/// contains every `expected` fragment, and no panic; within [`HANG_GUARD`].
pub fn assert_rejected(args: &[&str], expected: &[&str]) {
    let output = bumpsim().args(args).timeout(HANG_GUARD).output().unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(2), "{args:?}: {stderr}");
    assert!(output.stdout.is_empty(), "{args:?}");
    assert_eq!(stderr.trim_end().lines().count(), 1, "{args:?}: {stderr}");
    assert!(
        !stderr.contains("panicked") && !stderr.contains("backtrace"),
        "{stderr}"
    );
    for fragment in expected {
        assert!(
            stderr.contains(fragment),
            "{args:?}: `{fragment}` missing from {stderr}"
        );
    }
}

/// An asymmetric damper with a knee, a progressive damped bump stop and a stiff linear rebound
/// stop, whole-axle values on both axles: every kind of kink the non-linear integrator
/// handles (the half-car's tests in `tests/suspension.rs`, the full vehicle's in
/// `tests/fullcar.rs`).
pub fn nonlinear_section() -> bumpsim::model::suspension::Suspension {
    use bumpsim::model::suspension::{AxleSuspension, Damper, Stop, Suspension, SuspensionModel};
    let axle = AxleSuspension {
        damper: Some(Damper {
            compression_ns_per_m: Some(1200.0),
            rebound_ns_per_m: Some(3600.0),
            knee_mps: Some(0.15),
            compression_high_ns_per_m: Some(500.0),
            rebound_high_ns_per_m: Some(1500.0),
            table: None,
        }),
        bump_stop: Some(Stop {
            stiffness_n_per_m: Some(300_000.0),
            exponent: 2.5,
            table: None,
            damping_s_per_m: 0.8,
        }),
        rebound_stop: Some(Stop {
            stiffness_n_per_m: Some(500_000.0),
            exponent: 1.0,
            table: None,
            damping_s_per_m: 0.0,
        }),
        ..AxleSuspension::default()
    };
    Suspension {
        model: SuspensionModel::Nonlinear,
        source: String::new(),
        front: axle.clone(),
        rear: axle,
    }
}
