//! `bumpsim completions SHELL` and `bumpsim man [SUBCOMMAND]`: generated from the argument
//! definitions, so they must name every subcommand and option the parser accepts.

mod common;

use clap::CommandFactory;
use common::{assert_rejected, bumpsim, stdout_of};

/// The subcommands as the parser defines them (clap's own `help` aside).
fn subcommands() -> Vec<clap::Command> {
    bumpsim::cli::Cli::command()
        .get_subcommands()
        .filter(|c| c.get_name() != "help")
        .cloned()
        .collect()
}

/// The long options of a command, without clap's own `--help` and `--version`.
fn long_options(command: &clap::Command) -> Vec<String> {
    command
        .get_arguments()
        .filter_map(|a| a.get_long())
        .filter(|&l| l != "help" && l != "version")
        .map(str::to_string)
        .collect()
}

#[test]
fn the_parser_has_the_subcommands_the_docs_name() {
    let names: Vec<String> = subcommands()
        .iter()
        .map(|c| c.get_name().to_string())
        .collect();
    assert_eq!(
        names,
        [
            "run",
            "compare",
            "sweep",
            "sensitivity",
            "validate",
            "bumps",
            "check",
            "design",
            "completions",
            "man"
        ]
    );
}

#[test]
fn the_bash_completion_offers_every_subcommand_and_its_options() {
    let script = stdout_of(&["completions", "bash"]);
    assert!(script.contains("complete -F _bumpsim"), "registers itself");
    let top = script
        .lines()
        .find(|line| line.trim_start().starts_with("opts=\"-h -V --ascii"))
        .expect("the top level's words");
    for command in subcommands() {
        let name = command.get_name();
        assert!(
            top.split(['"', ' ']).any(|word| word == name),
            "top-level words lack {name}: {top}"
        );
        let case = format!("bumpsim__subcmd__{})", name.replace('-', "__"));
        let at = script
            .find(&format!("\n        {case}"))
            .unwrap_or_else(|| panic!("no completion case {case}"));
        let words = script[at..]
            .lines()
            .find(|line| line.trim_start().starts_with("opts=\""))
            .unwrap();
        for option in long_options(&command) {
            assert!(
                words.contains(&format!("--{option} ")) || words.contains(&format!("--{option}\"")),
                "{name}: --{option} missing from {words}"
            );
        }
    }
}

#[test]
fn every_shell_gets_a_script_that_names_every_subcommand() {
    for shell in ["bash", "zsh", "fish", "elvish", "powershell"] {
        let script = stdout_of(&["completions", shell]);
        for command in subcommands() {
            assert!(
                script.contains(command.get_name()),
                "{shell}: no {}",
                command.get_name()
            );
        }
        let option = if shell == "fish" {
            "-l design-speed"
        } else {
            "--design-speed"
        };
        assert!(script.contains(option), "{shell}: no {option}");
    }
}

#[test]
fn an_unknown_shell_is_refused_with_the_choices() {
    let output = bumpsim().args(["completions", "tcsh"]).output().unwrap();
    assert_eq!(output.status.code(), Some(2));
    assert!(output.stdout.is_empty());
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(stderr.contains("possible values: bash, elvish, fish, powershell, zsh"));
}

/// Checks that `page` looks like a man page: roff requests on their own lines, the sections
/// every page has, no raw control characters, and every dash of an option escaped.
fn assert_roff_page(page: &str, title: &str) {
    let first_request = page.lines().find(|l| l.starts_with(".TH")).unwrap();
    assert!(
        first_request.starts_with(&format!(".TH {title} 1 ")),
        "{first_request}"
    );
    assert!(first_request.contains(concat!("bumpsim ", env!("CARGO_PKG_VERSION"))));
    for section in [".SH NAME", ".SH SYNOPSIS", ".SH DESCRIPTION", ".SH OPTIONS"] {
        assert!(page.lines().any(|l| l == section), "{title}: no {section}");
    }
    let known = [
        ".ie", ".el", ".TH", ".SH", ".TP", ".br", ".RS", ".RE", ".IP", ".PP", ".P", ".sp", ".nf",
        ".fi", ".B", ".I", ".EX", ".EE",
    ];
    for line in page.lines().filter(|l| l.starts_with('.')) {
        let request = line.split_whitespace().next().unwrap();
        assert!(known.contains(&request), "{title}: unknown request {line}");
    }
    assert!(
        !page
            .chars()
            .any(|c| c.is_control() && c != '\n' && c != '\t'),
        "{title}: a control character"
    );
    assert!(!page.contains(" --"), "{title}: an unescaped option dash");
    // The NAME line is `name \- summary`.
    let name_at = page.find(".SH NAME\n").unwrap() + ".SH NAME\n".len();
    let name_line = page[name_at..].lines().next().unwrap();
    assert!(
        name_line.starts_with(&format!("{} \\- ", title.replace('-', "\\-"))),
        "{name_line}"
    );
}

#[test]
fn the_man_page_is_roff_with_every_subcommand() {
    let page = stdout_of(&["man"]);
    assert_roff_page(&page, "bumpsim");
    assert!(page.lines().any(|l| l == ".SH SUBCOMMANDS"));
    for command in subcommands() {
        let entry = format!("bumpsim\\-{}(1)", command.get_name());
        assert!(page.contains(&entry), "no {entry}");
    }
    assert!(!page.contains("bumpsim\\-help(1)"), "help has no page");
    for option in ["ascii", "vehicles\\-dir"] {
        assert!(
            page.contains(&format!("\\fB\\-\\-{option}\\fR")),
            "--{option}"
        );
    }
}

#[test]
fn every_subcommand_has_a_page_with_its_options() {
    for command in subcommands() {
        let name = command.get_name();
        let page = stdout_of(&["man", name]);
        assert_roff_page(&page, &format!("bumpsim-{name}"));
        assert!(
            page.contains(&format!("\\fBbumpsim {name}\\fR")),
            "{name}: the synopsis names `bumpsim {name}`"
        );
        for option in long_options(&command) {
            let flag = format!("\\fB\\-\\-{}\\fR", option.replace('-', "\\-"));
            assert!(page.contains(&flag), "{name}: no {flag}");
        }
    }
}

#[test]
fn a_page_for_an_unknown_subcommand_is_refused_naming_the_pages() {
    assert_rejected(
        &["man", "simulate"],
        &["invalid subcommand", "`simulate`", "run, compare, sweep"],
    );
    assert_rejected(&["man", "help"], &["`help` has no manual page"]);
}
