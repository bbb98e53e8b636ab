//! Helpers shared by the end-to-end tests of the `ladder` binary.
// Each test binary that includes this module uses some of its helpers.
#![allow(dead_code)]

use std::process::Command;

/// Runs the binary with `args`: exit code (-1 if killed), stdout, stderr.
pub fn ladder(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_ladder"))
        .args(args)
        .output()
        .expect("the binary runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// An empty scratch directory `ladder-TEST-NAME-PID` in the system's
/// temporary directory (removed first if a previous run left it).
pub fn scratch(test: &str, name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("ladder-{test}-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}
