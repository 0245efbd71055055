//! The `occlusion_culling` tool (see `realtime::tools::occlusion_culling` for what it does and prints).
fn main() -> std::process::ExitCode {
    realtime::tools::run(
        std::env::args_os(),
        realtime::tools::occlusion_culling::occlusion_culling,
    )
}
