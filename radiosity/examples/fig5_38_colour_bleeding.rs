//! Fig. 5.38: colour bleeding in the Cornell box: direct light, all the light, and the difference.
//!
//! The same box, patches, hemicube form factors and solve as
//! `fig5_36_cornell_box` (45 mm patches,
//! N = 64), all Gouraud-shaded from the file's camera:
//!
//! - left, the light that comes straight from the lamp: `B = E + ρ·F·E`,
//!   which is one `Jacobi` sweep from B = E (one bounce). Every white
//!   surface has the lamp's colour, shadows are black, and nothing is red
//!   or green but the two walls themselves;
//! - middle, the full radiosity solution `(I − ρF) B = E`;
//! - right, the difference, the light that arrived after at least one
//!   diffuse reflection off another surface, four times brighter. The floor,
//!   ceiling and blocks are red next to the red wall (left, +x in the data)
//!   and green next to the green wall: that is colour bleeding.
//!
//! `cargo run --release -p radiosity --example fig5_38_colour_bleeding`
//! writes `out/radiosity/fig5_38_colour_bleeding.png`; the floor's red/green
//! ratio next to each wall, direct and full, is in the measured sentence.

fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&radiosity::figures::fig5_38_colour_bleeding::FIGURE)
}
