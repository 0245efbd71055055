//! # Exercise 18
//!
//! One of the chapter's exercises on its later sections, 5.6 (real-time
//! rendering) and 5.7 (non-photorealistic rendering); its statement is not
//! written down here yet.
//!
//! Not done yet: it belongs to section 5.6 or 5.7, which have no crate
//! content yet.
