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
//!
//! For instructors, the `starter` binary writes a copy of the workspace with
//! the answers of chosen exercises taken out and every test kept, and the
//! `check` binary prints, in that copy or here, which exercises pass
//! ([`starter`] has the marker convention that says what is answer):
//!
//! ```text
//! cargo run -p exercises --bin starter -- --output ../ex7-10 --exercises 7-10
//! cargo run -p exercises --bin check
//! ```

pub mod figures;
pub mod gallery;
pub mod gallery_html;
pub mod starter;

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
