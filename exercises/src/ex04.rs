//! # Exercise 4: scan-line interpolation depends on orientation
//!
//! The chapter asks to show that interpolating a value across a polygon
//! bilinearly along scan lines (first down the edges, then across each
//! span) is not invariant under rotation: for a polygon with more than three
//! vertices, the same polygon turned on the screen is shaded differently,
//! because which edges bound each span changes with the orientation.
//!
//! Not done yet: see issue #3.
