//! The `vertex_cache` tool (see `realtime::tools::vertex_cache` for what it does and prints).
fn main() -> std::process::ExitCode {
    realtime::tools::run(
        std::env::args_os(),
        realtime::tools::vertex_cache::vertex_cache,
    )
}
