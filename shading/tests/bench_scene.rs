//! The benchmark scene of `shared/bench/raster.md`: the camera reproduces the
//! file's table to the last bit, and the OBJ the example writes reads back as
//! the same mesh.
//!
//! The scene is the `frame_rate` example's harness, included from this
//! crate's `examples/frame_rate/bench_scene.rs`: a fixture of the benchmark,
//! not part of the library's API.

// The example's harness, the same file: these tests check a part of it.
#[allow(dead_code)]
#[path = "../examples/frame_rate/bench_scene.rs"]
mod bench_scene;

use bench_scene::{
    BenchCamera, BenchScene, benchmark_teapot, blinn_phong_rgba8, format_g9,
    position_averaged_normals, write_obj,
};
use glam::Vec3;
use shading::clip::ClipVertex;
use shading::mesh::{Mesh, Up};
use shading::raster::FrameBuffer;

fn asset(name: &str) -> Mesh {
    Mesh::load_obj(format!("{}/assets/{name}", env!("CARGO_MANIFEST_DIR"))).unwrap()
}

/// One row of raster.md's camera table: eye, look_at, D, near, far.
struct Row {
    eye: [f64; 3],
    look_at: [f64; 3],
    d: f64,
    near: f64,
    far: f64,
}

fn assert_camera_is(mesh: &Mesh, up: Up, (width, height): (u32, u32), row: Row) {
    let c = BenchCamera::new(mesh, up, width, height).unwrap();
    let what = format!("{width}x{height}");
    assert_eq!(c.eye.to_array(), row.eye, "eye at {what}");
    assert_eq!(c.look_at.to_array(), row.look_at, "look_at at {what}");
    assert_eq!(
        [c.distance, c.near, c.far],
        [row.d, row.near, row.far],
        "D, near, far at {what}"
    );
}

#[test]
#[allow(clippy::excessive_precision)]
fn the_camera_reproduces_raster_md_table_bit_for_bit() {
    let teapot = benchmark_teapot();
    let look_at = [0.21675717830657959, 0.0, 1.5750000476837158];
    assert_camera_is(
        &teapot,
        Up::Z,
        (640, 480),
        Row {
            eye: [3.5922363044256365, -6.7509582522381137, 4.9504791738027727],
            look_at,
            d: 8.2682014964073538,
            near: 4.1659884480162033,
            far: 12.370414544798503,
        },
    );
    assert_camera_is(
        &teapot,
        Up::Z,
        (1920, 1080),
        Row {
            eye: [2.91990932137527, -5.4063042861373809, 4.2781521907524063],
            look_at,
            d: 6.6213434476291226,
            near: 2.5191303992379721,
            far: 10.723556496020272,
        },
    );
    let lowpoly = asset("teapot-lowpoly.obj");
    assert_camera_is(
        &lowpoly,
        Up::Y,
        (640, 480),
        Row {
            eye: [16.865614112452153, 16.865614112452153, 33.731228224904307],
            look_at: [0.0; 3],
            d: 41.31214877419076,
            near: 20.811647101118069,
            far: 61.812650447263451,
        },
    );
    assert_camera_is(
        &lowpoly,
        Up::Y,
        (1920, 1080),
        Row {
            eye: [13.506795239623996, 13.506795239623996, 27.013590479247991],
            look_at: [0.0; 3],
            d: 33.084756397331631,
            near: 12.58425472425894,
            far: 53.585258070404322,
        },
    );
    let bunny = asset("bunny.obj");
    for size in [(640, 480), (1920, 1080)] {
        assert_camera_is(
            &bunny,
            Up::Y,
            size,
            Row {
                eye: [7.4339391993721282, 12.264551159868882, 14.917906365243585],
                look_at: [
                    -0.0048124790191650391,
                    4.8257994814775884,
                    0.040403008460998535,
                ],
                d: 18.221145935330622,
                near: 10.342554967428597,
                far: 26.099736903232646,
            },
        );
    }
}

#[test]
fn the_written_obj_reads_back_as_the_same_mesh() {
    let teapot = benchmark_teapot();
    let mut text = Vec::new();
    write_obj(&teapot, &mut text).unwrap();
    let back = Mesh::from_obj_str(std::str::from_utf8(&text).unwrap(), "teapot.obj").unwrap();
    // `%.9g` reads back every f32 exactly. The reader numbers the vertices in the
    // order the faces first use them, so compare triangle by triangle, corner by corner.
    assert_eq!(back.triangle_count(), teapot.triangle_count());
    let corners = |m: &Mesh| -> Vec<_> {
        let normals = m.normals.as_ref().unwrap();
        m.triangles
            .iter()
            .flatten()
            .map(|&i| (m.positions[i as usize], normals[i as usize]))
            .collect()
    };
    assert_eq!(corners(&back), corners(&teapot));
}

#[test]
fn the_bunny_frame_is_the_same_bit_for_bit_on_one_and_two_threads() {
    let scene = BenchScene::new(asset("bunny.obj"), Up::Y, 160, 120).unwrap();
    let render = |threads: usize| {
        let mut image = FrameBuffer::new(160, 120, [0u8; 4]);
        let mut vertices: Vec<ClipVertex<_>> = Vec::new();
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| scene.frame(&mut image, &mut vertices));
        image.pixels().to_vec()
    };
    let one = render(1);
    assert_eq!(one, render(2));
    // The mesh fills most of the frame: the bunny covers a good part of the image.
    let covered = one.iter().filter(|&&p| p != [26, 26, 31, 255]).count();
    assert!(covered > 160 * 120 / 5, "only {covered} pixels covered");
}

#[test]
fn the_benchmark_teapot_has_9248_vertices_and_16384_triangles() {
    let mesh = benchmark_teapot();
    assert_eq!((mesh.vertex_count(), mesh.triangle_count()), (9248, 16384));
}

#[test]
fn position_averaged_normals_give_one_normal_per_position_weighted_by_area() {
    // Two copies of the origin, one in each of two faces folded along the x axis.
    let mesh = Mesh::from_triangles(
        vec![Vec3::ZERO, Vec3::X, Vec3::Y, Vec3::ZERO, Vec3::Z],
        vec![[0, 1, 2], [3, 4, 1]],
    );
    let n = position_averaged_normals(&mesh);
    assert_eq!(n[0], n[3]); // one normal for one position
    // Face normals X × Y = +z and Z × X = +y, each of length 1 (area ½ each).
    assert!((n[0] - Vec3::new(0.0, 1.0, 1.0).normalize()).length() < 1e-6);
}

#[test]
fn the_shader_with_light_and_eye_straight_above_saturates_red_and_green() {
    // ndl = 1, spec = 1, c = KD·1.15 + KS = (1.42, 1.075, 0.7875).
    let c = blinn_phong_rgba8(Vec3::ZERO, Vec3::Z, Vec3::Z, Vec3::Z);
    assert_eq!(c, [255, 255, 201, 255]);
}

#[test]
fn format_g9_writes_what_printf_percent_9g_writes() {
    assert_eq!(format_g9(0.1f32 as f64), "0.100000001");
    assert_eq!(format_g9(2.4), "2.4");
    assert_eq!(format_g9(-0.0), "-0");
    assert_eq!(format_g9(1.5e-5), "1.5e-05");
    assert_eq!(format_g9(123456789012.0), "1.23456789e+11");
}
