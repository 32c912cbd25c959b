//! The model imports downwards only: every file in `src/model` is read as text, its `use` lines
//! and in-code `crate::model::…` paths are turned into edges between model files, and the test
//! fails on a circle, on an import upwards through the layers below, and on a model file that
//! reaches outside the pure core (the front ends, files, threads).

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// The layers, bottom first; a module may import its own layer and the ones below. A directory
/// (`road`, `studies`) is one entry and covers every file in it. A model file missing from this
/// table fails the test, so a new module is placed on purpose.
const LAYERS: &[&[&str]] = &[
    &["road", "vehicle", "suspension"],
    &["halfcar", "discretization", "contact"],
    &["scenario"],
    &["metrics", "filter", "comfort", "response", "forces"],
    &["simulate", "nonlinear"],
    &["tyre", "safety", "assess"],
    &["fullcar"],
    &["studies"],
];

/// What a model file may name outside the model (outside its tests).
const OUTSIDE_ALLOWED: &[&str] = &["error", "finite"];

/// A model module by its path below `crate::model` (`road::bump`; `road` for `road/mod.rs`).
type Module = String;

#[derive(Debug, Default)]
struct Graph {
    /// Every module and the model modules its code names.
    edges: BTreeMap<Module, BTreeSet<Module>>,
    /// Every module and the paths outside the model its code names (`presets`, `cli`).
    outside: BTreeMap<Module, BTreeSet<String>>,
}

/// The module path of a file below `src/model`: `road/bump.rs` is `road::bump`, `road/mod.rs`
/// is `road`.
fn module_of(relative: &Path) -> Module {
    let mut parts: Vec<String> = relative
        .iter()
        .map(|p| p.to_string_lossy().trim_end_matches(".rs").to_string())
        .collect();
    if parts.last().is_some_and(|p| p == "mod") {
        parts.pop();
    }
    parts.join("::")
}

/// The code of a file before its `#[cfg(test)]` module, with comments removed.
fn code_of(source: &str) -> String {
    let mut code = String::new();
    for line in source.lines() {
        let trimmed = line.trim_start();
        if trimmed.starts_with("#[cfg(test)]") {
            break;
        }
        if trimmed.starts_with("//") {
            continue;
        }
        let line = match line.find("//") {
            // A `//` inside a string literal would cut the line short; the model has no such
            // line where a path follows.
            Some(at) => &line[..at],
            None => line,
        };
        code.push_str(line);
        code.push('\n');
    }
    code
}

/// `a::{b, c::{d, e}}` as `a::b`, `a::c::d`, `a::c::e`; `x as y` as `x`; `t::self` as `t`.
fn expand(tree: &str) -> Vec<String> {
    let tree = tree.trim();
    let Some(open) = tree.find('{') else {
        let path = tree.split(" as ").next().unwrap_or("").trim();
        let path = path.strip_suffix("::self").unwrap_or(path);
        return vec![path.to_string()];
    };
    let prefix = &tree[..open];
    let inner = &tree[open + 1..tree.rfind('}').expect("braces balance")];
    let mut items = Vec::new();
    let (mut depth, mut start) = (0, 0);
    for (i, c) in inner.char_indices() {
        match c {
            '{' => depth += 1,
            '}' => depth -= 1,
            ',' if depth == 0 => {
                items.push(&inner[start..i]);
                start = i + 1;
            }
            _ => {}
        }
    }
    items.push(&inner[start..]);
    items
        .into_iter()
        .filter(|item| !item.trim().is_empty())
        .flat_map(|item| {
            let item = item.trim();
            if item == "self" {
                vec![prefix.trim_end_matches("::").to_string()]
            } else {
                expand(&format!("{prefix}{item}"))
            }
        })
        .collect()
}

/// Every path the code names: the trees of its `use` statements, expanded, and every
/// `crate::…` path written inline.
fn paths_in(code: &str) -> Vec<String> {
    let mut paths = Vec::new();
    let mut rest = code;
    while let Some(at) = find_use(rest) {
        let statement = &rest[at..];
        let end = statement.find(';').expect("a use statement ends with ;");
        let tree = statement[..end].trim_start_matches("use").trim();
        paths.extend(expand(tree));
        rest = &statement[end..];
    }
    let mut rest = code;
    while let Some(at) = rest.find("crate::") {
        let path: String = rest[at..]
            .chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_' || *c == ':')
            .collect();
        // `crate::model::road::{…}` opens a use tree, read above.
        if !rest[at + path.len()..].starts_with('{') {
            paths.push(path.trim_end_matches(':').to_string());
        }
        rest = &rest[at + "crate::".len()..];
    }
    paths
}

/// The start of the next `use` statement (at a line start, after any `pub`/`pub(crate)`).
fn find_use(code: &str) -> Option<usize> {
    let mut offset = 0;
    for line in code.split_inclusive('\n') {
        let trimmed = line.trim_start();
        let after_pub = trimmed
            .strip_prefix("pub(crate) ")
            .or_else(|| trimmed.strip_prefix("pub(super) "))
            .or_else(|| trimmed.strip_prefix("pub "))
            .unwrap_or(trimmed);
        if after_pub.starts_with("use ") {
            return Some(offset + (line.len() - after_pub.len()));
        }
        offset += line.len();
    }
    None
}

/// The longest known module that `segments` (below `crate::model`) start with.
fn resolve(modules: &BTreeSet<Module>, segments: &[&str]) -> Option<Module> {
    (1..=segments.len())
        .rev()
        .map(|n| segments[..n].join("::"))
        .find(|candidate| modules.contains(candidate))
}

/// Builds the graph from `(module, source)` pairs.
fn graph(files: &[(Module, String)]) -> Graph {
    let modules: BTreeSet<Module> = files.iter().map(|(m, _)| m.clone()).collect();
    let mut graph = Graph::default();
    for (module, source) in files {
        let edges = graph.edges.entry(module.clone()).or_default();
        let outside = graph.outside.entry(module.clone()).or_default();
        let parent: Vec<&str> = module.split("::").collect();
        let parent = &parent[..parent.len() - 1];
        for path in paths_in(&code_of(source)) {
            let segments: Vec<&str> = path.split("::").collect();
            let below_model: Vec<&str> = match segments.as_slice() {
                ["crate", "model", rest @ ..] => rest.to_vec(),
                ["crate", first, ..] => {
                    outside.insert((*first).to_string());
                    continue;
                }
                ["super", rest @ ..] => {
                    parent.iter().copied().chain(rest.iter().copied()).collect()
                }
                ["self", rest @ ..] => module.split("::").chain(rest.iter().copied()).collect(),
                _ => continue,
            };
            let Some(target) = resolve(&modules, &below_model) else {
                continue;
            };
            // A directory's `mod.rs` re-exports its own files: that is its door, not a
            // dependency.
            let into_own_directory = target.starts_with(&format!("{module}::"));
            if target != *module && !into_own_directory {
                edges.insert(target);
            }
        }
    }
    graph
}

/// A circle of imports, if there is one, as the modules along it (the first repeated last).
fn find_cycle(edges: &BTreeMap<Module, BTreeSet<Module>>) -> Option<Vec<Module>> {
    #[derive(Clone, Copy, PartialEq)]
    enum Mark {
        New,
        Open,
        Done,
    }
    fn visit(
        node: &Module,
        edges: &BTreeMap<Module, BTreeSet<Module>>,
        marks: &mut BTreeMap<Module, Mark>,
        stack: &mut Vec<Module>,
    ) -> Option<Vec<Module>> {
        marks.insert(node.clone(), Mark::Open);
        stack.push(node.clone());
        for next in edges.get(node).into_iter().flatten() {
            match marks.get(next).copied().unwrap_or(Mark::New) {
                Mark::Open => {
                    let from = stack
                        .iter()
                        .position(|m| m == next)
                        .expect("open is on the stack");
                    let mut cycle = stack[from..].to_vec();
                    cycle.push(next.clone());
                    return Some(cycle);
                }
                Mark::New => {
                    if let Some(cycle) = visit(next, edges, marks, stack) {
                        return Some(cycle);
                    }
                }
                Mark::Done => {}
            }
        }
        stack.pop();
        marks.insert(node.clone(), Mark::Done);
        None
    }
    let mut marks = BTreeMap::new();
    for node in edges.keys() {
        if marks.get(node).copied().unwrap_or(Mark::New) == Mark::New {
            let mut stack = Vec::new();
            if let Some(cycle) = visit(node, edges, &mut marks, &mut stack) {
                return Some(cycle);
            }
        }
    }
    None
}

/// The layer of a module: its own entry in [`LAYERS`], or its top directory's.
fn layer_of(module: &str) -> Option<usize> {
    let top = module.split("::").next().unwrap_or(module);
    LAYERS.iter().position(|layer| layer.contains(&top))
}

/// Every import that goes up the layers, or out of a directory into a module above it, and
/// every module the table does not place.
fn layer_violations(edges: &BTreeMap<Module, BTreeSet<Module>>) -> Vec<String> {
    let mut problems = Vec::new();
    for (from, targets) in edges {
        if from.is_empty() {
            continue;
        }
        let Some(from_layer) = layer_of(from) else {
            problems.push(format!(
                "`{from}` is in no layer of LAYERS; add it where it belongs"
            ));
            continue;
        };
        for to in targets {
            if to.is_empty() {
                problems.push(format!("`{from}` imports through `crate::model` itself"));
                continue;
            }
            let Some(to_layer) = layer_of(to) else {
                continue;
            };
            if to_layer > from_layer {
                problems.push(format!(
                    "`{from}` (layer {from_layer}) imports `{to}` (layer {to_layer}), above it"
                ));
            }
        }
    }
    problems
}

fn read_model() -> Vec<(Module, String)> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("src/model");
    let mut files = Vec::new();
    let mut dirs = vec![root.clone()];
    while let Some(dir) = dirs.pop() {
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                dirs.push(path);
            } else if path.extension().is_some_and(|e| e == "rs") {
                let module = module_of(path.strip_prefix(&root).unwrap());
                files.push((module, std::fs::read_to_string(&path).unwrap()));
            }
        }
    }
    files.sort();
    files
}

#[test]
fn the_model_has_no_import_circle() {
    let graph = graph(&read_model());
    assert!(
        graph.edges.len() > 20,
        "the model's files were not found: {:?}",
        graph.edges.keys()
    );
    if let Some(cycle) = find_cycle(&graph.edges) {
        panic!("import circle in the model: {}", cycle.join(" → "));
    }
}

#[test]
fn the_model_imports_downwards_through_its_layers_only() {
    let graph = graph(&read_model());
    let problems = layer_violations(&graph.edges);
    assert!(problems.is_empty(), "{}", problems.join("\n"));
    // The road knows nothing of vehicles, time or studies; nothing below a study imports one.
    for (from, targets) in &graph.edges {
        for to in targets {
            if from.starts_with("road") {
                assert!(to.starts_with("road"), "`{from}` imports `{to}`");
            }
            if to.starts_with("studies") {
                assert!(from.starts_with("studies"), "`{from}` imports `{to}`");
            }
        }
    }
}

#[test]
fn the_model_stays_pure() {
    let graph = graph(&read_model());
    for (module, outside) in &graph.outside {
        for name in outside {
            assert!(
                OUTSIDE_ALLOWED.contains(&name.as_str()),
                "`model::{module}` uses `crate::{name}`; the model may use only {OUTSIDE_ALLOWED:?}"
            );
        }
    }
}

fn file(module: &str, source: &str) -> (Module, String) {
    (module.to_string(), source.to_string())
}

#[test]
fn the_reader_finds_use_trees_inline_paths_and_circles() {
    let files = [
        file(
            "road::bump",
            "use crate::model::road::{circular::CircularSegment, inputs::{self, Shape}};\n\
             // use crate::model::scenario::Scenario; a comment\n\
             fn f() { crate::model::road::limits::check(); }\n",
        ),
        file(
            "road::circular",
            "use super::limits::VERTICAL_SLOPE as V;\n",
        ),
        file("road::inputs", ""),
        file("road::limits", ""),
        file(
            "road",
            "pub use bump::Bump;\npub use self::circular::CircularSegment;\n",
        ),
        file(
            "scenario",
            "pub(crate) use crate::model::road::Bump;\n#[cfg(test)]\nmod tests { use crate::model::studies::sweep; }\n",
        ),
        file("studies::sweep", "use crate::presets;\n"),
    ];
    let g = graph(&files);
    let edges = |m: &str| g.edges[m].iter().cloned().collect::<Vec<_>>();
    assert_eq!(
        edges("road::bump"),
        ["road::circular", "road::inputs", "road::limits"]
    );
    assert_eq!(edges("road::circular"), ["road::limits"]);
    // The directory's door is not a dependency; tests and comments are not read.
    assert!(edges("road").is_empty());
    assert_eq!(edges("scenario"), ["road"]);
    assert!(g.outside["studies::sweep"].contains("presets"));
    assert_eq!(find_cycle(&g.edges), None);
    assert!(layer_violations(&g.edges).is_empty());
}

#[test]
fn a_circle_and_an_upward_import_are_found() {
    let files = [
        file("road::bump", "use crate::model::road::inputs::Shape;\n"),
        file("road::inputs", "use crate::model::road::bump::Bump;\n"),
        file("discretization", "use crate::model::simulate::Simulator;\n"),
        file("simulate", ""),
    ];
    let g = graph(&files);
    let cycle = find_cycle(&g.edges).expect("bump ↔ inputs");
    assert_eq!(cycle.first(), cycle.last());
    assert!(
        cycle.contains(&"road::bump".to_string()) && cycle.contains(&"road::inputs".to_string())
    );
    let problems = layer_violations(&g.edges);
    assert_eq!(problems.len(), 1, "{problems:?}");
    assert!(problems[0].contains("`discretization` (layer 1) imports `simulate` (layer 4)"));
    let unplaced = layer_violations(&graph(&[file("gearbox", "")]).edges);
    assert!(
        unplaced[0].contains("`gearbox` is in no layer"),
        "{unplaced:?}"
    );
}
