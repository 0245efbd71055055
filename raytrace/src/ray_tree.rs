//! The ray tree of Fig. 5.20, as data.
//!
//! Every ray the tracer follows for one pixel is a node: the primary ray is
//! the root, and each hit spawns a shadow ray per light (the leaves that end
//! at a light or at an occluder), a reflected ray and a transmitted ray,
//! which are traced the same way, one level deeper. The colour of the pixel
//! is the tree summed bottom-up by Whitted's model (5.14).
//!
//! [`Tracer::ray_tree`](crate::tracer::Tracer::ray_tree) records the tree of
//! one ray with exactly the decisions [`Tracer::ray_trace`](crate::tracer::Tracer::ray_trace)
//! makes (the same code, compiled twice); [`RayNode::to_json`] writes it.
//! Rays that are *not* traced (weight below the threshold, depth over the
//! maximum, or a weight of zero) are not in the tree: their contribution is
//! black.

use serde::{Deserialize, Serialize};

/// What a ray of the tree is for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RayKind {
    /// From the eye through the pixel (level 1).
    Primary,
    /// Along the mirror direction `R = D − 2(D·N)N`, weighted by ks.
    Reflected,
    /// Through the surface by Snell's law, weighted by kt.
    Transmitted,
    /// The mirror ray traced in place of the transmitted ray on total
    /// internal reflection, with weight 1 (and no ks reflection beside it).
    TotalInternalReflection,
    /// From the hit point towards a light: it decides `f_i` of (5.15)-(5.16).
    Shadow,
}

/// Where a ray of the tree hit.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct RayHit {
    /// Distance along the ray.
    pub t: f32,
    /// The hit point.
    pub point: [f32; 3],
    /// The surface's outward unit normal there.
    pub normal: [f32; 3],
    /// Index of the object hit, in the scene's `objects` order.
    pub object: usize,
    /// Whether the ray arrived from outside the surface (`D·N < 0`).
    pub entering: bool,
}

/// One ray of the tree and the rays it spawned.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RayNode {
    /// What the ray is for.
    pub kind: RayKind,
    /// Its level: the primary ray is 1, its reflected and transmitted rays 2, ...
    /// (a shadow ray has the level of the ray whose hit it leaves).
    pub level: u32,
    /// The product of the ks / kt factors along the path from the eye (1 for
    /// the primary ray); the tracer compares it with the THRESHOLD.
    pub weight: f32,
    /// Where the ray starts.
    pub origin: [f32; 3],
    /// Its unit direction.
    pub direction: [f32; 3],
    /// For a shadow ray: the index of the light it looks for (`None` otherwise).
    pub light: Option<usize>,
    /// The nearest hit (for a shadow ray: the occluder, `None` if it reaches the light).
    pub hit: Option<RayHit>,
    /// What the ray brings back: the colour it traced (the background on a
    /// miss), or for a shadow ray the light's intensity if it reaches the
    /// light and black if it is blocked.
    pub color: [f32; 3],
    /// The rays spawned at the hit: shadow rays first, then the reflected and
    /// the transmitted ray when they were traced.
    pub children: Vec<RayNode>,
}

impl RayNode {
    /// The number of rays in the tree, this one included.
    pub fn count(&self) -> usize {
        1 + self.children.iter().map(RayNode::count).sum::<usize>()
    }

    /// The number of rays of one kind in the tree.
    pub fn count_kind(&self, kind: RayKind) -> usize {
        usize::from(self.kind == kind)
            + self
                .children
                .iter()
                .map(|c| c.count_kind(kind))
                .sum::<usize>()
    }

    /// The deepest level of any ray in the tree.
    pub fn max_level(&self) -> u32 {
        self.children
            .iter()
            .map(RayNode::max_level)
            .fold(self.level, u32::max)
    }

    /// The smallest weight of any ray in the tree.
    pub fn min_weight(&self) -> f32 {
        self.children
            .iter()
            .map(RayNode::min_weight)
            .fold(self.weight, f32::min)
    }

    /// The tree as pretty-printed JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("a ray tree of finite numbers serialises")
    }
}
