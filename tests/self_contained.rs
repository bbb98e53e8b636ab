//! The repository stands on its own: a clone of it, alone in an empty
//! directory, lists and runs every shipped scenario, and no tracked file
//! names a path outside the repository.
//!
//! Regression test for "`ladder scenarios` fails on a fresh clone": two
//! shipped scenarios read their Moving AI map from a `shared/movingai`
//! directory two levels up, which exists only beside the development
//! checkout.

use std::path::{Path, PathBuf};
use std::process::Command;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn git(dir: &Path, args: &[&str]) -> String {
    let out = Command::new("git")
        .current_dir(dir)
        .args(args)
        .output()
        .expect("git runs (the tests need a git checkout)");
    assert!(
        out.status.success(),
        "git {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// A fresh, empty temporary directory.
fn empty_dir(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("ladder-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Runs the binary in `cwd` with no override of the data directory.
fn ladder_in(cwd: &Path, args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_ladder"))
        .current_dir(cwd)
        .env_remove("LADDER_MOVINGAI_DIR")
        .args(args)
        .output()
        .expect("the binary runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn no_tracked_file_names_a_path_outside_the_repository() {
    let files = git(root(), &["ls-files"]);
    let mut offenders = Vec::new();
    for f in files.lines() {
        if f == "Cargo.lock" || f == "tests/self_contained.rs" {
            continue;
        }
        // Spelled in two parts, so that this file does not name it.
        let outside = ["..", "/shared"].concat();
        let Ok(text) = std::fs::read_to_string(root().join(f)) else {
            continue; // binary files
        };
        for (i, line) in text.lines().enumerate() {
            if line.contains(&outside) || line.contains("/work/") {
                offenders.push(format!("{f}:{}: {line}", i + 1));
            }
        }
    }
    assert!(offenders.is_empty(), "{}", offenders.join("\n"));
}

#[test]
fn a_clone_alone_lists_and_runs_every_shipped_scenario() {
    let empty = empty_dir("clone");
    let clone = empty.join("ladder");
    git(
        &empty,
        &["clone", "--quiet", root().to_str().unwrap(), "ladder"],
    );
    assert!(
        !empty.join("shared").exists() && !empty.join("..").join("shared").join("ladder").exists()
    );

    // The built-in scenarios (maps embedded in the binary), from inside the clone.
    let (code, out, err) = ladder_in(&clone, &["scenarios"]);
    assert_eq!(code, 0, "{err}");
    assert!(err.is_empty(), "{err}");
    for (name, _) in ladder::scenario::file::BUILTIN {
        assert!(out.contains(name), "{name} not listed:\n{out}");
    }

    // Every scenario file of the clone, by path: map paths resolve inside the clone.
    let mut files: Vec<PathBuf> = std::fs::read_dir(clone.join("scenarios"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml" || e == "json"))
        .collect();
    files.sort();
    assert!(files.len() >= ladder::scenario::file::BUILTIN.len());
    for f in &files {
        let (code, out, err) = ladder_in(
            &empty,
            &[
                "run",
                f.to_str().unwrap(),
                "--policy",
                "greedy",
                "--step-limit",
                "3",
                "--json",
            ],
        );
        assert_eq!(code, 0, "{}: {err}", f.display());
        assert!(out.contains("\"outcome\""), "{}: {out}", f.display());
    }

    // One map scenario runs a real policy to its end from the clone.
    let room = clone.join("scenarios/den312d-room.toml");
    let (code, out, err) = ladder_in(
        &clone,
        &["run", room.to_str().unwrap(), "--policy", "alg1", "--json"],
    );
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("\"outcome\": \"reached\""), "{out}");
    let _ = std::fs::remove_dir_all(&empty);
}

/// The library compiles no command-line crates: without the default `cli`
/// feature its normal dependency tree has no clap, indicatif or anyhow.
#[test]
fn the_library_without_the_cli_feature_depends_on_no_cli_crate() {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let out = std::process::Command::new(cargo)
        .args([
            "tree",
            "--offline",
            "-e",
            "normal",
            "-p",
            "ladder",
            "--no-default-features",
            "--prefix",
            "none",
        ])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let tree = String::from_utf8_lossy(&out.stdout);
    assert!(tree.lines().any(|l| l.starts_with("ladder ")), "{tree}");
    for name in ["clap ", "indicatif ", "anyhow "] {
        assert!(
            !tree.lines().any(|l| l.starts_with(name)),
            "{name}in the library's tree:\n{tree}"
        );
    }
}
