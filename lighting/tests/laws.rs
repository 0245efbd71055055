//! The laws of section 5.1 that hold for all inputs: the answer key of the lighting crate.

use approx::assert_relative_eq;
use lighting::local::{ShadingPoint, local_illumination, local_illumination_shadowed};
use lighting::phong::{
    blinn_exponent_matching_phong, blinn_phong_specular, chapter_half_vector, half_vector,
    phong_specular,
};
use lighting::{Light, LightingModel, Material, Vec3, lambert::lambert, reflect, refract};
use proptest::prelude::*;
use std::f32::consts::{FRAC_PI_2, PI, TAU};

/// A unit vector from spherical angles: θ from the +y axis (the normal), φ around it.
fn dir(theta: f32, phi: f32) -> Vec3 {
    Vec3::new(
        theta.sin() * phi.cos(),
        theta.cos(),
        theta.sin() * phi.sin(),
    )
}

/// Directions in the upper hemisphere (above the surface whose normal is +y), not grazing.
fn upper() -> impl Strategy<Value = Vec3> {
    (0.0f32..1.5, 0.0f32..TAU).prop_map(|(t, p)| dir(t, p))
}

/// Any direction, away from the poles' rounding.
fn any_dir() -> impl Strategy<Value = Vec3> {
    (0.01f32..3.13, 0.0f32..TAU).prop_map(|(t, p)| dir(t, p))
}

const ONE: Vec3 = Vec3::ONE;

proptest! {
    #[test]
    fn lambert_follows_cos_alpha(theta in 0.0f32..FRAC_PI_2, phi in 0.0f32..TAU, k_d in 0.0f32..1.0) {
        let i = lambert(Vec3::splat(k_d), ONE, Vec3::Y, dir(theta, phi));
        prop_assert!((i.x - k_d * theta.cos()).abs() < 1e-5);
    }

    #[test]
    fn lambert_is_zero_behind_the_surface(theta in FRAC_PI_2..PI, phi in 0.0f32..TAU) {
        let l = dir(theta, phi);
        prop_assume!(Vec3::Y.dot(l) <= 0.0);
        prop_assert_eq!(lambert(ONE, ONE, Vec3::Y, l), Vec3::ZERO);
    }

    #[test]
    fn the_phong_highlight_peaks_in_the_mirror_direction(l in upper(), v in upper(), n in 1.0f32..200.0) {
        let r = reflect(l, Vec3::Y);
        let at_mirror = phong_specular(ONE, n, ONE, Vec3::Y, l, r).x;
        let elsewhere = phong_specular(ONE, n, ONE, Vec3::Y, l, v).x;
        prop_assert!((at_mirror - 1.0).abs() < 1e-4, "peak {at_mirror}");
        prop_assert!(elsewhere <= at_mirror + 1e-6);
    }

    #[test]
    fn phong_and_blinn_both_reach_one_exactly_when_r_equals_v(l in upper(), n in 1.0f32..500.0) {
        let v = reflect(l, Vec3::Y); // R = V, so H = N
        prop_assert!((phong_specular(ONE, n, ONE, Vec3::Y, l, v).x - 1.0).abs() < 1e-4);
        prop_assert!((blinn_phong_specular(ONE, n, ONE, Vec3::Y, l, v).x - 1.0).abs() < 1e-4);
    }

    #[test]
    fn blinn_is_below_one_whenever_v_is_away_from_r(l in upper(), v in upper(), n in 1.0f32..100.0) {
        let r = reflect(l, Vec3::Y);
        prop_assume!(r.dot(v) < 0.99);
        prop_assert!(blinn_phong_specular(ONE, n, ONE, Vec3::Y, l, v).x < 1.0);
    }

    #[test]
    fn reflect_keeps_the_angle_and_the_unit_length(l in upper()) {
        let r = reflect(l, Vec3::Y);
        prop_assert!((r.length() - 1.0).abs() < 1e-5);
        prop_assert!((r.dot(Vec3::Y) - l.dot(Vec3::Y)).abs() < 1e-5);
        // R lies in the plane of N and L.
        prop_assert!(r.dot(Vec3::Y.cross(l)).abs() < 1e-5);
    }

    #[test]
    fn reflect_is_its_own_inverse(l in any_dir(), n in any_dir()) {
        let back = reflect(reflect(l, n), n);
        prop_assert!((back - l).length() < 1e-5);
    }

    #[test]
    fn refract_obeys_snells_law_in_the_plane_of_incidence(
        theta in 0.0f32..1.55, phi in 0.0f32..TAU, eta1 in 1.0f32..2.5, eta2 in 1.0f32..2.5,
    ) {
        let d = -dir(theta, phi); // travelling down towards the surface y = 0
        let n = Vec3::Y;
        let sin1 = theta.sin();
        match refract(d, n, eta1, eta2) {
            Some(t) => {
                prop_assert!((t.length() - 1.0).abs() < 1e-5);
                prop_assert!(t.dot(n) < 0.0, "the ray goes into the second medium");
                let sin2 = t.cross(n).length();
                prop_assert!((eta1 * sin1 - eta2 * sin2).abs() < 1e-4);
                prop_assert!(t.dot(n.cross(d)).abs() < 1e-5, "in the plane of incidence");
            }
            None => prop_assert!(eta1 * sin1 > eta2 * 0.9999, "TIR only beyond the critical angle"),
        }
    }

    #[test]
    fn refract_returns_none_exactly_beyond_the_critical_angle(eta1 in 1.1f32..2.5, margin in 0.001f32..0.5) {
        let critical = (1.0 / eta1).asin();
        let inside = -dir(critical - margin.min(critical), 0.3);
        let beyond = -dir((critical + margin).min(FRAC_PI_2 - 1e-4), 0.3);
        prop_assert!(refract(inside, Vec3::Y, eta1, 1.0).is_some());
        prop_assert!(refract(beyond, Vec3::Y, eta1, 1.0).is_none());
    }

    #[test]
    fn the_sum_over_lights_is_the_sum_of_each_light(l1 in upper(), l2 in upper(), v in upper()) {
        let m = Material { k_s: 0.5, shininess: 30.0, ..Material::default() };
        let at = ShadingPoint { position: Vec3::ZERO, normal: Vec3::Y, to_viewer: v };
        let a = Light::Directional { to_light: l1, intensity: Vec3::new(0.3, 0.5, 0.7) };
        let b = Light::Directional { to_light: l2, intensity: Vec3::new(0.6, 0.2, 0.1) };
        let i_a = Vec3::splat(0.2);
        for model in [LightingModel::Lambert, LightingModel::Phong, LightingModel::BlinnPhong] {
            let both = local_illumination(model, &m, ONE, i_a, &[a, b], &at);
            let only_a = local_illumination(model, &m, ONE, i_a, &[a], &at);
            let only_b = local_illumination(model, &m, ONE, Vec3::ZERO, &[b], &at);
            prop_assert!((both - only_a - only_b).abs().max_element() < 1e-5);
        }
    }
}

#[test]
fn the_half_vector_of_opposite_l_and_v_is_none_and_the_highlight_is_finite() {
    let l = Vec3::new(0.0, 0.6, 0.8);
    assert_eq!(half_vector(l, -l), None);
    let i = blinn_phong_specular(ONE, 50.0, ONE, Vec3::Y, l, -l);
    assert!(i.is_finite());
    assert_eq!(i, Vec3::ZERO);
}

#[test]
fn the_chapters_unnormalised_half_vector_dims_the_highlight_by_cos_to_the_n_of_half_the_angle() {
    // L and V 90° apart, symmetric about N: the mirror configuration, where the
    // true highlight is exactly 1.
    let l = Vec3::new(1.0, 1.0, 0.0).normalize();
    let v = Vec3::new(-1.0, 1.0, 0.0).normalize();
    let n = 50.0;
    let normalised = blinn_phong_specular(ONE, n, ONE, Vec3::Y, l, v).x;
    let h = chapter_half_vector(l, v);
    let unnormalised = Vec3::Y.dot(h).max(0.0).powf(n);
    assert_relative_eq!(normalised, 1.0, epsilon = 1e-6);
    // |(L+V)/2| = cos 45°: the peak drops to cos^50(45°) = 2^-25 ≈ 3.0e-8.
    assert_relative_eq!(
        unnormalised,
        45f32.to_radians().cos().powf(n),
        max_relative = 1e-3
    );
    assert!(unnormalised < 1e-7);
    // With L = V the chapter's H happens to be unit, and both agree.
    let h_same = chapter_half_vector(Vec3::Y, Vec3::Y);
    assert_relative_eq!(h_same.length(), 1.0);
}

#[test]
fn blinn_with_four_times_the_exponent_matches_phongs_highlight_width() {
    // In the plane of incidence, find the view angle away from R at which each
    // highlight falls to half its peak.
    let l = dir(0.5, 0.0);
    let r = reflect(l, Vec3::Y);
    let n = 40.0;
    let half_width = |f: &dyn Fn(Vec3) -> f32| {
        let mut a = 0.0f32;
        while f(rotate_in_plane(r, a)) > 0.5 {
            a += 1e-4;
        }
        a
    };
    let phong = half_width(&|v| phong_specular(ONE, n, ONE, Vec3::Y, l, v).x);
    let blinn_same = half_width(&|v| blinn_phong_specular(ONE, n, ONE, Vec3::Y, l, v).x);
    let m = blinn_exponent_matching_phong(n);
    let blinn_matched = half_width(&|v| blinn_phong_specular(ONE, m, ONE, Vec3::Y, l, v).x);
    // Same n: Blinn's highlight is about twice as wide.
    assert!(blinn_same > 1.9 * phong, "{blinn_same} vs {phong}");
    // n' = 4n: the widths agree to 1%.
    assert_relative_eq!(blinn_matched, phong, max_relative = 0.01);
}

/// Rotates `v` by `angle` about the z axis (in the x-y plane of incidence used above).
fn rotate_in_plane(v: Vec3, angle: f32) -> Vec3 {
    let (s, c) = angle.sin_cos();
    Vec3::new(c * v.x - s * v.y, s * v.x + c * v.y, v.z)
}

#[test]
fn a_shadowed_light_leaves_only_the_ambient_term_and_the_others() {
    let m = Material {
        k_s: 0.5,
        shininess: 10.0,
        ..Material::default()
    };
    let at = ShadingPoint {
        position: Vec3::ZERO,
        normal: Vec3::Y,
        to_viewer: Vec3::Y,
    };
    let sun = Light::Directional {
        to_light: Vec3::Y,
        intensity: ONE,
    };
    let bulb = Light::Point {
        position: Vec3::new(1.0, 1.0, 0.0),
        intensity: ONE,
    };
    let lights = [sun, bulb];
    let i_a = Vec3::splat(0.5);
    // f_1 = 0 (the sun is blocked), f_2 = 1.
    let shadowed =
        local_illumination_shadowed(LightingModel::Phong, &m, ONE, i_a, &lights, &at, |s| {
            if s.distance.is_infinite() { 0.0 } else { 1.0 }
        });
    let bulb_only = local_illumination(LightingModel::Phong, &m, ONE, i_a, &[bulb], &at);
    assert_relative_eq!(shadowed.x, bulb_only.x, epsilon = 1e-6);
    // Every light blocked: ambient only.
    let dark =
        local_illumination_shadowed(LightingModel::Phong, &m, ONE, i_a, &lights, &at, |_| 0.0);
    assert_eq!(dark, m.k_a * i_a);
}

#[test]
fn a_light_behind_the_surface_casts_no_shadow_ray() {
    let at = ShadingPoint {
        position: Vec3::ZERO,
        normal: Vec3::Y,
        to_viewer: Vec3::Y,
    };
    let below = Light::Directional {
        to_light: -Vec3::Y,
        intensity: ONE,
    };
    let mut asked = 0;
    let _ = local_illumination_shadowed(
        LightingModel::Lambert,
        &Material::default(),
        ONE,
        ONE,
        &[below],
        &at,
        |_| {
            asked += 1;
            1.0
        },
    );
    assert_eq!(asked, 0);
}

#[test]
fn the_ambient_model_ignores_the_lights() {
    let at = ShadingPoint {
        position: Vec3::ZERO,
        normal: Vec3::Y,
        to_viewer: Vec3::Y,
    };
    let sun = Light::Directional {
        to_light: Vec3::Y,
        intensity: ONE,
    };
    let m = Material::default();
    let i = local_illumination(
        LightingModel::Ambient,
        &m,
        ONE,
        Vec3::splat(0.5),
        &[sun],
        &at,
    );
    assert_eq!(i, Vec3::splat(m.k_a * 0.5));
}

#[test]
fn refract_at_normal_incidence_and_with_equal_indices_goes_straight_through() {
    assert_eq!(refract(-Vec3::Y, Vec3::Y, 1.0, 1.5), Some(-Vec3::Y));
    let d = -dir(0.7, 1.0);
    let t = refract(d, Vec3::Y, 1.33, 1.33).unwrap();
    assert!((t - d).length() < 1e-6);
}

#[test]
fn srgb_encoding_is_monotone_and_round_trips() {
    use lighting::color::{srgb_decode, srgb_encode};
    let mut last = -1.0;
    for k in 0..=1000 {
        let c = k as f32 / 1000.0;
        let s = srgb_encode(c);
        assert!(s > last || c == 0.0);
        last = s;
        assert!((srgb_decode(s) - c).abs() < 1e-5);
    }
    assert_eq!(srgb_encode(f32::NAN), 0.0);
    // Above 1 clamps to the top of the scale (1.055 - 0.055 rounds to 1 - 2^-24 in f32).
    assert!((srgb_encode(2.0) - 1.0).abs() < 1e-6);
}

#[test]
fn refract_with_equal_indices_stays_exact_at_grazing_incidence_where_the_plain_formula_drifts() {
    // 89.98° from the normal, equal indices: the ray must pass straight through.
    let d = -dir(89.98f32.to_radians(), 0.0);
    let t = refract(d, Vec3::Y, 1.33, 1.33).unwrap();
    let error = (t - d).length();
    // The plain form k = 1 − r²(1 − c²), evaluated the same way in f32.
    let r = 1.33f32 / 1.33;
    let c = -d.dot(Vec3::Y);
    let k_plain = 1.0 - r * r * (1.0 - c * c);
    let t_plain = r * d + (r * c - k_plain.sqrt()) * Vec3::Y;
    let error_plain = (t_plain - d).length();
    assert!(error < 1e-7, "rearranged form: {error}");
    assert!(error_plain > 1e-6, "plain form: {error_plain}");
}

#[test]
fn a_16_bit_linear_png_round_trips_its_values_and_says_gamma_one() {
    use lighting::output::{LinearImage, write_png_linear16};
    let path = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("linear16.png");
    let img = LinearImage::from_fn(3, 2, |x, y| image::Rgb([x as f32 / 2.0, y as f32, 0.25]));
    write_png_linear16(&img, &path).unwrap();
    let back = image::open(&path).unwrap().to_rgb16();
    assert_eq!(back.get_pixel(2, 1).0, [65535, 65535, 16384]);
    assert_eq!(back.get_pixel(1, 0).0, [32768, 0, 16384]);
    let bytes = std::fs::read(&path).unwrap();
    let at = bytes
        .windows(4)
        .position(|w| w == b"gAMA")
        .expect("a gAMA chunk");
    // gAMA stores 1/gamma × 100000 as a big-endian u32: 100000 for gamma 1.
    assert_eq!(
        u32::from_be_bytes(bytes[at + 4..at + 8].try_into().unwrap()),
        100_000
    );
}
