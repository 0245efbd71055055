//! Strips and fans keep every triangle with its winding; the FIFO cache and Tipsify.

mod common;

use common::shipped;
use proptest::prelude::*;
use realtime::strips::{StripOptions, draws_exactly, parse, stripify, stripify_with, to_text};
use realtime::vertex_cache::{FifoCache, acmr, tipsify};
use std::collections::VecDeque;

#[test]
fn every_pass_of_the_stripifier_draws_every_triangle_once_with_its_winding() {
    for name in ["bunny", "teapot-lowpoly"] {
        let input = shipped(name);
        for options in StripOptions::ALL {
            let strips = stripify_with(&input.mesh, options);
            assert!(
                draws_exactly(&strips, &input.mesh.triangles),
                "{name} {options:?}"
            );
        }
    }
}

#[test]
fn vertices_sent_are_m_plus_2k_plus_the_swaps() {
    let input = shipped("bunny");
    let strips = stripify(&input.mesh);
    let m = input.mesh.triangle_count();
    assert_eq!(
        strips.vertices_sent(),
        m + 2 * strips.objects() + strips.swaps()
    );
}

#[test]
fn the_strips_file_names_the_input_objs_v_lines_and_reads_back_to_the_same_triangles() {
    let input = shipped("teapot-lowpoly");
    let strips = stripify(&input.mesh);
    let text = to_text(&strips, &input.file_vertex, "a comment");
    let back = parse(&text).unwrap();
    assert_eq!(back.objects(), strips.objects());
    // In v-line numbers, the triangles are the mesh's with each vertex replaced by its line.
    let in_lines: Vec<[u32; 3]> = input
        .mesh
        .triangles
        .iter()
        .map(|t| t.map(|i| input.file_vertex[i as usize]))
        .collect();
    assert!(draws_exactly(&back, &in_lines));
}

#[test]
fn the_chapters_example_is_m_plus_2k() {
    let c = realtime::strips::CHAPTER_EXAMPLE;
    assert_eq!(c.vertices_sent, c.triangles + 2 * c.objects);
    assert!((c.vertex_ratio() - 0.41).abs() < 0.01); // "about 2/5"
}

proptest! {
    #[test]
    fn strips_of_a_noisy_sphere_keep_every_triangle(seed in 0u64..500, level in 0u32..3) {
        let mesh = common::noisy_sphere(level, 0.05, seed);
        prop_assert!(draws_exactly(&stripify(&mesh), &mesh.triangles));
    }

    #[test]
    fn the_fifo_cache_counts_as_a_queue_does(stream in prop::collection::vec(0u32..20, 0..200), size in 1usize..12) {
        let mut cache = FifoCache::new(size, 20);
        let mut queue: VecDeque<u32> = VecDeque::new();
        let mut misses = 0;
        for &v in &stream {
            let hit = cache.look_up(v);
            let expected = queue.contains(&v);
            if !expected {
                misses += 1;
                queue.push_back(v);
                if queue.len() > size {
                    queue.pop_front();
                }
            }
            prop_assert_eq!(hit, expected);
        }
        prop_assert_eq!(cache.misses(), misses);
    }
}

#[test]
fn tipsify_reorders_the_same_triangles_and_beats_the_file_order_on_the_bunny() {
    let input = shipped("bunny");
    let v = input.mesh.vertex_count();
    let order = tipsify(&input.mesh, 16);
    let mut a = order.clone();
    a.sort_unstable();
    let mut b = input.mesh.triangles.clone();
    b.sort_unstable();
    assert_eq!(a, b);
    let lower_bound = v as f64 / input.mesh.triangle_count() as f64;
    let (file, ours) = (acmr(&input.mesh.triangles, 16, v), acmr(&order, 16, v));
    assert!(
        ours < 0.75 && ours < file / 3.0 && ours >= lower_bound,
        "{ours} (file {file})"
    );
    // A bigger cache never misses more in the same order.
    assert!(acmr(&order, 32, v) <= ours);
}
