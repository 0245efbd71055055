//! Triangle strips and fans (5.6.2, Figs. 5.42, 5.43): sending m triangles as m + 2 vertices.
//!
//! Every vertex of a mesh is shared by about six triangles, yet a plain
//! triangle list sends it with each of them: 3m vertices for m triangles.
//! The chapter's compound structures send each new triangle as one vertex:
//!
//! - a **strip** `V1 V2 V3 … Vn` draws the `n − 2` triangles `V_i V_{i+1}
//!   V_{i+2}`, each sharing an edge with the one before; every second one
//!   is read with its first two vertices swapped so that all keep their
//!   winding (the bench's convention: triangle k is `(i_k, i_{k+1},
//!   i_{k+2})` for even k and `(i_{k+1}, i_k, i_{k+2})` for odd k);
//! - a **fan** `V1 V2 … Vn` draws `V1 V_{i+1} V_{i+2}`: every triangle
//!   shares the first vertex, as around a pole;
//! - a lone triangle is a strip of three.
//!
//! So `m` triangles drawn as `k` objects send `m + 2k` vertices: the
//! chapter's example is 1770 triangles in 203 objects, 2176 vertices
//! instead of 5310 ([`CHAPTER_EXAMPLE`]).
//!
//! A strip that cannot continue across its natural edge (the last two
//! vertices) may turn across the other new edge by repeating a vertex, a
//! *swap*: `… x y z` becomes `… x y x z w`, which inserts one degenerate
//! triangle `(x, y, x)` and costs one index instead of the two of a new
//! object. The swap's index is counted in the vertices sent.
//!
//! [`stripify`] is greedy, in the manner of SGI's `tomesh`: start at a
//! triangle with the fewest free neighbours (the ones likely to be left
//! alone otherwise), try a strip in each of its three directions and a fan
//! around each of its three corners, keep the one that sends the fewest
//! vertices per triangle, and repeat.

use shading::mesh::Mesh;
use std::collections::HashMap;

/// A strip or a fan (see the module doc).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum StripKind {
    /// `V1 V2 … Vn`: triangle k is `V_k V_{k+1} V_{k+2}`, every other one read swapped.
    Strip,
    /// `V1 V2 … Vn`: triangle k is `V1 V_{k+2} V_{k+3}` (0-based: `(i_0, i_{k+1}, i_{k+2})`).
    Fan,
}

impl StripKind {
    /// The keyword of the strips file: `strip` or `fan`.
    pub fn keyword(self) -> &'static str {
        match self {
            StripKind::Strip => "strip",
            StripKind::Fan => "fan",
        }
    }
}

/// One object sent to the pipeline: a strip or fan and its vertex indices (into the mesh).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Strip {
    /// Strip or fan.
    pub kind: StripKind,
    /// The vertex indices sent, in order (at least 3).
    pub indices: Vec<u32>,
}

impl Strip {
    /// The triangles it draws, in order, each with its winding; degenerate ones (a swap) left out.
    ///
    /// ```
    /// use realtime::strips::{Strip, StripKind};
    /// let strip = Strip { kind: StripKind::Strip, indices: vec![0, 1, 2, 3, 4] };
    /// assert_eq!(strip.triangles(), vec![[0, 1, 2], [2, 1, 3], [2, 3, 4]]);
    /// let fan = Strip { kind: StripKind::Fan, indices: vec![0, 1, 2, 3] };
    /// assert_eq!(fan.triangles(), vec![[0, 1, 2], [0, 2, 3]]);
    /// let swapped = Strip { kind: StripKind::Strip, indices: vec![0, 1, 0, 2, 3] };
    /// assert_eq!(swapped.triangles(), vec![[0, 1, 2], [0, 2, 3]]); // (0, 1, 0) is the swap
    /// ```
    pub fn triangles(&self) -> Vec<[u32; 3]> {
        let i = &self.indices;
        (0..i.len().saturating_sub(2))
            .map(|k| match self.kind {
                StripKind::Strip if k % 2 == 0 => [i[k], i[k + 1], i[k + 2]],
                StripKind::Strip => [i[k + 1], i[k], i[k + 2]],
                StripKind::Fan => [i[0], i[k + 1], i[k + 2]],
            })
            .filter(|&[a, b, c]| a != b && b != c && c != a)
            .collect()
    }
}

/// A mesh as strips, fans and lone triangles, counted the chapter's way.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Stripification {
    /// The objects, in the order they are sent.
    pub strips: Vec<Strip>,
}

impl Stripification {
    /// The number of objects (strips, fans and lone triangles): `k`.
    pub fn objects(&self) -> usize {
        self.strips.len()
    }

    /// Every index of every object: `m + 2k`, plus one per swap.
    pub fn vertices_sent(&self) -> usize {
        self.strips.iter().map(|s| s.indices.len()).sum()
    }

    /// The triangles drawn, object by object (degenerate swaps left out).
    pub fn triangles(&self) -> Vec<[u32; 3]> {
        self.strips.iter().flat_map(|s| s.triangles()).collect()
    }

    /// The number of swaps (degenerate triangles sent).
    pub fn swaps(&self) -> usize {
        self.strips
            .iter()
            .map(|s| s.indices.len() - 2 - s.triangles().len())
            .sum()
    }

    /// How many objects of each kind: (strips of more than one triangle, fans, lone triangles).
    pub fn kinds(&self) -> (usize, usize, usize) {
        let lone = self.strips.iter().filter(|s| s.indices.len() == 3).count();
        let fans = self
            .strips
            .iter()
            .filter(|s| s.kind == StripKind::Fan && s.indices.len() > 3)
            .count();
        (self.strips.len() - lone - fans, fans, lone)
    }

    /// Vertices sent per triangle drawn (3 for a triangle list, about 1 for one long strip).
    pub fn per_triangle(&self) -> f64 {
        self.vertices_sent() as f64 / self.triangles().len().max(1) as f64
    }
}

/// The chapter's example (5.6.2, Fig. 5.43): 1770 triangles sent as 2176 vertices in 203 objects.
pub const CHAPTER_EXAMPLE: ChapterExample = ChapterExample {
    triangles: 1770,
    vertices_sent: 2176,
    objects: 203,
};

/// The chapter's numbers for a mesh sent as strips: triangles, vertices sent, objects.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ChapterExample {
    /// Triangles drawn, `m`.
    pub triangles: usize,
    /// Vertices sent, `m + 2k`.
    pub vertices_sent: usize,
    /// Objects, `k`.
    pub objects: usize,
}

impl ChapterExample {
    /// Vertices sent against a plain list's `3m`: the chapter's "about 2/5".
    pub fn vertex_ratio(&self) -> f64 {
        self.vertices_sent as f64 / (3 * self.triangles) as f64
    }

    /// Objects against triangles, `k/m`: the chapter's "about 1/9".
    pub fn object_ratio(&self) -> f64 {
        self.objects as f64 / self.triangles as f64
    }

    /// Vertices sent per triangle, `(m + 2k)/m`.
    pub fn per_triangle(&self) -> f64 {
        self.vertices_sent as f64 / self.triangles as f64
    }
}

impl Stripification {
    /// The chapter's three numbers for this stripification.
    pub fn as_chapter_example(&self) -> ChapterExample {
        ChapterExample {
            triangles: self.triangles().len(),
            vertices_sent: self.vertices_sent(),
            objects: self.objects(),
        }
    }
}

/// The neighbour of every triangle across each of its edges, `None` on a boundary or a non-manifold edge.
///
/// Edge `e` of triangle `[a, b, c]` runs from corner `e` to corner `e + 1`;
/// its neighbour is the one triangle with the same edge the other way round.
fn neighbours(mesh: &Mesh) -> Vec<[Option<u32>; 3]> {
    let mut directed: HashMap<(u32, u32), (u32, u32)> = HashMap::new();
    for (t, tri) in mesh.triangles.iter().enumerate() {
        for e in 0..3 {
            let entry = directed
                .entry((tri[e], tri[(e + 1) % 3]))
                .or_insert((t as u32, 0));
            entry.1 += 1;
        }
    }
    mesh.triangles
        .iter()
        .map(|tri| {
            std::array::from_fn(|e| {
                let (a, b) = (tri[e], tri[(e + 1) % 3]);
                match (directed.get(&(b, a)), directed[&(a, b)].1) {
                    (Some(&(n, 1)), 1) => Some(n),
                    _ => None,
                }
            })
        })
        .collect()
}

/// The edge index (0, 1, 2) of `tri` that joins vertices `a` and `b`, in either direction.
fn edge_of(tri: [u32; 3], a: u32, b: u32) -> Option<usize> {
    (0..3).find(|&e| {
        let (p, q) = (tri[e], tri[(e + 1) % 3]);
        (p == a && q == b) || (p == b && q == a)
    })
}

/// The vertex of `tri` that is neither `a` nor `b`.
fn third(tri: [u32; 3], a: u32, b: u32) -> u32 {
    tri.into_iter()
        .find(|&v| v != a && v != b)
        .expect("three distinct vertices")
}

/// The strips maker's state: which triangles are taken.
struct Stripper<'a> {
    triangles: &'a [[u32; 3]],
    neighbours: Vec<[Option<u32>; 3]>,
    taken: Vec<bool>,
    /// Per triangle, the stamp of the trial that tentatively took it (to try several candidates).
    trial: Vec<u32>,
    stamp: u32,
}

impl Stripper<'_> {
    fn free(&self, t: Option<u32>) -> Option<u32> {
        t.filter(|&t| !self.taken[t as usize] && self.trial[t as usize] != self.stamp)
    }

    fn neighbour_across(&self, t: u32, a: u32, b: u32) -> Option<u32> {
        let tri = self.triangles[t as usize];
        edge_of(tri, a, b).and_then(|e| self.free(self.neighbours[t as usize][e]))
    }

    /// Whether a strip that swaps into `next` across edge (x, z) can go on without another swap:
    /// a swap pays (one index instead of the two of a new object) only when the strip goes on.
    fn continues_after_swap(&self, next: u32, x: u32, z: u32) -> bool {
        let w = third(self.triangles[next as usize], x, z);
        // After the swap the sequence ends ... x z w: the natural edge is (z, w).
        self.neighbour_across(next, z, w).is_some()
    }

    /// The strip from `t` leaving first across edge `exit` (0, 1, 2), swapping by `swaps`; and its triangles.
    fn strip_from(&mut self, t: u32, exit: usize, swaps: SwapPolicy) -> (Strip, Vec<u32>) {
        self.stamp += 1;
        let tri = self.triangles[t as usize];
        let mut seq = vec![tri[(exit + 2) % 3], tri[exit], tri[(exit + 1) % 3]];
        let mut used = vec![t];
        self.trial[t as usize] = self.stamp;
        let mut current = t;
        loop {
            let n = seq.len();
            let (x, y, z) = (seq[n - 3], seq[n - 2], seq[n - 1]);
            if let Some(next) = self.neighbour_across(current, y, z) {
                seq.push(third(self.triangles[next as usize], y, z));
                current = next;
            } else if let Some(next) =
                self.neighbour_across(current, x, z)
                    .filter(|&next| match swaps {
                        SwapPolicy::Never => false,
                        SwapPolicy::Always => true,
                        SwapPolicy::WhenTheStripGoesOn => self.continues_after_swap(next, x, z),
                    })
            {
                // A swap: ... x y z -> ... x y x z w.
                seq.pop();
                seq.push(x);
                seq.push(z);
                seq.push(third(self.triangles[next as usize], x, z));
                current = next;
            } else {
                break;
            }
            self.trial[current as usize] = self.stamp;
            used.push(current);
        }
        (
            Strip {
                kind: StripKind::Strip,
                indices: seq,
            },
            used,
        )
    }

    /// The longest fan around corner `c` of `t` through free triangles; and its triangles.
    fn fan_from(&mut self, t: u32, corner: usize) -> (Strip, Vec<u32>) {
        self.stamp += 1;
        let c = self.triangles[t as usize][corner];
        // Rotate a triangle so that c comes first: (c, a, b).
        let at_c = |tri: [u32; 3]| {
            let k = tri.iter().position(|&v| v == c).expect("the fan's centre");
            [tri[k], tri[(k + 1) % 3], tri[(k + 2) % 3]]
        };
        // Back up to the first triangle of the run: the previous one is across edge (c, a).
        let mut first = t;
        self.trial[t as usize] = self.stamp;
        loop {
            let [_, a, _] = at_c(self.triangles[first as usize]);
            match self.neighbour_across(first, c, a) {
                Some(prev) if prev != t => {
                    first = prev;
                    self.trial[prev as usize] = self.stamp;
                }
                _ => break,
            }
        }
        // Then forward across edge (b, c), from `first`.
        self.stamp += 1;
        let [_, a, b] = at_c(self.triangles[first as usize]);
        let mut seq = vec![c, a, b];
        let mut used = vec![first];
        self.trial[first as usize] = self.stamp;
        let mut current = first;
        while let Some(next) = self.neighbour_across(current, *seq.last().expect("3"), c) {
            let [_, _, b] = at_c(self.triangles[next as usize]);
            seq.push(b);
            used.push(next);
            self.trial[next as usize] = self.stamp;
            current = next;
        }
        (
            Strip {
                kind: StripKind::Fan,
                indices: seq,
            },
            used,
        )
    }
}

/// When a strip that cannot go on across its natural edge turns with a swap.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SwapPolicy {
    /// Never: the strip ends (sequential strips, as SGI's `tomesh`).
    Never,
    /// Whenever the other edge leads to a free triangle.
    Always,
    /// Only when the strip can then go on without another swap (two swaps in a row send 2
    /// vertices per triangle, more than a new strip would).
    WhenTheStripGoesOn,
}

/// Which of a start triangle's candidates the greedy stripifier keeps.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Choice {
    /// The one that sends the fewest vertices per triangle (ties: the longer).
    FewestPerTriangle,
    /// The one that covers the most triangles (ties: the fewer vertices).
    Longest,
}

/// The settings of one greedy pass of [`stripify_with`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct StripOptions {
    /// When strips swap (strips without swaps are always candidates too).
    pub swaps: SwapPolicy,
    /// Which candidate is kept.
    pub choice: Choice,
}

impl StripOptions {
    /// The passes [`stripify`] runs, keeping the best.
    pub const ALL: [StripOptions; 6] = [
        StripOptions {
            swaps: SwapPolicy::Never,
            choice: Choice::FewestPerTriangle,
        },
        StripOptions {
            swaps: SwapPolicy::Always,
            choice: Choice::FewestPerTriangle,
        },
        StripOptions {
            swaps: SwapPolicy::WhenTheStripGoesOn,
            choice: Choice::FewestPerTriangle,
        },
        StripOptions {
            swaps: SwapPolicy::Never,
            choice: Choice::Longest,
        },
        StripOptions {
            swaps: SwapPolicy::Always,
            choice: Choice::Longest,
        },
        StripOptions {
            swaps: SwapPolicy::WhenTheStripGoesOn,
            choice: Choice::Longest,
        },
    ];
}

/// The mesh as strips, fans and lone triangles: the best of the greedy passes of
/// [`StripOptions::ALL`] (the one that sends the fewest vertices).
///
/// Every triangle appears exactly once, with its winding. Greedy choices
/// are myopic, and which one pays depends on the mesh (a regular grid like
/// the teapot's wants long sequential strips, the bunny's irregular one
/// wants swaps), so six cheap passes are run and the best kept.
///
/// ```
/// let sphere = shading::sphere::icosphere(2); // 320 triangles
/// let strips = realtime::strips::stripify(&sphere);
/// assert_eq!(strips.triangles().len(), 320);
/// assert!(strips.per_triangle() < 1.5); // a list would send 3
/// ```
pub fn stripify(mesh: &Mesh) -> Stripification {
    StripOptions::ALL
        .iter()
        .map(|&options| stripify_with(mesh, options))
        .min_by_key(|s| s.vertices_sent())
        .unwrap_or_default()
}

/// One greedy pass (see the module doc) with `options`.
pub fn stripify_with(mesh: &Mesh, options: StripOptions) -> Stripification {
    let m = mesh.triangle_count();
    let mut s = Stripper {
        triangles: &mesh.triangles,
        neighbours: neighbours(mesh),
        taken: vec![false; m],
        trial: vec![0; m],
        stamp: 0,
    };
    // Free neighbours per triangle, and buckets of triangles by that number (lazy: an entry is
    // current only if the triangle is free and its count still matches).
    let mut degree: Vec<u8> = s
        .neighbours
        .iter()
        .map(|n| n.iter().filter(|x| x.is_some()).count() as u8)
        .collect();
    let mut buckets: [Vec<u32>; 4] = Default::default();
    for t in (0..m as u32).rev() {
        buckets[degree[t as usize] as usize].push(t);
    }
    let cost = |strip: &Strip, n: usize| strip.indices.len() as f64 / n as f64;
    let better = |new: &(Strip, Vec<u32>), old: &(Strip, Vec<u32>)| {
        let (c_new, c_old) = (cost(&new.0, new.1.len()), cost(&old.0, old.1.len()));
        match options.choice {
            Choice::FewestPerTriangle => {
                c_new < c_old || (c_new == c_old && new.1.len() > old.1.len())
            }
            Choice::Longest => {
                new.1.len() > old.1.len() || (new.1.len() == old.1.len() && c_new < c_old)
            }
        }
    };
    let mut result = Stripification::default();
    loop {
        let mut start = None;
        'find: for (d, bucket) in buckets.iter_mut().enumerate() {
            while let Some(t) = bucket.pop() {
                if !s.taken[t as usize] && degree[t as usize] as usize == d {
                    start = Some(t);
                    break 'find;
                }
            }
        }
        let Some(t) = start else { break };
        // Candidates: a strip leaving across each edge (with and without swaps), a fan
        // around each corner.
        let mut best: Option<(Strip, Vec<u32>)> = None;
        for k in 0..3 {
            let mut candidates = vec![s.strip_from(t, k, SwapPolicy::Never), s.fan_from(t, k)];
            if options.swaps != SwapPolicy::Never {
                candidates.push(s.strip_from(t, k, options.swaps));
            }
            for candidate in candidates {
                if best.as_ref().is_none_or(|b| better(&candidate, b)) {
                    best = Some(candidate);
                }
            }
        }
        let (strip, used) = best.expect("three candidates");
        for &u in &used {
            s.taken[u as usize] = true;
        }
        for &u in &used {
            for n in s.neighbours[u as usize].into_iter().flatten() {
                if !s.taken[n as usize] {
                    degree[n as usize] -= 1;
                    buckets[degree[n as usize] as usize].push(n);
                }
            }
        }
        result.strips.push(strip);
    }
    result
}

/// An error in a strips file: the line (1-based) and what is wrong.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct StripsError {
    /// The 1-based line.
    pub line: usize,
    /// What is wrong.
    pub problem: String,
}

impl std::fmt::Display for StripsError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "line {}: {}", self.line, self.problem)
    }
}

impl std::error::Error for StripsError {}

/// The strips file (the bench's format): one object a line, `strip i j k …` or `fan i j k …`,
/// 1-based indices into the `v` lines of the input OBJ (`file_vertex` maps mesh vertices to
/// them), `#` comments first.
pub fn to_text(strips: &Stripification, file_vertex: &[u32], comment: &str) -> String {
    let mut text = String::new();
    for line in comment.lines() {
        text.push_str("# ");
        text.push_str(line);
        text.push('\n');
    }
    for s in &strips.strips {
        text.push_str(s.kind.keyword());
        for &i in &s.indices {
            text.push(' ');
            text.push_str(&(file_vertex[i as usize] + 1).to_string());
        }
        text.push('\n');
    }
    text
}

/// Reads a strips file back (indices 0-based `v` lines); errors name the line.
///
/// ```
/// let s = realtime::strips::parse("# a comment\nstrip 1 2 3 4\nfan 5 1 2\n").unwrap();
/// assert_eq!(s.objects(), 2);
/// assert_eq!(s.strips[0].indices, vec![0, 1, 2, 3]);
/// assert!(realtime::strips::parse("strip 1 2\n").unwrap_err().to_string().starts_with("line 1:"));
/// ```
pub fn parse(text: &str) -> Result<Stripification, StripsError> {
    let mut result = Stripification::default();
    for (k, line) in text.lines().enumerate() {
        let err = |problem: String| StripsError {
            line: k + 1,
            problem,
        };
        let line = line.split('#').next().unwrap_or("");
        let mut words = line.split_whitespace();
        let Some(keyword) = words.next() else {
            continue;
        };
        let kind = match keyword {
            "strip" => StripKind::Strip,
            "fan" => StripKind::Fan,
            other => return Err(err(format!("`{other}` is not `strip` or `fan`"))),
        };
        let indices = words
            .map(|w| match w.parse::<u32>() {
                Ok(i) if i >= 1 => Ok(i - 1),
                _ => Err(err(format!("`{w}` is not an index (counted from 1)"))),
            })
            .collect::<Result<Vec<u32>, _>>()?;
        if indices.len() < 3 {
            return Err(err(format!(
                "a {keyword} needs at least 3 vertices, found {}",
                indices.len()
            )));
        }
        result.strips.push(Strip { kind, indices });
    }
    Ok(result)
}

/// A triangle turned so that its smallest index comes first, keeping its winding.
pub fn canonical(t: [u32; 3]) -> [u32; 3] {
    let k = (0..3).min_by_key(|&k| t[k]).expect("three");
    [t[k], t[(k + 1) % 3], t[(k + 2) % 3]]
}

/// Whether `strips` draw exactly the triangles of `triangles`, each once and with its winding.
pub fn draws_exactly(strips: &Stripification, triangles: &[[u32; 3]]) -> bool {
    let mut drawn: Vec<[u32; 3]> = strips.triangles().into_iter().map(canonical).collect();
    let mut wanted: Vec<[u32; 3]> = triangles.iter().copied().map(canonical).collect();
    drawn.sort_unstable();
    wanted.sort_unstable();
    drawn == wanted
}
