//! The documentation shows what the program prints: every example marked `<!-- checked -->` in
//! README.md, ARCHITECTURE.md and docs/*.md is run through the built binary and compared with
//! the output shown, the links between the pages lead somewhere, and the machine interface page
//! names every key the JSON and CSV outputs hold.
//!
//! A checked example is either
//! - a ```` ```text ```` block holding a shell transcript: `$ ` starts a command, `> ` continues
//!   it (a loop, a here-document), and the lines up to the next `$ ` are what it prints, standard
//!   output and standard error together; or
//! - a ```` ```sh ```` block of commands, ready to copy, followed by a ```` ```text ```` block of
//!   what they print.
//!
//! The commands run in bash, in one fresh directory per page (a file one example writes is there
//! for the next), with the `bumpsim` under test first on `PATH`. Nothing in the outputs shown
//! varies from run to run (the commands print no timings), so they are compared exactly.
//!
//! After a deliberate change of output, `UPDATE_DOCS=1 cargo test --test docs_examples` writes
//! the new outputs into the pages (never when `CI` is set); review them like code.
#![cfg(unix)]

mod common;

use std::collections::{BTreeSet, HashMap};
use std::path::{Path, PathBuf};
use std::process::Command;

const MARKER: &str = "<!-- checked -->";

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn read(page: &str) -> String {
    std::fs::read_to_string(root().join(page)).unwrap_or_else(|e| panic!("{page}: {e}"))
}

/// One command of an example, with the output the page shows for it.
struct Step {
    /// The command as bash reads it (continuation lines joined by newlines).
    script: String,
    /// The lines shown for the command, as written in the page.
    shown_lines: Vec<String>,
    /// How the command itself is written in the page (kept when the page is rewritten).
    source_lines: Vec<String>,
}

/// A checked example: its steps and the byte range of the page its output occupies.
struct Example {
    line: usize,
    steps: Vec<Step>,
    /// The body of the ```text block (the part rewritten on update).
    body: std::ops::Range<usize>,
    /// A transcript keeps its commands in the text block; an sh example has them apart.
    transcript: bool,
}

/// The lines of a page with the byte offset each starts at.
fn lines_with_offsets(text: &str) -> Vec<(usize, &str)> {
    let mut offset = 0;
    text.split_inclusive('\n')
        .map(|line| {
            let start = offset;
            offset += line.len();
            (start, line.trim_end_matches('\n'))
        })
        .collect()
}

/// The next fenced block at or after line `from` (skipping blank lines): its language, the
/// index of its first body line and of its closing fence.
fn fenced_block(lines: &[(usize, &str)], from: usize, page: &str) -> (String, usize, usize) {
    let mut open = from;
    while open < lines.len() && lines[open].1.trim().is_empty() {
        open += 1;
    }
    let fence = lines.get(open).map(|l| l.1).unwrap_or("");
    assert!(
        fence.starts_with("```"),
        "{page}:{}: `{MARKER}` must be followed by a fenced block",
        from
    );
    let close = (open + 1..lines.len())
        .find(|&i| lines[i].1 == "```")
        .unwrap_or_else(|| panic!("{page}:{}: unclosed block", open + 1));
    (fence[3..].to_string(), open + 1, close)
}

fn examples(page: &str, text: &str) -> Vec<Example> {
    let lines = lines_with_offsets(text);
    let body_range = |first: usize, close: usize| lines[first].0..lines[close].0;
    let mut found = Vec::new();
    let mut i = 0;
    while i < lines.len() {
        if lines[i].1.trim() != MARKER {
            i += 1;
            continue;
        }
        let (lang, first, close) = fenced_block(&lines, i + 1, page);
        let body: Vec<&str> = lines[first..close].iter().map(|l| l.1).collect();
        match lang.as_str() {
            "text" => {
                let mut steps: Vec<Step> = Vec::new();
                for line in body {
                    if let Some(command) = line.strip_prefix("$ ") {
                        steps.push(Step {
                            script: command.to_string(),
                            shown_lines: Vec::new(),
                            source_lines: vec![line.to_string()],
                        });
                        continue;
                    }
                    let step = steps.last_mut().unwrap_or_else(|| {
                        panic!("{page}:{}: a transcript starts with `$ `", first + 1)
                    });
                    match line.strip_prefix("> ") {
                        Some(more) if step.shown_lines.is_empty() => {
                            step.script.push('\n');
                            step.script.push_str(more);
                            step.source_lines.push(line.to_string());
                        }
                        _ => step.shown_lines.push(line.to_string()),
                    }
                }
                found.push(Example {
                    line: i + 1,
                    steps,
                    body: body_range(first, close),
                    transcript: true,
                });
                i = close + 1;
            }
            "sh" => {
                let (out_lang, out_first, out_close) = fenced_block(&lines, close + 1, page);
                assert_eq!(
                    out_lang,
                    "text",
                    "{page}:{}: a checked sh block is followed by a text block of its output",
                    close + 1
                );
                found.push(Example {
                    line: i + 1,
                    steps: vec![Step {
                        script: body.join("\n"),
                        shown_lines: lines[out_first..out_close]
                            .iter()
                            .map(|l| l.1.to_string())
                            .collect(),
                        source_lines: Vec::new(),
                    }],
                    body: body_range(out_first, out_close),
                    transcript: false,
                });
                i = out_close + 1;
            }
            other => panic!("{page}:{}: cannot check a `{other}` block", i + 1),
        }
    }
    found
}

/// Runs the steps of one example in `dir`, one bash process, and returns each step's output.
fn run(steps: &[Step], dir: &Path) -> Vec<Vec<String>> {
    const SEPARATOR: &str = "\u{1e}end of step\u{1e}";
    let mut script = String::from("exec 2>&1\n");
    for step in steps {
        // The separator keeps the step's exit status for a following `echo $?`.
        script.push_str(&step.script);
        script.push_str(&format!(
            "\n__status=$?; printf '\\n{SEPARATOR}\\n'; (exit $__status)\n"
        ));
    }
    let bin = Path::new(env!("CARGO_BIN_EXE_bumpsim"));
    let path = format!(
        "{}:{}",
        bin.parent().unwrap().display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let output = Command::new("bash")
        .arg("-c")
        .arg(&script)
        .current_dir(dir)
        .env("PATH", path)
        .env_remove("NO_COLOR")
        .output()
        .expect("bash runs");
    let text = String::from_utf8(output.stdout).expect("output is UTF-8");
    let mut outputs: Vec<Vec<String>> = text
        .split(&format!("\n{SEPARATOR}\n"))
        .map(|part| part.lines().map(str::to_string).collect())
        .collect();
    // After the last separator there is nothing.
    assert_eq!(outputs.pop(), Some(Vec::new()), "{text}");
    assert_eq!(outputs.len(), steps.len(), "{text}");
    outputs
}

/// Checks every example of a page; with `UPDATE_DOCS=1` (and not in CI) writes the outputs
/// instead. Returns how many examples the page has.
fn check_page(page: &str) -> usize {
    let text = read(page);
    let examples = examples(page, &text);
    let dir = tempfile::tempdir().unwrap();
    let update = std::env::var_os("UPDATE_DOCS").is_some() && std::env::var_os("CI").is_none();
    let mut failures = Vec::new();
    let mut rewritten = text.clone();
    // Run in page order (they share the directory), then rewrite from the end of the page.
    let mut results = Vec::new();
    for example in &examples {
        results.push(run(&example.steps, dir.path()));
    }
    for (example, outputs) in examples.iter().zip(&results).rev() {
        for (step, actual) in example.steps.iter().zip(outputs) {
            if &step.shown_lines != actual {
                failures.push(format!(
                    "{page}:{}: `{}`\n--- shown\n{}\n--- printed\n{}\n",
                    example.line,
                    step.script,
                    step.shown_lines.join("\n"),
                    actual.join("\n")
                ));
            }
        }
        let mut body = String::new();
        for (step, actual) in example.steps.iter().zip(outputs) {
            if example.transcript {
                for line in &step.source_lines {
                    body.push_str(line);
                    body.push('\n');
                }
            }
            for line in actual {
                body.push_str(line);
                body.push('\n');
            }
        }
        rewritten.replace_range(example.body.clone(), &body);
    }
    if update && !failures.is_empty() {
        std::fs::write(root().join(page), rewritten).unwrap();
        eprintln!("{page}: {} outputs rewritten", failures.len());
    } else {
        assert!(failures.is_empty(), "{}", failures.join("\n"));
    }
    examples.len()
}

#[test]
fn the_readme_tasks_print_what_the_readme_shows() {
    let count = check_page("README.md");
    assert!(
        count >= 3,
        "the README shows three checked tasks, found {count}"
    );
}

#[test]
fn the_command_line_examples_print_what_docs_cli_shows() {
    let count = check_page("docs/cli.md");
    assert!(count >= 6, "docs/cli.md has {count} checked examples");
}

#[test]
fn the_model_and_validation_examples_print_what_they_show() {
    assert!(check_page("docs/model-and-validation.md") >= 6);
}

#[test]
fn the_file_format_examples_print_what_they_show() {
    assert!(check_page("docs/file-formats.md") >= 1);
}

#[test]
fn the_machine_interface_examples_print_what_they_show() {
    assert!(check_page("docs/machine-interface.md") >= 3);
}

#[test]
fn the_limits_examples_print_what_they_show() {
    assert!(check_page("docs/limits.md") >= 2);
}

#[test]
fn the_other_pages_have_no_stale_examples() {
    for page in [
        "ARCHITECTURE.md",
        "docs/tui.md",
        "docs/performance.md",
        "docs/design.md",
    ] {
        check_page(page);
    }
}

/// Every Markdown page of the documentation.
fn pages() -> Vec<String> {
    let mut pages = vec!["README.md".to_string(), "ARCHITECTURE.md".to_string()];
    let mut docs: Vec<String> = std::fs::read_dir(root().join("docs"))
        .unwrap()
        .map(|entry| entry.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|name| name.ends_with(".md"))
        .map(|name| format!("docs/{name}"))
        .collect();
    docs.sort();
    pages.extend(docs);
    pages
}

/// The text of a page outside fenced blocks and inline code.
fn prose(text: &str) -> String {
    let mut out = String::new();
    let mut fenced = false;
    for line in text.lines() {
        if line.starts_with("```") {
            fenced = !fenced;
            continue;
        }
        if !fenced {
            let mut in_code = false;
            for c in line.chars() {
                if c == '`' {
                    in_code = !in_code;
                } else if !in_code {
                    out.push(c);
                }
            }
            out.push('\n');
        }
    }
    out
}

/// GitHub's anchors for the headings of a page.
fn anchors(text: &str) -> BTreeSet<String> {
    let mut seen: HashMap<String, usize> = HashMap::new();
    let mut anchors = BTreeSet::new();
    let mut fenced = false;
    for line in text.lines() {
        if line.starts_with("```") {
            fenced = !fenced;
        }
        if fenced || !line.starts_with('#') {
            continue;
        }
        let title = line.trim_start_matches('#').trim();
        let slug: String = title
            .chars()
            .filter_map(|c| match c {
                ' ' => Some('-'),
                '-' | '_' => Some(c),
                c if c.is_alphanumeric() => Some(c),
                _ => None,
            })
            .flat_map(char::to_lowercase)
            .collect();
        let n = seen.entry(slug.clone()).or_insert(0);
        anchors.insert(if *n == 0 {
            slug.clone()
        } else {
            format!("{slug}-{n}")
        });
        *n += 1;
    }
    anchors
}

#[test]
fn every_link_between_the_pages_leads_to_a_page_and_a_heading() {
    let mut broken = Vec::new();
    let mut count = 0;
    for page in pages() {
        let text = read(&page);
        let base = Path::new(&page).parent().unwrap().to_path_buf();
        let prose = prose(&text);
        for (at, _) in prose.match_indices("](") {
            let rest = &prose[at + 2..];
            let Some(end) = rest.find(')') else { continue };
            let target = &rest[..end];
            if target.starts_with("http://") || target.starts_with("https://") {
                continue;
            }
            count += 1;
            let (file, anchor) = match target.split_once('#') {
                Some((file, anchor)) => (file, Some(anchor)),
                None => (target, None),
            };
            let file: PathBuf = if file.is_empty() {
                PathBuf::from(&page)
            } else {
                base.join(file)
            };
            let Ok(target_text) = std::fs::read_to_string(root().join(&file)) else {
                if !root().join(&file).exists() {
                    broken.push(format!("{page}: ({target}): no such file"));
                }
                continue;
            };
            if let Some(anchor) = anchor
                && !anchors(&target_text).contains(anchor)
            {
                broken.push(format!("{page}: ({target}): no such heading"));
            }
        }
    }
    assert!(count > 20, "only {count} links found");
    assert!(broken.is_empty(), "{}", broken.join("\n"));
}

#[test]
fn the_readme_is_a_front_page_under_12_kb_that_links_every_page() {
    let readme = read("README.md");
    assert!(
        readme.len() <= 12 * 1024,
        "README.md is {} bytes",
        readme.len()
    );
    for page in pages().into_iter().filter(|p| p.starts_with("docs/")) {
        assert!(
            readme.contains(&format!("]({page}")),
            "README does not link {page}"
        );
    }
    assert!(readme.contains("](ARCHITECTURE.md)"));
    for fragment in [
        "cargo run --release",
        "cargo test",
        "cargo install --locked --path .",
        "doi:10.1155/2014/736576",
        "Garcia-Pozuelo",
    ] {
        assert!(readme.contains(fragment), "README lacks {fragment}");
    }
}

/// The capture of the terminal app on the front page shows the default scenario's numbers as
/// `bumpsim run` computes them today.
#[test]
fn the_readme_screen_capture_shows_the_default_scenario() {
    let readme = read("README.md");
    let start = readme
        .find("┌ Vehicle ")
        .expect("the README shows the screen");
    let screen = &readme[start..start + readme[start..].find("```").unwrap()];
    assert_eq!(screen.lines().count(), 30, "a 100×30 capture");
    // tmux drops the spaces at the end of a line.
    assert!(screen.lines().all(|line| line.chars().count() <= 100));
    assert_eq!(
        screen.lines().map(|line| line.chars().count()).max(),
        Some(100)
    );
    let run = common::json_of(&["run", "--format", "json"]);
    let peak = |key: &str| run["peaks"][key].as_f64().unwrap();
    let time = |key: &str| run["peak_times_s"][key].as_f64().unwrap();
    for fragment in [
        format!(
            "accel {:.3} m/s²  {:.3} s",
            peak("vertical_acceleration_mps2"),
            time("vertical_acceleration_mps2")
        ),
        format!("pitch {:.3}°", peak("pitch_deg")),
        format!("front {:.4} m", peak("front_compression_m")),
        format!("rear  {:.4} m", peak("rear_compression_m")),
        format!("R {:.3} m", run["bump"]["radius_m"].as_f64().unwrap()),
        format!("{} samples, step 1 ms", run["samples"]),
        format!(
            "✓ safe · {} at 50 km/h",
            run["vehicle"]["name"].as_str().unwrap()
        ),
    ] {
        assert!(screen.contains(&fragment), "the capture lacks `{fragment}`");
    }
}

/// The overwrite prompt that docs/limits.md quotes is the one the UI draws (its snapshot).
#[test]
fn the_overwrite_prompt_quoted_in_the_limits_page_is_the_drawn_one() {
    let limits = read("docs/limits.md");
    let snapshot = read("tests/snapshots/tui__overwrite_prompt_100x40.snap");
    let quoted = limits
        .split("```text\n")
        .find(|block| block.starts_with("C-custom.toml exists"))
        .expect("docs/limits.md quotes the prompt");
    for line in quoted[..quoted.find("```").unwrap()].lines() {
        assert!(snapshot.contains(line), "the UI does not draw `{line}`");
    }
}

/// The vehicle file shown in docs/file-formats.md loads, and means category C.
#[test]
fn the_vehicle_file_shown_in_the_file_formats_page_loads() {
    let page = read("docs/file-formats.md");
    let start = page.find("```toml\n").unwrap() + "```toml\n".len();
    let toml = &page[start..start + page[start..].find("```").unwrap()];
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("c.toml");
    std::fs::write(&file, toml).unwrap();
    let shown = common::json_of(&[
        "run",
        "--vehicle",
        file.to_str().unwrap(),
        "--format",
        "json",
    ]);
    let builtin = common::json_of(&["run", "--vehicle", "C", "--format", "json"]);
    assert_eq!(shown["vehicle"], builtin["vehicle"]);
    assert_eq!(shown["peaks"], builtin["peaks"]);
}

/// The bump file shown in docs/file-formats.md is the preset's, without its comments.
#[test]
fn the_bump_file_shown_in_the_file_formats_page_is_the_preset() {
    let page = read("docs/file-formats.md");
    let marker = "```toml\nname = \"seminole-flat-top\"";
    let start = page.find(marker).unwrap() + "```toml\n".len();
    let shown = &page[start..start + page[start..].find("```").unwrap()];
    let preset = read("presets/bumps/seminole-flat-top.toml");
    let without_comments: String = preset
        .lines()
        .filter(|line| !line.starts_with('#'))
        .map(|line| format!("{line}\n"))
        .collect();
    assert_eq!(shown, without_comments);
}

/// Every key in a JSON document.
fn json_keys(value: &serde_json::Value, keys: &mut BTreeSet<String>) {
    match value {
        serde_json::Value::Object(map) => {
            for (key, inner) in map {
                keys.insert(key.clone());
                json_keys(inner, keys);
            }
        }
        serde_json::Value::Array(items) => items.iter().for_each(|v| json_keys(v, keys)),
        _ => {}
    }
}

/// The names inside the page's inline code and code blocks: every run of letters, digits and
/// `_` (so `{hit, travel_m}` names `hit` and `travel_m`, and a CSV header each column).
fn code_names(page: &str) -> BTreeSet<String> {
    let (mut code, mut prose) = (String::new(), String::new());
    let mut fenced = false;
    for line in page.lines() {
        if line.starts_with("```") {
            fenced = !fenced;
        } else if fenced {
            code.push_str(line);
            code.push('\n');
        } else {
            prose.push_str(line);
            prose.push('\n');
        }
    }
    // An inline code span may run over a line break.
    for (i, span) in prose.split('`').enumerate() {
        if i % 2 == 1 {
            code.push_str(span);
            code.push('\n');
        }
    }
    code.split(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
        .filter(|name| !name.is_empty())
        .map(str::to_string)
        .collect()
}

/// Whether the page names `key`: as itself, or as `front_…`/`rear_…` beside its stem
/// ("per wheel (`front_…`, `rear_…`) `static_load_n`").
fn names_key(page: &str, names: &BTreeSet<String>, key: &str) -> bool {
    names.contains(key)
        || ["front_", "rear_"].iter().any(|prefix| {
            key.strip_prefix(prefix)
                .is_some_and(|stem| names.contains(stem) && page.contains(&format!("`{prefix}…`")))
        })
}

/// Every key of every command's JSON, and every CSV column, is named (in backticks) in
/// docs/machine-interface.md.
#[test]
fn the_machine_interface_page_names_every_json_key_and_csv_column() {
    let page = read("docs/machine-interface.md");
    let dir = tempfile::tempdir().unwrap();
    let profile = dir.path().join("hump.csv");
    std::fs::write(&profile, "0,0\n1,0.05\n2,0\n").unwrap();
    let profile = profile.to_str().unwrap();
    let json_commands: &[&[&str]] = &[
        &["run"],
        &[
            "run",
            "--vehicle",
            "D",
            "--bump",
            "paper-10x90",
            "--speed",
            "30",
            "--suspension",
            "nonlinear",
        ],
        &["sensitivity", "--suspension", "nonlinear"],
        &[
            "run",
            "--vehicle",
            "D",
            "--bump",
            "paper-10x90",
            "--speed",
            "50",
        ],
        &[
            "run",
            "--bump",
            "seminole-flat-top",
            "--enveloping",
            "--lowpass",
            "20",
        ],
        &["run", "--profile-file", profile, "--profile", "exact"],
        &["run", "--profile", "paper", "--points", "3"],
        &["compare", "--vehicles", "A,C"],
        &[
            "sweep",
            "--vehicles",
            "C",
            "--speed",
            "10:20:10",
            "--lowpass",
            "20",
        ],
        &["sweep", "--vehicles", "C", "--height", "2cm:4cm:2cm"],
        &["sweep", "--vehicles", "C", "--length", "2:4:2"],
        &["sensitivity", "--lowpass", "20"],
        &[
            "run",
            "--model",
            "full",
            "--vehicle",
            "city-bus",
            "--bump",
            "pr32-bus-cushion",
            "--lowpass",
            "20",
        ],
        &[
            "sweep",
            "--model",
            "full",
            "--vehicles",
            "city-bus",
            "--speed",
            "10:20:10",
        ],
        &["sensitivity", "--model", "full", "--vehicle", "city-bus"],
        &[
            "run",
            "--model",
            "full",
            "--vehicle",
            "D",
            "--bump",
            "paper-10x90",
            "--speed",
            "30",
            "--one-sided",
            "left",
            "--suspension",
            "nonlinear",
        ],
        &[
            "check",
            "--model",
            "full",
            "--suspension",
            "nonlinear",
            "--bump",
            "paper-10x90",
            "--design-speed",
            "30",
            "--vehicles",
            "D",
            "--speed-step",
            "10",
        ],
        &[
            "check",
            "--model",
            "full",
            "--bump",
            "pr32-bus-cushion",
            "--design-speed",
            "25",
            "--vehicles",
            "city-bus",
            "--speed-step",
            "10",
        ],
        &["validate"],
        &["validate", "--lowpass", "20"],
        &["bumps"],
        &[
            "check",
            "--length",
            "90cm",
            "--height",
            "10cm",
            "--design-speed",
            "30",
            "--vehicles",
            "D",
        ],
        &[
            "design",
            "--shape",
            "cosine",
            "--length",
            "3:4:1",
            "--height",
            "0.08",
            "--design-speed",
            "30",
            "--vehicles",
            "C",
            "--through",
            "D",
            "--emergency",
            "E@40",
        ],
        &[
            "design",
            "--model",
            "full",
            "--height",
            "0.075",
            "--ramp-length",
            "1.2",
            "--plateau-length",
            "2.5",
            "--cushion-width",
            "1.4:1.8:0.4",
            "--design-speed",
            "30",
            "--vehicles",
            "C",
            "--through",
            "city-bus@25",
            "--straddle",
            "city-bus",
            "--speed-step",
            "10",
        ],
        &[
            "map",
            "--x",
            "length=0.1:0.3:0.2",
            "--y",
            "height=0.04:0.1:0.06",
        ],
    ];
    let names = code_names(&page);
    let mut missing = std::collections::BTreeMap::new();
    for args in json_commands {
        let mut all: Vec<&str> = args.to_vec();
        all.extend(["--format", "json"]);
        // `check` exits with 1 when a check fails; its report is printed all the same.
        let output = common::bumpsim().args(&all).output().unwrap();
        assert!(
            output.status.code() != Some(2),
            "{all:?}: {}",
            String::from_utf8_lossy(&output.stderr)
        );
        let document: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
        let mut keys = BTreeSet::new();
        json_keys(&document, &mut keys);
        for key in keys {
            if !names_key(&page, &names, &key) {
                missing
                    .entry(key)
                    .or_insert_with(|| format!("bumpsim {} --format json", args.join(" ")));
            }
        }
    }
    let csv_commands: &[&[&str]] = &[
        &["run"],
        &["run", "--suspension", "nonlinear"],
        &["compare", "--vehicles", "A"],
        &["sweep", "--vehicles", "C", "--speed", "10:20:10"],
        &["sweep", "--vehicles", "C", "--height", "2cm:4cm:2cm"],
        &["sweep", "--vehicles", "C", "--length", "2:4:2"],
        &["sensitivity"],
        &["sweep", "--model", "full", "--speed", "10:20:10"],
        &["sensitivity", "--model", "full"],
        &["run", "--model", "full", "--suspension", "nonlinear"],
        &["validate"],
        &[
            "design",
            "--height",
            "0.06:0.08:0.02",
            "--ramp-length",
            "1:2:1",
            "--plateau-length",
            "4",
            "--design-speed",
            "30",
            "--vehicles",
            "C",
        ],
        &[
            "design",
            "--model",
            "full",
            "--height",
            "0.075",
            "--ramp-length",
            "1.2",
            "--plateau-length",
            "2.5",
            "--cushion-width",
            "1.4:1.8:0.4",
            "--side-ramp",
            "4",
            "--design-speed",
            "30",
            "--vehicles",
            "C",
            "--through",
            "city-bus@25",
            "--straddle",
            "city-bus",
            "--speed-step",
            "10",
        ],
        &[
            "map",
            "--x",
            "speed=20:30:10",
            "--y",
            "height=0.04:0.1:0.06",
        ],
    ];
    for args in csv_commands {
        let mut all: Vec<&str> = args.to_vec();
        all.extend(["--format", "csv"]);
        // `design` exits with 1 when nothing is feasible; its report is printed all the same.
        let output = common::bumpsim().args(&all).output().unwrap();
        assert!(output.status.code() != Some(2), "{all:?}");
        let out = String::from_utf8(output.stdout).unwrap();
        let header = out.lines().next().unwrap();
        for column in header.split(',') {
            if !names.contains(column) {
                missing
                    .entry(column.to_string())
                    .or_insert_with(|| format!("bumpsim {} --format csv", args.join(" ")));
            }
        }
    }
    assert!(
        missing.is_empty(),
        "docs/machine-interface.md does not name:\n{}",
        missing
            .into_iter()
            .map(|(name, command)| format!("{name} ({command})"))
            .collect::<Vec<_>>()
            .join("\n")
    );
}

/// A signed percentage as the pages print it: `+5.0 %`, `−19.1 %` (a true minus sign).
fn signed_pct(value: f64) -> String {
    format!("{value:+.1} %").replace('-', "−")
}

/// The tables of docs/model-and-validation.md that hold numbers rather than a transcript: the
/// Table 3 cases through each low-pass cutoff, and with and without the enveloping tyre.
#[test]
fn the_derived_validation_tables_hold_the_numbers_bumpsim_computes() {
    let page = read("docs/model-and-validation.md");
    let runs: Vec<serde_json::Value> = [None, Some("30"), Some("20"), Some("10")]
        .iter()
        .map(|cutoff| {
            let mut args = vec!["validate", "--format", "json"];
            if let Some(hz) = cutoff {
                args.extend(["--lowpass", hz]);
            }
            common::json_of(&args)
        })
        .collect();
    let cases = runs[0]["rows"].as_array().unwrap();
    let mut expected = Vec::new();
    for (i, case) in cases.iter().enumerate() {
        let name = case["bump"].as_str().unwrap();
        let speed = format!("{} km/h", case["speed_kmh"].as_f64().unwrap());
        let measured = format!("{:.1}", case["measured_mps2"].as_f64().unwrap());
        let mut row = format!("| {name} | {speed} | {measured} |");
        for run in &runs {
            let r = &run["rows"][i];
            row.push_str(&format!(
                " {:.3} ({}) {}/{} |",
                r["simulated_mps2"].as_f64().unwrap(),
                signed_pct(r["error_pct"].as_f64().unwrap()),
                r["front_peak_count"],
                r["rear_peak_count"]
            ));
        }
        expected.push(row);

        let (length, height) = (
            format!("{}cm", case["length_cm"].as_f64().unwrap()),
            format!("{}cm", case["height_cm"].as_f64().unwrap()),
        );
        let speed_kmh = case["speed_kmh"].as_f64().unwrap().to_string();
        let peak = |enveloping: bool| {
            let mut args = vec![
                "run",
                "--vehicle",
                "D",
                "--length",
                &length,
                "--height",
                &height,
                "--speed",
                &speed_kmh,
                "--format",
                "json",
            ];
            if enveloping {
                args.push("--enveloping");
            }
            common::json_of(&args)["peaks"]["vertical_acceleration_mps2"]
                .as_f64()
                .unwrap()
        };
        expected.push(format!(
            "| {name} | {speed} | {:.2} | {:.2} | {measured} |",
            peak(false),
            peak(true)
        ));
    }
    let mut summary = String::from("| mean / largest \\|error\\| | | |");
    for run in &runs {
        summary.push_str(&format!(
            " {:.1} / {:.1} % |",
            run["summary"]["mean_abs_error_pct"].as_f64().unwrap(),
            run["summary"]["max_abs_error_pct"].as_f64().unwrap()
        ));
    }
    expected.push(summary);
    for row in expected {
        assert!(
            page.lines().any(|line| line == row),
            "docs/model-and-validation.md lacks the row\n{row}"
        );
    }
}
