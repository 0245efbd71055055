//! The chapter's equation numbers, (5.1) to (5.23), as the sources and the book cite them.
//!
//! The chapter's text is not part of the repository, so this test keeps its
//! own copy of the one thing it needs: the list of the chapter's numbered
//! equations, each with a short label in our words. Against that list it
//! checks three things:
//!
//! 1. the book's table of equations (`docs/src/equations.md`) has one row per
//!    equation, in the chapter's order, with the same label;
//! 2. every equation cited anywhere in the crates (`src`, `examples`, `tests`,
//!    `benches`), the book's pages and the README exists in the chapter;
//! 3. a line that writes out a formula the chapter numbers and cites an
//!    equation cites (one of) the number(s) the chapter gives that formula:
//!    `R = 2(N·L)N − L` is (5.10), never (5.9);
//!    `B_i = E_i + ρ_i H_i` is (5.19), the sum with the form factors is
//!    (5.22); and so on.

use std::collections::BTreeSet;
use std::fs;
use std::path::{Path, PathBuf};

/// The chapter's numbered equations: (number after "5.", what it states).
const CHAPTER_EQUATIONS: &[(u32, &str)] = &[
    (1, "the ambient term, I_env = K_a·I_a"),
    (2, "the ambient term per colour channel"),
    (3, "Lambert's diffuse term, I_d = K_d·I_e·cos α"),
    (4, "the dot product, N·L = \\|N\\|·\\|L\\|·cos α"),
    (5, "cos α from dot products and a square root"),
    (6, "Lambert's model: ambient plus diffuse"),
    (7, "Phong's highlight, I_s = k_s·I_e·cos^n θ"),
    (8, "the mirror direction's construction, L + R = 2S"),
    (9, "the projection of L on N, S = (N·L)N"),
    (10, "the mirror direction, R = 2(N·L)N − L"),
    (11, "Blinn's highlight with the half vector H, cos^n γ"),
    (
        12,
        "m lights: ambient plus each light's diffuse and highlight, in angles",
    ),
    (13, "m lights, in dot products: (N·L) and (N·H)^n"),
    (14, "Whitted's model, I = I_c + k_s·I_s + k_t·I_t"),
    (
        15,
        "the local model with shadows, each light weighted by f_i(P)",
    ),
    (16, "f_i(P): 1 if light i reaches P, 0 if not"),
    (17, "Blinn's displaced surface S' = S + P·n/\\|n\\|"),
    (18, "Blinn's perturbed normal n'"),
    (19, "a patch's balance, B_i = E_i + ρ_i·H_i"),
    (20, "the light arriving, H_i = Σ_{j≠i} F_ji·B_j·A_j / A_i"),
    (21, "by reciprocity, H_i = Σ_j F_ij·B_j"),
    (22, "B_i = E_i + ρ_i·Σ_j F_ij·B_j, one equation per patch"),
    (23, "the matrix form, (I − P F) B = E"),
];

/// Formulas (as the sources write them) and the equations the chapter numbers them with.
const FORMULA_NUMBERS: &[(&str, &[u32])] = &[
    ("K_a·I_a", &[1, 2, 6, 12, 13, 15]),
    ("Ka·Ia", &[1, 2, 6, 12, 13, 15]),
    ("ambient light", &[1, 2, 6, 12, 13, 15]),
    ("N·L = |N|·|L|", &[4]),
    ("R·V)^n", &[7, 12]),
    ("N·H)^n", &[11, 13, 15]),
    ("N·H_i)^n", &[11, 13, 15]),
    ("L + R = 2S", &[8]),
    ("2(N·L)N − L", &[8, 9, 10]),
    ("k_t·I_t", &[14]),
    ("I_transmitted", &[14]),
    ("shadowed local model", &[15]),
    ("f_i(P)", &[15, 16]),
    ("S'(u, v) = S(u, v)", &[17]),
    ("n' = n + P_u", &[18]),
    ("ρ_i H_i", &[19]),
    ("ρ_i·H_i", &[19]),
    ("F_ji B_j A_j", &[20]),
    ("F_ji·B_j·A_j", &[20]),
    ("H_i = Σ_j F_ij B_j", &[21]),
    ("H_i = Σ_j F_ij·B_j", &[21]),
    ("ρ_i Σ_j F_ij B_j", &[22]),
    ("ρ_i·Σ_j F_ij·B_j", &[22]),
    ("I − P F", &[23]),
];

fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// Every `.rs` and `.md` file under `dir`, recursively (skipping `target` and `book`).
fn sources(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = fs::read_dir(dir) else {
        return;
    };
    for entry in entries {
        let path = entry.expect("a readable directory entry").path();
        let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("");
        if path.is_dir() {
            if name != "target" && name != "book" && !name.starts_with('.') {
                sources(&path, out);
            }
        } else if name.ends_with(".rs") || name.ends_with(".md") {
            out.push(path);
        }
    }
}

/// The crates' sources, the book's pages and the README.
fn all_sources() -> Vec<PathBuf> {
    let root = workspace();
    let mut files = vec![root.join("README.md")];
    for krate in [
        "lighting",
        "shading",
        "raytrace",
        "texture",
        "radiosity",
        "realtime",
        "npr",
        "exercises",
    ] {
        for part in ["src", "examples", "tests", "benches"] {
            sources(&root.join(krate).join(part), &mut files);
        }
    }
    sources(&root.join("docs").join("src"), &mut files);
    files.sort();
    files
}

/// Reads the number `N` of `5.N` at the start of `s`, with the rest after it.
fn number_after_five(s: &str) -> Option<(u32, &str)> {
    let rest = s.strip_prefix("5.")?;
    let digits = rest.chars().take_while(|c| c.is_ascii_digit()).count();
    if digits == 0 {
        return None;
    }
    Some((rest[..digits].parse().ok()?, &rest[digits..]))
}

/// The equation numbers a line cites: `(5.N)`, `(5.N)-(5.M)`, `(5.N-5.M)`,
/// and `Eq. 5.N`, `Eqs. 5.N-5.M`, `Eqs. 5.N, 5.M and 5.K` (ranges expanded).
/// `5.N.k` (a section) and `Fig. 5.N` are not equations.
fn cited_equations(line: &str) -> Vec<u32> {
    let mut cited = Vec::new();
    let mut i = 0;
    while let Some(pos) = line[i..].find("5.") {
        let at = i + pos;
        i = at + 2;
        let before = &line[..at];
        let in_parens = before.ends_with('(');
        let after_eq = ["Eq. ", "Eqs. ", "equation ", "equations "]
            .iter()
            .any(|p| before.ends_with(p));
        if !in_parens && !after_eq {
            continue;
        }
        let Some((first, mut rest)) = number_after_five(&line[at..]) else {
            continue;
        };
        // `(5.1.2` or `Eq. 5.1.2` would be a section, not an equation.
        if rest.starts_with('.') && rest[1..].starts_with(|c: char| c.is_ascii_digit()) {
            continue;
        }
        if in_parens && !(rest.starts_with(')') || rest.starts_with('-')) {
            continue;
        }
        cited.push(first);
        let mut last = first;
        loop {
            let (next, is_range) = if let Some(r) = rest.strip_prefix(")-(") {
                (r, true)
            } else if let Some(r) = rest.strip_prefix('-') {
                (r, true)
            } else if let Some(r) = rest.strip_prefix(")–(") {
                (r, true)
            } else if let Some(r) = rest.strip_prefix(", ").filter(|_| after_eq) {
                (r, false)
            } else if let Some(r) = rest.strip_prefix(" and ").filter(|_| after_eq) {
                (r, false)
            } else {
                break;
            };
            let Some((n, r)) = number_after_five(next) else {
                break;
            };
            if is_range {
                cited.extend(last + 1..=n);
            } else {
                cited.push(n);
            }
            last = n;
            rest = r;
        }
        i = line.len() - rest.len();
    }
    cited
}

/// Whether a line of a `.rs` file is prose a reader sees (a comment, or a string with "Eq").
fn is_prose(path: &Path, line: &str) -> bool {
    if path.extension().is_some_and(|e| e == "md") {
        return true;
    }
    let t = line.trim_start();
    t.starts_with("//") || (line.contains('"') && line.contains("Eq"))
}

#[test]
fn the_citation_reader_finds_single_numbers_ranges_and_lists_and_skips_sections() {
    assert_eq!(cited_equations("Eq. (5.10)"), vec![10]);
    assert_eq!(cited_equations("Eqs. (5.3)-(5.6)"), vec![3, 4, 5, 6]);
    assert_eq!(cited_equations("(5.19-5.22)"), vec![19, 20, 21, 22]);
    assert_eq!(
        cited_equations("(Eqs. 5.1, 5.3, 5.7 and 5.12)"),
        vec![1, 3, 7, 12]
    );
    assert_eq!(cited_equations("(Eqs. 5.15-5.16)"), vec![15, 16]);
    assert!(cited_equations("Fig. 5.9, section 5.1.2, Chart 5.5.2, (5.1.5 BRDFs)").is_empty());
    assert!(cited_equations("format(5.0x)").is_empty());
}

#[test]
fn the_books_equation_table_lists_the_chapters_equations_in_order() {
    let page = workspace().join("docs").join("src").join("equations.md");
    let text = fs::read_to_string(&page).expect("docs/src/equations.md");
    let rows: Vec<(u32, String)> = text
        .lines()
        .filter_map(|line| {
            let rest = line.strip_prefix("| (5.")?;
            let (n, rest) = rest.split_once(") | ")?;
            let (label, _) = rest.split_once(" | ")?;
            Some((n.parse().ok()?, label.to_string()))
        })
        .collect();
    let expected: Vec<(u32, String)> = CHAPTER_EQUATIONS
        .iter()
        .map(|&(n, label)| (n, label.to_string()))
        .collect();
    assert_eq!(rows, expected, "the rows of {}", page.display());
}

#[test]
fn every_cited_equation_exists_in_the_chapter() {
    let numbers: BTreeSet<u32> = CHAPTER_EQUATIONS.iter().map(|&(n, _)| n).collect();
    let mut bad = Vec::new();
    let mut count = 0;
    for path in all_sources() {
        let Ok(text) = fs::read_to_string(&path) else {
            continue;
        };
        for (k, line) in text.lines().enumerate() {
            if !is_prose(&path, line) {
                continue;
            }
            for n in cited_equations(line) {
                count += 1;
                if !numbers.contains(&n) {
                    bad.push(format!("{}:{}: (5.{n})", path.display(), k + 1));
                }
            }
        }
    }
    assert!(
        count > 200,
        "only {count} citations found: is the reader broken?"
    );
    assert!(
        bad.is_empty(),
        "equations the chapter does not have:\n{}",
        bad.join("\n")
    );
}

#[test]
fn a_formula_written_out_cites_the_number_the_chapter_gives_it() {
    let mut bad = Vec::new();
    let mut checked = 0;
    for path in all_sources() {
        let Ok(text) = fs::read_to_string(&path) else {
            continue;
        };
        for (k, line) in text.lines().enumerate() {
            if !is_prose(&path, line) {
                continue;
            }
            let cited = cited_equations(line);
            if cited.is_empty() {
                continue;
            }
            for &(formula, allowed) in FORMULA_NUMBERS {
                if !line.contains(formula) {
                    continue;
                }
                checked += 1;
                if !cited.iter().any(|n| allowed.contains(n)) {
                    bad.push(format!(
                        "{}:{}: `{formula}` cited as {:?}, the chapter numbers it {:?}\n    {}",
                        path.display(),
                        k + 1,
                        cited,
                        allowed,
                        line.trim()
                    ));
                }
            }
        }
    }
    assert!(
        checked > 20,
        "only {checked} formulas checked: is the reader broken?"
    );
    assert!(
        bad.is_empty(),
        "formulas cited with the wrong number:\n{}",
        bad.join("\n")
    );
}
