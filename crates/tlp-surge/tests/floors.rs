//! The module map of the crate docs (lib.rs) is the truth: every `crate::<module>` a module's
//! non-test code names is on a lower floor, or on its own floor without a cycle (issue 18.1).

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

fn src() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("src")
}

/// `module -> floor` from the table rows `//! | N | [`module`] | ...` of lib.rs (a row naming a
/// submodule, `solve::exact`, gives the floor of its top-level module).
fn floors() -> BTreeMap<String, u32> {
    let lib = std::fs::read_to_string(src().join("lib.rs")).unwrap();
    let mut floors = BTreeMap::new();
    for line in lib.lines() {
        let Some(row) = line.strip_prefix("//! | ") else {
            continue;
        };
        let mut cells = row.split(" | ");
        let (Some(floor), Some(module)) = (cells.next(), cells.next()) else {
            continue;
        };
        let Ok(floor) = floor.trim().parse::<u32>() else {
            continue;
        };
        let module = module
            .trim()
            .trim_start_matches("[`")
            .trim_end_matches("`]");
        let top = module.split("::").next().unwrap().to_string();
        let f = floors.entry(top).or_insert(floor);
        *f = (*f).max(floor);
    }
    floors
}

fn rust_files(path: &Path, out: &mut Vec<PathBuf>) {
    if path.is_dir() {
        for e in std::fs::read_dir(path).unwrap() {
            rust_files(&e.unwrap().path(), out);
        }
    } else if path.extension().is_some_and(|e| e == "rs") {
        out.push(path.to_path_buf());
    }
}

/// The top-level modules each module's non-test code names as `crate::<module>`.
fn uses(modules: &BTreeSet<String>) -> BTreeMap<String, BTreeSet<String>> {
    let mut uses = BTreeMap::new();
    for m in modules {
        let dir = src().join(m);
        let mut files = Vec::new();
        if dir.is_dir() {
            rust_files(&dir, &mut files);
        } else {
            files.push(src().join(format!("{m}.rs")));
        }
        let mut named = BTreeSet::new();
        for f in files {
            let text = std::fs::read_to_string(&f).unwrap();
            for line in text.lines() {
                let line = line.trim_start();
                if line.starts_with("#[cfg(test)]") {
                    break; // test modules close the file in this crate
                }
                if line.starts_with("//") {
                    continue;
                }
                let code = line.split("//").next().unwrap();
                for (i, _) in code.match_indices("crate::") {
                    let rest = &code[i + "crate::".len()..];
                    let name: String = rest
                        .chars()
                        .take_while(|c| c.is_alphanumeric() || *c == '_')
                        .collect();
                    if modules.contains(&name) && &name != m {
                        named.insert(name);
                    }
                }
            }
        }
        uses.insert(m.clone(), named);
    }
    uses
}

#[test]
fn every_module_uses_only_lower_floors() {
    let floors = floors();
    let modules: BTreeSet<String> = floors.keys().cloned().collect();
    // Every module of lib.rs is in the table.
    let lib = std::fs::read_to_string(src().join("lib.rs")).unwrap();
    for line in lib.lines() {
        if let Some(m) = line.strip_prefix("pub mod ") {
            let m = m.trim_end_matches(';');
            assert!(modules.contains(m), "module {m} has no row in lib.rs's map");
        }
    }
    let uses = uses(&modules);
    let mut wrong = Vec::new();
    for (m, named) in &uses {
        for d in named {
            if floors[d] > floors[m] {
                wrong.push(format!(
                    "{m} (floor {}) uses {d} (floor {})",
                    floors[m], floors[d]
                ));
            }
        }
    }
    assert!(wrong.is_empty(), "{wrong:#?}");
    // No cycle among the modules of one floor.
    for (m, named) in &uses {
        for d in named {
            assert!(
                !uses[d].contains(m),
                "{m} and {d} (floor {}) use each other",
                floors[m]
            );
        }
    }
}

#[test]
fn the_map_sees_a_knot_when_there_is_one() {
    // The checker itself: the old knot (the model floor naming the sea floor) is seen.
    let floors = floors();
    assert!(floors["model"] < floors["sea"]);
    assert!(floors["case"] > floors["sea"] && floors["case"] > floors["fatigue"]);
    let modules: BTreeSet<String> = floors.keys().cloned().collect();
    assert!(uses(&modules)["case"].contains("sea"));
}
