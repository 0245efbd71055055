//! # Lalonde and Dawson's square root by table lookup
//!
//! The chapter, after Eq. (5.5) `cos α = (N·L)/(√(N·N)·√(L·L))`, points to
//! Lalonde's fast square root with its C source: Lalonde and Dawson, "A
//! high speed, low precision square root", *Graphics Gems* (1990). It looks
//! the answer up. Write a positive float as `x = 2^e · m`, `m ∈ [1, 2)`:
//!
//! ```text
//! e even:  √x = 2^(e/2)       · √m        √m  ∈ [1, √2)
//! e odd:   √x = 2^((e−1)/2)   · √(2m)     √2m ∈ [√2, 2)
//! ```
//!
//! The new exponent is a shift, `⌊e/2⌋`; the new mantissa depends only on
//! the parity of `e` and on `m`, and a table indexed by the parity and the
//! top `p` bits of `m` holds it: `2^(p+1)` entries, each already a mantissa
//! in `[1, 2)`, so the result is one OR of the entry and the new exponent.
//! The published code has `p = 7` (a 256-entry table) and, like its table,
//! keeps only 7 bits of the result.
//!
//! **The error**, the same for every normal float because scaling `x` by 4
//! only moves the exponent (so [`max_relative_error`](crate::fast_sqrt::max_relative_error)
//! over `[1, 4)` measures it exhaustively): each table entry stands for a
//! cell `[a, a(1 + w))` of inputs whose relative width is `w ≤ 2^−p`.
//!
//! - [`SqrtTable::graphics_gems`], as published: the entry is `√a` of the
//!   cell's lower end, truncated to `p` bits. Both truncations err low, so
//!   the error is at most `1 − (1 − 2^−p)/√(1 + 2^−p) ≈ 1.5 · 2^−p`
//!   ([`SqrtTable::graphics_gems_error_bound`]): 1.17 % for `p = 7`.
//! - [`SqrtTable::new`], the remedy at the same table size: the entry is
//!   the value that makes the relative errors at both ends of the cell
//!   equal, `2√a√b/(√a + √b)` with `b = a(1 + w)`, kept to all 23 bits.
//!   Then the error is `(√(1+2^−p) − 1)/(√(1+2^−p) + 1) ≈ 2^−p/4`
//!   ([`SqrtTable::error_bound`]), six times smaller: 0.19 % for `p = 7`.
//!
//! Each bit of `p` halves the error and doubles the table; a Newton step of
//! [`crate::fast_sqrt`] squares the error for a few multiplications. The
//! chart `chart_sqrt` puts both on one chart of error against time, and
//! `tests/sqrt_table.rs` holds every table size to its bound.

/// A square root by table lookup (module doc): `2^(p+1)` mantissas indexed
/// by the exponent's parity and the top `p` mantissa bits.
///
/// ```
/// use lighting::sqrt_table::SqrtTable;
/// let table = SqrtTable::new(7);
/// assert_eq!(table.len(), 256);
/// let s = table.sqrt(2.0);
/// assert!((s - 2f32.sqrt()).abs() <= 2f32.sqrt() * SqrtTable::error_bound(7) as f32);
/// assert_eq!(table.sqrt(0.0), 0.0);
/// ```
#[doc(alias = "Lalonde")]
#[doc(alias = "Graphics Gems")]
#[derive(Clone, Debug, PartialEq)]
pub struct SqrtTable {
    bits: u32,
    /// Entry `(parity << p) | top p bits of m`: the 23 mantissa bits of the result.
    mantissas: Vec<u32>,
}

/// The largest number of mantissa bits a table may be indexed by (a table of 2²⁴ entries, 64 MiB).
pub const MAX_TABLE_BITS: u32 = 23;

impl SqrtTable {
    /// The table indexed by `bits` mantissa bits whose entries minimise the
    /// maximum relative error of their cell, to all 23 bits (module doc).
    ///
    /// # Panics
    /// If `bits > MAX_TABLE_BITS`.
    pub fn new(bits: u32) -> SqrtTable {
        SqrtTable::build(bits, |a, b| {
            let (sa, sb) = (a.sqrt(), b.sqrt());
            2.0 * sa * sb / (sa + sb)
        })
    }

    /// The table as Lalonde and Dawson published it: each entry is the square
    /// root of its cell's lower end, truncated to `bits` mantissa bits
    /// (`bits = 7` is their 256-entry table).
    ///
    /// # Panics
    /// If `bits > MAX_TABLE_BITS`.
    pub fn graphics_gems(bits: u32) -> SqrtTable {
        let mut table = SqrtTable::build(bits, |a, _| a.sqrt());
        let dropped = 23 - bits;
        for m in &mut table.mantissas {
            *m = (*m >> dropped) << dropped;
        }
        table
    }

    // ANCHOR: build
    /// Fills the table with `entry(a, b)` for each cell `[a, b)` of `[1, 4)`.
    fn build(bits: u32, entry: impl Fn(f64, f64) -> f64) -> SqrtTable {
        assert!(
            bits <= MAX_TABLE_BITS,
            "at most {MAX_TABLE_BITS} bits: {bits}"
        );
        let cells = 1u32 << bits;
        let mantissas = (0..2 * cells)
            .map(|index| {
                // Parity 0 (even exponent) covers [1, 2), parity 1 covers [2, 4).
                let scale = if index >= cells { 2.0 } else { 1.0 };
                let k = f64::from(index % cells);
                let width = 1.0 / f64::from(cells);
                let (a, b) = (scale * (1.0 + k * width), scale * (1.0 + (k + 1.0) * width));
                // A square root in [1, 2): keep its 23 mantissa bits, rounded.
                (entry(a, b) as f32).to_bits() & 0x007F_FFFF
            })
            .collect();
        SqrtTable { bits, mantissas }
    }
    // ANCHOR_END: build

    /// The number of mantissa bits `p` that index the table.
    pub fn bits(&self) -> u32 {
        self.bits
    }

    /// The number of entries, `2^(p+1)`.
    pub fn len(&self) -> usize {
        self.mantissas.len()
    }

    /// Whether the table has no entries (never: even `p = 0` has two).
    pub fn is_empty(&self) -> bool {
        self.mantissas.is_empty()
    }

    /// The bound on the relative error of [`SqrtTable::new`]`(bits)`:
    /// `(√(1+2^−p) − 1)/(√(1+2^−p) + 1) + 2^−24` (the last term for rounding
    /// the entry to `f32`). Attained to within 1 % for every `p` up to 16 (tested).
    pub fn error_bound(bits: u32) -> f64 {
        let r = (1.0 + 0.5f64.powi(bits as i32)).sqrt();
        (r - 1.0) / (r + 1.0) + 0.5f64.powi(24)
    }

    /// The bound on the relative error of [`SqrtTable::graphics_gems`]`(bits)`:
    /// `1 − (1 − 2^−p)/√(1 + 2^−p)`.
    pub fn graphics_gems_error_bound(bits: u32) -> f64 {
        let w = 0.5f64.powi(bits as i32);
        1.0 - (1.0 - w) / (1.0 + w).sqrt()
    }

    // ANCHOR: table_sqrt
    /// `√x` by one table lookup, for positive normal `x` (module doc).
    ///
    /// `x = ±0` gives `+0` (one branch, as in the published code). What it
    /// does elsewhere, without checks (tested): negative `x` gives `√|x|`,
    /// subnormal `x` a wrong but finite value, `∞` and NaN finite numbers
    /// near `1.8e19`.
    #[inline]
    pub fn sqrt(&self, x: f32) -> f32 {
        let bits = x.to_bits() & 0x7FFF_FFFF; // the sign bit is ignored
        if bits == 0 {
            return 0.0;
        }
        let biased = (bits >> 23) as i32; // e + 127
        let e = biased - 127;
        // e odd ⇔ biased exponent even: the second half of the table.
        let parity = (e & 1) as u32;
        let index = (parity << self.bits) | ((bits & 0x007F_FFFF) >> (23 - self.bits));
        let exponent = ((e >> 1) + 127) as u32; // ⌊e/2⌋, arithmetic shift
        f32::from_bits((exponent << 23) | self.mantissas[index as usize])
    }
    // ANCHOR_END: table_sqrt
}
