//! The (s, t) convention, pinned: (0, 0) is the bottom-left corner, t runs up against the image rows.

use glam::Vec3;
use texture::texture::{Texture, WrapMode};

/// A 2 × 2 image whose top-left pixel is red, top-right green, bottom-left blue, bottom-right white.
fn corners_image() -> image::DynamicImage {
    let mut img = image::RgbImage::new(2, 2);
    img.put_pixel(0, 0, image::Rgb([255, 0, 0]));
    img.put_pixel(1, 0, image::Rgb([0, 255, 0]));
    img.put_pixel(0, 1, image::Rgb([0, 0, 255]));
    img.put_pixel(1, 1, image::Rgb([255, 255, 255]));
    image::DynamicImage::ImageRgb8(img)
}

#[test]
fn st_zero_zero_is_the_bottom_left_pixel_of_the_image_and_t_runs_up() {
    let t = Texture::from_image(&corners_image());
    assert_eq!(
        t.nearest(0.25, 0.25),
        Vec3::new(0.0, 0.0, 1.0),
        "bottom-left: blue"
    );
    assert_eq!(t.nearest(0.75, 0.25), Vec3::ONE, "bottom-right: white");
    assert_eq!(
        t.nearest(0.25, 0.75),
        Vec3::new(1.0, 0.0, 0.0),
        "top-left: red"
    );
    assert_eq!(
        t.nearest(0.75, 0.75),
        Vec3::new(0.0, 1.0, 0.0),
        "top-right: green"
    );
    // Texel (a, b) counts rows from the bottom.
    assert_eq!(t.texel(0, 0), Vec3::new(0.0, 0.0, 1.0));
    assert_eq!(t.texel(0, 1), Vec3::new(1.0, 0.0, 0.0));
}

#[test]
fn an_obj_v_of_zero_is_the_bottom_of_the_image_like_t() {
    // An OBJ with (u, v) = (0, 0) at one corner and (0, 1) at another: looked up
    // with (s, t) = (u, v) they land on the image's bottom and top rows.
    let obj =
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0.25 0.25\nvt 0.75 0.25\nvt 0.25 0.75\nf 1/1 2/2 3/3\n";
    let mesh = shading::Mesh::from_obj_str(obj, "uv.obj").unwrap();
    let uvs = mesh.uvs.expect("the OBJ has vt");
    let t = Texture::from_image(&corners_image());
    let at = |k: usize| t.nearest(uvs[k].x, uvs[k].y);
    assert_eq!(at(0), Vec3::new(0.0, 0.0, 1.0), "v = 0.25: the bottom row");
    assert_eq!(at(2), Vec3::new(1.0, 0.0, 0.0), "v = 0.75: the top row");
}

#[test]
fn repeat_and_clamp_bring_coordinates_outside_the_unit_square_back() {
    let mut t = Texture::from_image(&corners_image());
    assert_eq!(t.nearest(1.25, -0.75), t.nearest(0.25, 0.25), "repeat");
    t.wrap = WrapMode::Clamp;
    assert_eq!(
        t.nearest(7.0, -3.0),
        t.nearest(0.75, 0.25),
        "clamp to the bottom-right texel"
    );
}

#[test]
fn texel_centres_are_at_a_plus_a_half_over_the_width() {
    let t = Texture::from_fn(4, 2, |a, b| Vec3::new(a as f32, b as f32, 0.0));
    for a in 0..4 {
        for b in 0..2 {
            let s = (a as f32 + 0.5) / 4.0;
            let tt = (b as f32 + 0.5) / 2.0;
            assert_eq!(t.nearest(s, tt), Vec3::new(a as f32, b as f32, 0.0));
        }
    }
}
