//! The section's figures that are cheap enough for `cargo test`: the empty cube (Extra 5.5.1),
//! whose text the book quotes, and the floor by the glowing wall (Extra 5.5.3). The other
//! figures render in the gallery.

use radiosity::figures::empty_cube::FIGURE;
use std::path::Path;

/// The number after `key=` in the line that starts with `label:` and has `key=` in it.
fn value(text: &str, label: &str, key: &str) -> f64 {
    let line = text
        .lines()
        .find(|l| l.starts_with(&format!("{label}:")) && l.contains(&format!(" {key}=")))
        .unwrap_or_else(|| panic!("no line {label}: … {key}= in\n{text}"));
    let rest = &line[line.find(&format!(" {key}=")).unwrap() + key.len() + 2..];
    rest.split_whitespace().next().unwrap().parse().unwrap()
}

#[test]
fn the_empty_cube_figure_solves_exactly_and_shows_the_centre_hemicubes_error_and_its_remedy() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("radiosity_empty_cube");
    std::fs::create_dir_all(&dir).unwrap();
    let output = (FIGURE.render)(&dir).unwrap();
    assert_eq!(output.files, vec![dir.join("empty_cube.txt")]);
    let text = std::fs::read_to_string(&output.files[0]).unwrap();
    // The energy identity, to every printed digit.
    assert!(text.contains("mean_B·24(1 − ρ)=1.000000000000"), "{text}");
    // Gauss-Seidel needs about half of Jacobi's sweeps.
    let (jacobi, gauss_seidel) = (
        value(&text, "hemicube_64", "sweeps_jacobi"),
        value(&text, "hemicube_64", "sweeps_gauss_seidel"),
    );
    assert!((0.4..=0.65).contains(&(gauss_seidel / jacobi)), "{text}");
    // The centre hemicube's rows close to 1e-4, its solution is still off by several per cent;
    // the hemicubes over the patch at the same N bring that down by more than five times.
    let centre = value(&text, "hemicube_64", "relative");
    let over_patch = value(&text, "hemicube_k4_64", "relative");
    assert!(value(&text, "hemicube_64", "closure_error") < 2e-4);
    assert!(centre > 0.05 && over_patch < centre / 5.0, "{text}");
    // ρ = 0.999 with the hemicube's rows summing above 1 is refused, not iterated.
    assert!(
        text.contains("hemicube_16: closure_error=2.12e-3 not solved: patch 0: reflectance 0.999"),
        "{text}"
    );
    assert!(
        output.measured.contains("Gauss-Seidel"),
        "{}",
        output.measured
    );
}

#[test]
fn the_wavelet_floor_figure_draws_haars_staircase_beside_the_linear_segments() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("radiosity_wavelet_floor");
    std::fs::create_dir_all(&dir).unwrap();
    let output = (radiosity::figures::wavelet_floor::FIGURE.render)(&dir).unwrap();
    assert_eq!(
        output.files,
        vec![dir.join("wavelet_floor.svg"), dir.join("wavelet_floor.csv")]
    );
    let svg = std::fs::read_to_string(&output.files[0]).unwrap();
    assert!(svg.contains("Haar (hierarchical radiosity)") && svg.contains("linear"));
    // The profile: x, exact, haar, linear, from the lamp's foot to the far edge.
    let text = std::fs::read_to_string(&output.files[1]).unwrap();
    let rows: Vec<[f64; 4]> = text
        .lines()
        .skip(1)
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
            [v[0], v[1], v[2], v[3]]
        })
        .collect();
    assert_eq!(rows.len(), 1001);
    // Haar is constant on each element: a handful of values, one per element along the line.
    let mut steps: Vec<f64> = rows.iter().map(|r| r[2]).collect();
    steps.dedup();
    assert!((5..=12).contains(&steps.len()), "{} steps", steps.len());
    // The linear basis follows the exact curve far more closely.
    let worst = |k: usize| rows.iter().map(|r| (r[k] - r[1]).abs()).fold(0.0, f64::max);
    assert!(worst(3) < worst(2) / 3.0, "{} {}", worst(2), worst(3));
    assert!(output.measured.contains("links"), "{}", output.measured);
}
