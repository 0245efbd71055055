//! Hierarchical radiosity (Hanrahan, Salzman and Aupperle 1991): links between a quadtree's nodes.
//!
//! The plain solvers need all n² form factors of n patches, though most of
//! the exchange is between patches far apart, where a whole group of
//! patches sends nearly the same light to a whole group of others.
//! Hierarchical radiosity cuts each *input* patch into a quadtree and lets a
//! refinement oracle decide, pair by pair, at which level two surfaces
//! exchange light: a *link* `q ← p` says that node q gathers from node p
//! with one form factor F_qp. Big far-apart nodes share one link; near
//! ones are subdivided until the estimate is small or the nodes reach the
//! minimum area.
//!
//! ```text
//! Refine(q, p):  F_qp, F_pq ← estimates from each node's centre
//!   if F_qp < F_ε and F_pq < F_ε     link q ← p
//!   else subdivide the node that looks larger from the other
//!        (q if F_pq > F_qp, else p), down to the minimum area, and refine the children
//! Gather:        g_q = ρ_q Σ_{links q←p} F_qp B_p
//! Push-pull:     B_leaf = E + Σ_{ancestors a, itself} g_a;  B_parent = Σ_children (A_c / A) B_c
//! ```
//!
//! Gather and push-pull together are one Jacobi sweep over the hierarchy;
//! [`Hierarchy::solve`] repeats them until no leaf changes by more than the
//! tolerance.
//!
//! **The form-factor estimate** of the oracle is
//! [`analytic::point_to_polygon`] from the receiver's centre to the source
//! polygon (exact for a differential receiver, bounded by 1, finite for
//! patches that share an edge), zero when the source faces away from that
//! centre ([`Hierarchy::estimate`]). The link itself carries the mean of the
//! same formula over [`LINK_QUADRATURE`]² Gauss-Legendre points of the receiver: the centre
//! alone overestimates F for nearby pairs, and on the empty cube the light
//! then grows by up to 35 % instead of being conserved. **Visibility** is
//! off by default: the estimate is then unoccluded, which is exact for a
//! convex enclosure such as the empty cube, where every pair of patches
//! sees each other completely. With [`HierarchicalOptions::visibility`] each
//! link's form factor is weighted, point by point, by a shadow ray from each
//! of its receiver points to a point of the source (a BVH of the input
//! patches from `raytrace`), and links that no ray gets through are
//! dropped. Pairs whose rays are partly blocked are refined further (down
//! to A_ε, while their estimate is at least
//! [`PARTIAL_VISIBILITY_FRACTION`]·F_ε), so that shadow edges are not
//! smeared over large nodes.
//!
//! **The cost** is the number of links, against the n² entries of the
//! matrix of the finest level: `tests/hierarchical.rs` measures both, and
//! the error against the exact solution of the empty cube.
//!
//! Input patches must be quadrilaterals (parallelograms for
//! [`Hierarchy::radiosity_at`]); children are the four bilinear quarters.

use crate::form_factor::analytic;
use crate::patch::Patch;
use glam::{DVec2, DVec3};
use raytrace::accel::bvh::Bvh;
use raytrace::accel::{Accelerator, Stats};
use raytrace::ray::Ray;
use raytrace::triangle::Triangle;

/// The receiver points along each side at which a link's form factor is averaged: a grid of
/// `LINK_QUADRATURE²` Gauss-Legendre points on the receiver ([`GAUSS_LEGENDRE`]).
pub const LINK_QUADRATURE: usize = 3;

/// The Gauss-Legendre rule of [`LINK_QUADRATURE`] points on [0, 1]: `(node, weight)`, the weights
/// summing to 1; exact for polynomials up to degree 5.
///
/// The midpoint rule at the centres of three cells is exact only up to
/// degree 1. That is enough for the mean of a smooth form factor, but not
/// for the couplings of [`crate::wavelet`]'s linear basis, where a linear
/// basis function multiplies the integrand: their slopes came out a ninth
/// too small, and the linear basis converged at first order instead of
/// second (`tests/wavelet.rs`).
///
/// ```
/// use radiosity::hierarchical::GAUSS_LEGENDRE;
/// // ∫_0^1 s⁵ ds = 1/6, exactly.
/// let sum: f64 = GAUSS_LEGENDRE.iter().map(|(s, w)| w * s.powi(5)).sum();
/// assert!((sum - 1.0 / 6.0).abs() < 1e-15);
/// ```
pub const GAUSS_LEGENDRE: [(f64, f64); LINK_QUADRATURE] = [
    (0.112_701_665_379_258_31, 5.0 / 18.0),
    (0.5, 8.0 / 18.0),
    (0.887_298_334_620_741_7, 5.0 / 18.0),
];

/// With visibility, a partly visible pair is refined while its larger form-factor estimate is
/// at least this fraction of F_ε (see [`HierarchicalOptions::visibility`]).
pub const PARTIAL_VISIBILITY_FRACTION: f64 = 0.1;

/// When the oracle links and when the iteration stops.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HierarchicalOptions {
    /// F_ε: two nodes are linked when both form-factor estimates are below it.
    pub f_eps: f64,
    /// A_ε: nodes of this area or less are not subdivided (they are linked whatever F).
    pub min_area: f64,
    /// Stop when no leaf's radiosity changes by more than this in one sweep.
    pub tolerance: f64,
    /// Give up after this many gather/push-pull sweeps.
    pub max_sweeps: usize,
    /// Whether links test visibility with shadow rays (needed when something
    /// occludes; not for a convex enclosure such as the empty cube).
    pub visibility: bool,
}

impl Default for HierarchicalOptions {
    /// F_ε = 0.02, A_ε = 1/256 (of the unit cube's faces: 16 × 16 leaves), tolerance 10⁻⁶,
    /// 1000 sweeps, no visibility.
    fn default() -> HierarchicalOptions {
        HierarchicalOptions {
            f_eps: 0.02,
            min_area: 1.0 / 256.0,
            tolerance: 1e-6,
            max_sweeps: 1000,
            visibility: false,
        }
    }
}

/// One node of an input patch's quadtree: the part `[u0, u1] × [v0, v1]` of the patch.
#[derive(Clone, Debug, PartialEq)]
pub struct Node {
    /// The input patch this node is part of.
    pub input: usize,
    /// The lower corner (u0, v0) of its parameter rectangle in the input patch.
    pub uv_min: DVec2,
    /// The upper corner (u1, v1).
    pub uv_max: DVec2,
    /// The four corners, counter-clockwise seen from the front (as the input's).
    pub vertices: [DVec3; 4],
    /// The centre of the parameter rectangle.
    pub centre: DVec3,
    /// The input patch's unit normal.
    pub normal: DVec3,
    /// The area A.
    pub area: f64,
    /// The four children, if it has been subdivided.
    pub children: Option<[usize; 4]>,
}

/// A link q ← p: node `receiver` gathers from node `source` with form factor `form_factor`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Link {
    /// q, the node that gathers.
    pub receiver: usize,
    /// p, the node whose radiosity it gathers.
    pub source: usize,
    /// F_qp, the fraction of the light leaving q that arrives at p (estimated from q's centre).
    pub form_factor: f64,
}

/// A link's form factor and how many of its receiver points see the source.
struct LinkEstimate {
    form_factor: f64,
    visible: usize,
}

/// A point of a link's receiver at which its coupling is sampled ([`Hierarchy::link_points`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct LinkPoint {
    /// Its place (s, t) ∈ (0, 1)² in the receiver node's own parameters.
    pub(crate) st: DVec2,
    /// The point itself.
    pub(crate) point: DVec3,
    /// Its quadrature weight (the weights of all the points of a receiver sum to 1).
    pub(crate) weight: f64,
}

/// The quadtrees of all input patches, their links, and the radiosities of every node.
#[derive(Clone, Debug)]
pub struct Hierarchy {
    inputs: Vec<Patch>,
    nodes: Vec<Node>,
    links: Vec<Link>,
    radiosity: Vec<DVec3>,
    sweeps: Vec<f64>,
    options: HierarchicalOptions,
}

/// The point `(u, v)` of the bilinear patch with corners `c` (c0 at (0,0), c1 (1,0), c2 (1,1), c3 (0,1)).
pub(crate) fn bilinear(c: &[DVec3], u: f64, v: f64) -> DVec3 {
    (1.0 - u) * (1.0 - v) * c[0] + u * (1.0 - v) * c[1] + u * v * c[2] + (1.0 - u) * v * c[3]
}

impl Hierarchy {
    /// Builds the quadtrees and the links of `inputs` with the refinement oracle of `options`.
    ///
    /// Every ordered pair of input patches (receiver, source), i ≠ j, is
    /// refined, except the pairs whose receiver reflects nothing (ρ = 0 in
    /// every channel, as a lamp): its links would carry light that
    /// `g_q = ρ_q Σ F_qp B_p` multiplies by zero. Nothing is solved yet (all radiosities are zero until
    /// [`Hierarchy::solve`]).
    ///
    /// # Panics
    /// If an input patch is not a quadrilateral.
    ///
    /// ```
    /// use radiosity::hierarchical::{Hierarchy, HierarchicalOptions};
    /// use radiosity::patch::Patch;
    /// use glam::DVec3;
    /// // Two unit squares facing each other at distance 1, the lower one glowing.
    /// let (grey, one) = (DVec3::splat(0.5), DVec3::ONE);
    /// let floor = Patch::new(vec![DVec3::ZERO, DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::Y], grey, one);
    /// let ceiling = Patch::new(vec![DVec3::Z, DVec3::new(0.0, 1.0, 1.0), DVec3::ONE, DVec3::new(1.0, 0.0, 1.0)], grey, DVec3::ZERO);
    /// let h = Hierarchy::build(&[floor, ceiling], HierarchicalOptions::default());
    /// assert!(h.link_count() >= 2 && h.leaf_count() >= 2);
    /// ```
    pub fn build(inputs: &[Patch], options: HierarchicalOptions) -> Hierarchy {
        let mut h = Hierarchy {
            inputs: inputs.to_vec(),
            nodes: Vec::new(),
            links: Vec::new(),
            radiosity: Vec::new(),
            sweeps: Vec::new(),
            options,
        };
        for (i, patch) in inputs.iter().enumerate() {
            assert_eq!(
                patch.vertices.len(),
                4,
                "hierarchical radiosity takes quadrilateral input patches"
            );
            h.push_node(i, DVec2::ZERO, DVec2::ONE);
        }
        let occluders = options.visibility.then(|| Occluders::new(inputs));
        for q in 0..inputs.len() {
            // A receiver that reflects nothing (a lamp of ρ = 0) would gather for nothing.
            if inputs[q].reflectance == DVec3::ZERO {
                continue;
            }
            for p in 0..inputs.len() {
                if p != q {
                    h.refine(q, p, occluders.as_ref());
                }
            }
        }
        h.radiosity = vec![DVec3::ZERO; h.nodes.len()];
        h
    }

    /// Adds the node `[uv_min, uv_max]` of input patch `input` and returns its index.
    fn push_node(&mut self, input: usize, uv_min: DVec2, uv_max: DVec2) -> usize {
        let c = &self.inputs[input].vertices;
        let vertices = [
            bilinear(c, uv_min.x, uv_min.y),
            bilinear(c, uv_max.x, uv_min.y),
            bilinear(c, uv_max.x, uv_max.y),
            bilinear(c, uv_min.x, uv_max.y),
        ];
        let mid = (uv_min + uv_max) / 2.0;
        let vector_area = ((vertices[2] - vertices[0]).cross(vertices[3] - vertices[1])) / 2.0;
        self.nodes.push(Node {
            input,
            uv_min,
            uv_max,
            vertices,
            centre: bilinear(c, mid.x, mid.y),
            normal: self.inputs[input].normal(),
            area: vector_area.length(),
            children: None,
        });
        self.nodes.len() - 1
    }

    /// The four children of node `k`, made on first use; `None` at the minimum area.
    fn subdivide(&mut self, k: usize) -> Option<[usize; 4]> {
        if let Some(children) = self.nodes[k].children {
            return Some(children);
        }
        if self.nodes[k].area <= self.options.min_area {
            return None;
        }
        let (lo, hi, input) = (
            self.nodes[k].uv_min,
            self.nodes[k].uv_max,
            self.nodes[k].input,
        );
        let mid = (lo + hi) / 2.0;
        let children = [
            self.push_node(input, lo, mid),
            self.push_node(input, DVec2::new(mid.x, lo.y), DVec2::new(hi.x, mid.y)),
            self.push_node(input, mid, hi),
            self.push_node(input, DVec2::new(lo.x, mid.y), DVec2::new(mid.x, hi.y)),
        ];
        self.nodes[k].children = Some(children);
        Some(children)
    }

    /// The unoccluded estimate of F_qp: from q's centre to p's polygon, zero if p faces away.
    pub fn estimate(&self, q: usize, p: usize) -> f64 {
        let (q, p) = (&self.nodes[q], &self.nodes[p]);
        if p.normal.dot(q.centre - p.centre) <= 0.0 {
            return 0.0;
        }
        analytic::point_to_polygon(q.centre, q.normal, &p.vertices)
    }

    /// The receiver points of a link q ← p that see p: the [`LINK_QUADRATURE`]² Gauss-Legendre
    /// points of q ([`GAUSS_LEGENDRE`] along each side, with the products of their weights),
    /// less those that p faces away from and, with `occluders`, those whose shadow ray to p is
    /// blocked.
    ///
    /// The shadow ray from the receiver point (a, b) goes to the source's
    /// point ((a + b) mod k, (2a + b) mod k), so the k² rays spread over the
    /// source. Every link's coupling is an integral over these points: the
    /// form factor here ([`Hierarchy::build`]), and the couplings of the
    /// other bases of [`crate::wavelet`], which therefore see exactly what a
    /// Haar link sees.
    pub(crate) fn link_points(
        &self,
        q: usize,
        p: usize,
        occluders: Option<&Occluders>,
    ) -> Vec<LinkPoint> {
        let (q, p) = (&self.nodes[q], &self.nodes[p]);
        let k = LINK_QUADRATURE;
        let node_of = |a: usize, b: usize| DVec2::new(GAUSS_LEGENDRE[a].0, GAUSS_LEGENDRE[b].0);
        let point = |node: &Node, st: DVec2| {
            let uv = node.uv_min + (node.uv_max - node.uv_min) * st;
            bilinear(&self.inputs[node.input].vertices, uv.x, uv.y)
        };
        let mut points = Vec::with_capacity(k * k);
        for (a, &(_, w_a)) in GAUSS_LEGENDRE.iter().enumerate() {
            for (b, &(_, w_b)) in GAUSS_LEGENDRE.iter().enumerate() {
                let st = node_of(a, b);
                let x = point(q, st);
                if p.normal.dot(x - p.centre) <= 0.0 {
                    continue;
                }
                if let Some(occluders) = occluders
                    && !occluders.visible(x, point(p, node_of((a + b) % k, (2 * a + b) % k)))
                {
                    continue;
                }
                points.push(LinkPoint {
                    st,
                    point: x,
                    weight: w_a * w_b,
                });
            }
        }
        points
    }

    /// The form factor a link q ← p carries: the mean of the point-to-polygon form factor over
    /// q by the [`LINK_QUADRATURE`]² Gauss-Legendre points of [`Hierarchy::link_points`], zero
    /// where p faces away; with `occluders`, each point's term counts only if a shadow ray
    /// reaches a point of p.
    ///
    /// The oracle's one-point estimate decides *where* to link; the link
    /// itself carries this better average, since the centre alone
    /// overestimates F for nearby pairs and the light would then not be
    /// conserved.
    fn link_form_factor(&self, q: usize, p: usize, occluders: Option<&Occluders>) -> LinkEstimate {
        let points = self.link_points(q, p, occluders);
        let (receiver, source) = (&self.nodes[q], &self.nodes[p]);
        let form_factor = points
            .iter()
            .map(|x| {
                x.weight * analytic::point_to_polygon(x.point, receiver.normal, &source.vertices)
            })
            .sum();
        LinkEstimate {
            form_factor,
            visible: points.len(),
        }
    }

    /// Hanrahan's Refine(q, p): link q ← p, or subdivide one of them and recurse.
    ///
    /// With visibility, a pair that the oracle would link is also subdivided
    /// when its shadow rays are partly blocked and its larger estimate is at
    /// least [`PARTIAL_VISIBILITY_FRACTION`]·F_ε: a link carries one form
    /// factor for its whole receiver, so a shadow edge inside it would be
    /// smeared over the node.
    fn refine(&mut self, q: usize, p: usize, occluders: Option<&Occluders>) {
        let (f_qp, f_pq) = (self.estimate(q, p), self.estimate(p, q));
        if f_qp == 0.0 && f_pq == 0.0 {
            return; // they do not see each other
        }
        let f_eps = self.options.f_eps;
        let mut link = None;
        let mut split = f_qp >= f_eps || f_pq >= f_eps;
        if !split {
            let l = self.link_form_factor(q, p, occluders);
            let k2 = LINK_QUADRATURE * LINK_QUADRATURE;
            split = l.visible > 0
                && l.visible < k2
                && f_qp.max(f_pq) >= PARTIAL_VISIBILITY_FRACTION * f_eps;
            link = Some(l);
        }
        if split {
            // The node that looks larger from the other is split first.
            let order = if f_pq > f_qp {
                [true, false]
            } else {
                [false, true]
            };
            for split_receiver in order {
                if split_receiver {
                    if let Some(children) = self.subdivide(q) {
                        children
                            .into_iter()
                            .for_each(|c| self.refine(c, p, occluders));
                        return;
                    }
                } else if let Some(children) = self.subdivide(p) {
                    children
                        .into_iter()
                        .for_each(|c| self.refine(q, c, occluders));
                    return;
                }
            }
        }
        let l = link.unwrap_or_else(|| self.link_form_factor(q, p, occluders));
        if l.form_factor > 0.0 {
            self.links.push(Link {
                receiver: q,
                source: p,
                form_factor: l.form_factor,
            });
        }
    }

    /// Solves by gather and push-pull sweeps (Jacobi over the hierarchy) until no leaf changes
    /// by more than `options.tolerance`; returns the number of sweeps.
    ///
    /// Starts from B = E ([`Hierarchy::reset`]) and repeats [`Hierarchy::sweep`].
    pub fn solve(&mut self) -> usize {
        self.reset();
        while self.sweeps.len() < self.options.max_sweeps {
            if self.sweep() <= self.options.tolerance {
                break;
            }
        }
        self.sweeps.len()
    }

    /// Sets B = E on every leaf (and the area means above), forgetting earlier sweeps.
    pub fn reset(&mut self) {
        let gathered = vec![DVec3::ZERO; self.nodes.len()];
        for r in 0..self.inputs.len() {
            self.push_pull(r, DVec3::ZERO, &gathered);
        }
        self.sweeps.clear();
    }

    /// One sweep: gathers `g_q = ρ_q Σ F_qp B_p` along every link with the current B, then
    /// pushes each node's gathered light down to its leaves and pulls the area-weighted means
    /// back up. Returns the largest change of a leaf's radiosity (any channel).
    ///
    /// A sweep costs one multiply-add per link and channel, plus one visit per node.
    pub fn sweep(&mut self) -> f64 {
        let mut gathered = vec![DVec3::ZERO; self.nodes.len()];
        for link in &self.links {
            gathered[link.receiver] += link.form_factor * self.radiosity[link.source];
        }
        for (g, node) in gathered.iter_mut().zip(&self.nodes) {
            *g *= self.inputs[node.input].reflectance;
        }
        let old = self.radiosity.clone();
        for r in 0..self.inputs.len() {
            self.push_pull(r, DVec3::ZERO, &gathered);
        }
        let change = (0..self.nodes.len())
            .filter(|&k| self.nodes[k].children.is_none())
            .map(|k| (self.radiosity[k] - old[k]).abs().max_element())
            .fold(0.0, f64::max);
        self.sweeps.push(change);
        change
    }

    /// Push-pull: gives node `k` and its subtree their radiosity from the light gathered above it.
    fn push_pull(&mut self, k: usize, down: DVec3, gathered: &[DVec3]) -> DVec3 {
        let down = down + gathered[k];
        let b = match self.nodes[k].children {
            None => self.inputs[self.nodes[k].input].emission + down,
            Some(children) => {
                let area = self.nodes[k].area;
                children
                    .into_iter()
                    .map(|c| self.nodes[c].area / area * self.push_pull(c, down, gathered))
                    .sum()
            }
        };
        self.radiosity[k] = b;
        b
    }

    /// The options it was built with.
    pub fn options(&self) -> HierarchicalOptions {
        self.options
    }

    /// The input patches.
    pub fn inputs(&self) -> &[Patch] {
        &self.inputs
    }

    /// Every node; the first `inputs().len()` are the roots, in the inputs' order.
    pub fn nodes(&self) -> &[Node] {
        &self.nodes
    }

    /// Every link.
    pub fn links(&self) -> &[Link] {
        &self.links
    }

    /// The number of links: the cost of a sweep, to compare with the n² form factors of the plain solvers.
    pub fn link_count(&self) -> usize {
        self.links.len()
    }

    /// The number of leaves (the elements of the finest level actually used).
    pub fn leaf_count(&self) -> usize {
        self.nodes.iter().filter(|n| n.children.is_none()).count()
    }

    /// The radiosity B of every node (the area-weighted mean of its leaves).
    pub fn radiosity(&self) -> &[DVec3] {
        &self.radiosity
    }

    /// The largest change of a leaf's radiosity in each sweep since the last [`Hierarchy::reset`].
    pub fn sweep_changes(&self) -> &[f64] {
        &self.sweeps
    }

    /// The area-weighted mean radiosity of input patch `i` (its root's B).
    pub fn input_mean(&self, i: usize) -> DVec3 {
        self.radiosity[i]
    }

    /// The leaf of input patch `i` that holds `point`, and the point's (u, v) in the input patch.
    ///
    /// The point's (u, v) are found by projecting on the patch's edges,
    /// exact for a parallelogram. Points outside the patch are clamped to it.
    pub fn leaf_at(&self, i: usize, point: DVec3) -> (usize, DVec2) {
        let c = &self.inputs[i].vertices;
        let (eu, ev) = (c[1] - c[0], c[3] - c[0]);
        let d = point - c[0];
        let uv = DVec2::new(
            d.dot(eu) / eu.length_squared(),
            d.dot(ev) / ev.length_squared(),
        )
        .clamp(DVec2::ZERO, DVec2::ONE);
        let mut k = i;
        while let Some(children) = self.nodes[k].children {
            k = children
                .into_iter()
                .find(|&ch| {
                    let n = &self.nodes[ch];
                    uv.cmpge(n.uv_min).all() && uv.cmple(n.uv_max).all()
                })
                .unwrap_or(children[0]);
        }
        (k, uv)
    }

    /// The radiosity of the leaf that holds `point` of input patch `i` ([`Hierarchy::leaf_at`]).
    pub fn radiosity_at(&self, i: usize, point: DVec3) -> DVec3 {
        self.radiosity[self.leaf_at(i, point).0]
    }
}

/// The input patches as triangles in a BVH, for the links' shadow rays.
pub(crate) struct Occluders {
    bvh: Bvh,
    /// How far shadow rays stay from their ends, [`SHADOW_OFFSET`] of the scene's size.
    offset: f64,
}

/// How far a link's shadow ray stays from the two points it joins, as a fraction of the
/// scene's size, so that `f32` rounding does not let the ray hit the patches it starts and
/// ends on.
pub const SHADOW_OFFSET: f64 = 1e-5;

impl Occluders {
    /// The BVH of `inputs`' triangles.
    pub(crate) fn new(inputs: &[Patch]) -> Occluders {
        let mut triangles = Vec::new();
        let (mut lo, mut hi) = (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY));
        for patch in inputs {
            let v = &patch.vertices;
            v.iter().for_each(|p| {
                lo = lo.min(*p);
                hi = hi.max(*p);
            });
            for k in 1..v.len() - 1 {
                triangles.push(Triangle::new(
                    v[0].as_vec3(),
                    v[k].as_vec3(),
                    v[k + 1].as_vec3(),
                ));
            }
        }
        Occluders {
            bvh: Bvh::sah(&triangles),
            offset: SHADOW_OFFSET * (hi - lo).length().max(f64::MIN_POSITIVE),
        }
    }

    /// Whether nothing lies between `x` and `y`.
    fn visible(&self, x: DVec3, y: DVec3) -> bool {
        let d = y - x;
        let r = d.length();
        if r <= 2.0 * self.offset {
            return true;
        }
        let ray = Ray::new(x.as_vec3(), (d / r).as_vec3());
        let mut stats = Stats::default();
        !self.bvh.any_hit(
            &ray,
            self.offset as f32,
            (r - self.offset) as f32,
            &mut stats,
        )
    }
}
