//! The chapter's diagrams drawn by code: each writes one whole SVG, and a figure of several panels labels every one of them.
//!
//! The diagrams are cheap (vectors, a ray tree, a pyramid of 16 × 16
//! texels), so the test renders every one of them into a temporary folder
//! and reads what it wrote.

use exercises::gallery::all_figures;

/// The diagram figures (Figs. 5.2-5.54 drawn as SVG) by example name.
const DIAGRAMS: &[&str] = &[
    "fig5_02_diffuse_scattering",
    "fig5_03_lambert_vectors",
    "fig5_06_specular_vectors",
    "fig5_07_mirror_direction",
    "fig5_08_half_vector",
    "fig5_10_reflection_transmission",
    "fig5_13_gouraud_diagram",
    "fig5_15_normal_interpolation",
    "fig5_19_ray_spawning",
    "fig5_20_ray_tree",
    "fig5_23_bounding_volumes",
    "fig5_31_prefilter",
    "fig5_32_mipmap_levels",
    "fig5_33_mipmap_lookup",
    "fig5_37_form_factor_geometry",
    "fig5_42_strips_and_fans",
    "fig5_52_reflection",
    "fig5_53_refraction",
    "fig5_54_ray_sphere",
];

#[test]
fn every_diagram_is_registered_with_its_chapter_label() {
    for name in DIAGRAMS {
        let figure = all_figures()
            .find(|f| f.name == *name)
            .unwrap_or_else(|| panic!("{name} is in no crate's figures::ALL"));
        let number: u32 = name[5..7].parse().expect("fig5_NN_...");
        assert_eq!(figure.label, format!("Fig. 5.{number}"), "{name}");
    }
}

#[test]
fn every_diagram_writes_one_whole_svg_and_labels_each_of_its_panels() {
    let dir = std::env::temp_dir().join(format!("diagrams_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for name in DIAGRAMS {
        let figure = all_figures().find(|f| f.name == *name).unwrap();
        let output = (figure.render)(&dir).unwrap_or_else(|e| panic!("{name}: {e}"));
        let svgs: Vec<_> = output
            .files
            .iter()
            .filter(|p| p.extension().is_some_and(|e| e == "svg"))
            .collect();
        assert_eq!(svgs.len(), 1, "{name} writes one SVG");
        let svg = std::fs::read_to_string(svgs[0]).unwrap();
        assert_eq!(svg.matches("<svg").count(), 1, "{name}");
        assert!(svg.trim_end().ends_with("</svg>"), "{name} is whole");
        assert!(
            !svg.contains("NaN"),
            "{name} has a coordinate that is not a number"
        );
        // Panels side by side are `<g transform="translate(...)">` groups; each needs its label.
        let panels = svg.matches("<g transform=\"translate(").count();
        for k in 0..panels {
            let label = format!(">({}) ", (b'a' + k as u8) as char);
            assert!(
                svg.contains(&label),
                "{name}: panel {k} has no label {label:?}"
            );
        }
        assert!(
            !output.measured.is_empty(),
            "{name} states what it measured"
        );
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
