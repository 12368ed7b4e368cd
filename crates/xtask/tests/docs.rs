//! The user documentation (README.md, docs/*.md) lists what exists: every model and SSP system,
//! the variables of docs/models.md as the variable tables declare them, every repository path
//! and link it names, and the figures of docs/performance.md as the last `cargo xtask bench`
//! measured them.

use serde_json::Value;
use std::path::{Path, PathBuf};
use tremor_imu_fmu::models::MODELS;
use tremor_imu_fmu::ssp::SYSTEMS;
use tremor_imu_fmu::variables::Variable;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn read(rel: &str) -> String {
    std::fs::read_to_string(root().join(rel)).unwrap_or_else(|e| panic!("cannot read {rel}: {e}"))
}

/// README.md and every docs/*.md, as (path relative to the root, text).
fn pages() -> Vec<(String, String)> {
    let mut out = vec![("README.md".to_string(), read("README.md"))];
    let mut docs: Vec<_> = std::fs::read_dir(root().join("docs"))
        .expect("docs/ exists")
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|e| e == "md"))
        .collect();
    docs.sort();
    for p in docs {
        let rel = format!("docs/{}", p.file_name().unwrap().to_string_lossy());
        out.push((rel.clone(), read(&rel)));
    }
    out
}

/// The cells of a Markdown table row (`| a | b |`), trimmed; `None` for other lines and for
/// the header separator.
fn cells(line: &str) -> Option<Vec<&str>> {
    let l = line.trim();
    if !l.starts_with('|') || l.starts_with("|---") {
        return None;
    }
    Some(l.trim_matches('|').split('|').map(str::trim).collect())
}

/// The text between the first pair of backticks of `cell`.
fn code(cell: &str) -> Option<&str> {
    let start = cell.find('`')? + 1;
    let len = cell[start..].find('`')?;
    Some(&cell[start..start + len])
}

#[test]
fn readme_names_every_model_and_system() {
    let readme = read("README.md");
    for m in MODELS {
        assert!(
            readme.contains(&format!("`{}`", m.identifier)),
            "README.md does not name {}",
            m.identifier
        );
    }
    for s in SYSTEMS {
        assert!(
            readme.contains(s.name),
            "README.md does not name the SSP system {}",
            s.name
        );
    }
    let models = read("docs/models.md");
    for m in MODELS {
        assert!(
            models.contains(&format!("## {}\n", m.identifier)),
            "docs/models.md has no section {}",
            m.identifier
        );
    }
}

/// The variables a docs/models.md name stands for: the variable itself, or for `prefix.*` every
/// variable `prefix.<component>`.
fn matching<'a>(vars: &'a [Variable], name: &str) -> Vec<&'a Variable> {
    match name.strip_suffix(".*") {
        Some(prefix) => vars
            .iter()
            .filter(|v| {
                v.name
                    .strip_prefix(prefix)
                    .is_some_and(|r| r.starts_with('.') && !r[1..].contains('.'))
            })
            .collect(),
        None => vars.iter().filter(|v| v.name == name).collect(),
    }
}

#[test]
fn models_page_matches_the_variable_tables() {
    let page = read("docs/models.md");
    let mut model = None;
    let mut rows = 0;
    let mut wrong = Vec::new();
    for line in page.lines() {
        if let Some(h) = line.strip_prefix("## ") {
            model = Some(
                MODELS
                    .iter()
                    .find(|m| m.identifier == h.trim())
                    .unwrap_or_else(|| panic!("no model {h}")),
            );
            continue;
        }
        let (Some(info), Some(c)) = (model, cells(line)) else {
            continue;
        };
        let Some(name) = code(c[0]) else { continue };
        rows += 1;
        let (vars, _) = (info.build)();
        let found = matching(&vars, name);
        if found.is_empty() {
            wrong.push(format!("{}: {name} is not a variable", info.identifier));
        }
        let unit = if c[2] == "-" { "" } else { c[2] };
        for v in found {
            if v.causality.as_str() != c[1] || v.unit != unit {
                wrong.push(format!(
                    "{}: {} is {} [{}], the page says {} [{}]",
                    info.identifier,
                    v.name,
                    v.causality.as_str(),
                    v.unit,
                    c[1],
                    c[2]
                ));
            }
        }
    }
    assert!(rows > 40, "only {rows} variable rows parsed from docs/models.md");
    assert!(wrong.is_empty(), "docs/models.md:\n{}", wrong.join("\n"));
}

/// `a/{b,c}.rs` -> `a/b.rs`, `a/c.rs` (one brace group).
fn expand(path: &str) -> Vec<String> {
    match (path.find('{'), path.find('}')) {
        (Some(i), Some(j)) if i < j => path[i + 1..j]
            .split(',')
            .map(|alt| format!("{}{alt}{}", &path[..i], &path[j + 1..]))
            .collect(),
        _ => vec![path.to_string()],
    }
}

/// Every repository path the pages name in backticks (build outputs and placeholders aside) and
/// every relative link exists.
#[test]
fn paths_and_links_in_the_docs_exist() {
    const IN_REPO: [&str; 6] = [
        "crates/",
        "verification/",
        "modelDescription/",
        "fmu/documentation",
        "docs/",
        ".ci/",
    ];
    let mut missing = Vec::new();
    let mut checked = 0;
    for (rel, text) in pages() {
        let dir = Path::new(&rel).parent().unwrap_or(Path::new("")).to_path_buf();
        for (i, piece) in text.split('`').enumerate() {
            let p = piece.trim_end_matches(['.', ',', ':']);
            if i % 2 == 0 || !IN_REPO.iter().any(|r| p.starts_with(r)) || p.contains(['<', '*', ' ']) {
                continue;
            }
            for path in expand(p) {
                checked += 1;
                if !root().join(&path).exists() {
                    missing.push(format!("{rel}: `{path}`"));
                }
            }
        }
        for link in text.split("](").skip(1).filter_map(|s| s.split(')').next()) {
            if link.contains("://") || link.starts_with('#') {
                continue;
            }
            checked += 1;
            if !root().join(&dir).join(link).exists() {
                missing.push(format!("{rel}: link {link}"));
            }
        }
    }
    assert!(checked > 30, "only {checked} paths checked");
    assert!(
        missing.is_empty(),
        "named in the docs but absent:\n{}",
        missing.join("\n")
    );
}

/// `target/bench/summary.json` of the last `cargo xtask bench`, where `bench.rs` writes it.
fn bench_summary() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map_or_else(|| root().join("target"), PathBuf::from)
        .join("bench/summary.json")
}

/// One row of the performance table: (id, recorded median, unit).
fn performance_rows(page: &str) -> Vec<(String, f64, String)> {
    page.lines()
        .filter_map(cells)
        .filter(|c| c.len() >= 4)
        .filter_map(|c| {
            let id = code(c[1])?;
            let median = c[2]
                .parse::<f64>()
                .unwrap_or_else(|_| panic!("{id}: median {} is not a number", c[2]));
            Some((id.to_string(), median, c[3].to_string()))
        })
        .collect()
}

fn tolerance_factor(page: &str) -> f64 {
    let line = page
        .lines()
        .find_map(|l| l.strip_prefix("Tolerance factor:"))
        .expect("docs/performance.md states its tolerance factor");
    let f: f64 = line.trim().parse().expect("a number");
    assert!(f > 1.0, "tolerance factor {f}");
    f
}

#[test]
fn performance_page_matches_the_bench_summary() {
    let page = read("docs/performance.md");
    let rows = performance_rows(&page);
    let factor = tolerance_factor(&page);
    assert!(
        rows.len() >= 20,
        "only {} figures parsed from docs/performance.md",
        rows.len()
    );
    let path = bench_summary();
    let Ok(text) = std::fs::read_to_string(&path) else {
        eprintln!(
            "SKIPPED: {} is absent (written by `cargo xtask bench`): docs/performance.md's {} \
             recorded figures are not checked against a measurement",
            path.display(),
            rows.len()
        );
        return;
    };
    let summary: Value = serde_json::from_str(&text).expect("summary.json parses");
    let figures = summary["figures"].as_array().expect("summary.json has figures");
    let group = |id: &str| id.split('/').next().unwrap_or("").to_string();
    let mut wrong = Vec::new();
    for (id, recorded, unit) in &rows {
        match figures.iter().find(|f| f["id"] == id.as_str()) {
            Some(f) => {
                let measured = f["median"].as_f64().unwrap_or(f64::NAN);
                if f["unit"] != unit.as_str() {
                    wrong.push(format!("{id}: unit {unit}, the summary's {}", f["unit"]));
                }
                let ratio = recorded / measured;
                if !(ratio <= factor && ratio >= 1.0 / factor) {
                    wrong.push(format!(
                        "{id}: recorded {recorded}, measured {measured} (ratio {ratio:.3})"
                    ));
                }
            }
            // A filtered run (TREMOR_BENCH_ARGS) leaves whole groups out; an id missing from a
            // group that was run is stale.
            None if figures
                .iter()
                .any(|f| f["id"].as_str().is_some_and(|g| group(g) == group(id))) =>
            {
                wrong.push(format!("{id}: not in the summary, though its group {} ran", group(id)));
            }
            None => eprintln!("not checked: {id} (its group did not run)"),
        }
    }
    assert!(
        wrong.is_empty(),
        "docs/performance.md disagrees with {} (tolerance factor {factor}):\n{}",
        path.display(),
        wrong.join("\n")
    );
}

/// The README is a user's guide: at most this many lines, the figures in the report and docs/.
const README_MAX_LINES: usize = 300;

#[test]
fn readme_is_a_guide_of_at_most_300_lines() {
    let n = read("README.md").lines().count();
    assert!(
        n <= README_MAX_LINES,
        "README.md has {n} lines, more than {README_MAX_LINES}"
    );
}

/// The position of a work-history reference (the word, optionally plural, a space, an optional
/// `#` and a number) in `text`.
fn issue_number(text: &str) -> Option<usize> {
    let lower = text.to_ascii_lowercase();
    lower.match_indices("issue").find_map(|(i, _)| {
        let rest = lower[i + 5..].strip_prefix('s').unwrap_or(&lower[i + 5..]);
        let rest = rest.strip_prefix(' ')?;
        let rest = rest.strip_prefix('#').unwrap_or(rest);
        rest.starts_with(|c: char| c.is_ascii_digit()).then_some(i)
    })
}

#[test]
fn issue_numbers_are_found() {
    // The examples are put together at run time, so that this file does not hold the pattern.
    let word = "issue";
    assert_eq!(issue_number(&format!("see {word} 13, parts 1")), Some(4));
    assert_eq!(issue_number(&format!("I{}s #7 and 8", &word[1..])), Some(0));
    assert_eq!(issue_number(&format!("no {word} here, 13 tests")), None);
    assert_eq!(issue_number(&format!("a GitHub {word}: fmpy#123")), None);
}

/// Code and docs speak of the product (requirement ids, modules), not of the work's history:
/// no "issue N" in the README, docs/, or any tracked source, script or register file.
#[test]
fn no_issue_numbers_in_code_or_docs() {
    let out = std::process::Command::new("git")
        .args(["ls-files", "*.rs", "*.md", "*.py", "*.toml", "*.html"])
        .current_dir(root())
        .output()
        .expect("git runs");
    let files = String::from_utf8(out.stdout).expect("utf-8 file names");
    let mut found = Vec::new();
    for f in files.lines() {
        let Ok(text) = std::fs::read_to_string(root().join(f)) else {
            continue;
        };
        for (n, line) in text.lines().enumerate() {
            if issue_number(line).is_some() {
                found.push(format!("{f}:{}: {}", n + 1, line.trim()));
            }
        }
    }
    assert!(found.is_empty(), "work-history references:\n{}", found.join("\n"));
}
