//! Helpers shared by the end-to-end tests of the `ladder` binary.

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
