//! The `view_interpolation` tool (see `realtime::tools::view_interpolation` for what it does and prints).
fn main() -> std::process::ExitCode {
    realtime::tools::run(
        std::env::args_os(),
        realtime::tools::view_interpolation::view_interpolation,
    )
}
