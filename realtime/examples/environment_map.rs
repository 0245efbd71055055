//! The `environment_map` tool (see `realtime::tools::environment_map` for what it does and prints).
fn main() -> std::process::ExitCode {
    realtime::tools::run(
        std::env::args_os(),
        realtime::tools::environment_map::environment_map,
    )
}
