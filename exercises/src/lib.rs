//! # The chapter's exercises, answered
//!
//! One module per problem, `ex01` ... `ex20`. Each module's doc states the
//! problem and works out the answer; its `#[cfg(test)]` module is the answer
//! key, run by `cargo test -p exercises`. The answers use the section crates'
//! public API, so they double as examples of it. Problems whose section is not
//! written yet say so in their doc and hold no code.
//!
//! The crate also holds the gallery (`src/bin/gallery.rs`), which renders every
//! figure and chart of the workspace into `out/` with an `out/index.html`:
//!
//! ```text
//! cargo run --release -p exercises --bin gallery
//! ```

pub mod figures;
pub mod gallery;

pub mod ex01;
pub mod ex02;
pub mod ex03;
pub mod ex04;
pub mod ex05;
pub mod ex06;
pub mod ex07;
pub mod ex08;
pub mod ex09;
pub mod ex10;
pub mod ex11;
pub mod ex12;
pub mod ex13;
pub mod ex14;
pub mod ex15;
pub mod ex16;
pub mod ex17;
pub mod ex18;
pub mod ex19;
pub mod ex20;
