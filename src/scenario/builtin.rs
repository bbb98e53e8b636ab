//! The built-in scenarios: the shipped scenario files and the maps they
//! use, embedded in the binary, the corridor of any ladder length
//! (`corridor-L`), and the lookup of a command-line argument as a built-in
//! name or a file.

use super::file::{RunDefaults, Scenario, load, parse_spec};
use crate::error::FileError;
use crate::model::ModelError;
use std::path::{Path, PathBuf};

/// The shipped scenarios, embedded in the binary: (name, file text).
pub const BUILTIN: &[(&str, &str)] = &[
    ("fig3-L200", include_str!("../../scenarios/fig3-L200.toml")),
    ("fig3-L400", include_str!("../../scenarios/fig3-L400.toml")),
    ("fig4-L200", include_str!("../../scenarios/fig4-L200.toml")),
    ("fig4-L400", include_str!("../../scenarios/fig4-L400.toml")),
    ("fig6", include_str!("../../scenarios/fig6.toml")),
    ("fig8", include_str!("../../scenarios/fig8.toml")),
    (
        "fig8-rotate",
        include_str!("../../scenarios/fig8-rotate.toml"),
    ),
    (
        "corridor-460",
        include_str!("../../scenarios/corridor-460.toml"),
    ),
    (
        "corridor-460-past",
        include_str!("../../scenarios/corridor-460-past.toml"),
    ),
    (
        "den312d-room",
        include_str!("../../scenarios/den312d-room.toml"),
    ),
    (
        "den312d-passage",
        include_str!("../../scenarios/den312d-passage.toml"),
    ),
    (
        "den520d-crossing",
        include_str!("../../scenarios/den520d-crossing.toml"),
    ),
    (
        "brc202d-crossing",
        include_str!("../../scenarios/brc202d-crossing.toml"),
    ),
];

/// The Moving AI maps the shipped scenarios use, embedded in the binary:
/// (path relative to the repository, file text). A built-in scenario reads
/// its map from here, so `ladder run den312d-room` needs no file on disk.
pub const BUILTIN_MAPS: &[(&str, &str)] = &[
    (
        "data/movingai/maps/den312d.map",
        include_str!("../../data/movingai/maps/den312d.map"),
    ),
    (
        "data/movingai-large/maps/den520d.map",
        include_str!("../../data/movingai-large/maps/den520d.map"),
    ),
    (
        "data/movingai-large/maps/brc202d.map",
        include_str!("../../data/movingai-large/maps/brc202d.map"),
    ),
];

/// The directory of the shipped scenario files (map paths are relative to it).
pub fn builtin_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios")
}

/// The embedded text of a map that a built-in scenario names (its path
/// resolved against [`builtin_dir`]); an error naming the path otherwise.
fn builtin_map(path: &Path) -> std::io::Result<String> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    // `scenarios/../data/...`: drop the `..` lexically, then look it up.
    let mut parts: Vec<std::path::Component<'_>> = Vec::new();
    for c in path.strip_prefix(root).unwrap_or(path).components() {
        match c {
            std::path::Component::ParentDir => {
                parts.pop();
            }
            std::path::Component::CurDir => {}
            other => parts.push(other),
        }
    }
    let rel: PathBuf = parts.iter().collect();
    BUILTIN_MAPS
        .iter()
        .find(|(p, _)| Path::new(p) == rel)
        .map(|(_, text)| (*text).to_string())
        .ok_or_else(|| {
            std::io::Error::new(
                std::io::ErrorKind::NotFound,
                format!(
                    "{} is not among the maps embedded for the built-in scenarios",
                    rel.display()
                ),
            )
        })
}

/// Loads a built-in scenario by name.
///
/// ```
/// let s = ladder::scenario::file::builtin("fig8").unwrap().unwrap();
/// assert_eq!(s.instance.pair.ladder_length, 100.0);
/// assert!(ladder::scenario::file::builtin("nowhere").is_none());
/// ```
pub fn builtin(name: &str) -> Option<Result<Scenario, FileError>> {
    let (n, text) = BUILTIN.iter().find(|(n, _)| *n == name)?;
    let file = builtin_dir().join(format!("{n}.toml"));
    Some(parse_spec(text, &file).and_then(|spec| spec.into_scenario_with(&file, &builtin_map)))
}

/// The corridor of paper Sec. 4 with ladder length `l` (`corridor-L` on the
/// command line), as the search comparison runs it: both robots of speed 1
/// starting and ending on the middle line (A in front), and a right leg of
/// `l + 150` (the Sec. 4 study's is 900), so that the goal lies just past
/// the corner for both robots: the comparison is about the corner, not the
/// straight. `corridor-460.toml` is the same for 460 (tested); the study's
/// own corridors are [`crate::paper::sec4::corridor_setup`]'s.
///
/// ```
/// let s = ladder::scenario::file::corridor(430.0).unwrap();
/// assert_eq!(s.name, "corridor-430");
/// assert!(s.instance.validate().is_ok());
/// let e = ladder::scenario::file::corridor(600.0).unwrap_err();
/// assert!(e.to_string().starts_with("corridor-600: ladder:"), "{e}");
/// ```
pub fn corridor(l: f64) -> Result<Scenario, FileError> {
    use crate::model::Robot;
    use crate::scenario::corridor::{Corridor, PathChoice};
    let name = format!("corridor-{l}");
    let instance = Corridor {
        right_leg: l + 150.0,
        ..Corridor::default()
    }
    .instance(
        (Robot::default(), PathChoice::Middle),
        (Robot::default(), PathChoice::Middle),
        &Default::default(),
        l,
    )
    .and_then(|i| {
        i.validate().map(|()| i).map_err(|e| match e {
            crate::sim::SimError::Model(m) => m,
            other => ModelError::Invalid {
                field: other.to_string(),
                expected: "a ladder that fits the corridor",
                value: l,
            },
        })
    })
    .map_err(|e| FileError::field(&name, "ladder", e.to_string()))?;
    Ok(Scenario {
        name: name.clone(),
        description: Some(format!(
            "Paper Sec. 4: the corridor's corner, ladder {l} (the search comparison's corridor)"
        )),
        source: PathBuf::from(name),
        instance,
        run: RunDefaults {
            policy: Some("lss-lrta:budget=64".into()),
            step_limit: Some(4000),
            ..RunDefaults::default()
        },
        finish_region: None,
    })
}

/// A scenario by name alone, with no file read: a built-in name
/// ([`BUILTIN`]) or `corridor-L`. The experiments load their scenes this
/// way, so that each scene has one source, its file in `scenarios/`.
///
/// ```
/// use ladder::scenario::file::named;
/// let fig8 = named("fig8").unwrap();
/// assert_eq!(fig8.instance.world.obstacles.len(), 1);
/// assert_eq!(named("corridor-500").unwrap().instance.pair.ladder_length, 500.0);
/// let e = named("fig9").unwrap_err();
/// assert!(e.to_string().contains("unknown scenario `fig9`"), "{e}");
/// ```
pub fn named(name: &str) -> Result<Scenario, FileError> {
    by_name(name).unwrap_or_else(|| {
        Err(FileError::field(
            name,
            "name",
            format!(
                "unknown scenario `{name}`; expected one of {} or corridor-L",
                builtin_names()
            ),
        ))
    })
}

/// A built-in name or `corridor-L`, if `name` is one.
fn by_name(name: &str) -> Option<Result<Scenario, FileError>> {
    builtin(name).or_else(|| {
        name.strip_prefix("corridor-")
            .and_then(|l| l.parse::<f64>().ok())
            .map(corridor)
    })
}

/// The built-in scenarios' names, comma-separated, for messages.
///
/// ```
/// assert!(ladder::scenario::file::builtin_names().starts_with("fig3-L200, fig3-L400"));
/// ```
pub fn builtin_names() -> String {
    BUILTIN
        .iter()
        .map(|(n, _)| *n)
        .collect::<Vec<_>>()
        .join(", ")
}

/// A scenario given on the command line: a file path, a built-in name, or
/// `corridor-L` for the corridor with ladder length L.
pub fn resolve(arg: &str) -> Result<Scenario, FileError> {
    let path = Path::new(arg);
    if !path.exists() {
        if let Some(s) = by_name(arg) {
            return s;
        }
        // A bare word that is no file: a mistyped name, most likely.
        if !arg.contains(['/', '\\']) && !arg.ends_with(".toml") && !arg.ends_with(".json") {
            return Err(FileError::file(
                arg,
                format!(
                    "not a scenario file or a built-in scenario; expected a path to a TOML or JSON file, corridor-L, or one of {}",
                    builtin_names()
                ),
            ));
        }
    }
    load(path)
}
