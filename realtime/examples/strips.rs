//! The `strips` tool (see `realtime::tools::strips` for what it does and prints).
fn main() -> std::process::ExitCode {
    realtime::tools::run(std::env::args_os(), realtime::tools::strips::strips)
}
