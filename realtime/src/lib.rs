//! # Section 5.6: real-time rendering (5.6.1-5.6.2)
//!
//! Real-time rendering is a balance between the speed of a frame and the
//! quality of the picture. The chapter measures speed in frames per second
//! and names four thresholds: at 1 the jumps between pictures are plain, at
//! 6 the user feels in control, at 15 interaction is smooth, and from 72 on
//! the eye sees no difference ([`pipeline::THRESHOLDS`]). This crate holds
//! the half of the section that works on meshes, on top of shading's
//! z-buffered scan-line rasterizer. Read the modules in this order:
//!
//! | module | what it holds | figures (examples) |
//! |---|---|---|
//! | [`pipeline`] | 5.6.1: the five stages (scene description, viewing transform, scan set-up, rasterization, display) with counters and times per frame; the frame report against the thresholds | Fig. 5.39, exercise 17 |
//! | [`diagram`] | Fig. 5.39 drawn from the stage list | `fig5_39_pipeline` |
//! | [`input`] | meshes loaded by the benchmark's rules (welded, degenerate and repeated triangles dropped) | |
//! | [`quadric`] | Garland and Heckbert's error quadrics | |
//! | [`simplify`] | the family of simplifiers (one trait), targets, boundaries, folds | |
//! | [`collapse`] | quadric edge collapse: heap, placement with fallback, link and flip checks, boundary planes | Figs. 5.40, 5.41 |
//! | [`cluster`] | vertex clustering, the fast crude alternative | |
//! | [`metric`] | the bench's error: RMS over area-uniform samples, Hausdorff by branch and bound | `chart_lod_error` |
//! | [`lod`] | level-of-detail chains and their choice by projected error under a pixel budget | Figs. 5.40, 5.41, `chart_lod_frame_rate` |
//! | [`scene`] | models placed as objects; the field of bunnies | `chart_lod_frame_rate` |
//! | [`strips`] | triangle strips and fans, counted the chapter's way (m + 2k) | Fig. 5.43 |
//! | [`vertex_cache`] | the FIFO post-transform cache, ACMR, Tipsify | `chart_strips_cache` |
//! | [`viewer`] | the window's camera, title and scripted headless path | `viewer` |
//! | [`tools`] | the command lines `simplify`, `strips`, `vertex_cache` | |
//! | [`figures`] | the figures and charts, in chapter order | all |
//!
//! Every method is measured for accuracy (the bench file's metric,
//! `shared/bench/mesh-optimisation.md`) and speed (`benches/`), against
//! meshoptimizer's figures; `chart_lod_error` puts them side by side.

pub mod diagram;
pub mod pipeline;

pub mod cluster;
pub mod collapse;
pub mod input;
pub mod lod;
pub mod metric;
pub mod quadric;
pub mod scene;
pub mod simplify;

pub mod strips;
pub mod vertex_cache;

pub mod tools;
pub mod viewer;

pub mod figures;
