//! Parsers for the Moving AI grid benchmark formats (`.map` and `.scen`,
//! <https://movingai.com/benchmarks/formats.html>), with errors that name
//! the file, the line and what was expected.
//!
//! A map becomes a [`heuristics::OccupancyGrid`]: `.`, `G` and `S` are
//! passable; `@`, `O`, `T` and `W` are blocked. Cell `(x, y)` is column `x`
//! of row `y` (row 0 is the first row of the file), as in the scenario
//! files.

use crate::error::FileError;
use std::path::{Path, PathBuf};

use heuristics::OccupancyGrid;

/// One row of a scenario file: a start, a goal and the optimal cost.
///
/// # Example
///
/// ```
/// use ladder::scenario::movingai::parse_scen;
/// let rows = parse_scen("version 1\n0\tmaps/dao/arena.map\t49\t49\t1\t11\t1\t12\t1\n", "a.scen".as_ref()).unwrap();
/// assert_eq!(rows[0].map_basename(), "arena.map");
/// assert_eq!((rows[0].start, rows[0].goal, rows[0].optimal), ((1, 11), (1, 12), 1.0));
/// ```
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct ScenarioRow {
    /// The bucket (the Moving AI files use `floor(optimal / 4)`).
    pub bucket: u32,
    /// The map as the file names it (a path or a bare name).
    pub map: String,
    /// The map width the row was made for.
    pub width: usize,
    /// The map height the row was made for.
    pub height: usize,
    /// Start cell `(x, y)`.
    pub start: (usize, usize),
    /// Goal cell `(x, y)`.
    pub goal: (usize, usize),
    /// The optimal cost (8-connected, diagonal sqrt(2), no corner cutting;
    /// the Dragon Age files round it to about 6 significant digits).
    pub optimal: f64,
    /// The line of the row in its file (1-based).
    pub line: usize,
}

impl ScenarioRow {
    /// The map's file name without directories: rows name maps as
    /// `maps/dao/arena.map` or `empty-32-32.map`; loaders resolve by this.
    ///
    /// # Example
    ///
    /// See [`ScenarioRow`].
    pub fn map_basename(&self) -> &str {
        basename(&self.map)
    }
}

/// The last component of a `/`- or `\`-separated path.
///
/// # Example
///
/// ```
/// assert_eq!(ladder::scenario::movingai::basename("maps/dao/den312d.map"), "den312d.map");
/// assert_eq!(ladder::scenario::movingai::basename("empty-32-32.map"), "empty-32-32.map");
/// ```
pub fn basename(path: &str) -> &str {
    path.rsplit(['/', '\\']).next().unwrap_or(path)
}

fn syntax(file: &Path, line: usize, expected: &str, found: &str) -> FileError {
    FileError::line(file, line, format!("expected {expected}, found {found:?}"))
}

fn read(path: &Path) -> Result<String, FileError> {
    std::fs::read_to_string(path).map_err(|e| FileError::unreadable(path, e))
}

/// Parses the text of a `.map` file; `file` is only used in errors.
///
/// # Example
///
/// ```
/// use ladder::scenario::movingai::parse_map;
/// let g = parse_map("type octile\nheight 2\nwidth 3\nmap\n..@\nT.G\n", "m.map".as_ref()).unwrap();
/// assert!(g.is_free(0, 0) && !g.is_free(2, 0) && !g.is_free(0, 1) && g.is_free(2, 1));
/// // Errors name the file and the line.
/// let err = parse_map("type octile\nheight x\n", "bad.map".as_ref()).unwrap_err();
/// assert_eq!(err.line_number(), Some(2));
/// assert_eq!(err.to_string(), "bad.map:2: expected `height N` with a positive integer N, found \"height x\"");
/// ```
pub fn parse_map(text: &str, file: &Path) -> Result<OccupancyGrid, FileError> {
    let mut lines = text.lines().map(|l| l.trim_end_matches('\r')).enumerate();
    let mut next = |expected: &str| {
        lines
            .next()
            .map(|(i, l)| (i + 1, l))
            .ok_or_else(|| syntax(file, text.lines().count() + 1, expected, "end of file"))
    };
    let (n, l) = next("`type octile`")?;
    if l.trim() != "type octile" {
        return Err(syntax(file, n, "`type octile`", l));
    }
    let mut dimension = |name: &str| -> Result<usize, FileError> {
        let expected = format!("`{name} N` with a positive integer N");
        let (n, l) = next(&expected)?;
        let mut words = l.split_whitespace();
        match (
            words.next(),
            words.next().map(str::parse::<usize>),
            words.next(),
        ) {
            (Some(w), Some(Ok(v)), None) if w == name && v > 0 => Ok(v),
            _ => Err(syntax(file, n, &expected, l)),
        }
    };
    let height = dimension("height")?;
    let width = dimension("width")?;
    let (n, l) = next("`map`")?;
    if l.trim() != "map" {
        return Err(syntax(file, n, "`map`", l));
    }
    // Check the header against the rows actually present before allocating
    // anything of its size (a header may claim 10^9 rows).
    let present = text.lines().count() - n;
    if height > present {
        return Err(syntax(
            file,
            text.lines().count() + 1,
            &format!("map row {} of {height} (the header's height)", present + 1),
            "end of file",
        ));
    }
    if let Some(first) = text.lines().nth(n)
        && first.trim_end_matches('\r').chars().count() != width
    {
        return Err(syntax(
            file,
            n + 1,
            &format!("map row 1 of {height}: {width} characters of .GS@OTW (the header's width)"),
            first,
        ));
    }
    let mut grid = OccupancyGrid::new(width, height);
    for y in 0..height {
        let expected = format!(
            "map row {} of {height}: {width} characters of .GS@OTW",
            y + 1
        );
        let (n, l) = next(&expected)?;
        if l.chars().count() != width {
            return Err(syntax(file, n, &expected, l));
        }
        for (x, c) in l.chars().enumerate() {
            match c {
                '.' | 'G' | 'S' => {}
                '@' | 'O' | 'T' | 'W' => grid.set_blocked(x, y, true),
                _ => {
                    return Err(syntax(
                        file,
                        n,
                        &format!("a terrain character (.GS@OTW) at column {}", x + 1),
                        l,
                    ));
                }
            }
        }
    }
    for (i, l) in lines {
        if !l.trim().is_empty() {
            return Err(syntax(file, i + 1, "end of file after the map rows", l));
        }
    }
    Ok(grid)
}

/// Reads and parses a `.map` file.
///
/// # Example
///
/// ```
/// let err = ladder::scenario::movingai::load_map("no/such.map".as_ref()).unwrap_err();
/// assert!(err.to_string().starts_with("no/such.map: cannot read"));
/// ```
pub fn load_map(path: &Path) -> Result<OccupancyGrid, FileError> {
    parse_map(&read(path)?, path)
}

/// Parses the text of a `.scen` file (`version 1`, then one row per line:
/// bucket, map, width, height, start x, start y, goal x, goal y, optimal
/// length, separated by tabs or spaces); `file` is only used in errors.
///
/// # Example
///
/// ```
/// use ladder::scenario::movingai::parse_scen;
/// let err = parse_scen("version 1\n0 m.map 4 4 0 0 9 z 1.0\n", "s.scen".as_ref()).unwrap_err();
/// assert!(err.to_string().starts_with("s.scen:2: expected the goal y"));
/// ```
pub fn parse_scen(text: &str, file: &Path) -> Result<Vec<ScenarioRow>, FileError> {
    let mut lines = text.lines().map(|l| l.trim_end_matches('\r')).enumerate();
    match lines.next() {
        Some((_, l)) if matches!(l.split_whitespace().collect::<Vec<_>>()[..], ["version", v] if v.parse::<f64>() == Ok(1.0)) =>
            {}
        Some((_, l)) => return Err(syntax(file, 1, "`version 1`", l)),
        None => return Err(syntax(file, 1, "`version 1`", "end of file")),
    }
    let mut rows = Vec::new();
    for (i, l) in lines {
        let n = i + 1;
        if l.trim().is_empty() {
            continue;
        }
        let f: Vec<&str> = l.split_whitespace().collect();
        if f.len() != 9 {
            return Err(syntax(
                file,
                n,
                "9 fields: bucket map width height start-x start-y goal-x goal-y optimal",
                l,
            ));
        }
        let int = |k: usize, what: &str| {
            f[k].parse::<usize>().map_err(|_| {
                syntax(
                    file,
                    n,
                    &format!("the {what} (a non-negative integer) in field {}", k + 1),
                    l,
                )
            })
        };
        let optimal = f[8]
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite() && *v >= 0.0)
            .ok_or_else(|| {
                syntax(
                    file,
                    n,
                    "the optimal length (a non-negative number) in field 9",
                    l,
                )
            })?;
        rows.push(ScenarioRow {
            bucket: u32::try_from(int(0, "bucket")?)
                .map_err(|_| syntax(file, n, "the bucket (an integer below 2^32) in field 1", l))?,
            map: f[1].to_string(),
            width: int(2, "map width")?,
            height: int(3, "map height")?,
            start: (int(4, "start x")?, int(5, "start y")?),
            goal: (int(6, "goal x")?, int(7, "goal y")?),
            optimal,
            line: n,
        });
    }
    Ok(rows)
}

/// Reads and parses a `.scen` file.
///
/// # Example
///
/// ```
/// let dir = ladder::scenario::movingai::data_dir();
/// let rows = ladder::scenario::movingai::load_scen(&dir.join("scen/arena.map.scen")).unwrap();
/// assert_eq!(rows.len(), 160);
/// ```
pub fn load_scen(path: &Path) -> Result<Vec<ScenarioRow>, FileError> {
    parse_scen(&read(path)?, path)
}

/// The Moving AI benchmark data shipped with the project (`data/movingai`:
/// `maps/` and `scen/`, with its provenance in `data/movingai/README.md`):
/// the environment variable `LADDER_MOVINGAI_DIR` if set, otherwise
/// `data/movingai` in the repository (the root package's manifest
/// directory). For tests, benches and examples; the CLI takes explicit paths.
///
/// # Example
///
/// ```
/// let dir = ladder::scenario::movingai::data_dir();
/// assert!(dir.ends_with("movingai"));
/// ```
pub fn data_dir() -> PathBuf {
    match std::env::var_os("LADDER_MOVINGAI_DIR") {
        Some(dir) => PathBuf::from(dir),
        None => Path::new(env!("CARGO_MANIFEST_DIR")).join("data/movingai"),
    }
}

/// The map files and scenario files of a Moving AI data directory, paired by the map
/// each scenario names (resolved by basename in `maps/`), sorted by map.
///
/// # Errors
///
/// If a directory or a scenario file cannot be read or parsed, or a
/// scenario names a map that is not in `maps/`.
///
/// # Example
///
/// ```
/// let pairs = ladder::scenario::movingai::benchmark_pairs(&ladder::scenario::movingai::data_dir()).unwrap();
/// assert_eq!(pairs.len(), 5);
/// ```
pub fn benchmark_pairs(dir: &Path) -> Result<Vec<(PathBuf, PathBuf)>, FileError> {
    let scen_dir = dir.join("scen");
    let entries = std::fs::read_dir(&scen_dir).map_err(|e| FileError::unreadable(&scen_dir, e))?;
    let mut pairs = Vec::new();
    for entry in entries {
        let scen = entry
            .map_err(|e| FileError::unreadable(&scen_dir, e))?
            .path();
        if scen.extension().is_none_or(|e| e != "scen") {
            continue;
        }
        let rows = load_scen(&scen)?;
        let Some(first) = rows.first() else { continue };
        let map = dir.join("maps").join(first.map_basename());
        if !map.is_file() {
            return Err(syntax(
                &scen,
                first.line,
                &format!("a map present in {}", dir.join("maps").display()),
                &first.map,
            ));
        }
        pairs.push((map, scen));
    }
    pairs.sort();
    Ok(pairs)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn map_err(text: &str) -> String {
        parse_map(text, Path::new("t.map")).unwrap_err().to_string()
    }

    #[test]
    fn map_errors_name_the_line_and_what_was_expected() {
        assert_eq!(
            map_err(""),
            "t.map:1: expected `type octile`, found \"end of file\""
        );
        assert_eq!(
            map_err("type hex\n"),
            "t.map:1: expected `type octile`, found \"type hex\""
        );
        assert!(
            map_err("type octile\nheight 2\nwidth 0\n").starts_with("t.map:3: expected `width N`")
        );
        assert!(
            map_err("type octile\nheight 1\nwidth 2\nmaps\n")
                .starts_with("t.map:4: expected `map`")
        );
        assert!(
            map_err("type octile\nheight 2\nwidth 2\nmap\n..\n.\n")
                .starts_with("t.map:6: expected map row 2 of 2: 2 characters")
        );
        assert!(
            map_err("type octile\nheight 1\nwidth 2\nmap\n.x\n")
                .starts_with("t.map:5: expected a terrain character (.GS@OTW) at column 2")
        );
        assert!(
            map_err("type octile\nheight 1\nwidth 1\nmap\n.\n.\n")
                .starts_with("t.map:6: expected end of file")
        );
        assert!(
            map_err("type octile\nheight 2\nwidth 1\nmap\n.\n")
                .starts_with("t.map:6: expected map row 2 of 2")
        );
    }

    #[test]
    fn map_accepts_crlf_and_every_terrain_character() {
        let g = parse_map(
            "type octile\r\nheight 1\r\nwidth 7\r\nmap\r\n.GS@OTW\r\n",
            Path::new("t.map"),
        )
        .unwrap();
        let free: Vec<bool> = (0..7).map(|x| g.is_free(x, 0)).collect();
        assert_eq!(free, [true, true, true, false, false, false, false]);
    }

    #[test]
    fn scen_errors_name_the_line_and_field() {
        let err = |t: &str| parse_scen(t, Path::new("s.scen")).unwrap_err().to_string();
        assert_eq!(
            err("version one\n"),
            "s.scen:1: expected `version 1`, found \"version one\""
        );
        assert!(err("version 1\n0 m.map 4 4 0 0 1\n").starts_with("s.scen:2: expected 9 fields"));
        assert!(
            err("version 1\n\n0 m.map 4 -4 0 0 1 1 1\n")
                .starts_with("s.scen:3: expected the map height")
        );
        assert!(
            err("version 1\n0 m.map 4 4 0 0 1 1 -1\n")
                .starts_with("s.scen:2: expected the optimal length")
        );
    }

    #[test]
    fn bundled_data_is_present() {
        let dir = data_dir();
        let pairs =
            benchmark_pairs(&dir).unwrap_or_else(|e| panic!("bundled Moving AI data missing: {e}"));
        let rows: usize = pairs.iter().map(|(_, s)| load_scen(s).unwrap().len()).sum();
        assert_eq!(rows, 1422);
    }
}
