//! The viewer: orbit a mesh in a window, drawn through the section's pipeline (see
//! `realtime::viewer` for the controls). Without a display it says so and exits with code 2;
//! `--frames N --output DIR` renders a scripted camera path headless instead.
//!
//! `cargo run --release -p realtime --example viewer -- shading/assets/bunny.obj`

use clap::Parser;
use minifb::{Key, KeyRepeat, MouseButton, MouseMode, Window, WindowOptions};
use realtime::pipeline::{Frame, render};
use realtime::viewer::{Args, Orbit, Toggles, load_scene, run_headless, title};
use std::process::ExitCode;
use std::time::Instant;

fn main() -> ExitCode {
    let args = Args::parse();
    let scene = match load_scene(&args.mesh) {
        Ok(scene) => scene,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::from(2);
        }
    };
    if let (Some(frames), Some(output)) = (args.frames, &args.output) {
        return match run_headless(&scene, frames, output, args.width, args.height) {
            Ok(done) => {
                for f in &done {
                    println!("wrote {}", f.file.display());
                }
                ExitCode::SUCCESS
            }
            Err(e) => {
                eprintln!("error: {e}");
                ExitCode::from(2)
            }
        };
    }
    let (width, height) = (args.width as usize, args.height as usize);
    let mut window = match Window::new("realtime viewer", width, height, WindowOptions::default()) {
        Ok(window) => window,
        Err(e) => {
            eprintln!(
                "error: no display to open a window on ({e}); set DISPLAY, or render headless \
                 with --frames N --output DIR"
            );
            return ExitCode::from(2);
        }
    };
    let levels = scene.models[0].lod.levels.len();
    let mut orbit = Orbit::default();
    let mut toggles = Toggles::default();
    let mut frame = Frame::new(args.width, args.height);
    let mut last_mouse: Option<(f32, f32)> = None;
    let mut fps = 0.0f64;
    let mut shown = Instant::now();
    let mut frames_since = 0u32;
    while window.is_open() && !window.is_key_down(Key::Escape) {
        // Orbit: drag with the left button, or the arrow keys; zoom: wheel or +/-.
        let mouse = window.get_mouse_pos(MouseMode::Pass);
        if window.get_mouse_down(MouseButton::Left) {
            if let (Some((x0, y0)), Some((x, y))) = (last_mouse, mouse) {
                orbit.rotate(-(x - x0) * 0.01, (y - y0) * 0.01);
            }
            last_mouse = mouse;
        } else {
            last_mouse = None;
        }
        if let Some((_, dy)) = window.get_scroll_wheel() {
            orbit.zoom((-dy * 0.1).exp());
        }
        let step = 0.04;
        for (key, yaw, pitch) in [
            (Key::Left, step, 0.0),
            (Key::Right, -step, 0.0),
            (Key::Up, 0.0, step),
            (Key::Down, 0.0, -step),
        ] {
            if window.is_key_down(key) {
                orbit.rotate(yaw, pitch);
            }
        }
        if window.is_key_down(Key::Equal) || window.is_key_down(Key::NumPadPlus) {
            orbit.zoom(0.97);
        }
        if window.is_key_down(Key::Minus) || window.is_key_down(Key::NumPadMinus) {
            orbit.zoom(1.03);
        }
        if window.is_key_pressed(Key::L, KeyRepeat::No) {
            toggles.lod = !toggles.lod;
        }
        if window.is_key_pressed(Key::C, KeyRepeat::No) {
            toggles.culling = !toggles.culling;
        }
        let camera = orbit.camera(args.width as f32 / args.height as f32);
        let report = render(&scene, &camera, &toggles.settings(), &mut frame);
        frames_since += 1;
        let elapsed = shown.elapsed().as_secs_f64();
        if elapsed > 0.25 {
            fps = frames_since as f64 / elapsed;
            frames_since = 0;
            shown = Instant::now();
        }
        window.set_title(&title(&report, fps, &toggles, levels));
        if window
            .update_with_buffer(&frame.display, width, height)
            .is_err()
        {
            break;
        }
    }
    ExitCode::SUCCESS
}
