//! User files on the command line: only regular files of bounded size are read (a named pipe
//! or a device is refused at once, never waited for or read without end), and names from files
//! are printed with their control characters escaped.

use std::path::{Path, PathBuf};

mod common;
use common::{HANG_GUARD, assert_rejected, bumpsim, stdout_of};

fn mkfifo(path: &Path) {
    let status = std::process::Command::new("mkfifo")
        .arg(path)
        .status()
        .unwrap();
    assert!(status.success(), "mkfifo {}", path.display());
}

fn text(path: &Path) -> &str {
    path.to_str().unwrap()
}

/// A directory with a named pipe under each name a user file can have.
fn pipes() -> (tempfile::TempDir, PathBuf, PathBuf, PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    let vehicle = dir.path().join("vehicle.toml");
    let bump = dir.path().join("bump.toml");
    let profile = dir.path().join("profile.csv");
    for path in [&vehicle, &bump, &profile] {
        mkfifo(path);
    }
    (dir, vehicle, bump, profile)
}

#[test]
fn a_named_pipe_is_refused_at_once_wherever_a_file_is_read() {
    let (_dir, vehicle, bump, profile) = pipes();
    let pipe = "is not a regular file (a named pipe)";
    assert_rejected(
        &["run", "--vehicle", text(&vehicle)],
        &[text(&vehicle), "cannot read the vehicle file", pipe],
    );
    assert_rejected(
        &["run", "--bump", text(&bump)],
        &[text(&bump), "cannot read the bump file", pipe],
    );
    assert_rejected(
        &["run", "--profile-file", text(&profile)],
        &[text(&profile), "cannot read the profile file", pipe],
    );
    assert_rejected(
        &["compare", "--vehicles", &format!("C,{}", text(&vehicle))],
        &[text(&vehicle), pipe],
    );
    assert_rejected(
        &["validate", "--vehicle", text(&vehicle)],
        &[text(&vehicle), pipe],
    );
}

#[test]
fn a_profile_named_by_a_bump_file_is_checked_the_same_way() {
    let (dir, _vehicle, _bump, _profile) = pipes();
    let bump = dir.path().join("measured.toml");
    std::fs::write(
        &bump,
        "name = \"m\"\ndescription = \"d\"\nsource = \"s\"\nshape = \"profile\"\nfile = \"profile.csv\"\n",
    )
    .unwrap();
    assert_rejected(
        &["run", "--bump", text(&bump)],
        &["profile.csv", "cannot read the profile file", "named pipe"],
    );
}

#[cfg(target_os = "linux")]
#[test]
fn a_device_is_refused_instead_of_read_until_memory_runs_out() {
    let device = "is not a regular file (a character device)";
    assert_rejected(
        &["run", "--vehicle", "/dev/zero"],
        &["/dev/zero: cannot read the vehicle file", device],
    );
    assert_rejected(
        &["run", "--bump", "/dev/zero"],
        &["/dev/zero: cannot read the bump file", device],
    );
    assert_rejected(
        &["run", "--profile-file", "/dev/zero"],
        &["/dev/zero: cannot read the profile file", device],
    );
    // Also through a link with an innocent name.
    let dir = tempfile::tempdir().unwrap();
    let link = dir.path().join("car.toml");
    std::os::unix::fs::symlink("/dev/zero", &link).unwrap();
    assert_rejected(&["run", "--vehicle", text(&link)], &[text(&link), device]);
}

#[test]
fn a_file_over_the_size_limit_is_refused_with_its_size() {
    let dir = tempfile::tempdir().unwrap();
    let big = dir.path().join("big.csv");
    // Sparse: no disk space used.
    std::fs::File::create(&big)
        .unwrap()
        .set_len(bumpsim::files::MAX_FILE_BYTES * 3)
        .unwrap();
    assert_rejected(
        &["run", "--profile-file", text(&big)],
        &[
            text(&big),
            "cannot read the profile file: it is 12.0 MiB, more than the limit of 4 MiB",
        ],
    );
    let big_vehicle = dir.path().join("big.toml");
    std::fs::rename(&big, &big_vehicle).unwrap();
    assert_rejected(
        &["run", "--vehicle", text(&big_vehicle)],
        &["cannot read the vehicle file: it is 12.0 MiB"],
    );
}

#[test]
fn a_directory_is_refused_by_name() {
    let dir = tempfile::tempdir().unwrap();
    let folder = dir.path().join("folder.toml");
    std::fs::create_dir(&folder).unwrap();
    assert_rejected(
        &["run", "--vehicle", text(&folder)],
        &[text(&folder), "is not a regular file (a directory)"],
    );
}

/// A vehicle file whose name would clear the screen and ring the bell if printed raw.
fn hostile_vehicle(dir: &Path) -> PathBuf {
    let mut v = bumpsim::presets::vehicle("C").unwrap();
    v.name = "evil\u{1b}[2J\u{7}".into();
    v.description = "beeps\u{7}\nand breaks lines".into();
    let path = dir.join("evil.toml");
    std::fs::write(&path, bumpsim::presets::vehicle_to_toml(&v)).unwrap();
    path
}

fn assert_escaped(output: &str) {
    assert!(
        !output.contains('\u{1b}') && !output.contains('\u{7}'),
        "raw control characters in {output:?}"
    );
}

#[test]
fn control_characters_in_a_name_are_escaped_in_every_table() {
    let dir = tempfile::tempdir().unwrap();
    let file = hostile_vehicle(dir.path());
    let file = text(&file);
    let name = "evil\\u{1b}[2J\\u{7}";

    let run = stdout_of(&["run", "--vehicle", file]);
    assert_escaped(&run);
    assert!(
        run.contains(&format!(
            "vehicle {name} (beeps\\u{{7}}\\nand breaks lines)"
        )),
        "{run}"
    );

    let compare = stdout_of(&["compare", "--vehicles", &format!("C,{file}")]);
    assert_escaped(&compare);
    assert!(
        compare.contains("\nevil\\u{ "),
        "cut to the column: {compare}"
    );

    let sweep = stdout_of(&["sweep", "--vehicle", file, "--speed", "30:50:10"]);
    assert_escaped(&sweep);
    assert!(sweep.contains("\nevil\\u{1b"), "cut to the column: {sweep}");

    let sensitivity = stdout_of(&["sensitivity", "--vehicle", file]);
    assert_escaped(&sensitivity);
    assert!(sensitivity.contains(name), "{sensitivity}");

    let validate = stdout_of(&["validate", "--vehicle", file]);
    assert_escaped(&validate);
    assert!(validate.contains(name), "{validate}");

    let output = bumpsim()
        .args([
            "check",
            "--length",
            "4",
            "--height",
            "0.06",
            "--design-speed",
            "30",
            "--vehicles",
            file,
        ])
        .timeout(HANG_GUARD)
        .output()
        .unwrap();
    let check = String::from_utf8(output.stdout).unwrap();
    assert_escaped(&check);
    assert!(check.contains(&format!("vehicle {name}")), "{check}");

    // JSON escapes them itself, and keeps the name exact.
    let json: serde_json::Value =
        serde_json::from_str(&stdout_of(&["run", "--vehicle", file, "--format", "json"])).unwrap();
    assert_eq!(json["vehicle"]["name"], "evil\u{1b}[2J\u{7}");
}

#[test]
fn control_characters_in_a_profile_file_name_are_escaped() {
    let dir = tempfile::tempdir().unwrap();
    let profile = dir.path().join("bell\u{7}.csv");
    std::fs::write(&profile, "0,0\n1,0.05\n2,0\n").unwrap();
    let run = stdout_of(&["run", "--profile-file", text(&profile)]);
    assert_escaped(&run);
    assert!(run.contains("bell\\u{7}.csv"), "{run}");
    // An error message naming such a file is escaped too, and stays on one line.
    let broken = dir.path().join("two\nlines\u{1b}.csv");
    std::fs::write(&broken, "0,0\n1,x\n").unwrap();
    assert_rejected(
        &["run", "--profile-file", text(&broken)],
        &["two\\nlines\\u{1b}.csv:2:"],
    );
}
