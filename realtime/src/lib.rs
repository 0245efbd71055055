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
//! | [`pipeline`] | 5.6.1: the five stages (scene description, viewing transform, scan set-up, rasterization, display) with counters and times per frame, culling counted, occlusion culling in stage 1; the frame report against the thresholds | Fig. 5.39, exercises 17, 18 |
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
//! | [`housing`] | the scene of Fig. 5.44: a closed housing of compartments, parts inside, the PVS cells | Fig. 5.44 |
//! | [`pvs`] | potentially visible sets: cells, rays from sample points, one bit per object per cell | Fig. 5.44, `chart_culling` |
//! | [`hierarchical_z`] | the depth pyramid and occlusion queries, the on-line alternative | `chart_culling` |
//! | [`boxes`] | scenes of solid boxes, rasterized and ray cast exactly (the truth of the image-based methods) | |
//! | [`image_error`] | PSNR of 8-bit images | |
//! | [`environment_map`] | cube and sphere maps, the parallax-corrected cube map, the traced reflection | `environment_maps`, `chart_environment_map` |
//! | [`panorama`] | cylindrical panoramas, re-projection with pan, tilt and zoom, hot spots (QuickTime VR) | Fig. 5.45, `chart_panorama` |
//! | [`view_interpolation`] | forward warping of views with depth, holes filled from the other view | `chart_view_interpolation` |
//! | [`viewer`] | the window's camera, title and scripted headless path | `viewer` |
//! | [`tools`] | the command lines `simplify`, `strips`, `vertex_cache`, `occlusion_culling`, `environment_map`, `view_interpolation` | |
//! | [`figures`] | the figures and charts, in chapter order | all |
//!
//! Every method is measured for accuracy (the bench file's metric,
//! `shared/bench/mesh-optimisation.md`) and speed (`benches/`), against
//! meshoptimizer's figures; `chart_lod_error` puts them side by side.
//! Culling is measured by what it draws and its frame time along a camera
//! path, with the image checked bit for bit (`chart_culling`); the
//! image-based methods by their PSNR against the true image and their time
//! per view (`chart_image_based`); `benches/culling_and_images.rs` times
//! both.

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

pub mod hierarchical_z;
pub mod housing;
pub mod pvs;

pub mod boxes;
pub mod environment_map;
pub mod image_error;
pub mod panorama;
pub mod view_interpolation;

pub mod tools;
pub mod viewer;

pub mod figures;
