//! The `simplify` tool (see `realtime::tools::simplify` for what it does and prints).
fn main() -> std::process::ExitCode {
    realtime::tools::run(std::env::args_os(), realtime::tools::simplify::simplify)
}
