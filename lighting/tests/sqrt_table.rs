//! Lalonde and Dawson's table-lookup square root against its error bounds,
//! exhaustively over the 2²⁴ floats of `[1, 4)` (which covers every
//! positive normal float: scaling by 4 only moves the exponent, checked
//! below), for several table sizes; the published table beside the remedy.

use lighting::fast_sqrt::max_relative_error;
use lighting::sqrt_table::SqrtTable;

fn measured(table: &SqrtTable) -> f64 {
    max_relative_error(|x| table.sqrt(x), f64::sqrt)
}

/// Asserts that the table of `bits` index bits has `2^(bits+1)` entries and
/// a measured error at most `bound`, and at least `tightness·bound` (the
/// bound is not loose).
fn assert_meets_bound(table: &SqrtTable, bits: u32, bound: f64, tightness: f64) {
    assert_eq!(table.len(), 2 << bits);
    let e = measured(table);
    assert!(e <= bound, "{bits} bits: {e:e} > {bound:e}");
    assert!(
        e >= tightness * bound,
        "{bits} bits: bound {bound:e} is loose, measured {e:e}"
    );
}

#[test]
fn the_minimax_table_meets_its_bound_to_within_one_percent_for_every_size() {
    for bits in [0u32, 4, 7, 10, 13, 16] {
        let bound = SqrtTable::error_bound(bits);
        assert_meets_bound(&SqrtTable::new(bits), bits, bound, 0.99);
    }
}

#[test]
fn the_published_table_meets_its_bound_for_every_size() {
    // Measured: 8.23e-2 (4 bits), 1.152e-2 (7 bits, the 256 entries of
    // Graphics Gems), 1.462e-3 (10), 1.829e-4 (13).
    for bits in [4u32, 7, 10, 13] {
        let bound = SqrtTable::graphics_gems_error_bound(bits);
        assert_meets_bound(&SqrtTable::graphics_gems(bits), bits, bound, 0.9);
    }
}

#[test]
fn the_minimax_entries_are_more_than_five_times_better_than_the_published_ones_at_the_same_size() {
    // The published table errs low twice (lower end of the cell, truncated
    // result): about 1.5·2⁻ᵖ. Centring each entry and keeping all 23 bits: 2⁻ᵖ/4.
    for bits in [4u32, 7, 10, 13] {
        let gems = measured(&SqrtTable::graphics_gems(bits));
        let minimax = measured(&SqrtTable::new(bits));
        assert!(gems > 5.4 * minimax, "{bits} bits: {gems:e} vs {minimax:e}");
    }
}

#[test]
fn each_bit_of_the_index_halves_the_error_and_doubles_the_table() {
    let errors = [4u32, 7, 10, 13].map(|bits| measured(&SqrtTable::new(bits)));
    for pair in errors.windows(2) {
        // Three bits: an eighth.
        assert!((pair[0] / pair[1] / 8.0 - 1.0).abs() < 0.05, "{errors:?}");
    }
}

#[test]
fn the_published_table_always_errs_low_and_the_minimax_one_both_ways() {
    let (gems, minimax) = (SqrtTable::graphics_gems(7), SqrtTable::new(7));
    let (mut low, mut high) = (0, 0);
    for bits in (1.0f32.to_bits()..4.0f32.to_bits()).step_by(997) {
        let x = f32::from_bits(bits);
        let exact = f64::from(x).sqrt();
        assert!(f64::from(gems.sqrt(x)) <= exact, "{x}");
        if f64::from(minimax.sqrt(x)) < exact {
            low += 1;
        } else {
            high += 1;
        }
    }
    assert!(low > 1000 && high > 1000, "{low} low, {high} high");
}

#[test]
fn scaling_x_by_four_exactly_doubles_the_table_square_root() {
    let table = SqrtTable::new(10);
    for bits in (1.0f32.to_bits()..4.0f32.to_bits()).step_by(9973) {
        let x = f32::from_bits(bits);
        for k in -30..30 {
            assert_eq!(
                table.sqrt(x * 4f32.powi(k)),
                table.sqrt(x) * 2f32.powi(k),
                "x = {x}, 4^{k}"
            );
        }
    }
}

#[test]
fn zero_gives_zero_and_the_rest_gives_the_documented_results() {
    let table = SqrtTable::new(7);
    assert_eq!(table.sqrt(0.0).to_bits(), 0.0f32.to_bits());
    assert_eq!(table.sqrt(-0.0).to_bits(), 0.0f32.to_bits());
    // The sign bit is ignored: √|x|.
    assert_eq!(table.sqrt(-9.0), table.sqrt(9.0));
    // Infinity and NaN have the largest exponent: a finite 2⁶⁴-ish result.
    for x in [f32::INFINITY, f32::NAN] {
        let s = table.sqrt(x);
        assert!(s.is_finite() && (1.8e19..3.7e19).contains(&s), "{x}: {s}");
    }
    // Subnormals read as if their exponent were the smallest normal one: far off.
    let x = f32::from_bits(1000);
    let relative = (f64::from(table.sqrt(x)) - f64::from(x).sqrt()).abs() / f64::from(x).sqrt();
    assert!(relative > 0.5, "{relative}");
}
