//! Wavelet radiosity (Gortler, Schröder, Cohen and Hanrahan 1993): hierarchical radiosity is its
//! Haar case, and a piecewise-linear basis carries more per link.
//!
//! Behind the patches of Eqs. (5.19)-(5.23) there is one equation for the
//! radiosity B(x) at every point x of the surfaces, of which (5.22) is the
//! patch-by-patch version:
//!
//! ```text
//! B(x) = E(x) + ρ(x) ∫ G(x, y) B(y) dA_y,     G(x, y) = cos θ_x cos θ_y V(x, y) / (π r²)
//! ```
//!
//! A *basis* turns it into a linear system: write B on each element as a
//! sum of basis functions φ_a with coefficients b_a, and ask the equation to
//! hold on average against each φ_a (a Galerkin projection). With one
//! constant function per patch (a "box") the coefficient is the patch's
//! mean B_i, the coupling of two boxes is the form factor F_ij, and the
//! system is (5.23). Hierarchical radiosity ([`crate::hierarchical`],
//! Hanrahan, Salzman and Aupperle 1991) uses boxes at every level of a
//! quadtree and links the pairs its oracle picks; Gortler et al. showed that
//! this is the projection of the kernel G onto the **Haar** wavelets (in the
//! "non-standard" form, where a link couples two boxes of any two levels),
//! with push-pull as the Haar two-scale relation between a parent's box and
//! its children's, and F_ε as the rule that keeps the large coefficients
//! only. Change the basis and the same algorithm is another method: this
//! module runs it with
//!
//! - [`Basis::Haar`]: one constant function per node; it gives
//!   [`Hierarchy::solve`]'s answer (`tests/wavelet.rs` checks the two agree
//!   on every node), so hierarchical radiosity *is* this case;
//! - [`Basis::Linear`]: the piecewise-linear multiwavelets "M₂" of Gortler
//!   et al. (Alpert's), four functions per node: the tensor products of the
//!   Legendre polynomials 1 and √3 (2s − 1) in the node's own parameters
//!   (s, t) ∈ [0, 1]², so that B varies linearly along each side of an
//!   element instead of being constant on it.
//!
//! ```text
//! basis on a node:   L_0(s) = 1,  L_1(s) = √3 (2s − 1),   φ_(i,j)(s, t) = L_i(s) L_j(t)
//!                    B(x) = Σ_a b_a φ_a(s, t),   b_(0,0) = the node's mean B (the Haar coefficient)
//! link q ← p:        K_ab = (1/A_q) ∫_q φ_a(x) ∫_p G(x, y) φ_b(y) dA_y dA_x     (K_00 = F_qp)
//! gather:            g_q,a = ρ_q Σ_{links q←p} Σ_b K_ab b_p,b
//! push (to a child): down_c = R_c (down + g_q);   leaf: b = E + down
//! pull (to parent):  b_q = Σ_c (A_c / A_q) R_cᵀ b_c
//! ```
//!
//! R_c is the two-scale relation: it gives the coefficients on child c of a
//! function written on its parent. For the Haar basis it is the number 1
//! (a parent's box is 1 on every child), and push-pull is exactly
//! hierarchical radiosity's. For the linear basis, on the child over the
//! lower half of s, the parent's `L_1 = L_1/2 − (√3/2) L_0` of the child's
//! (over the upper half, `+ (√3/2)`): a parent's linear function is linear
//! on each child, so pushing loses nothing, and pulling is the projection of
//! the children's functions back onto the parent's.
//!
//! **The links are hierarchical radiosity's.** [`WaveletRadiosity::build`]
//! builds a [`Hierarchy`] with the given [`HierarchicalOptions`], so the
//! oracle (F_ε, A_ε, visibility) decides *where* two nodes exchange light,
//! and the basis decides *what* a link carries: 1 coupling for Haar, 4 × 4
//! for the linear basis (a node's mean and slopes from the other's). A
//! linear link costs 16 times as much in every sweep and 17 times as many
//! form-factor evaluations to build (below); in exchange the linear basis
//! needs far fewer links for the same error (`chart_wavelet`, Chart 5.5.3;
//! `wavelet_floor`, Extra 5.5.3, draws both solutions beside the exact one).
//!
//! **The couplings.** Each K_ab is a mean over the receiver and an integral
//! over the source. The mean is taken at the Gauss-Legendre points of a
//! Haar link (3 × 3 of them, [`GAUSS_LEGENDRE`], with the same shadow
//! rays), so K_00 is the link's form factor itself. The integral over
//! the source, `S_b(x) = ∫_p G(x, y) φ_b(y) dA_y`, uses Lambert's formula
//! ([`analytic::point_to_polygon`]), which stays exact for nodes that touch:
//! for b = 0 it *is* Lambert's formula, and for the varying functions it is
//! Lambert's formula to parts of the source, integrated by parts
//! ([`source_integrals`], 16 evaluations per receiver point). Both rules are
//! exact for the polynomials a linear link meets where G varies linearly,
//! which is what keeps the basis second order: with the midpoint rule (exact
//! only for linear integrands) the slopes come out a ninth too small and the
//! error falls only like h (see [`GAUSS_LEGENDRE`]).
//!
//! Input patches must be parallelograms for [`Basis::Linear`] (the basis is
//! orthonormal in the area only where (s, t) ↦ x has a constant Jacobian).

use crate::form_factor::analytic;
use crate::hierarchical::{GAUSS_LEGENDRE, HierarchicalOptions, Hierarchy, Link, Occluders};
use crate::hierarchical::{Node, bilinear};
use crate::patch::Patch;
use glam::{DVec2, DVec3};

/// The most basis functions a node carries (the linear basis' four).
pub const MAX_FUNCTIONS: usize = 4;

/// The coefficients of one node's radiosity, per channel (only the first [`Basis::functions`] are used).
pub type Coefficients = [DVec3; MAX_FUNCTIONS];

/// The basis functions on every node of the quadtrees.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Basis {
    /// One constant function per node: hierarchical radiosity (Hanrahan, Salzman and Aupperle 1991).
    #[doc(alias = "box")]
    #[doc(alias = "piecewise constant")]
    Haar,
    /// Four functions per node, `L_i(s) L_j(t)` for i, j ∈ {0, 1} with `L_0 = 1` and
    /// `L_1 = √3 (2s − 1)`: B varies bilinearly over each element (Gortler et al.'s M₂).
    #[doc(alias = "M2")]
    #[doc(alias = "multiwavelet")]
    #[doc(alias = "piecewise linear")]
    Linear,
}

impl Basis {
    /// Both bases, in order of their degree.
    pub const ALL: [Basis; 2] = [Basis::Haar, Basis::Linear];

    /// The Legendre polynomials per side: 1 (Haar) or 2 (linear).
    pub fn order(self) -> usize {
        match self {
            Basis::Haar => 1,
            Basis::Linear => 2,
        }
    }

    /// The functions per node, `order²`: 1 or 4.
    pub fn functions(self) -> usize {
        self.order() * self.order()
    }

    /// The name used in charts and files: `haar` or `linear`.
    pub fn name(self) -> &'static str {
        match self {
            Basis::Haar => "haar",
            Basis::Linear => "linear",
        }
    }

    /// φ_a(s, t) = L_i(s) L_j(t) with `a = i + order·j`, at `st` ∈ [0, 1]² in the node's parameters.
    ///
    /// The functions are orthonormal under the mean over the node:
    /// `∫∫ φ_a φ_b ds dt = δ_ab`.
    ///
    /// ```
    /// use radiosity::wavelet::Basis;
    /// use glam::DVec2;
    /// let corner = DVec2::new(1.0, 0.0);
    /// assert_eq!(Basis::Linear.value(0, corner), 1.0);
    /// assert!((Basis::Linear.value(1, corner) - 3f64.sqrt()).abs() < 1e-15); // L_1(1) L_0(0)
    /// assert!((Basis::Linear.value(3, corner) + 3.0).abs() < 1e-15); // L_1(1) L_1(0) = √3 · (−√3)
    /// ```
    pub fn value(self, a: usize, st: DVec2) -> f64 {
        let order = self.order();
        debug_assert!(a < order * order, "basis function {a} of {self:?}");
        legendre(a % order, st.x) * legendre(a / order, st.y)
    }

    /// Σ_a b_a φ_a(st): the radiosity that the coefficients `b` stand for at `st`.
    pub fn evaluate(self, b: &Coefficients, st: DVec2) -> DVec3 {
        (0..self.functions())
            .map(|a| b[a] * self.value(a, st))
            .sum()
    }

    /// The coefficients on a child of a function with coefficients `b` on its parent: R_c b.
    ///
    /// `upper` says, for s and for t, whether the child is the upper half
    /// of its parent. For the Haar basis this is `b` itself.
    ///
    /// ```
    /// use radiosity::wavelet::Basis;
    /// use glam::{BVec2, DVec2, DVec3};
    /// // B = s on the parent: L_0/2 + L_1/(2√3). On its upper half in s, B runs from 1/2 to 1.
    /// let mut b = [DVec3::ZERO; 4];
    /// b[0] = DVec3::splat(0.5);
    /// b[1] = DVec3::splat(0.5 / 3f64.sqrt());
    /// let child = Basis::Linear.restrict(&b, BVec2::new(true, false));
    /// let at = |s: f64| Basis::Linear.evaluate(&child, DVec2::new(s, 0.3)).x;
    /// assert!((at(0.0) - 0.5).abs() < 1e-15 && (at(1.0) - 1.0).abs() < 1e-15);
    /// ```
    pub fn restrict(self, b: &Coefficients, upper: glam::BVec2) -> Coefficients {
        let order = self.order();
        let r_s = two_scale(order, upper.x);
        let r_t = two_scale(order, upper.y);
        let mut child = [DVec3::ZERO; MAX_FUNCTIONS];
        for j in 0..order {
            for i in 0..order {
                let mut sum = DVec3::ZERO;
                for l in 0..order {
                    for k in 0..order {
                        sum += b[k + order * l] * (r_s[i][k] * r_t[j][l]);
                    }
                }
                child[i + order * j] = sum;
            }
        }
        child
    }

    /// The coefficients on a parent of the projection of a child's function `b`: R_cᵀ b
    /// (not yet weighted by the child's share A_c / A of the parent's area).
    pub fn lift(self, b: &Coefficients, upper: glam::BVec2) -> Coefficients {
        let order = self.order();
        let r_s = two_scale(order, upper.x);
        let r_t = two_scale(order, upper.y);
        let mut parent = [DVec3::ZERO; MAX_FUNCTIONS];
        for l in 0..order {
            for k in 0..order {
                let mut sum = DVec3::ZERO;
                for j in 0..order {
                    for i in 0..order {
                        sum += b[i + order * j] * (r_s[i][k] * r_t[j][l]);
                    }
                }
                parent[k + order * l] = sum;
            }
        }
        parent
    }
}

/// The Legendre polynomial L_i on [0, 1], normalised so that ∫ L_i² = 1: `1` or `√3 (2s − 1)`.
fn legendre(i: usize, s: f64) -> f64 {
    match i {
        0 => 1.0,
        _ => 3f64.sqrt() * (2.0 * s - 1.0),
    }
}

/// The 1-D two-scale matrix `r[i][k]`: coefficient i on the child (lower or `upper` half) of the
/// parent's L_k. For order 2: `L_0 → L_0`, `L_1 → L_1/2 ∓ (√3/2) L_0`.
fn two_scale(order: usize, upper: bool) -> [[f64; 2]; 2] {
    if order == 1 {
        return [[1.0, 0.0], [0.0, 0.0]];
    }
    let shift = if upper { 1.0 } else { -1.0 } * 3f64.sqrt() / 2.0;
    [[1.0, shift], [0.0, 0.5]]
}

/// Hierarchical radiosity with a basis: the links of a [`Hierarchy`], each carrying the couplings
/// K_ab of its two nodes' basis functions, and the radiosity coefficients of every node.
#[derive(Clone, Debug)]
pub struct WaveletRadiosity {
    hierarchy: Hierarchy,
    basis: Basis,
    /// `functions²` couplings per link, row-major: receiver function a, source function b.
    couplings: Vec<f64>,
    /// The coefficients of every node's radiosity.
    coefficients: Vec<Coefficients>,
    sweeps: Vec<f64>,
}

impl WaveletRadiosity {
    /// Builds the quadtrees and links of `inputs` with hierarchical radiosity's oracle
    /// ([`Hierarchy::build`] with `options`), then every link's couplings in `basis`.
    ///
    /// Nothing is solved yet (all coefficients are zero until [`WaveletRadiosity::solve`]).
    ///
    /// # Panics
    /// If an input patch is not a quadrilateral, or, for [`Basis::Linear`], not a parallelogram.
    ///
    /// ```
    /// use radiosity::hierarchical::HierarchicalOptions;
    /// use radiosity::wavelet::{Basis, WaveletRadiosity};
    /// use radiosity::patch::Patch;
    /// use glam::DVec3;
    /// // A glowing wall (ρ = 0) and the floor in front of it.
    /// let floor = Patch::new(vec![DVec3::ZERO, DVec3::Z, DVec3::new(1.0, 0.0, 1.0), DVec3::X], DVec3::splat(0.5), DVec3::ZERO);
    /// let lamp = Patch::new(vec![DVec3::ZERO, DVec3::Y, DVec3::new(0.0, 1.0, 1.0), DVec3::Z], DVec3::ZERO, DVec3::ONE);
    /// let mut w = WaveletRadiosity::build(&[floor, lamp], HierarchicalOptions::default(), Basis::Linear);
    /// w.solve();
    /// // The floor is brighter next to the lamp (x = 0) than far from it.
    /// let b = |x: f64| w.radiosity_at(0, DVec3::new(x, 0.0, 0.5)).x;
    /// assert!(b(0.01) > 2.0 * b(0.99));
    /// ```
    pub fn build(inputs: &[Patch], options: HierarchicalOptions, basis: Basis) -> WaveletRadiosity {
        if basis != Basis::Haar {
            for (i, patch) in inputs.iter().enumerate() {
                let v = &patch.vertices;
                let skew = (v[0] + v[2] - v[1] - v[3]).length();
                let size = (v[2] - v[0]).length();
                assert!(
                    v.len() == 4 && skew <= 1e-9 * size,
                    "input patch {i} is not a parallelogram, which the linear basis needs"
                );
            }
        }
        let hierarchy = Hierarchy::build(inputs, options);
        let occluders = options.visibility.then(|| Occluders::new(inputs));
        let m = basis.functions();
        let mut couplings = Vec::with_capacity(hierarchy.link_count() * m * m);
        for link in hierarchy.links() {
            couplings.extend_from_slice(&couplings_of(&hierarchy, link, basis, occluders.as_ref()));
        }
        WaveletRadiosity {
            coefficients: vec![[DVec3::ZERO; MAX_FUNCTIONS]; hierarchy.nodes().len()],
            hierarchy,
            basis,
            couplings,
            sweeps: Vec::new(),
        }
    }

    /// Solves by gather and push-pull sweeps until no leaf coefficient changes by more than the
    /// options' tolerance; returns the number of sweeps. Starts from B = E.
    pub fn solve(&mut self) -> usize {
        self.reset();
        let options = self.hierarchy.options();
        while self.sweeps.len() < options.max_sweeps {
            if self.sweep() <= options.tolerance {
                break;
            }
        }
        self.sweeps.len()
    }

    /// Sets B = E on every leaf (and its projections above), forgetting earlier sweeps.
    pub fn reset(&mut self) {
        let gathered = vec![[DVec3::ZERO; MAX_FUNCTIONS]; self.coefficients.len()];
        for r in 0..self.hierarchy.inputs().len() {
            self.push_pull(r, [DVec3::ZERO; MAX_FUNCTIONS], &gathered);
        }
        self.sweeps.clear();
    }

    /// One sweep: gathers `g_q,a = ρ_q Σ_b K_ab b_p,b` along every link, then pushes each node's
    /// gathered light down to its leaves and pulls the projections back up. Returns the largest
    /// change of a leaf's coefficient (any channel).
    ///
    /// A sweep costs `functions²` multiply-adds per link and channel, plus one visit per node.
    pub fn sweep(&mut self) -> f64 {
        let m = self.basis.functions();
        let mut gathered = vec![[DVec3::ZERO; MAX_FUNCTIONS]; self.coefficients.len()];
        // ANCHOR: wavelet_gather
        for (link, k) in self
            .hierarchy
            .links()
            .iter()
            .zip(self.couplings.chunks_exact(m * m))
        {
            let b_p = &self.coefficients[link.source];
            let g_q = &mut gathered[link.receiver];
            for a in 0..m {
                let mut sum = DVec3::ZERO;
                for b in 0..m {
                    sum += k[a * m + b] * b_p[b];
                }
                g_q[a] += sum;
            }
        }
        // ANCHOR_END: wavelet_gather
        let inputs = self.hierarchy.inputs();
        for (g, node) in gathered.iter_mut().zip(self.hierarchy.nodes()) {
            for g_a in &mut g[..m] {
                *g_a *= inputs[node.input].reflectance;
            }
        }
        let old = self.coefficients.clone();
        for r in 0..inputs.len() {
            self.push_pull(r, [DVec3::ZERO; MAX_FUNCTIONS], &gathered);
        }
        let change = self
            .hierarchy
            .nodes()
            .iter()
            .enumerate()
            .filter(|(_, node)| node.children.is_none())
            .flat_map(|(k, _)| (0..m).map(move |a| (k, a)))
            .map(|(k, a)| (self.coefficients[k][a] - old[k][a]).abs().max_element())
            .fold(0.0, f64::max);
        self.sweeps.push(change);
        change
    }

    /// Push-pull: gives node `k` and its subtree their coefficients from the light gathered above.
    fn push_pull(
        &mut self,
        k: usize,
        down: Coefficients,
        gathered: &[Coefficients],
    ) -> Coefficients {
        let m = self.basis.functions();
        let mut down = down;
        for a in 0..m {
            down[a] += gathered[k][a];
        }
        let node = &self.hierarchy.nodes()[k];
        let b = match node.children {
            None => {
                // E is constant over each input patch: only its mean coefficient.
                let mut b = down;
                b[0] = self.hierarchy.inputs()[node.input].emission + down[0];
                b
            }
            Some(children) => {
                let (area, uv_min) = (node.area, node.uv_min);
                let mut b = [DVec3::ZERO; MAX_FUNCTIONS];
                for c in children {
                    let child = &self.hierarchy.nodes()[c];
                    let (share, upper) = (child.area / area, child.uv_min.cmpgt(uv_min));
                    let pulled = self.push_pull(c, self.basis.restrict(&down, upper), gathered);
                    let lifted = self.basis.lift(&pulled, upper);
                    for a in 0..m {
                        b[a] += share * lifted[a];
                    }
                }
                b
            }
        };
        self.coefficients[k] = b;
        b
    }

    /// The hierarchy: nodes, links (with their form factors K_00) and options.
    pub fn hierarchy(&self) -> &Hierarchy {
        &self.hierarchy
    }

    /// The basis.
    pub fn basis(&self) -> Basis {
        self.basis
    }

    /// The number of links.
    pub fn link_count(&self) -> usize {
        self.hierarchy.link_count()
    }

    /// The number of couplings stored and read in every sweep: `functions²` per link.
    pub fn coupling_count(&self) -> usize {
        self.couplings.len()
    }

    /// The couplings K_ab of link `l` (row-major, `functions²` of them).
    pub fn couplings(&self, l: usize) -> &[f64] {
        let m2 = self.basis.functions() * self.basis.functions();
        &self.couplings[l * m2..(l + 1) * m2]
    }

    /// The coefficients of node `k`'s radiosity (the first [`Basis::functions`] of them).
    pub fn coefficients(&self, k: usize) -> &Coefficients {
        &self.coefficients[k]
    }

    /// The largest change of a leaf coefficient in each sweep since the last [`WaveletRadiosity::reset`].
    pub fn sweep_changes(&self) -> &[f64] {
        &self.sweeps
    }

    /// The radiosity of node `k` at `st` ∈ [0, 1]² in its own parameters.
    pub fn radiosity_in(&self, k: usize, st: DVec2) -> DVec3 {
        self.basis.evaluate(&self.coefficients[k], st)
    }

    /// The radiosity B(x) at `point` of input patch `i`: its leaf's functions there.
    pub fn radiosity_at(&self, i: usize, point: DVec3) -> DVec3 {
        let (k, uv) = self.hierarchy.leaf_at(i, point);
        let node = &self.hierarchy.nodes()[k];
        let st = (uv - node.uv_min) / (node.uv_max - node.uv_min);
        self.radiosity_in(k, st)
    }

    /// The area-weighted mean radiosity of input patch `i` (its root's mean coefficient).
    pub fn input_mean(&self, i: usize) -> DVec3 {
        self.coefficients[i][0]
    }
}

/// The couplings K_ab of `link` in `basis` (`functions²` of them, row-major).
///
/// K_00 is the link's form factor. The others are integrals over the
/// same Gauss-Legendre receiver points ([`Hierarchy::link_points`], with
/// their visibility) of φ_a(x) S_b(x), where `S_b(x) = ∫_p G(x, y) φ_b(y) dA_y`
/// comes from Lambert's formula by parts ([`source_integrals`]).
fn couplings_of(
    hierarchy: &Hierarchy,
    link: &Link,
    basis: Basis,
    occluders: Option<&Occluders>,
) -> Vec<f64> {
    let m = basis.functions();
    let mut k = vec![0.0; m * m];
    k[0] = link.form_factor;
    if m == 1 {
        return k;
    }
    let nodes = hierarchy.nodes();
    let (q, p) = (&nodes[link.receiver], &nodes[link.source]);
    for x in hierarchy.link_points(link.receiver, link.source, occluders) {
        let s = source_integrals(x.point, q.normal, p);
        for a in 0..m {
            let phi_a = basis.value(a, x.st);
            for b in 0..m {
                if a + b > 0 {
                    k[a * m + b] += x.weight * phi_a * s[b];
                }
            }
        }
    }
    k
}

/// `S_b(x) = ∫_p G(x, y) φ_b(y) dA_y` for the four linear functions φ_b of source node `p`, seen
/// from `point` with unit `normal` (unoccluded), by parts against Lambert's formula.
///
/// Let `F(σ, τ)` be Lambert's form factor from x to the part [0, σ] × [0, τ]
/// of p (in its parameters s, t): exact, also for nodes that touch. Then
/// G's integral against `L_1(s) = √3 (2s − 1)`, whose derivative is 2√3,
/// is by parts `√3 F(1, 1) − 2√3 ∫_0^1 F(σ, 1) dσ`, and likewise in t and in
/// both:
///
/// ```text
/// S_00 = F(1, 1)
/// S_10 = √3 F(1, 1) − 2√3 ∫ F(σ, 1) dσ          S_01 = √3 F(1, 1) − 2√3 ∫ F(1, τ) dτ
/// S_11 = 3 F(1, 1) − 6 ∫ F(σ, 1) dσ − 6 ∫ F(1, τ) dτ + 12 ∫∫ F(σ, τ) dσ dτ
/// ```
///
/// with the integrals over σ and τ by [`GAUSS_LEGENDRE`]: 16 Lambert
/// evaluations. F is one order smoother than G (its integral), so the rule
/// is exact where G varies linearly over p. Cutting p into cells and
/// weighting each cell's form factor by φ_b at its centre, the obvious
/// alternative, is a midpoint rule in disguise and gets the slopes 1/n² too
/// small with n cells a side (6 % for 4 × 4 cells, the same cost).
///
/// ```
/// use radiosity::hierarchical::{HierarchicalOptions, Hierarchy};
/// use radiosity::wavelet::source_integrals;
/// use radiosity::patch::Patch;
/// use glam::DVec3;
/// // Seen from straight above its centre, a square source has no slope: S_10 = S_01 = S_11 = 0.
/// let square = Patch::new(vec![DVec3::ZERO, DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::Y], DVec3::ONE, DVec3::ZERO);
/// let h = Hierarchy::build(&[square], HierarchicalOptions::default());
/// let s = source_integrals(DVec3::new(0.5, 0.5, 1.0), DVec3::NEG_Z, &h.nodes()[0]);
/// assert!((s[0] - 4.0 * radiosity::form_factor::analytic::point_to_rectangle_corner(0.5, 0.5, 1.0)).abs() < 1e-12);
/// assert!(s[1].abs() < 1e-12 && s[2].abs() < 1e-12 && s[3].abs() < 1e-12);
/// ```
pub fn source_integrals(point: DVec3, normal: DVec3, p: &Node) -> [f64; MAX_FUNCTIONS] {
    // ANCHOR: source_by_parts
    let part = |sigma: f64, tau: f64| {
        let at = |s, t| bilinear(&p.vertices, s, t);
        let corners = [at(0.0, 0.0), at(sigma, 0.0), at(sigma, tau), at(0.0, tau)];
        analytic::point_to_polygon(point, normal, &corners)
    };
    let whole = analytic::point_to_polygon(point, normal, &p.vertices);
    let (mut along_s, mut along_t, mut both) = (0.0, 0.0, 0.0);
    for &(sigma, w_sigma) in &GAUSS_LEGENDRE {
        along_s += w_sigma * part(sigma, 1.0);
        along_t += w_sigma * part(1.0, sigma);
        for &(tau, w_tau) in &GAUSS_LEGENDRE {
            both += w_sigma * w_tau * part(sigma, tau);
        }
    }
    let r3 = 3f64.sqrt();
    [
        whole,
        r3 * whole - 2.0 * r3 * along_s,
        r3 * whole - 2.0 * r3 * along_t,
        3.0 * whole - 6.0 * along_s - 6.0 * along_t + 12.0 * both,
    ]
    // ANCHOR_END: source_by_parts
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::BVec2;

    /// Coefficients with one value per function (the same in every channel).
    fn coefficients(values: [f64; 4]) -> Coefficients {
        values.map(DVec3::splat)
    }

    #[test]
    fn the_linear_functions_are_orthonormal_on_a_node() {
        // 2-point Gauss-Legendre per side is exact for the products (degree ≤ 2 per side).
        let g = [0.5 - 0.5 / 3f64.sqrt(), 0.5 + 0.5 / 3f64.sqrt()];
        for a in 0..4 {
            for b in 0..4 {
                let mut mean = 0.0;
                for s in g {
                    for t in g {
                        let st = DVec2::new(s, t);
                        mean += Basis::Linear.value(a, st) * Basis::Linear.value(b, st) / 4.0;
                    }
                }
                let want = if a == b { 1.0 } else { 0.0 };
                assert!((mean - want).abs() < 1e-14, "<φ_{a}, φ_{b}> = {mean}");
            }
        }
    }

    #[test]
    fn pushing_a_linear_function_to_the_children_loses_nothing() {
        let b = coefficients([0.7, -0.2, 0.3, 0.05]);
        for (upper, offset) in [
            (BVec2::new(false, false), DVec2::new(0.0, 0.0)),
            (BVec2::new(true, false), DVec2::new(0.5, 0.0)),
            (BVec2::new(true, true), DVec2::new(0.5, 0.5)),
            (BVec2::new(false, true), DVec2::new(0.0, 0.5)),
        ] {
            let child = Basis::Linear.restrict(&b, upper);
            for st in [DVec2::ZERO, DVec2::ONE, DVec2::new(0.3, 0.8)] {
                let on_child = Basis::Linear.evaluate(&child, st).x;
                let on_parent = Basis::Linear.evaluate(&b, offset + st / 2.0).x;
                assert!((on_child - on_parent).abs() < 1e-14, "{upper:?} {st}");
            }
        }
    }

    #[test]
    fn pulling_the_pushed_children_back_gives_the_parent() {
        // Σ_c ¼ R_cᵀ R_c = I: the projection of a linear function is itself.
        for basis in Basis::ALL {
            let b = coefficients([0.7, -0.2, 0.3, 0.05]);
            let mut back = [DVec3::ZERO; 4];
            for upper in [
                BVec2::new(false, false),
                BVec2::new(true, false),
                BVec2::new(true, true),
                BVec2::new(false, true),
            ] {
                let lifted = basis.lift(&basis.restrict(&b, upper), upper);
                for a in 0..basis.functions() {
                    back[a] += 0.25 * lifted[a];
                }
            }
            for a in 0..basis.functions() {
                assert!(
                    (back[a] - b[a]).abs().max_element() < 1e-15,
                    "{basis:?} {a}"
                );
            }
        }
    }

    #[test]
    fn the_haar_two_scale_relation_is_the_number_one() {
        let b = coefficients([0.7, 0.0, 0.0, 0.0]);
        let upper = BVec2::new(true, false);
        assert_eq!(Basis::Haar.restrict(&b, upper)[0], b[0]);
        assert_eq!(Basis::Haar.lift(&b, upper)[0], b[0]);
    }
}
