//! Issue 12's table of bad inputs: every field of the scenario format (TOML
//! and JSON), every command and flag of the command line, policy specs,
//! Moving AI `.map` and `.scen` files, traces for `render` and `validate`,
//! and `bench merge` directories, each crossed with the kinds of bad value
//! that apply to it (missing, wrong type, NaN, infinity, negative, zero, out
//! of range, unknown key, duplicate, truncated).
//!
//! Each row is one run of the binary in an empty working directory of its
//! own (every output it names points there too). The row holds when the run
//! exits 2, its stderr starts with the row's message (which names the file
//! and line or field, or the flag), it prints nothing on stdout, nothing on
//! stderr says "panicked", and the directory is still empty afterwards. A
//! run that has not ended after 10 s is killed and the row fails (a guard
//! against hangs, not a measure of speed).
//!
//! In the messages `{D}` stands for the directory of the input files and
//! `{R}` for the repository. `LADDER_WRITE_TABLE=1` also writes the table as
//! docs/bad-inputs.md.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// One row: an id (unique), what it tries, the arguments, and where the
/// input files are made.
struct Row {
    id: String,
    args: Vec<String>,
}

/// Builds the rows and writes their input files into `d`.
struct Table {
    d: PathBuf,
    rows: Vec<Row>,
    fig8: String,
    json: serde_json::Value,
    trace: String,
}

const REPO: &str = env!("CARGO_MANIFEST_DIR");

impl Table {
    fn new(d: &Path, trace: String) -> Table {
        let fig8 = std::fs::read_to_string(Path::new(REPO).join("scenarios/fig8.toml")).unwrap();
        let json: serde_json::Value = toml::from_str(&fig8).unwrap();
        Table {
            d: d.to_path_buf(),
            rows: Vec::new(),
            fig8,
            json,
            trace,
        }
    }

    /// A row with these arguments (`{D}`, `{R}` are substituted).
    fn row(&mut self, id: &str, args: &[&str]) {
        assert!(
            self.rows.iter().all(|r| r.id != id),
            "the id {id} is given twice"
        );
        self.rows.push(Row {
            id: id.into(),
            args: args.iter().map(|a| a.to_string()).collect(),
        });
    }

    /// Writes `text` as the input file `name`; returns its path as `{D}/name`.
    fn file(&self, name: &str, text: &str) -> String {
        std::fs::write(self.d.join(name), text).unwrap();
        format!("{{D}}/{name}")
    }

    /// fig8.toml with `from` replaced by `to` (once), as the file `name`.
    fn toml(&self, name: &str, from: &str, to: &str) -> String {
        assert!(self.fig8.contains(from), "{name}: {from}");
        self.file(name, &self.fig8.replacen(from, to, 1))
    }

    /// fig8 in JSON, changed by `edit`, as the file `name`.
    fn json(&self, name: &str, edit: &dyn Fn(&mut serde_json::Value)) -> String {
        let mut v = self.json.clone();
        edit(&mut v);
        self.file(name, &serde_json::to_string_pretty(&v).unwrap())
    }

    /// fig8 in JSON (pretty) with `from` replaced by `to` in its text.
    fn json_text(&self, name: &str, from: &str, to: &str) -> String {
        let text = serde_json::to_string_pretty(&self.json).unwrap();
        assert!(text.contains(from), "{name}: {from}");
        self.file(name, &text.replacen(from, to, 1))
    }

    /// The saved trace of fig8 with `edit` applied to its text.
    fn trace(&self, name: &str, edit: &dyn Fn(&str) -> String) -> String {
        self.file(name, &edit(&self.trace))
    }
}

/// A pointer into the JSON value, which must exist.
fn at<'a>(v: &'a mut serde_json::Value, ptr: &str) -> &'a mut serde_json::Value {
    v.pointer_mut(ptr)
        .unwrap_or_else(|| panic!("no {ptr} in fig8's JSON"))
}

/// Removes the key at `ptr` (`/a/b`: key `b` of object `/a`).
fn remove(v: &mut serde_json::Value, ptr: &str) {
    let (parent, key) = ptr.rsplit_once('/').unwrap();
    let obj = at(v, parent).as_object_mut().unwrap();
    assert!(obj.remove(key).is_some(), "no {ptr}");
}

/// fig8's obstacle list, which a `map` row replaces.
const OBSTACLES: &str =
    "obstacles = [\n    { rectangle = { min = [250.0, 150.0], max = [350.0, 250.0] } },\n]";

/// A small valid Moving AI map (4 x 3, one wall cell) and its lines.
const SMALL_MAP: &str = "type octile\nheight 3\nwidth 4\nmap\n....\n.@..\n....\n";
const SMALL_SCEN: &str = "version 1\n0\tsmall.map\t4\t3\t0\t0\t3\t2\t3.82842712\n";

fn build(t: &mut Table) {
    scenario_toml(t);
    scenario_json(t);
    policies(t);
    run_flags(t);
    bench_flags(t);
    other_commands(t);
    maps(t);
    scens(t);
    traces(t);
    merges(t);
}

fn scenario_toml(t: &mut Table) {
    // Each number of the format, crossed with the bad values that apply.
    let numbers: [(&str, &str, &str); 13] = [
        ("ladder", "ladder = 100.0", "ladder = V"),
        (
            "robots.a.radius",
            "a = { radius = 10.0, max_speed = 1.0 }",
            "a = { radius = V, max_speed = 1.0 }",
        ),
        (
            "robots.a.max_speed",
            "a = { radius = 10.0, max_speed = 1.0 }",
            "a = { radius = 10.0, max_speed = V }",
        ),
        (
            "robots.b.radius",
            "b = { radius = 10.0, max_speed = 1.0 }",
            "b = { radius = V, max_speed = 1.0 }",
        ),
        (
            "robots.b.max_speed",
            "b = { radius = 10.0, max_speed = 1.0 }",
            "b = { radius = 10.0, max_speed = V }",
        ),
        ("start.a.x", "a = [100.0, 150.0]", "a = [V, 150.0]"),
        ("start.b.y", "b = [100.0, 250.0]", "b = [100.0, V]"),
        ("goal.a.x", "a = [500.0, 150.0]", "a = [V, 150.0]"),
        ("goal.b.y", "b = [500.0, 250.0]", "b = [500.0, V]"),
        ("bounds.max.x", "max = [600.0, 400.0]", "max = [V, 400.0]"),
        (
            "rectangle.min.y",
            "min = [250.0, 150.0]",
            "min = [250.0, V]",
        ),
        (
            "rectangle.max.x",
            "max = [350.0, 250.0]",
            "max = [V, 250.0]",
        ),
        ("run.step_limit", "step_limit = 3000", "step_limit = V"),
    ];
    let values = [
        ("string", "\"x\""),
        ("nan", "nan"),
        ("inf", "inf"),
        ("-inf", "-inf"),
        ("negative", "-5.0"),
        ("zero", "0.0"),
        ("huge", "1e308"),
    ];
    for (field, from, to) in numbers {
        for (kind, v) in values {
            // Values that are fine for the field are left out: a coordinate
            // of 0 or -5 may be a place in the room, an integer field takes
            // integers only (so its float values are wrong types).
            if field == "rectangle.min.y" && matches!(kind, "negative" | "zero") {
                continue; // an obstacle may reach past the bounds
            }
            let id = format!("toml {field} {kind}");
            let name = format!("{}-{kind}.toml", field.replace('.', "-"));
            let v = if field == "run.step_limit" && kind == "negative" {
                "-5"
            } else if field == "run.step_limit" && kind == "zero" {
                "0"
            } else if field == "run.step_limit" && kind == "huge" {
                "99999999999999999999"
            } else {
                v
            };
            let p = t.toml(&name, from, &to.replace('V', v));
            t.row(&id, &["run", &p]);
        }
    }
    let rows: &[(&str, &str, &str)] = &[
        ("name wrong type", "name = \"fig8\"", "name = 8"),
        (
            "description wrong type",
            "description = \"Fig. 8: translate past a square obstacle in a bounded room\"",
            "description = [1]",
        ),
        ("ladder missing", "ladder = 100.0\n", ""),
        (
            "ladder duplicate",
            "ladder = 100.0",
            "ladder = 100.0\nladder = 90.0",
        ),
        (
            "unknown top-level key",
            "ladder = 100.0",
            "ladder = 100.0\ncolour = 1",
        ),
        (
            "workspace unknown key",
            "[workspace]",
            "[workspace]\nwalls = 3",
        ),
        (
            "workspace duplicate table",
            "[robots]",
            "[workspace]\nbounds = { min = [0.0, 0.0], max = [600.0, 400.0] }\n\n[robots]",
        ),
        (
            "bounds min above max",
            "bounds = { min = [0.0, 0.0], max = [600.0, 400.0] }",
            "bounds = { min = [700.0, 0.0], max = [600.0, 400.0] }",
        ),
        (
            "bounds unknown key",
            "bounds = { min = [0.0, 0.0], max = [600.0, 400.0] }",
            "bounds = { min = [0.0, 0.0], max = [600.0, 400.0], mid = [1.0, 1.0] }",
        ),
        (
            "bounds missing max",
            "bounds = { min = [0.0, 0.0], max = [600.0, 400.0] }",
            "bounds = { min = [0.0, 0.0] }",
        ),
        (
            "bounds wrong type",
            "bounds = { min = [0.0, 0.0], max = [600.0, 400.0] }",
            "bounds = 600.0",
        ),
        ("point of one number", "a = [100.0, 150.0]", "a = [100.0]"),
        ("point empty", "a = [100.0, 150.0]", "a = []"),
        (
            "point of strings",
            "a = [100.0, 150.0]",
            "a = [\"100\", \"150\"]",
        ),
        ("start.a missing", "a = [100.0, 150.0]\n", ""),
        (
            "start.a duplicate",
            "a = [100.0, 150.0]",
            "a = [100.0, 150.0]\na = [100.0, 160.0]",
        ),
        (
            "start unknown robot",
            "a = [100.0, 150.0]",
            "a = [100.0, 150.0]\nc = [1.0, 1.0]",
        ),
        (
            "start table missing",
            "[start]\na = [100.0, 150.0]\nb = [100.0, 250.0]\n",
            "",
        ),
        (
            "goal table missing",
            "[goal]\na = [500.0, 150.0]\nb = [500.0, 250.0]\n",
            "",
        ),
        (
            "goal inside the obstacle",
            "[goal]\na = [500.0, 150.0]\nb = [500.0, 250.0]",
            "[goal]\na = [300.0, 150.0]\nb = [300.0, 250.0]",
        ),
        (
            "start outside the bounds",
            "[start]\na = [100.0, 150.0]\nb = [100.0, 250.0]",
            "[start]\na = [-100.0, 150.0]\nb = [-100.0, 250.0]",
        ),
        (
            "start disk past the bounds",
            "[start]\na = [100.0, 150.0]\nb = [100.0, 250.0]",
            "[start]\na = [5.0, 150.0]\nb = [5.0, 250.0]",
        ),
        (
            "goal with a stretched ladder",
            "b = [500.0, 250.0]",
            "b = [500.0, 300.0]",
        ),
        ("name empty", "name = \"fig8\"", "name = \"\""),
        ("name blank", "name = \"fig8\"", "name = \"   \""),
        (
            "robot unknown key",
            "a = { radius = 10.0, max_speed = 1.0 }",
            "a = { radius = 10.0, max_speed = 1.0, colour = 3 }",
        ),
        (
            "robot duplicate key",
            "a = { radius = 10.0, max_speed = 1.0 }",
            "a = { radius = 10.0, radius = 12.0, max_speed = 1.0 }",
        ),
        (
            "robot wrong type",
            "a = { radius = 10.0, max_speed = 1.0 }",
            "a = 10.0",
        ),
        (
            "robots unknown robot",
            "b = { radius = 10.0, max_speed = 1.0 }",
            "b = { radius = 10.0, max_speed = 1.0 }\nc = { radius = 10.0, max_speed = 1.0 }",
        ),
        (
            "run unknown key",
            "step_limit = 3000",
            "step_limit = 3000\nsteps = 4",
        ),
        (
            "run.policy unknown",
            "policy = \"lss-lrta:budget=16\"",
            "policy = \"dijkstra\"",
        ),
        (
            "run.policy wrong type",
            "policy = \"lss-lrta:budget=16\"",
            "policy = 16",
        ),
        (
            "run.policy empty",
            "policy = \"lss-lrta:budget=16\"",
            "policy = \"\"",
        ),
        (
            "run.partner out of range",
            "step_limit = 3000",
            "step_limit = 3000\npartner = \"rtaa:budget=0\"",
        ),
        (
            "run.step_limit float",
            "step_limit = 3000",
            "step_limit = 30.5",
        ),
        (
            "run.finish_region min above max",
            "step_limit = 3000",
            "step_limit = 3000\nfinish_region = { min = [500.0, 400.0], max = [420.0, 0.0] }",
        ),
        (
            "run.finish_region wrong type",
            "step_limit = 3000",
            "step_limit = 3000\nfinish_region = [1.0, 2.0]",
        ),
        (
            "obstacle unknown kind",
            "{ rectangle = { min = [250.0, 150.0], max = [350.0, 250.0] } },",
            "{ triangle = { min = [250.0, 150.0], max = [350.0, 250.0] } },",
        ),
        (
            "obstacle wrong type",
            "{ rectangle = { min = [250.0, 150.0], max = [350.0, 250.0] } },",
            "5,",
        ),
        (
            "obstacles wrong type",
            "obstacles = [",
            "obstacles = 3\nold = [",
        ),
        (
            "rectangle min above max",
            "{ rectangle = { min = [250.0, 150.0], max = [350.0, 250.0] } },",
            "{ rectangle = { min = [350.0, 150.0], max = [250.0, 250.0] } },",
        ),
        (
            "rectangle unknown key",
            "{ rectangle = { min = [250.0, 150.0], max = [350.0, 250.0] } },",
            "{ rectangle = { min = [250.0, 150.0], max = [350.0, 250.0], z = 1 } },",
        ),
        (
            "rectangle missing min",
            "{ rectangle = { min = [250.0, 150.0], max = [350.0, 250.0] } },",
            "{ rectangle = { max = [350.0, 250.0] } },",
        ),
        (
            "circle radius zero",
            "{ rectangle = { min = [250.0, 150.0], max = [350.0, 250.0] } },",
            "{ circle = { center = [300.0, 200.0], radius = 0.0 } },",
        ),
        (
            "circle radius negative",
            "{ rectangle = { min = [250.0, 150.0], max = [350.0, 250.0] } },",
            "{ circle = { center = [300.0, 200.0], radius = -3.0 } },",
        ),
        (
            "circle radius nan",
            "{ rectangle = { min = [250.0, 150.0], max = [350.0, 250.0] } },",
            "{ circle = { center = [300.0, 200.0], radius = nan } },",
        ),
        (
            "circle centre inf",
            "{ rectangle = { min = [250.0, 150.0], max = [350.0, 250.0] } },",
            "{ circle = { center = [inf, 200.0], radius = 20.0 } },",
        ),
        (
            "circle sides 2",
            "{ rectangle = { min = [250.0, 150.0], max = [350.0, 250.0] } },",
            "{ circle = { center = [300.0, 200.0], radius = 20.0, sides = 2 } },",
        ),
        (
            "circle sides huge",
            "{ rectangle = { min = [250.0, 150.0], max = [350.0, 250.0] } },",
            "{ circle = { center = [300.0, 200.0], radius = 20.0, sides = 4000000000 } },",
        ),
        (
            "circle sides negative",
            "{ rectangle = { min = [250.0, 150.0], max = [350.0, 250.0] } },",
            "{ circle = { center = [300.0, 200.0], radius = 20.0, sides = -8 } },",
        ),
        (
            "circle missing radius",
            "{ rectangle = { min = [250.0, 150.0], max = [350.0, 250.0] } },",
            "{ circle = { center = [300.0, 200.0] } },",
        ),
        (
            "polygon of two points",
            "{ rectangle = { min = [250.0, 150.0], max = [350.0, 250.0] } },",
            "{ polygon = [[250.0, 150.0], [350.0, 250.0]] },",
        ),
        (
            "polygon empty",
            "{ rectangle = { min = [250.0, 150.0], max = [350.0, 250.0] } },",
            "{ polygon = [] },",
        ),
        (
            "polygon not convex",
            "{ rectangle = { min = [250.0, 150.0], max = [350.0, 250.0] } },",
            "{ polygon = [[250.0, 150.0], [350.0, 150.0], [300.0, 180.0], [350.0, 250.0], [250.0, 250.0]] },",
        ),
        (
            "polygon collinear",
            "{ rectangle = { min = [250.0, 150.0], max = [350.0, 250.0] } },",
            "{ polygon = [[250.0, 150.0], [300.0, 200.0], [350.0, 250.0]] },",
        ),
        (
            "polygon nan vertex",
            "{ rectangle = { min = [250.0, 150.0], max = [350.0, 250.0] } },",
            "{ polygon = [[250.0, 150.0], [350.0, nan], [300.0, 250.0]] },",
        ),
        (
            "obstacle over the start",
            "{ rectangle = { min = [250.0, 150.0], max = [350.0, 250.0] } },",
            "{ rectangle = { min = [90.0, 140.0], max = [110.0, 160.0] } },",
        ),
        (
            "map file missing",
            OBSTACLES,
            "map = { file = \"no-such.map\", cell = 10.0 }",
        ),
        (
            "syntax unterminated string",
            "name = \"fig8\"",
            "name = \"fig8",
        ),
        ("syntax no value", "ladder = 100.0", "ladder ="),
        ("syntax bare word", "ladder = 100.0", "ladder = hundred"),
        ("syntax unclosed table", "[robots]", "[robots"),
    ];
    for (what, from, to) in rows {
        let name = format!("{}.toml", what.replace([' ', '.'], "-"));
        let p = t.toml(&name, from, to);
        t.row(&format!("toml {what}"), &["run", &p]);
    }
    let p = t.file("empty.toml", "");
    t.row("toml empty file", &["run", &p]);
    let p = t.file("binary.toml", "\u{0}\u{1}\u{2}\u{ff}");
    t.row("toml binary file", &["run", &p]);
    let cut = t.fig8[..t.fig8.len() / 2].to_string();
    let p = t.file("cut.toml", &cut);
    t.row("toml cut in the middle", &["run", &p]);
}

fn scenario_json(t: &mut Table) {
    use serde_json::json;
    // (A missing workspace is free space, fine.)
    for field in ["/ladder", "/start", "/goal", "/start/b", "/goal/a"] {
        let name = format!("missing{}.json", field.replace('/', "-"));
        let p = t.json(&name, &|v| remove(v, field));
        t.row(&format!("json {field} missing"), &["run", &p]);
    }
    let numbers = [
        "/ladder",
        "/robots/a/radius",
        "/robots/b/max_speed",
        "/start/a/0",
        "/goal/b/1",
        "/workspace/bounds/max/0",
        "/workspace/obstacles/0/rectangle/max/1",
        "/run/step_limit",
    ];
    let values = [
        ("string", json!("10")),
        ("null", json!(null)),
        ("negative", json!(-5.0)),
        ("zero", json!(0.0)),
        ("huge", json!(1e300)),
        ("bool", json!(true)),
    ];
    for field in numbers {
        for (kind, value) in &values {
            if field == "/run/step_limit" && *kind == "null" {
                continue; // null is "not given": the default limit
            }
            let name = format!("json{}-{kind}.json", field.replace('/', "-"));
            let p = t.json(&name, &|v| *at(v, field) = value.clone());
            t.row(&format!("json {field} {kind}"), &["run", &p]);
        }
    }
    let p = t.json_text("overflow.json", "\"ladder\": 100.0", "\"ladder\": 1e999");
    t.row("json /ladder beyond f64", &["run", &p]);
    let p = t.json_text("nan.json", "\"ladder\": 100.0", "\"ladder\": NaN");
    t.row("json /ladder NaN", &["run", &p]);
    let p = t.json_text(
        "dup.json",
        "\"ladder\": 100.0",
        "\"ladder\": 100.0,\n  \"ladder\": 90.0",
    );
    t.row("json /ladder duplicate", &["run", &p]);
    let p = t.json("unknown.json", &|v| {
        v.as_object_mut().unwrap().insert("colour".into(), json!(1));
    });
    t.row("json unknown top-level key", &["run", &p]);
    let p = t.json("unknown-robot.json", &|v| {
        at(v, "/robots/a")
            .as_object_mut()
            .unwrap()
            .insert("mass".into(), json!(1));
    });
    t.row("json /robots/a unknown key", &["run", &p]);
    let p = t.json("point3.json", &|v| {
        *at(v, "/start/a") = json!([100.0, 150.0, 3.0])
    });
    t.row("json /start/a of three numbers", &["run", &p]);
    let p = t.json("obstacle-kind.json", &|v| {
        *at(v, "/workspace/obstacles/0") = json!({"ellipse": {"center": [1.0, 2.0]}})
    });
    t.row("json obstacle unknown kind", &["run", &p]);
    let p = t.json("policy.json", &|v| {
        *at(v, "/run/policy") = json!("lss-lrta:budget=-1")
    });
    t.row("json /run/policy out of range", &["run", &p]);
    let text = serde_json::to_string_pretty(&t.json).unwrap();
    let p = t.file("trailing.json", &format!("{text},"));
    t.row("json trailing comma", &["run", &p]);
    let p = t.file("truncated.json", &text[..text.len() / 2]);
    t.row("json truncated", &["run", &p]);
    let p = t.file("array.json", "[1, 2]");
    t.row("json an array", &["run", &p]);
    let p = t.file("empty.json", "");
    t.row("json empty file", &["run", &p]);
}

fn policies(t: &mut Table) {
    let specs = [
        ("unknown planner", "dijkstra"),
        ("empty", ""),
        ("unknown parameter", "lss-lrta:depth2=4"),
        ("duplicate parameter", "lrta:depth=4:depth=8"),
        ("alias duplicate", "lrta:depth=4:budget=8"),
        ("budget zero", "lss-lrta:budget=0"),
        ("budget negative", "rtaa:budget=-3"),
        ("budget not a number", "rtaa:budget=many"),
        ("budget over the limit", "tba:budget=1000001"),
        ("depth over the limit", "rta:depth=2000000"),
        ("expansions zero", "lrta:expansions=0"),
        ("parameter without value", "lss-lrta:budget"),
        ("parameter empty value", "lss-lrta:budget="),
        ("trailing colon", "lss-lrta:"),
        ("no name", ":budget=4"),
        ("alg2 estimate zero", "alg2:estimate=0"),
        ("alg2 estimate nan", "alg2:estimate=nan"),
        ("alg2 estimate inf", "alg2:estimate=inf"),
        ("alg1 c1 negative", "alg1:c1=-1"),
        ("alg1 s nan", "alg1:s=nan"),
        ("alg1 unknown parameter", "alg1:budget=4"),
        ("alg3 without a type", "alg3"),
        ("alg3 unknown type", "alg3:out-high-low-cubic"),
        ("deadline zero", "rtaa:deadline_ms=0"),
        ("deadline negative", "rtaa:deadline_ms=-5"),
        ("partner model unknown", "lss-lrta:partner=psychic"),
        ("rollout negative", "lss-lrta:rollout=-1"),
        ("rollout too long", "lss-lrta:rollout=10001"),
        ("central with a rollout", "central:rtaa:rollout=4"),
        ("partner_speed zero", "rtaa:partner_speed=0"),
        ("adapt not a bool", "rtaa:adapt=maybe"),
        ("offline weight below 1", "offline:weight=0.5"),
        ("central without a planner", "central"),
        ("central of central", "central:central:rtaa"),
        ("central of alg1", "central:alg1"),
        ("greedy with a parameter", "greedy:budget=4"),
        ("upper case", "LSS-LRTA"),
    ];
    for (what, spec) in specs {
        t.row(
            &format!("policy {what}"),
            &["run", "fig8", "--policy", spec, "--step-limit", "5"],
        );
    }
    t.row(
        "policy --partner unknown",
        &["run", "fig8", "--partner", "astar", "--step-limit", "5"],
    );
    t.row(
        "policy central for one robot only",
        &[
            "run",
            "fig8",
            "--policy",
            "central:rtaa",
            "--partner",
            "alg1",
            "--step-limit",
            "5",
        ],
    );
    for (what, list) in [
        ("pair of three", "alg1+alg1+alg1"),
        ("pair with an empty half", "alg1+"),
        ("empty list", ""),
        ("empty item", "alg1,,rtaa"),
        ("unknown in a list", "alg1,dijkstra"),
    ] {
        t.row(
            &format!("policy --policies {what}"),
            &["bench", "fig3-L200", "--policies", list, "--out", "out"],
        );
    }
}

fn run_flags(t: &mut Table) {
    let flags: &[(&str, &[(&str, &str)])] = &[
        (
            "--alpha",
            &[
                ("nan", "nan"),
                ("negative", "-1"),
                ("over 180", "181"),
                ("word", "thirty"),
                ("inf", "inf"),
            ],
        ),
        (
            "--length",
            &[("nan", "nan"), ("inf", "inf"), ("huge", "1e12")],
        ),
        (
            "--k",
            &[
                ("zero", "0"),
                ("negative", "-1"),
                ("nan", "nan"),
                ("inf", "inf"),
            ],
        ),
        (
            "--ladder",
            &[("zero", "0"), ("negative", "-10"), ("nan", "nan")],
        ),
        ("--estimate", &[("zero", "0"), ("nan", "nan")]),
        ("--c1", &[("nan", "nan"), ("negative", "-2")]),
        ("--c2", &[("inf", "inf")]),
        ("--s", &[("nan", "nan")]),
        (
            "--step-limit",
            &[("negative", "-1"), ("word", "many"), ("zero", "0")],
        ),
        ("--noise", &[("negative", "-1"), ("nan", "nan")]),
        (
            "--slip",
            &[("negative", "-0.1"), ("over 1", "1.5"), ("nan", "nan")],
        ),
        ("--seed", &[("negative", "-1"), ("float", "1.5")]),
        ("--scenario", &[("unknown family", "maze")]),
    ];
    for (flag, values) in flags {
        for (kind, v) in *values {
            t.row(&format!("run {flag} {kind}"), &["run", flag, v]);
        }
    }
    t.row("run --alpha without a value", &["run", "--alpha"]);
    t.row("run unknown flag", &["run", "--speed", "2"]);
    t.row("run two scenarios", &["run", "fig8", "fig3-L200"]);
    t.row("run unknown built-in", &["run", "fig9"]);
    t.row("run missing file", &["run", "{D}/no-such.toml"]);
    t.row("run a directory", &["run", "{D}"]);
    t.row(
        "run --front unknown type",
        &[
            "run",
            "--scenario",
            "corridor",
            "--front",
            "out-high-low",
            "--rear",
            "out-low-low-nonlinear",
        ],
    );
    t.row(
        "run corridor without --rear",
        &[
            "run",
            "--scenario",
            "corridor",
            "--front",
            "out-high-low-nonlinear",
        ],
    );
    t.row(
        "run --svg into a missing directory",
        &["run", "fig3-L200", "--svg", "/nonexistent-dir/x.svg"],
    );
    t.row(
        "run --trace into a missing directory",
        &["run", "fig3-L200", "--trace", "/nonexistent-dir/x.csv"],
    );
    t.row(
        "run --html into /proc",
        &["run", "fig3-L200", "--html", "/proc/ladder.html"],
    );
    t.row(
        "run --svg named .png",
        &["run", "fig3-L200", "--svg", "{D}/run.png"],
    );
    t.row(
        "run --html named .svg",
        &["run", "fig3-L200", "--html", "{D}/run.svg"],
    );
    t.row(
        "run --json twice",
        &["run", "fig3-L200", "--json", "--json"],
    );
}

fn bench_flags(t: &mut Table) {
    let rows: &[(&str, &[&str])] = &[
        ("--seeds zero", &["fig3-L200", "--seeds", "0"]),
        ("--seeds word", &["fig3-L200", "--seeds", "two"]),
        ("--seeds negative", &["fig3-L200", "--seeds", "-2"]),
        (
            "--budgets zero",
            &["fig8", "--policies", "rtaa", "--budgets", "0"],
        ),
        (
            "--budgets word",
            &["fig8", "--policies", "rtaa", "--budgets", "8,x"],
        ),
        (
            "--budgets empty",
            &["fig8", "--policies", "rtaa", "--budgets", ""],
        ),
        (
            "--budgets over the limit",
            &["fig8", "--policies", "rtaa", "--budgets", "9999999"],
        ),
        ("--noise negative", &["fig3-L200", "--noise", "-1"]),
        ("--noise nan", &["fig3-L200", "--noise", "nan"]),
        ("--step-limit zero", &["fig3-L200", "--step-limit", "0"]),
        ("--threads zero", &["fig3-L200", "--threads", "0"]),
        (
            "--threads a million",
            &["fig3-L200", "--threads", "1000000"],
        ),
        ("--shard zero", &["fig3-L200", "--shard", "0/2"]),
        ("--shard past the count", &["fig3-L200", "--shard", "3/2"]),
        ("--shard of zero", &["fig3-L200", "--shard", "1/0"]),
        ("--shard word", &["fig3-L200", "--shard", "half"]),
        (
            "--shard env outside a job",
            &["fig3-L200", "--shard", "env"],
        ),
        (
            "--shard-count disagrees",
            &["fig3-L200", "--shard", "1/2", "--shard-count", "3"],
        ),
        ("--format unknown", &["fig3-L200", "--format", "parquet"]),
        ("unknown suite", &["nosuchsuite"]),
        ("a scenario named twice", &["fig8", "fig8"]),
        (
            "--out onto a file",
            &["fig3-L200", "--out", "{R}/Cargo.toml"],
        ),
    ];
    for (what, args) in rows {
        let mut a = vec!["bench"];
        a.extend_from_slice(args);
        if !args.contains(&"--out") {
            a.extend_from_slice(&["--out", "out"]);
        }
        t.row(&format!("bench {what}"), &a);
    }
    let p = t.toml("bad-in-suite.toml", "ladder = 100.0", "ladder = -1.0");
    t.row("bench a bad scenario file", &["bench", &p, "--out", "out"]);
}

fn other_commands(t: &mut Table) {
    let rows: &[(&str, &[&str])] = &[
        ("no command", &[]),
        ("unknown command", &["simulate"]),
        (
            "reproduce --sections unknown",
            &["reproduce", "--sections", "sec9"],
        ),
        (
            "reproduce --sections empty",
            &["reproduce", "--sections", ""],
        ),
        (
            "reproduce --out into /proc",
            &["reproduce", "--sections", "sec3", "--out", "/proc/ladder-x"],
        ),
        (
            "reproduce --out onto a file",
            &["reproduce", "--sections", "sec3", "--out", "{R}/Cargo.toml"],
        ),
        (
            "scenarios --instance unknown",
            &["scenarios", "--instance", "fig9"],
        ),
        ("scenarios unknown flag", &["scenarios", "--all"]),
        ("completions unknown shell", &["completions", "tcsh"]),
        ("completions without a shell", &["completions"]),
        ("man unknown command", &["man", "fly"]),
        (
            "grid --planner unknown",
            &[
                "grid",
                "{R}/data/movingai/maps/arena.map",
                "{R}/data/movingai/scen/arena.map.scen",
                "--planner",
                "dfs",
            ],
        ),
        (
            "grid --planner missing",
            &[
                "grid",
                "{R}/data/movingai/maps/arena.map",
                "{R}/data/movingai/scen/arena.map.scen",
            ],
        ),
        (
            "grid --lookahead zero",
            &[
                "grid",
                "{R}/data/movingai/maps/arena.map",
                "{R}/data/movingai/scen/arena.map.scen",
                "--planner",
                "lss-lrta",
                "--lookahead",
                "0",
            ],
        ),
        (
            "grid --lookahead depth above u32",
            &[
                "grid",
                "{R}/data/movingai/maps/arena.map",
                "{R}/data/movingai/scen/arena.map.scen",
                "--planner",
                "lrta",
                "--lookahead",
                "4294967296",
            ],
        ),
        (
            "grid --weight below 1",
            &[
                "grid",
                "{R}/data/movingai/maps/arena.map",
                "{R}/data/movingai/scen/arena.map.scen",
                "--planner",
                "wastar",
                "--weight",
                "0.5",
            ],
        ),
        (
            "grid --weight nan",
            &[
                "grid",
                "{R}/data/movingai/maps/arena.map",
                "{R}/data/movingai/scen/arena.map.scen",
                "--planner",
                "wastar",
                "--weight",
                "nan",
            ],
        ),
        (
            "grid --move-limit zero",
            &[
                "grid",
                "{R}/data/movingai/maps/arena.map",
                "{R}/data/movingai/scen/arena.map.scen",
                "--planner",
                "lrta",
                "--move-limit",
                "0",
            ],
        ),
        (
            "grid --engine unknown",
            &[
                "grid",
                "{R}/data/movingai/maps/arena.map",
                "{R}/data/movingai/scen/arena.map.scen",
                "--planner",
                "astar",
                "--engine",
                "sparse",
            ],
        ),
        (
            "grid scen of another map",
            &[
                "grid",
                "{R}/data/movingai/maps/den312d.map",
                "{R}/data/movingai/scen/arena.map.scen",
                "--planner",
                "astar",
            ],
        ),
        (
            "grid missing map",
            &[
                "grid",
                "{D}/no.map",
                "{R}/data/movingai/scen/arena.map.scen",
                "--planner",
                "astar",
            ],
        ),
        (
            "render missing trace",
            &["render", "{D}/no.csv", "--out", "x.svg"],
        ),
        ("validate missing trace", &["validate", "{D}/no.csv"]),
    ];
    for (what, args) in rows {
        t.row(what, args);
    }
    let tr = t.trace("good.csv", &|s| s.to_string());
    t.row(
        "render --out of an unknown kind",
        &["render", &tr, "--out", "x.png"],
    );
    t.row(
        "render --out into a missing directory",
        &["render", &tr, "--out", "/nonexistent-dir/x.svg"],
    );
    t.row(
        "render --out the trace itself",
        &["render", &tr, "--out", &tr],
    );
    t.row("validate --slack nan", &["validate", &tr, "--slack", "nan"]);
    t.row(
        "validate --slack negative",
        &["validate", &tr, "--slack", "-1"],
    );
    t.row(
        "validate --substeps zero",
        &["validate", &tr, "--substeps", "0"],
    );
    t.row("validate --slack inf", &["validate", &tr, "--slack", "inf"]);
    t.row(
        "validate --substeps negative",
        &["validate", &tr, "--substeps", "-4"],
    );
    t.row(
        "validate --scenario unknown",
        &["validate", &tr, "--scenario", "fig9"],
    );
    t.row(
        "validate --scenario of another instance",
        &["validate", &tr, "--scenario", "fig8-rotate"],
    );
}

fn maps(t: &mut Table) {
    let variants: &[(&str, &str, &str)] = &[
        ("no type line", "type octile\n", ""),
        ("unknown type", "type octile", "type hexagonal"),
        ("height zero", "height 3", "height 0"),
        ("height negative", "height 3", "height -3"),
        ("height word", "height 3", "height three"),
        ("height huge", "height 3", "height 1000000000"),
        ("width huge", "width 4", "width 99999999999"),
        ("width missing", "width 4\n", ""),
        ("no map line", "map\n", ""),
        ("row too short", "\n.@..\n", "\n.@.\n"),
        ("row too long", "\n.@..\n", "\n.@...\n"),
        ("unknown character", "\n.@..\n", "\n.@x.\n"),
        ("one row missing", "....\n.@..\n", ".@..\n"),
        (
            "an extra row",
            "....\n.@..\n....\n",
            "....\n.@..\n....\n....\n",
        ),
        ("header twice", "height 3\n", "height 3\nheight 3\n"),
    ];
    for (what, from, to) in variants {
        assert!(SMALL_MAP.contains(from), "{what}");
        let name = format!("map-{}", what.replace(' ', "-"));
        std::fs::create_dir_all(t.d.join(&name)).unwrap();
        let m = t.file(
            &format!("{name}/small.map"),
            &SMALL_MAP.replacen(from, to, 1),
        );
        let s = t.file(&format!("{name}/small.map.scen"), SMALL_SCEN);
        t.row(
            &format!("map {what} (grid)"),
            &["grid", &m, &s, "--planner", "astar"],
        );
    }
    let m = t.file("empty.map", "");
    let s = t.file("empty.map.scen", SMALL_SCEN);
    t.row(
        "map empty file (grid)",
        &["grid", &m, &s, "--planner", "astar"],
    );
    // The same kinds through a scenario's `map` field.
    for (what, text) in [
        (
            "row too short",
            SMALL_MAP.replacen("\n.@..\n", "\n.@.\n", 1),
        ),
        (
            "height huge",
            SMALL_MAP.replacen("height 3", "height 1000000000", 1),
        ),
        (
            "unknown character",
            SMALL_MAP.replacen("\n.@..\n", "\n.@x.\n", 1),
        ),
    ] {
        let name = format!("scn-{}.map", what.replace(' ', "-"));
        t.file(&name, &text);
        let p = t.toml(
            &format!("scn-{}.toml", what.replace(' ', "-")),
            OBSTACLES,
            &format!("map = {{ file = \"{name}\", cell = 100.0 }}"),
        );
        t.row(&format!("map {what} (scenario)"), &["run", &p]);
    }
    t.file("scn-good.map", SMALL_MAP);
    for (what, to) in [
        ("cell zero", "cell = 0.0"),
        ("cell negative", "cell = -10.0"),
        ("cell nan", "cell = nan"),
        ("cell huge", "cell = 1e308"),
        ("origin of three", "cell = 100.0, origin = [0.0, 0.0, 0.0]"),
        ("unknown key", "cell = 100.0, scale = 2"),
    ] {
        let p = t.toml(
            &format!("scn-map-{}.toml", what.replace(' ', "-")),
            OBSTACLES,
            &format!("map = {{ file = \"scn-good.map\", {to} }}"),
        );
        t.row(&format!("scenario map {what}"), &["run", &p]);
    }
}

fn scens(t: &mut Table) {
    std::fs::create_dir_all(t.d.join("scen")).unwrap();
    let m = t.file("scen/small.map", SMALL_MAP);
    let row = "0\tsmall.map\t4\t3\t0\t0\t3\t2\t3.82842712";
    let variants: &[(&str, String)] = &[
        ("no version line", format!("{row}\n")),
        ("version 2", format!("version 2\n{row}\n")),
        ("version 1.5", format!("version 1.5\n{row}\n")),
        (
            "eight fields",
            format!("version 1\n{}\n", row.rsplit_once('\t').unwrap().0),
        ),
        ("ten fields", format!("version 1\n{row}\t7\n")),
        (
            "start x word",
            format!("version 1\n{}\n", row.replacen("\t0\t0\t", "\tx\t0\t", 1)),
        ),
        (
            "start outside the map",
            format!("version 1\n{}\n", row.replacen("\t0\t0\t", "\t9\t0\t", 1)),
        ),
        (
            "start on a wall",
            format!("version 1\n{}\n", row.replacen("\t0\t0\t", "\t1\t1\t", 1)),
        ),
        (
            "goal negative",
            format!("version 1\n{}\n", row.replacen("\t3\t2\t", "\t-3\t2\t", 1)),
        ),
        (
            "another map's name",
            format!("version 1\n{}\n", row.replacen("small.map", "big.map", 1)),
        ),
        (
            "size disagrees with the map",
            format!("version 1\n{}\n", row.replacen("\t4\t3\t", "\t5\t3\t", 1)),
        ),
        (
            "optimal length nan",
            format!("version 1\n{}\n", row.replacen("3.82842712", "nan", 1)),
        ),
        (
            "optimal length negative",
            format!("version 1\n{}\n", row.replacen("3.82842712", "-1", 1)),
        ),
        (
            "bucket negative",
            format!("version 1\n{}\n", row.replacen("0\t", "-1\t", 1)),
        ),
        ("empty file", String::new()),
    ];
    for (what, text) in variants {
        let s = t.file(&format!("scen/{}.scen", what.replace(' ', "-")), text);
        t.row(
            &format!("scen {what}"),
            &["grid", &m, &s, "--planner", "astar"],
        );
    }
}

/// Replaces the `col`-th comma field (0-based) of the row at time `time`.
fn set_field(text: &str, time: &str, col: usize, to: &str) -> String {
    let mut done = false;
    let mut out: String = text
        .lines()
        .map(|l| {
            if !done && l.starts_with(&format!("{time},")) {
                done = true;
                let mut v: Vec<&str> = l.split(',').collect();
                v[col] = to;
                format!("{}\n", v.join(","))
            } else {
                format!("{l}\n")
            }
        })
        .collect();
    assert!(done, "no row at t = {time}");
    if !text.ends_with('\n') {
        out.pop();
    }
    out
}

fn traces(t: &mut Table) {
    type Edit = Box<dyn Fn(&str) -> String>;
    let rep = |from: &'static str, to: &'static str| -> Edit {
        Box::new(move |s: &str| {
            assert!(s.contains(from), "{from}");
            s.replacen(from, to, 1)
        })
    };
    let edits: Vec<(&str, Edit)> = vec![
        ("empty file", Box::new(|_| String::new())),
        ("no magic line", rep("# ladder trace v1\n", "")),
        (
            "another version",
            rep("# ladder trace v1", "# ladder trace v2"),
        ),
        (
            "no scenario line",
            Box::new(|s| {
                let i = s.find("# scenario:").unwrap();
                let j = i + s[i..].find('\n').unwrap() + 1;
                format!("{}{}", &s[..i], &s[j..])
            }),
        ),
        (
            "no instance line",
            Box::new(|s| {
                let i = s.find("# instance:").unwrap();
                let j = i + s[i..].find('\n').unwrap() + 1;
                format!("{}{}", &s[..i], &s[j..])
            }),
        ),
        ("instance not JSON", rep("# instance: {", "# instance: {{")),
        (
            "instance radius zero",
            rep("\"radius\":10.0", "\"radius\":0.0"),
        ),
        (
            "instance speed negative",
            rep("\"max_speed\":1.0", "\"max_speed\":-1.0"),
        ),
        (
            "instance bounds min above max",
            rep("\"min\":[0.0,0.0]", "\"min\":[900.0,0.0]"),
        ),
        (
            "instance missing the goal",
            rep(",\"goal\":{\"pos\":[[500.0,150.0],[500.0,250.0]]}", ""),
        ),
        (
            "instance ladder nan",
            rep("\"ladder_length\":100.0", "\"ladder_length\":NaN"),
        ),
        ("columns line changed", rep("t,ax,ay,bx,by", "t,x,ay,bx,by")),
        (
            "row of nine fields",
            Box::new(|s| {
                let r = set_field(s, "3", 9, "");
                r.replacen(",\n4,", "\n4,", 1)
            }),
        ),
        (
            "row of eleven fields",
            Box::new(|s| set_field(s, "3", 9, "0,0")),
        ),
        (
            "coordinate word",
            Box::new(|s| set_field(s, "3", 1, "left")),
        ),
        ("coordinate nan", Box::new(|s| set_field(s, "3", 2, "NaN"))),
        ("coordinate inf", Box::new(|s| set_field(s, "3", 3, "inf"))),
        ("time negative", Box::new(|s| set_field(s, "3", 0, "-3"))),
        ("time repeated", Box::new(|s| set_field(s, "3", 0, "2"))),
        ("first time not 0", Box::new(|s| set_field(s, "0", 0, "1"))),
        (
            "end marker count wrong",
            Box::new(|s| {
                let i = s.rfind("# end:").unwrap();
                format!("{}# end: 99 steps\n", &s[..i])
            }),
        ),
        (
            "end marker garbled",
            Box::new(|s| {
                let i = s.rfind("# end:").unwrap();
                format!("{}# end: many steps\n", &s[..i])
            }),
        ),
        (
            "a row after the end",
            Box::new(|s| format!("{s}21,1,1,1,1,0,0,0,0,0\n")),
        ),
        (
            "no rows",
            Box::new(|s| {
                let i = s.find("\n0,").unwrap() + 1;
                let j = s.rfind("# end:").unwrap();
                format!(
                    "{}{}# end: 0 steps\n",
                    &s[..i],
                    &s[j..s.rfind("# end:").unwrap()]
                )
            }),
        ),
    ];
    for (what, edit) in edits {
        let name = format!("trace-{}.csv", what.replace(' ', "-"));
        let p = t.trace(&name, &*edit);
        t.row(
            &format!("trace {what} (render)"),
            &["render", &p, "--out", "x.svg"],
        );
        if matches!(
            what,
            "empty file"
                | "instance radius zero"
                | "coordinate nan"
                | "end marker count wrong"
                | "time negative"
        ) {
            t.row(&format!("trace {what} (validate)"), &["validate", &p]);
        }
    }
}

fn merges(t: &mut Table) {
    std::fs::create_dir_all(t.d.join("merge/empty")).unwrap();
    t.row(
        "merge a missing directory",
        &["bench", "merge", "{D}/merge/none", "--out", "out"],
    );
    t.row(
        "merge an empty directory",
        &["bench", "merge", "{D}/merge/empty", "--out", "out"],
    );
    t.row(
        "merge a file",
        &["bench", "merge", "{R}/Cargo.toml", "--out", "out"],
    );
    t.row("merge nothing", &["bench", "merge", "--out", "out"]);
    let shard = |t: &Table, i: usize| -> String {
        let dir = t.d.join(format!("merge/s{i}"));
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_ladder"))
            .args([
                "bench",
                "smoke",
                "--seeds",
                "1",
                "--shard",
                &format!("{i}/2"),
                "--out",
            ])
            .arg(&dir)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        format!("{{D}}/merge/s{i}")
    };
    let (a, b) = (shard(t, 1), shard(t, 2));
    t.row(
        "merge one shard of two",
        &["bench", "merge", &a, "--out", "out"],
    );
    t.row(
        "merge one shard twice",
        &["bench", "merge", &a, &a, "--out", "out"],
    );
    let copy = |t: &Table, name: &str, edit: &dyn Fn(&Path)| -> String {
        let from = t.d.join("merge/s1");
        let to = t.d.join(format!("merge/{name}"));
        std::fs::create_dir_all(&to).unwrap();
        for e in std::fs::read_dir(&from).unwrap() {
            let p = e.unwrap().path();
            if p.is_file() {
                std::fs::copy(&p, to.join(p.file_name().unwrap())).unwrap();
            }
        }
        edit(&to);
        format!("{{D}}/merge/{name}")
    };
    let edit_file = |file: &'static str, f: &'static dyn Fn(&str) -> String| {
        move |d: &Path| {
            let p = d.join(file);
            let text = std::fs::read_to_string(&p).unwrap();
            std::fs::write(&p, f(&text)).unwrap();
        }
    };
    let cases: Vec<(&str, String)> = vec![
        (
            "no manifest",
            copy(t, "no-manifest", &|d| {
                std::fs::remove_file(d.join("manifest.json")).unwrap()
            }),
        ),
        (
            "no records",
            copy(t, "no-records", &|d| {
                std::fs::remove_file(d.join("records.jsonl")).unwrap()
            }),
        ),
        (
            "no timings",
            copy(t, "no-timings", &|d| {
                std::fs::remove_file(d.join("timings.csv")).unwrap()
            }),
        ),
        (
            "manifest not JSON",
            copy(
                t,
                "bad-manifest",
                &edit_file("manifest.json", &|s| s[..s.len() / 2].to_string()),
            ),
        ),
        (
            "manifest empty",
            copy(
                t,
                "empty-manifest",
                &edit_file("manifest.json", &|_| String::new()),
            ),
        ),
        (
            "a record not JSON",
            copy(
                t,
                "bad-record",
                &edit_file("records.jsonl", &|s| s.replacen('{', "[", 1)),
            ),
        ),
        (
            "a record cut",
            copy(
                t,
                "cut-record",
                &edit_file("records.jsonl", &|s| s[..s.len() - 10].to_string()),
            ),
        ),
        (
            "a record repeated",
            copy(
                t,
                "twice-record",
                &edit_file("records.jsonl", &|s| {
                    let first = s.lines().next().unwrap();
                    format!("{first}\n{s}")
                }),
            ),
        ),
        (
            "a timing not a number",
            copy(
                t,
                "bad-timing",
                &edit_file("timings.csv", &|s| {
                    let mut lines: Vec<String> = s.lines().map(str::to_string).collect();
                    let v: Vec<&str> = lines[1].split(',').collect();
                    let mut w: Vec<String> = v.iter().map(|x| x.to_string()).collect();
                    let n = w.len();
                    w[n - 1] = "fast".into();
                    lines[1] = w.join(",");
                    lines.join("\n") + "\n"
                }),
            ),
        ),
    ];
    for (what, dir) in cases {
        t.row(
            &format!("merge {what}"),
            &["bench", "merge", &dir, &b, "--out", "out"],
        );
    }
    t.row(
        "merge --out an input",
        &["bench", "merge", &a, &b, "--out", &a],
    );
}

/// The result of one row's run.
struct Ran {
    code: Option<i32>,
    stdout: String,
    stderr: String,
    timed_out: bool,
    written: Vec<String>,
}

fn run_row(row: &Row, d: &Path, work: &Path) -> Ran {
    let sub = |a: &str| a.replace("{D}", d.to_str().unwrap()).replace("{R}", REPO);
    std::fs::create_dir_all(work).unwrap();
    let logs = work.with_extension("logs");
    std::fs::create_dir_all(&logs).unwrap();
    let (out_path, err_path) = (logs.join("stdout"), logs.join("stderr"));
    let mut child = Command::new(env!("CARGO_BIN_EXE_ladder"))
        .args(row.args.iter().map(|a| sub(a)))
        .current_dir(work)
        .stdin(Stdio::null())
        .stdout(std::fs::File::create(&out_path).unwrap())
        .stderr(std::fs::File::create(&err_path).unwrap())
        .spawn()
        .unwrap();
    let start = Instant::now();
    let mut timed_out = false;
    let status = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break s;
        }
        if start.elapsed() > Duration::from_secs(10) {
            timed_out = true;
            let _ = child.kill();
            break child.wait().unwrap();
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    let unsub = |s: String| s.replace(d.to_str().unwrap(), "{D}").replace(REPO, "{R}");
    let written = std::fs::read_dir(work)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    Ran {
        code: status.code(),
        stdout: unsub(std::fs::read_to_string(&out_path).unwrap_or_default()),
        stderr: unsub(String::from_utf8_lossy(&std::fs::read(&err_path).unwrap()).into_owned()),
        timed_out,
        written,
    }
}

/// Every row exits 2 with its located message, within 10 s, without a
/// panic, printing nothing on stdout and writing nothing.
#[test]
fn every_bad_input_is_a_located_error_that_writes_nothing() {
    let base = std::env::temp_dir().join(format!("ladder-bit-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&base);
    let d = base.join("in");
    std::fs::create_dir_all(&d).unwrap();
    // A saved run of fig8, 20 steps, the base of the trace rows.
    let trace_path = d.join("base.csv");
    let st = Command::new(env!("CARGO_BIN_EXE_ladder"))
        .args(["run", "fig8", "--step-limit", "20", "--trace"])
        .arg(&trace_path)
        .output()
        .unwrap();
    assert!(st.status.success());
    let trace = std::fs::read_to_string(&trace_path).unwrap();
    let mut t = Table::new(&d, trace);
    build(&mut t);
    let rows = t.rows;
    assert!(rows.len() >= 180, "{} rows", rows.len());
    // Run the rows on a few threads, each in its own working directory.
    let next = std::sync::atomic::AtomicUsize::new(0);
    let results: Vec<std::sync::Mutex<Option<Ran>>> =
        rows.iter().map(|_| std::sync::Mutex::new(None)).collect();
    std::thread::scope(|s| {
        for _ in 0..4 {
            s.spawn(|| {
                loop {
                    let i = next.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
                    if i >= rows.len() {
                        break;
                    }
                    let work = base.join(format!("w{i}"));
                    *results[i].lock().unwrap() = Some(run_row(&rows[i], &d, &work));
                }
            });
        }
    });
    let ran: Vec<Ran> = results
        .into_iter()
        .map(|m| m.into_inner().unwrap().unwrap())
        .collect();
    let discover = std::env::var_os("LADDER_TABLE_DISCOVER").is_some();
    let mut failures = Vec::new();
    let mut table = String::new();
    for (row, r) in rows.iter().zip(&ran) {
        let expected = EXPECTED.iter().find(|(id, _)| *id == row.id).map(|e| e.1);
        let first = r.stderr.lines().next().unwrap_or("").to_string();
        if discover {
            println!("DISCOVER\t{}\t{:?}\t{}", row.id, r.code, first);
            continue;
        }
        let mut why = Vec::new();
        if r.timed_out {
            why.push("still running after 10 s".to_string());
        }
        if r.code != Some(2) {
            why.push(format!("exit {:?}", r.code));
        }
        if r.stderr.contains("panicked") {
            why.push("panicked".into());
        }
        if !r.stdout.is_empty() {
            why.push(format!("printed {:?}", r.stdout));
        }
        if !r.written.is_empty() {
            why.push(format!("wrote {:?}", r.written));
        }
        match expected {
            None => why.push("no expected message in EXPECTED".into()),
            Some(e) if !r.stderr.starts_with(e) => {
                why.push(format!("stderr {:?} does not start with {e:?}", r.stderr))
            }
            Some(_) => {}
        }
        if !why.is_empty() {
            failures.push(format!("{} {:?}: {}", row.id, row.args, why.join("; ")));
        }
        table.push_str(&format!(
            "| {} | `ladder {}` | {} | `{}` |\n",
            row.id.replace('|', "\\|"),
            row.args.join(" ").replace('|', "\\|").replace('`', "'"),
            r.code.map_or("killed".to_string(), |c| c.to_string()),
            expected.unwrap_or("").replace('|', "\\|").replace('`', "'"),
        ));
    }
    for (id, _) in EXPECTED {
        if !rows.iter().any(|r| r.id == *id) {
            failures.push(format!("{id}: in EXPECTED but not a row"));
        }
    }
    let _ = std::fs::remove_dir_all(&base);
    if discover {
        return;
    }
    assert!(
        failures.is_empty(),
        "{} of {} rows fail:\n{}",
        failures.len(),
        rows.len(),
        failures.join("\n")
    );
    if std::env::var_os("LADDER_WRITE_TABLE").is_some() {
        let doc = format!(
            "# Bad inputs and their messages\n\n\
             Generated by `LADDER_WRITE_TABLE=1 cargo test --release --test bad_input_table` \
             (tests/bad_input_table.rs): {} bad inputs, each run in an empty directory of its own; \
             each exits 2 with the message below (a prefix of stderr), within 10 s, without a panic, \
             printing nothing on stdout and writing no file. `{{D}}` is the directory of the input \
             files (each a fig8 scenario, trace, map or scen file with the one change the row \
             names), `{{R}}` the repository. The inputs of issue 12's own list (those that got through before it) are in \
             tests/reliability.rs (`bad_inputs_are_located_errors_and_write_nothing`).\n\n\
             | row | command | exit | stderr starts with |\n|---|---|---|---|\n{table}",
            rows.len()
        );
        std::fs::write(Path::new(REPO).join("docs/bad-inputs.md"), doc).unwrap();
    }
}

/// The expected start of stderr for each row, by id.
const EXPECTED: &[(&str, &str)] = &[
    // BEGIN EXPECTED
    (
        "toml ladder string",
        "error: {D}/ladder-string.toml:5: invalid type: string \"x\", expected f64",
    ),
    (
        "toml ladder nan",
        "error: {D}/ladder-nan.toml: ladder: expected a finite number > 0, got NaN",
    ),
    (
        "toml ladder inf",
        "error: {D}/ladder-inf.toml: ladder: expected a finite number > 0, got inf",
    ),
    (
        "toml ladder -inf",
        "error: {D}/ladder--inf.toml: ladder: expected a finite number > 0, got -inf",
    ),
    (
        "toml ladder negative",
        "error: {D}/ladder-negative.toml: ladder: expected a finite number > 0, got -5",
    ),
    (
        "toml ladder zero",
        "error: {D}/ladder-zero.toml: ladder: expected a finite number > 0, got 0",
    ),
    (
        "toml ladder huge",
        "error: {D}/ladder-huge.toml: ladder: expected a length of at most 1e9, got 1e308",
    ),
    (
        "toml robots.a.radius string",
        "error: {D}/robots-a-radius-string.toml:14: invalid type: string \"x\", expected f64",
    ),
    (
        "toml robots.a.radius nan",
        "error: {D}/robots-a-radius-nan.toml: robots.a.radius: expected a finite number > 0, got NaN",
    ),
    (
        "toml robots.a.radius inf",
        "error: {D}/robots-a-radius-inf.toml: robots.a.radius: expected a finite number > 0, got inf",
    ),
    (
        "toml robots.a.radius -inf",
        "error: {D}/robots-a-radius--inf.toml: robots.a.radius: expected a finite number > 0, got -inf",
    ),
    (
        "toml robots.a.radius negative",
        "error: {D}/robots-a-radius-negative.toml: robots.a.radius: expected a finite number > 0, got -5",
    ),
    (
        "toml robots.a.radius zero",
        "error: {D}/robots-a-radius-zero.toml: robots.a.radius: expected a finite number > 0, got 0",
    ),
    (
        "toml robots.a.radius huge",
        "error: {D}/robots-a-radius-huge.toml: robots.a.radius: expected a length of at most 1e9, got 1e308",
    ),
    (
        "toml robots.a.max_speed string",
        "error: {D}/robots-a-max_speed-string.toml:14: invalid type: string \"x\", expected f64",
    ),
    (
        "toml robots.a.max_speed nan",
        "error: {D}/robots-a-max_speed-nan.toml: robots.a.max_speed: expected a finite number > 0, got NaN",
    ),
    (
        "toml robots.a.max_speed inf",
        "error: {D}/robots-a-max_speed-inf.toml: robots.a.max_speed: expected a finite number > 0, got inf",
    ),
    (
        "toml robots.a.max_speed -inf",
        "error: {D}/robots-a-max_speed--inf.toml: robots.a.max_speed: expected a finite number > 0, got -inf",
    ),
    (
        "toml robots.a.max_speed negative",
        "error: {D}/robots-a-max_speed-negative.toml: robots.a.max_speed: expected a finite number > 0, got -5",
    ),
    (
        "toml robots.a.max_speed zero",
        "error: {D}/robots-a-max_speed-zero.toml: robots.a.max_speed: expected a finite number > 0, got 0",
    ),
    (
        "toml robots.a.max_speed huge",
        "error: {D}/robots-a-max_speed-huge.toml: robots.a.max_speed: expected a length of at most 1e9, got 1e308",
    ),
    (
        "toml robots.b.radius string",
        "error: {D}/robots-b-radius-string.toml:15: invalid type: string \"x\", expected f64",
    ),
    (
        "toml robots.b.radius nan",
        "error: {D}/robots-b-radius-nan.toml: robots.b.radius: expected a finite number > 0, got NaN",
    ),
    (
        "toml robots.b.radius inf",
        "error: {D}/robots-b-radius-inf.toml: robots.b.radius: expected a finite number > 0, got inf",
    ),
    (
        "toml robots.b.radius -inf",
        "error: {D}/robots-b-radius--inf.toml: robots.b.radius: expected a finite number > 0, got -inf",
    ),
    (
        "toml robots.b.radius negative",
        "error: {D}/robots-b-radius-negative.toml: robots.b.radius: expected a finite number > 0, got -5",
    ),
    (
        "toml robots.b.radius zero",
        "error: {D}/robots-b-radius-zero.toml: robots.b.radius: expected a finite number > 0, got 0",
    ),
    (
        "toml robots.b.radius huge",
        "error: {D}/robots-b-radius-huge.toml: robots.b.radius: expected a length of at most 1e9, got 1e308",
    ),
    (
        "toml robots.b.max_speed string",
        "error: {D}/robots-b-max_speed-string.toml:15: invalid type: string \"x\", expected f64",
    ),
    (
        "toml robots.b.max_speed nan",
        "error: {D}/robots-b-max_speed-nan.toml: robots.b.max_speed: expected a finite number > 0, got NaN",
    ),
    (
        "toml robots.b.max_speed inf",
        "error: {D}/robots-b-max_speed-inf.toml: robots.b.max_speed: expected a finite number > 0, got inf",
    ),
    (
        "toml robots.b.max_speed -inf",
        "error: {D}/robots-b-max_speed--inf.toml: robots.b.max_speed: expected a finite number > 0, got -inf",
    ),
    (
        "toml robots.b.max_speed negative",
        "error: {D}/robots-b-max_speed-negative.toml: robots.b.max_speed: expected a finite number > 0, got -5",
    ),
    (
        "toml robots.b.max_speed zero",
        "error: {D}/robots-b-max_speed-zero.toml: robots.b.max_speed: expected a finite number > 0, got 0",
    ),
    (
        "toml robots.b.max_speed huge",
        "error: {D}/robots-b-max_speed-huge.toml: robots.b.max_speed: expected a length of at most 1e9, got 1e308",
    ),
    (
        "toml start.a.x string",
        "error: {D}/start-a-x-string.toml:18: invalid type: string \"x\", expected f64",
    ),
    (
        "toml start.a.x nan",
        "error: {D}/start-a-x-nan.toml: start.a: expected a finite number, got NaN",
    ),
    (
        "toml start.a.x inf",
        "error: {D}/start-a-x-inf.toml: start.a: expected a finite number, got inf",
    ),
    (
        "toml start.a.x -inf",
        "error: {D}/start-a-x--inf.toml: start.a: expected a finite number, got -inf",
    ),
    (
        "toml start.a.x negative",
        "error: {D}/start-a-x-negative.toml: start: the robots are 145.000 apart, so the offset |D - l| / 2 = 22.500 exceeds the robot radius 10;",
    ),
    (
        "toml start.a.x zero",
        "error: {D}/start-a-x-zero.toml: start: the robots are 141.421 apart, so the offset |D - l| / 2 = 20.711 exceeds the robot radius 10;",
    ),
    (
        "toml start.a.x huge",
        "error: {D}/start-a-x-huge.toml: start.a: expected coordinates within +-1e9, got 1e308",
    ),
    (
        "toml start.b.y string",
        "error: {D}/start-b-y-string.toml:19: invalid type: string \"x\", expected f64",
    ),
    (
        "toml start.b.y nan",
        "error: {D}/start-b-y-nan.toml: start.b: expected a finite number, got NaN",
    ),
    (
        "toml start.b.y inf",
        "error: {D}/start-b-y-inf.toml: start.b: expected a finite number, got inf",
    ),
    (
        "toml start.b.y -inf",
        "error: {D}/start-b-y--inf.toml: start.b: expected a finite number, got -inf",
    ),
    (
        "toml start.b.y negative",
        "error: {D}/start-b-y-negative.toml: start: the robots are 155.000 apart, so the offset |D - l| / 2 = 27.500 exceeds the robot radius 10;",
    ),
    (
        "toml start.b.y zero",
        "error: {D}/start-b-y-zero.toml: start: the robots are 150.000 apart, so the offset |D - l| / 2 = 25.000 exceeds the robot radius 10;",
    ),
    (
        "toml start.b.y huge",
        "error: {D}/start-b-y-huge.toml: start.b: expected coordinates within +-1e9, got 1e308",
    ),
    (
        "toml goal.a.x string",
        "error: {D}/goal-a-x-string.toml:22: invalid type: string \"x\", expected f64",
    ),
    (
        "toml goal.a.x nan",
        "error: {D}/goal-a-x-nan.toml: goal.a: expected a finite number, got NaN",
    ),
    (
        "toml goal.a.x inf",
        "error: {D}/goal-a-x-inf.toml: goal.a: expected a finite number, got inf",
    ),
    (
        "toml goal.a.x -inf",
        "error: {D}/goal-a-x--inf.toml: goal.a: expected a finite number, got -inf",
    ),
    (
        "toml goal.a.x negative",
        "error: {D}/goal-a-x-negative.toml: goal: the robots are 514.806 apart, so the offset |D - l| / 2 = 207.403 exceeds the robot radius 10;",
    ),
    (
        "toml goal.a.x zero",
        "error: {D}/goal-a-x-zero.toml: goal: the robots are 509.902 apart, so the offset |D - l| / 2 = 204.951 exceeds the robot radius 10;",
    ),
    (
        "toml goal.a.x huge",
        "error: {D}/goal-a-x-huge.toml: goal.a: expected coordinates within +-1e9, got 1e308",
    ),
    (
        "toml goal.b.y string",
        "error: {D}/goal-b-y-string.toml:23: invalid type: string \"x\", expected f64",
    ),
    (
        "toml goal.b.y nan",
        "error: {D}/goal-b-y-nan.toml: goal.b: expected a finite number, got NaN",
    ),
    (
        "toml goal.b.y inf",
        "error: {D}/goal-b-y-inf.toml: goal.b: expected a finite number, got inf",
    ),
    (
        "toml goal.b.y -inf",
        "error: {D}/goal-b-y--inf.toml: goal.b: expected a finite number, got -inf",
    ),
    (
        "toml goal.b.y negative",
        "error: {D}/goal-b-y-negative.toml: goal: the robots are 155.000 apart, so the offset |D - l| / 2 = 27.500 exceeds the robot radius 10;",
    ),
    (
        "toml goal.b.y zero",
        "error: {D}/goal-b-y-zero.toml: goal: the robots are 150.000 apart, so the offset |D - l| / 2 = 25.000 exceeds the robot radius 10;",
    ),
    (
        "toml goal.b.y huge",
        "error: {D}/goal-b-y-huge.toml: goal.b: expected coordinates within +-1e9, got 1e308",
    ),
    (
        "toml bounds.max.x string",
        "error: {D}/bounds-max-x-string.toml:8: invalid type: string \"x\", expected f64",
    ),
    (
        "toml bounds.max.x nan",
        "error: {D}/bounds-max-x-nan.toml: workspace.bounds.max: expected a finite number, got NaN",
    ),
    (
        "toml bounds.max.x inf",
        "error: {D}/bounds-max-x-inf.toml: workspace.bounds.max: expected a finite number, got inf",
    ),
    (
        "toml bounds.max.x -inf",
        "error: {D}/bounds-max-x--inf.toml: workspace.bounds.max: expected a finite number, got -inf",
    ),
    (
        "toml bounds.max.x negative",
        "error: {D}/bounds-max-x-negative.toml: workspace.bounds: expected min < max in both axes, got min [0, 0] max [-5, 400]",
    ),
    (
        "toml bounds.max.x zero",
        "error: {D}/bounds-max-x-zero.toml: workspace.bounds: expected min < max in both axes, got min [0, 0] max [0, 400]",
    ),
    (
        "toml bounds.max.x huge",
        "error: {D}/bounds-max-x-huge.toml: workspace.bounds.max: expected coordinates within +-1e9, got 1e308",
    ),
    (
        "toml rectangle.min.y string",
        "error: {D}/rectangle-min-y-string.toml:10: invalid type: string \"x\", expected f64",
    ),
    (
        "toml rectangle.min.y nan",
        "error: {D}/rectangle-min-y-nan.toml: workspace.obstacles[0].rectangle.min: expected a finite number, got NaN",
    ),
    (
        "toml rectangle.min.y inf",
        "error: {D}/rectangle-min-y-inf.toml: workspace.obstacles[0].rectangle.min: expected a finite number, got inf",
    ),
    (
        "toml rectangle.min.y -inf",
        "error: {D}/rectangle-min-y--inf.toml: workspace.obstacles[0].rectangle.min: expected a finite number, got -inf",
    ),
    (
        "toml rectangle.min.y huge",
        "error: {D}/rectangle-min-y-huge.toml: workspace.obstacles[0].rectangle.min: expected coordinates within +-1e9, got 1e308",
    ),
    (
        "toml rectangle.max.x string",
        "error: {D}/rectangle-max-x-string.toml:10: invalid type: string \"x\", expected f64",
    ),
    (
        "toml rectangle.max.x nan",
        "error: {D}/rectangle-max-x-nan.toml: workspace.obstacles[0].rectangle.max: expected a finite number, got NaN",
    ),
    (
        "toml rectangle.max.x inf",
        "error: {D}/rectangle-max-x-inf.toml: workspace.obstacles[0].rectangle.max: expected a finite number, got inf",
    ),
    (
        "toml rectangle.max.x -inf",
        "error: {D}/rectangle-max-x--inf.toml: workspace.obstacles[0].rectangle.max: expected a finite number, got -inf",
    ),
    (
        "toml rectangle.max.x negative",
        "error: {D}/rectangle-max-x-negative.toml: workspace.obstacles[0].rectangle: expected min < max in both axes, got min [250, 150] max [-5, 250]",
    ),
    (
        "toml rectangle.max.x zero",
        "error: {D}/rectangle-max-x-zero.toml: workspace.obstacles[0].rectangle: expected min < max in both axes, got min [250, 150] max [0, 250]",
    ),
    (
        "toml rectangle.max.x huge",
        "error: {D}/rectangle-max-x-huge.toml: workspace.obstacles[0].rectangle.max: expected coordinates within +-1e9, got 1e308",
    ),
    (
        "toml run.step_limit string",
        "error: {D}/run-step_limit-string.toml:27: invalid type: string \"x\", expected u64",
    ),
    (
        "toml run.step_limit nan",
        "error: {D}/run-step_limit-nan.toml:27: invalid type: floating point `NaN`, expected u64",
    ),
    (
        "toml run.step_limit inf",
        "error: {D}/run-step_limit-inf.toml:27: invalid type: floating point `inf`, expected u64",
    ),
    (
        "toml run.step_limit -inf",
        "error: {D}/run-step_limit--inf.toml:27: invalid type: floating point `-inf`, expected u64",
    ),
    (
        "toml run.step_limit negative",
        "error: {D}/run-step_limit-negative.toml:27: invalid value: integer `-5`, expected u64",
    ),
    (
        "toml run.step_limit zero",
        "error: {D}/run-step_limit-zero.toml: run.step_limit: expected an integer >= 1 (the number of unit steps a run may take), got 0",
    ),
    (
        "toml run.step_limit huge",
        "error: {D}/run-step_limit-huge.toml:27: invalid type: integer `99999999999999999999` as i128, expected u64",
    ),
    (
        "toml name wrong type",
        "error: {D}/name-wrong-type.toml:3: invalid type: integer `8`, expected a string",
    ),
    (
        "toml description wrong type",
        "error: {D}/description-wrong-type.toml:4: invalid type: sequence, expected a string",
    ),
    (
        "toml ladder missing",
        "error: {D}/ladder-missing.toml:1: missing field `ladder`",
    ),
    (
        "toml ladder duplicate",
        "error: {D}/ladder-duplicate.toml:6: duplicate key",
    ),
    (
        "toml unknown top-level key",
        "error: {D}/unknown-top-level-key.toml:6: unknown field `colour`, expected one of `name`, `description`, `ladder`, `workspace`, `robots`, `start`,",
    ),
    (
        "toml workspace unknown key",
        "error: {D}/workspace-unknown-key.toml:8: unknown field `walls`, expected one of `bounds`, `map`, `obstacles`",
    ),
    (
        "toml workspace duplicate table",
        "error: {D}/workspace-duplicate-table.toml:13: duplicate key",
    ),
    (
        "toml bounds min above max",
        "error: {D}/bounds-min-above-max.toml: workspace.bounds: expected min < max in both axes, got min [700, 0] max [600, 400]",
    ),
    (
        "toml bounds unknown key",
        "error: {D}/bounds-unknown-key.toml:8: unknown field `mid`, expected `min` or `max`",
    ),
    (
        "toml bounds missing max",
        "error: {D}/bounds-missing-max.toml:8: missing field `max`",
    ),
    (
        "toml bounds wrong type",
        "error: {D}/bounds-wrong-type.toml:8: invalid type: floating point `600.0`, expected struct BoxSpec",
    ),
    (
        "toml point of one number",
        "error: {D}/point-of-one-number.toml:18: invalid length 1, expected a point [x, y] of two numbers",
    ),
    (
        "toml point empty",
        "error: {D}/point-empty.toml:18: invalid length 0, expected a point [x, y] of two numbers",
    ),
    (
        "toml point of strings",
        "error: {D}/point-of-strings.toml:18: invalid type: string \"100\", expected f64",
    ),
    (
        "toml start.a missing",
        "error: {D}/start-a-missing.toml:17: missing field `a`",
    ),
    (
        "toml start.a duplicate",
        "error: {D}/start-a-duplicate.toml:19: duplicate key",
    ),
    (
        "toml start unknown robot",
        "error: {D}/start-unknown-robot.toml:19: unknown field `c`, expected `a` or `b`",
    ),
    (
        "toml start table missing",
        "error: {D}/start-table-missing.toml:1: missing field `start`",
    ),
    (
        "toml goal table missing",
        "error: {D}/goal-table-missing.toml:1: missing field `goal`",
    ),
    (
        "toml goal inside the obstacle",
        "error: {D}/goal-inside-the-obstacle.toml: goal.a: robot A hit obstacle 0; expected a free configuration",
    ),
    (
        "toml start outside the bounds",
        "error: {D}/start-outside-the-bounds.toml: start.a: robot A left the workspace bounds; expected a free configuration",
    ),
    (
        "toml start disk past the bounds",
        "error: {D}/start-disk-past-the-bounds.toml: start.a: robot A left the workspace bounds; expected a free configuration",
    ),
    (
        "toml goal with a stretched ladder",
        "error: {D}/goal-with-a-stretched-ladder.toml: goal: the robots are 150.000 apart, so the offset |D - l| / 2 = 25.000 exceeds the robot radius 10;",
    ),
    (
        "toml robot unknown key",
        "error: {D}/robot-unknown-key.toml:14: unknown field `colour`, expected `radius` or `max_speed`",
    ),
    (
        "toml robot duplicate key",
        "error: {D}/robot-duplicate-key.toml:14: duplicate key",
    ),
    (
        "toml robot wrong type",
        "error: {D}/robot-wrong-type.toml:14: invalid type: floating point `10.0`, expected struct RobotSpec",
    ),
    (
        "toml robots unknown robot",
        "error: {D}/robots-unknown-robot.toml:16: unknown field `c`, expected `a` or `b`",
    ),
    (
        "toml run unknown key",
        "error: {D}/run-unknown-key.toml:28: unknown field `steps`, expected one of `policy`, `partner`, `step_limit`, `finish_region`",
    ),
    (
        "toml run.policy unknown",
        "error: {D}/run-policy-unknown.toml: run.policy: dijkstra: unknown policy `dijkstra`; expected one of alg1, alg2, alg3:TYPE, lss-lrta, rtaa, lrta,",
    ),
    (
        "toml run.policy wrong type",
        "error: {D}/run-policy-wrong-type.toml:26: invalid type: integer `16`, expected a string",
    ),
    (
        "toml run.policy empty",
        "error: {D}/run-policy-empty.toml: run.policy: : unknown policy ``; expected one of alg1, alg2, alg3:TYPE, lss-lrta, rtaa, lrta, rta, tba,",
    ),
    (
        "toml run.partner out of range",
        "error: {D}/run-partner-out-of-range.toml: run.partner: rtaa:budget=0: budget: expected an integer from 1 to 1000000, got `0`",
    ),
    (
        "toml run.step_limit float",
        "error: {D}/run-step_limit-float.toml:27: invalid type: floating point `30.5`, expected u64",
    ),
    (
        "toml run.finish_region min above max",
        "error: {D}/run-finish_region-min-above-max.toml: run.finish_region: expected min < max in both axes, got min [500, 400] max [420, 0]",
    ),
    (
        "toml run.finish_region wrong type",
        "error: {D}/run-finish_region-wrong-type.toml:28: invalid type: floating point `1.0`, expected a sequence",
    ),
    (
        "toml obstacle unknown kind",
        "error: {D}/obstacle-unknown-kind.toml:10: unknown variant `triangle`, expected one of `rectangle`, `circle`, `polygon`",
    ),
    (
        "toml obstacle wrong type",
        "error: {D}/obstacle-wrong-type.toml:10: wanted string or table",
    ),
    (
        "toml obstacles wrong type",
        "error: {D}/obstacles-wrong-type.toml:9: invalid type: integer `3`, expected a sequence",
    ),
    (
        "toml rectangle min above max",
        "error: {D}/rectangle-min-above-max.toml: workspace.obstacles[0].rectangle: expected min < max in both axes, got min [350, 150] max [250, 250]",
    ),
    (
        "toml rectangle unknown key",
        "error: {D}/rectangle-unknown-key.toml:10: unknown field `z`, expected `min` or `max`",
    ),
    (
        "toml rectangle missing min",
        "error: {D}/rectangle-missing-min.toml:10: missing field `min`",
    ),
    (
        "toml circle radius zero",
        "error: {D}/circle-radius-zero.toml: workspace.obstacles[0].circle.radius: expected a finite number > 0, got 0",
    ),
    (
        "toml circle radius negative",
        "error: {D}/circle-radius-negative.toml: workspace.obstacles[0].circle.radius: expected a finite number > 0, got -3",
    ),
    (
        "toml circle radius nan",
        "error: {D}/circle-radius-nan.toml: workspace.obstacles[0].circle.radius: expected a finite number > 0, got NaN",
    ),
    (
        "toml name empty",
        "error: {D}/name-empty.toml: name: expected a non-empty name (or none: the file's stem), got \"\"",
    ),
    (
        "toml name blank",
        "error: {D}/name-blank.toml: name: expected a non-empty name (or none: the file's stem), got \"   \"",
    ),
    (
        "toml circle centre inf",
        "error: {D}/circle-centre-inf.toml: workspace.obstacles[0].circle.center: expected a finite number, got inf",
    ),
    (
        "toml circle sides 2",
        "error: {D}/circle-sides-2.toml: workspace.obstacles[0].circle.sides: expected an integer in [3, 1024], got 2",
    ),
    (
        "toml circle sides huge",
        "error: {D}/circle-sides-huge.toml: workspace.obstacles[0].circle.sides: expected an integer in [3, 1024], got 4000000000",
    ),
    (
        "toml circle sides negative",
        "error: {D}/circle-sides-negative.toml:10: invalid value: integer `-8`, expected usize",
    ),
    (
        "toml circle missing radius",
        "error: {D}/circle-missing-radius.toml:10: missing field `radius`",
    ),
    (
        "toml polygon of two points",
        "error: {D}/polygon-of-two-points.toml: workspace.obstacles[0].polygon: expected at least three points that are not collinear",
    ),
    (
        "toml polygon empty",
        "error: {D}/polygon-empty.toml: workspace.obstacles[0].polygon: expected at least three points that are not collinear",
    ),
    (
        "toml polygon not convex",
        "error: {D}/polygon-not-convex.toml: workspace.obstacles[0].polygon: expected the vertices of a convex polygon,",
    ),
    (
        "toml polygon collinear",
        "error: {D}/polygon-collinear.toml: workspace.obstacles[0].polygon: expected at least three points that are not collinear",
    ),
    (
        "toml polygon nan vertex",
        "error: {D}/polygon-nan-vertex.toml: workspace.obstacles[0].polygon: expected a finite number, got NaN",
    ),
    (
        "toml obstacle over the start",
        "error: {D}/obstacle-over-the-start.toml: start.a: robot A hit obstacle 0; expected a free configuration",
    ),
    (
        "toml map file missing",
        "error: {D}/map-file-missing.toml: workspace.map.file: cannot read {D}/no-such.map: No such file or directory (os error 2)",
    ),
    (
        "toml syntax unterminated string",
        "error: {D}/syntax-unterminated-string.toml:3: invalid basic string, expected `\"`",
    ),
    (
        "toml syntax no value",
        "error: {D}/syntax-no-value.toml:5: string values must be quoted, expected literal string",
    ),
    (
        "toml syntax bare word",
        "error: {D}/syntax-bare-word.toml:5: string values must be quoted, expected literal string",
    ),
    (
        "toml syntax unclosed table",
        "error: {D}/syntax-unclosed-table.toml:13: unclosed table, expected `]`",
    ),
    (
        "toml empty file",
        "error: {D}/empty.toml:1: missing field `ladder`",
    ),
    (
        "toml binary file",
        "error: {D}/binary.toml:1: key with no value, expected `=`",
    ),
    (
        "toml cut in the middle",
        "error: {D}/cut.toml:8: unclosed array, expected `]`",
    ),
    (
        "json /ladder missing",
        "error: {D}/missing-ladder.json:64: missing field `ladder`",
    ),
    (
        "json /start missing",
        "error: {D}/missing-start.json:55: missing field `start`",
    ),
    (
        "json /goal missing",
        "error: {D}/missing-goal.json:55: missing field `goal`",
    ),
    (
        "json /start/b missing",
        "error: {D}/missing-start-b.json:34: missing field `b`",
    ),
    (
        "json /goal/a missing",
        "error: {D}/missing-goal-a.json:8: missing field `a`",
    ),
    (
        "json /ladder string",
        "error: {D}/json-ladder-string.json:13: invalid type: string \"10\", expected f64",
    ),
    (
        "json /ladder null",
        "error: {D}/json-ladder-null.json:13: invalid type: null, expected f64",
    ),
    (
        "json /ladder negative",
        "error: {D}/json-ladder-negative.json: ladder: expected a finite number > 0, got -5",
    ),
    (
        "json /ladder zero",
        "error: {D}/json-ladder-zero.json: ladder: expected a finite number > 0, got 0",
    ),
    (
        "json /ladder huge",
        "error: {D}/json-ladder-huge.json: ladder: expected a length of at most 1e9, got 1e300",
    ),
    (
        "json /ladder bool",
        "error: {D}/json-ladder-bool.json:13: invalid type: boolean `true`, expected f64",
    ),
    (
        "json /robots/a/radius string",
        "error: {D}/json-robots-a-radius-string.json:18: invalid type: string \"10\", expected f64",
    ),
    (
        "json /robots/a/radius null",
        "error: {D}/json-robots-a-radius-null.json:18: invalid type: null, expected f64",
    ),
    (
        "json /robots/a/radius negative",
        "error: {D}/json-robots-a-radius-negative.json: robots.a.radius: expected a finite number > 0, got -5",
    ),
    (
        "json /robots/a/radius zero",
        "error: {D}/json-robots-a-radius-zero.json: robots.a.radius: expected a finite number > 0, got 0",
    ),
    (
        "json /robots/a/radius huge",
        "error: {D}/json-robots-a-radius-huge.json: robots.a.radius: expected a length of at most 1e9, got 1e300",
    ),
    (
        "json /robots/a/radius bool",
        "error: {D}/json-robots-a-radius-bool.json:18: invalid type: boolean `true`, expected f64",
    ),
    (
        "json /robots/b/max_speed string",
        "error: {D}/json-robots-b-max_speed-string.json:21: invalid type: string \"10\", expected f64",
    ),
    (
        "json /robots/b/max_speed null",
        "error: {D}/json-robots-b-max_speed-null.json:21: invalid type: null, expected f64",
    ),
    (
        "json /robots/b/max_speed negative",
        "error: {D}/json-robots-b-max_speed-negative.json: robots.b.max_speed: expected a finite number > 0, got -5",
    ),
    (
        "json /robots/b/max_speed zero",
        "error: {D}/json-robots-b-max_speed-zero.json: robots.b.max_speed: expected a finite number > 0, got 0",
    ),
    (
        "json /robots/b/max_speed huge",
        "error: {D}/json-robots-b-max_speed-huge.json: robots.b.max_speed: expected a length of at most 1e9, got 1e300",
    ),
    (
        "json /robots/b/max_speed bool",
        "error: {D}/json-robots-b-max_speed-bool.json:21: invalid type: boolean `true`, expected f64",
    ),
    (
        "json /start/a/0 string",
        "error: {D}/json-start-a-0-string.json:31: invalid type: string \"10\", expected f64",
    ),
    (
        "json /start/a/0 null",
        "error: {D}/json-start-a-0-null.json:31: invalid type: null, expected f64",
    ),
    (
        "json /start/a/0 negative",
        "error: {D}/json-start-a-0-negative.json: start: the robots are 145.000 apart, so the offset |D - l| / 2 = 22.500 exceeds the robot radius 10;",
    ),
    (
        "json /start/a/0 zero",
        "error: {D}/json-start-a-0-zero.json: start: the robots are 141.421 apart, so the offset |D - l| / 2 = 20.711 exceeds the robot radius 10;",
    ),
    (
        "json /start/a/0 huge",
        "error: {D}/json-start-a-0-huge.json: start.a: expected coordinates within +-1e9, got 1e300",
    ),
    (
        "json /start/a/0 bool",
        "error: {D}/json-start-a-0-bool.json:31: invalid type: boolean `true`, expected f64",
    ),
    (
        "json /goal/b/1 string",
        "error: {D}/json-goal-b-1-string.json:10: invalid type: string \"10\", expected f64",
    ),
    (
        "json /goal/b/1 null",
        "error: {D}/json-goal-b-1-null.json:10: invalid type: null, expected f64",
    ),
    (
        "json /goal/b/1 negative",
        "error: {D}/json-goal-b-1-negative.json: goal: the robots are 155.000 apart, so the offset |D - l| / 2 = 27.500 exceeds the robot radius 10;",
    ),
    (
        "json /goal/b/1 zero",
        "error: {D}/json-goal-b-1-zero.json: goal: the robots are 150.000 apart, so the offset |D - l| / 2 = 25.000 exceeds the robot radius 10;",
    ),
    (
        "json /goal/b/1 huge",
        "error: {D}/json-goal-b-1-huge.json: goal.b: expected coordinates within +-1e9, got 1e300",
    ),
    (
        "json /goal/b/1 bool",
        "error: {D}/json-goal-b-1-bool.json:10: invalid type: boolean `true`, expected f64",
    ),
    (
        "json /workspace/bounds/max/0 string",
        "error: {D}/json-workspace-bounds-max-0-string.json:42: invalid type: string \"10\", expected f64",
    ),
    (
        "json /workspace/bounds/max/0 null",
        "error: {D}/json-workspace-bounds-max-0-null.json:42: invalid type: null, expected f64",
    ),
    (
        "json /workspace/bounds/max/0 negative",
        "error: {D}/json-workspace-bounds-max-0-negative.json: workspace.bounds: expected min < max in both axes, got min [0, 0] max [-5, 400]",
    ),
    (
        "json /workspace/bounds/max/0 zero",
        "error: {D}/json-workspace-bounds-max-0-zero.json: workspace.bounds: expected min < max in both axes, got min [0, 0] max [0, 400]",
    ),
    (
        "json /workspace/bounds/max/0 huge",
        "error: {D}/json-workspace-bounds-max-0-huge.json: workspace.bounds.max: expected coordinates within +-1e9, got 1e300",
    ),
    (
        "json /workspace/bounds/max/0 bool",
        "error: {D}/json-workspace-bounds-max-0-bool.json:42: invalid type: boolean `true`, expected f64",
    ),
    (
        "json /workspace/obstacles/0/rectangle/max/1 string",
        "error: {D}/json-workspace-obstacles-0-rectangle-max-1-string.json:55: invalid type: string \"10\", expected f64",
    ),
    (
        "json /workspace/obstacles/0/rectangle/max/1 null",
        "error: {D}/json-workspace-obstacles-0-rectangle-max-1-null.json:55: invalid type: null, expected f64",
    ),
    (
        "json /workspace/obstacles/0/rectangle/max/1 negative",
        "error: {D}/json-workspace-obstacles-0-rectangle-max-1-negative.json: workspace.obstacles[0].rectangle: expected min < max in both axes, got min [250,",
    ),
    (
        "json /workspace/obstacles/0/rectangle/max/1 zero",
        "error: {D}/json-workspace-obstacles-0-rectangle-max-1-zero.json: workspace.obstacles[0].rectangle: expected min < max in both axes, got min [250,",
    ),
    (
        "json /workspace/obstacles/0/rectangle/max/1 huge",
        "error: {D}/json-workspace-obstacles-0-rectangle-max-1-huge.json: workspace.obstacles[0].rectangle.max: expected coordinates within +-1e9, got 1e300",
    ),
    (
        "json /workspace/obstacles/0/rectangle/max/1 bool",
        "error: {D}/json-workspace-obstacles-0-rectangle-max-1-bool.json:55: invalid type: boolean `true`, expected f64",
    ),
    (
        "json /run/step_limit string",
        "error: {D}/json-run-step_limit-string.json:27: invalid type: string \"10\", expected u64",
    ),
    (
        "json /run/step_limit negative",
        "error: {D}/json-run-step_limit-negative.json:27: invalid type: floating point `-5.0`, expected u64",
    ),
    (
        "json /run/step_limit zero",
        "error: {D}/json-run-step_limit-zero.json:27: invalid type: floating point `0.0`, expected u64",
    ),
    (
        "json /run/step_limit huge",
        "error: {D}/json-run-step_limit-huge.json:27: invalid type: floating point `1e+300`, expected u64",
    ),
    (
        "json /run/step_limit bool",
        "error: {D}/json-run-step_limit-bool.json:27: invalid type: boolean `true`, expected u64",
    ),
    (
        "json /ladder beyond f64",
        "error: {D}/overflow.json:13: number out of range",
    ),
    ("json /ladder NaN", "error: {D}/nan.json:13: expected value"),
    (
        "json /ladder duplicate",
        "error: {D}/dup.json:14: duplicate field `ladder`",
    ),
    (
        "json unknown top-level key",
        "error: {D}/unknown.json:2: unknown field `colour`, expected one of `name`, `description`, `ladder`, `workspace`, `robots`, `start`, `goal`, `run`",
    ),
    (
        "json /robots/a unknown key",
        "error: {D}/unknown-robot.json:17: unknown field `mass`, expected `radius` or `max_speed`",
    ),
    (
        "json /start/a of three numbers",
        "error: {D}/point3.json:34: invalid length 3, expected a point [x, y] of two numbers",
    ),
    (
        "json obstacle unknown kind",
        "error: {D}/obstacle-kind.json:52: unknown variant `ellipse`, expected one of `rectangle`, `circle`, `polygon`",
    ),
    (
        "json /run/policy out of range",
        "error: {D}/policy.json: run.policy: lss-lrta:budget=-1: budget: expected an integer from 1 to 1000000, got `-1`",
    ),
    (
        "json trailing comma",
        "error: {D}/trailing.json:65: trailing characters",
    ),
    (
        "json truncated",
        "error: {D}/truncated.json:29: EOF while parsing a value",
    ),
    (
        "json an array",
        "error: {D}/array.json:1: invalid type: integer `1`, expected a string",
    ),
    (
        "json empty file",
        "error: {D}/empty.json:1: EOF while parsing a value",
    ),
    (
        "policy unknown planner",
        "error: --policy: dijkstra: unknown policy `dijkstra`; expected one of alg1, alg2, alg3:TYPE, lss-lrta, rtaa, lrta, rta, tba, central:PLANNER,",
    ),
    (
        "policy empty",
        "error: --policy: : unknown policy ``; expected one of alg1, alg2, alg3:TYPE, lss-lrta, rtaa, lrta, rta, tba, central:PLANNER, offline, greedy",
    ),
    (
        "policy unknown parameter",
        "error: --policy: lss-lrta:depth2=4: unknown parameter `depth2`: expected one of budget, partner_speed, adapt, deadline_ms, partner, rollout",
    ),
    (
        "policy duplicate parameter",
        "error: --policy: lrta:depth=4:depth=8: parameter `depth` given twice",
    ),
    (
        "policy alias duplicate",
        "error: --policy: lrta:depth=4:budget=8: give the depth once: `depth` and `budget` are the same parameter",
    ),
    (
        "policy budget zero",
        "error: --policy: lss-lrta:budget=0: budget: expected an integer from 1 to 1000000, got `0`",
    ),
    (
        "policy budget negative",
        "error: --policy: rtaa:budget=-3: budget: expected an integer from 1 to 1000000, got `-3`",
    ),
    (
        "policy budget not a number",
        "error: --policy: rtaa:budget=many: budget: expected an integer from 1 to 1000000, got `many`",
    ),
    (
        "policy budget over the limit",
        "error: --policy: tba:budget=1000001: budget: expected an integer from 1 to 1000000, got `1000001`",
    ),
    (
        "policy depth over the limit",
        "error: --policy: rta:depth=2000000: depth: expected an integer from 1 to 1000000, got `2000000`",
    ),
    (
        "policy expansions zero",
        "error: --policy: lrta:expansions=0: expansions: expected an integer from 1 to 1000000, got `0`",
    ),
    (
        "policy parameter without value",
        "error: --policy: lss-lrta:budget: parameter `budget`: expected KEY=VALUE",
    ),
    (
        "policy parameter empty value",
        "error: --policy: lss-lrta:budget=: budget: expected an integer from 1 to 1000000, got ``",
    ),
    (
        "policy trailing colon",
        "error: --policy: lss-lrta:: parameter ``: expected KEY=VALUE",
    ),
    (
        "policy no name",
        "error: --policy: :budget=4: unknown policy ``; expected one of alg1, alg2, alg3:TYPE, lss-lrta, rtaa, lrta, rta, tba, central:PLANNER, offline, greedy",
    ),
    (
        "policy alg2 estimate zero",
        "error: --policy: alg2:estimate=0: estimate: expected a finite number > 0, got `0`",
    ),
    (
        "policy alg2 estimate nan",
        "error: --policy: alg2:estimate=nan: estimate: expected a finite number > 0, got `nan`",
    ),
    (
        "policy alg2 estimate inf",
        "error: --policy: alg2:estimate=inf: estimate: expected a finite number > 0, got `inf`",
    ),
    (
        "policy alg1 c1 negative",
        "error: --policy: alg1:c1=-1: c1: expected a finite number >= 0, got `-1`",
    ),
    (
        "policy alg1 s nan",
        "error: --policy: alg1:s=nan: s: expected a finite number >= 0, got `nan`",
    ),
    (
        "policy alg1 unknown parameter",
        "error: --policy: alg1:budget=4: unknown parameter `budget`: expected one of c1, c2, s",
    ),
    (
        "policy alg3 without a type",
        "error: --policy: alg3: expected alg3:TYPE with TYPE = path-speed-adherence-reaction, e.g. alg3:out-high-low-nonlinear",
    ),
    (
        "policy alg3 unknown type",
        "error: --policy: alg3:out-high-low-cubic: robot type `out-high-low-cubic`: reaction `cubic`: expected high, low or nonlinear",
    ),
    (
        "policy deadline zero",
        "error: --policy: rtaa:deadline_ms=0: deadline_ms: expected a finite number > 0, got `0`",
    ),
    (
        "policy deadline negative",
        "error: --policy: rtaa:deadline_ms=-5: deadline_ms: expected a finite number > 0, got `-5`",
    ),
    (
        "policy partner model unknown",
        "error: --policy: lss-lrta:partner=psychic: partner: expected one of plan, observed, detect, identify, alg1, got `psychic`",
    ),
    (
        "policy rollout negative",
        "error: --policy: lss-lrta:rollout=-1: rollout: expected an integer from 0 (no rollouts) to 10000, got `-1`",
    ),
    (
        "policy rollout too long",
        "error: --policy: lss-lrta:rollout=10001: rollout: expected an integer from 0 (no rollouts) to 10000, got `10001`",
    ),
    (
        "policy central with a rollout",
        "error: --policy: central:rtaa:rollout=4: central: the central planner knows both true speeds and plans for both robots; partner_speed, partner, rollout and adapt do not apply",
    ),
    (
        "policy partner_speed zero",
        "error: --policy: rtaa:partner_speed=0: partner_speed: expected a finite number > 0, got `0`",
    ),
    (
        "policy adapt not a bool",
        "error: --policy: rtaa:adapt=maybe: adapt: expected true or false, got `maybe`",
    ),
    (
        "policy offline weight below 1",
        "error: --policy: offline:weight=0.5: weight: expected a finite number >= 1, got `0.5`",
    ),
    (
        "policy central without a planner",
        "error: --policy: central: expected central:PLANNER with PLANNER one of lrta, rta, lss-lrta, rtaa, tba",
    ),
    (
        "policy central of central",
        "error: --policy: central:central:rtaa: expected central:PLANNER with PLANNER one of lrta, rta, lss-lrta, rtaa, tba",
    ),
    (
        "policy central of alg1",
        "error: --policy: central:alg1: expected central:PLANNER with PLANNER one of lrta, rta, lss-lrta, rtaa, tba",
    ),
    (
        "policy greedy with a parameter",
        "error: --policy: greedy:budget=4: unknown parameter `budget`: this policy takes none",
    ),
    (
        "policy upper case",
        "error: --policy: LSS-LRTA: unknown policy `LSS-LRTA`; expected one of alg1, alg2, alg3:TYPE, lss-lrta, rtaa, lrta, rta, tba, central:PLANNER,",
    ),
    (
        "policy --partner unknown",
        "error: --partner: astar: unknown policy `astar`; expected one of alg1, alg2, alg3:TYPE, lss-lrta, rtaa, lrta, rta, tba, central:PLANNER, offline,",
    ),
    (
        "policy central for one robot only",
        "error: --policy/--partner: central:rtaa+alg1: `central:rtaa` drives both robots: give it for both (A+B the same) or alone",
    ),
    (
        "policy --policies pair of three",
        "error: --policies: `alg1+alg1+alg1` names 3 policies; expected a pair A[+B] (robot A's policy, then robot B's)",
    ),
    (
        "policy --policies pair with an empty half",
        "error: --policies: `alg1+` has an empty policy; expected a pair A[+B] with both named",
    ),
    (
        "policy --policies empty list",
        "error: --policies: expected at least one policy",
    ),
    (
        "policy --policies empty item",
        "error: --policies: item 2 of `alg1,,rtaa` is empty; expected comma-separated pairs A[+B]",
    ),
    (
        "policy --policies unknown in a list",
        "error: --policies: dijkstra: unknown policy `dijkstra`; expected one of alg1, alg2, alg3:TYPE, lss-lrta, rtaa, lrta, rta, tba, central:PLANNER,",
    ),
    (
        "run --alpha nan",
        "error: --alpha: expected a finite number, got NaN",
    ),
    (
        "run --alpha negative",
        "error: --alpha: expected degrees in [0, 180], got -1",
    ),
    (
        "run --alpha over 180",
        "error: --alpha: expected degrees in [0, 180], got 181",
    ),
    (
        "run --alpha word",
        "error: invalid value 'thirty' for '--alpha <ALPHA>': invalid float literal",
    ),
    (
        "run --alpha inf",
        "error: --alpha: expected a finite number, got inf",
    ),
    (
        "run --length nan",
        "error: --length: expected a finite number >= 0, got NaN",
    ),
    (
        "run --length inf",
        "error: --length: expected a finite number >= 0, got inf",
    ),
    (
        "run --length huge",
        "error: --length: expected at most 1e9, got 1e12",
    ),
    (
        "run --k zero",
        "error: --k: expected a finite number > 0, got 0",
    ),
    (
        "run --k negative",
        "error: --k: expected a finite number > 0, got -1",
    ),
    (
        "run --k nan",
        "error: --k: expected a finite number > 0, got NaN",
    ),
    (
        "run --k inf",
        "error: --k: expected a finite number > 0, got inf",
    ),
    (
        "run --ladder zero",
        "error: --ladder: expected a finite number > 0, got 0",
    ),
    (
        "run --ladder negative",
        "error: --ladder: expected a finite number > 0, got -10",
    ),
    (
        "run --ladder nan",
        "error: --ladder: expected a finite number > 0, got NaN",
    ),
    (
        "run --estimate zero",
        "error: --estimate: expected a finite number > 0, got 0",
    ),
    (
        "run --estimate nan",
        "error: --estimate: expected a finite number > 0, got NaN",
    ),
    (
        "run --c1 nan",
        "error: --c1: expected a finite number >= 0, got NaN",
    ),
    (
        "run --c1 negative",
        "error: --c1: expected a finite number >= 0, got -2",
    ),
    (
        "run --c2 inf",
        "error: --c2: expected a finite number >= 0, got inf",
    ),
    (
        "run --s nan",
        "error: --s: expected a finite number >= 0, got NaN",
    ),
    (
        "run --step-limit negative",
        "error: invalid value '-1' for '--step-limit <STEP_LIMIT>': invalid digit found in string",
    ),
    (
        "run --step-limit word",
        "error: invalid value 'many' for '--step-limit <STEP_LIMIT>': invalid digit found in string",
    ),
    (
        "run --step-limit zero",
        "error: --step-limit: expected an integer >= 1 (the number of unit steps a run may take), got 0",
    ),
    (
        "run --noise negative",
        "error: --noise: expected a finite number >= 0, got -1",
    ),
    (
        "run --noise nan",
        "error: --noise: expected a finite number >= 0, got NaN",
    ),
    (
        "run --slip negative",
        "error: --slip: expected a number in [0, 1], got -0.1",
    ),
    (
        "run --slip over 1",
        "error: --slip: expected a number in [0, 1], got 1.5",
    ),
    (
        "run --slip nan",
        "error: --slip: expected a number in [0, 1], got NaN",
    ),
    (
        "run --seed negative",
        "error: invalid value '-1' for '--seed <SEED>': invalid digit found in string",
    ),
    (
        "run --seed float",
        "error: invalid value '1.5' for '--seed <SEED>': invalid digit found in string",
    ),
    (
        "run --scenario unknown family",
        "error: invalid value 'maze' for '--scenario <FAMILY>'",
    ),
    (
        "run --alpha without a value",
        "error: a value is required for '--alpha <ALPHA>' but none was supplied",
    ),
    (
        "run unknown flag",
        "error: unexpected argument '--speed' found",
    ),
    (
        "run two scenarios",
        "error: unexpected argument 'fig3-L200' found",
    ),
    (
        "run unknown built-in",
        "error: fig9: not a scenario file or a built-in scenario; expected a path to a TOML or JSON file, corridor-L, or one of fig3-L200, fig3-L400",
    ),
    (
        "run missing file",
        "error: {D}/no-such.toml: cannot read the file: No such file or directory (os error 2)",
    ),
    (
        "run a directory",
        "error: {D}: cannot read the file: Is a directory (os error 21)",
    ),
    (
        "run --front unknown type",
        "error: invalid value 'out-high-low' for '--front <TYPE>': robot type `out-high-low`: expected path-speed-adherence-reaction,",
    ),
    (
        "run corridor without --rear",
        "error: --rear: expected a robot type like out-high-low-nonlinear with --scenario corridor",
    ),
    (
        "run --svg into a missing directory",
        "error: /nonexistent-dir/x.svg: cannot write the file: No such file or directory (os error 2)",
    ),
    (
        "run --trace into a missing directory",
        "error: /nonexistent-dir/x.csv: cannot write the file: No such file or directory (os error 2)",
    ),
    (
        "run --html into /proc",
        "error: /proc/ladder.html: cannot write the file: No such file or directory (os error 2)",
    ),
    (
        "run --svg named .png",
        "error: --svg: {D}/run.png: expected a file ending in .svg (an SVG picture)",
    ),
    (
        "run --html named .svg",
        "error: --html: {D}/run.svg: expected a file ending in .html or .htm (an HTML page)",
    ),
    (
        "run --json twice",
        "error: the argument '--json' cannot be used multiple times",
    ),
    (
        "bench --seeds zero",
        "error: --seeds: expected an integer > 0, got 0",
    ),
    (
        "bench --seeds word",
        "error: invalid value 'two' for '--seeds <N>': invalid digit found in string",
    ),
    (
        "bench --seeds negative",
        "error: invalid value '-2' for '--seeds <N>': invalid digit found in string",
    ),
    (
        "bench --budgets zero",
        "error: --budgets: expected integers > 0, got 0",
    ),
    (
        "bench --budgets word",
        "error: invalid value 'x' for '--budgets <LIST>': invalid digit found in string",
    ),
    (
        "bench --budgets empty",
        "error: invalid value '' for '--budgets <LIST>': cannot parse integer from empty string",
    ),
    (
        "bench --budgets over the limit",
        "error: --budgets: expected integers from 1 to 1000000, got 9999999",
    ),
    (
        "bench --noise negative",
        "error: --noise: expected a finite number >= 0, got -1",
    ),
    (
        "bench --noise nan",
        "error: --noise: expected a finite number >= 0, got NaN",
    ),
    (
        "bench --step-limit zero",
        "error: --step-limit: expected an integer >= 1 (the number of unit steps a run may take), got 0",
    ),
    (
        "bench --threads zero",
        "error: --threads: expected an integer from 1 to 256, got 0",
    ),
    (
        "bench --threads a million",
        "error: --threads: expected an integer from 1 to 256, got 1000000",
    ),
    (
        "bench --shard zero",
        "error: invalid value '0/2' for '--shard <I/N|env>': expected I/N with 1 <= I <= N, got `0/2`, or `env`",
    ),
    (
        "bench --shard past the count",
        "error: invalid value '3/2' for '--shard <I/N|env>': expected I/N with 1 <= I <= N, got `3/2`, or `env`",
    ),
    (
        "bench --shard of zero",
        "error: invalid value '1/0' for '--shard <I/N|env>': expected I/N with 1 <= I <= N, got `1/0`, or `env`",
    ),
    (
        "bench --shard word",
        "error: invalid value 'half' for '--shard <I/N|env>': expected I/N with 1 <= I <= N, got `half`, or `env`",
    ),
    (
        "bench --shard env outside a job",
        "error: --shard env: neither SLURM_ARRAY_TASK_ID nor JOB_COMPLETION_INDEX is set (run it as a Slurm job array task or a Kubernetes Indexed Job,",
    ),
    (
        "bench --shard-count disagrees",
        "error: --shard-count: disagrees with --shard 1/2",
    ),
    (
        "bench --format unknown",
        "error: invalid value 'parquet' for '--format <FORMAT>'",
    ),
    (
        "bench unknown suite",
        "error: `nosuchsuite`: not a suite, a built-in scenario or a file; suites: default, corridor, search-vs-vector, smoke, faults; scenarios: fig3-L200,",
    ),
    (
        "bench a scenario named twice",
        "error: scenario name `fig8` given twice ({R}/scenarios/fig8.toml): the summary's rows are keyed by name; give each scenario once,",
    ),
    (
        "bench --out onto a file",
        "error: {R}/Cargo.toml: exists and is not a directory; expected a directory for the results",
    ),
    (
        "bench a bad scenario file",
        "error: {D}/bad-in-suite.toml: ladder: expected a finite number > 0, got -1",
    ),
    (
        "no command",
        "Distributed motion generation and real-time heuristic search for two robots carrying a ladder",
    ),
    (
        "unknown command",
        "error: unrecognized subcommand 'simulate'",
    ),
    (
        "reproduce --sections unknown",
        "error: --sections: unknown section `sec9`: expected sec3, sec4 or search",
    ),
    (
        "reproduce --sections empty",
        "error: --sections: unknown section ``: expected sec3, sec4 or search",
    ),
    (
        "reproduce --out into /proc",
        "error: /proc/ladder-x: cannot create the directory: No such file or directory (os error 2)",
    ),
    (
        "reproduce --out onto a file",
        "error: {R}/Cargo.toml: exists and is not a directory; expected a directory for the tables and figures",
    ),
    (
        "scenarios --instance unknown",
        "error: fig9: not a scenario file or a built-in scenario; expected a path to a TOML or JSON file, corridor-L, or one of fig3-L200, fig3-L400",
    ),
    (
        "scenarios unknown flag",
        "error: unexpected argument '--all' found",
    ),
    (
        "completions unknown shell",
        "error: invalid value 'tcsh' for '<SHELL>'",
    ),
    (
        "completions without a shell",
        "error: the following required arguments were not provided:",
    ),
    (
        "man unknown command",
        "error: man: unknown command `fly`; commands: reproduce, run, bench, render, scenarios, grid, validate, completions, man",
    ),
    (
        "grid --planner unknown",
        "error: invalid value 'dfs' for '--planner <PLANNER>'",
    ),
    (
        "grid --planner missing",
        "error: the following required arguments were not provided:",
    ),
    (
        "grid --lookahead zero",
        "error: invalid argument: --lookahead must be at least 1",
    ),
    (
        "grid --lookahead depth above u32",
        "error: invalid argument: --lookahead is a depth for LRTA*: expected at most 4294967295, got 4294967296",
    ),
    (
        "grid --weight below 1",
        "error: invalid argument: --weight must be a number of at least 1, found 0.5",
    ),
    (
        "grid --weight nan",
        "error: invalid argument: --weight must be a number of at least 1, found NaN",
    ),
    (
        "grid --move-limit zero",
        "error: invalid argument: --move-limit must be at least 1",
    ),
    (
        "grid --engine unknown",
        "error: invalid value 'sparse' for '--engine <ENGINE>'",
    ),
    (
        "grid scen of another map",
        "error: {R}/data/movingai/scen/arena.map.scen:2: expected a row for map den312d.map, found one for maps/dao/arena.map",
    ),
    (
        "grid missing map",
        "error: {D}/no.map: cannot read the file: No such file or directory (os error 2)",
    ),
    (
        "render missing trace",
        "error: {D}/no.csv: cannot read the file: No such file or directory (os error 2)",
    ),
    (
        "validate missing trace",
        "error: {D}/no.csv: cannot read the file: No such file or directory (os error 2)",
    ),
    (
        "render --out of an unknown kind",
        "error: --out: x.png: expected a file ending in .svg (a picture) or .html (an animation)",
    ),
    (
        "render --out into a missing directory",
        "error: /nonexistent-dir/x.svg: cannot write the file: No such file or directory (os error 2)",
    ),
    (
        "render --out the trace itself",
        "error: --out: the picture would overwrite the trace {D}/good.csv; give --out another file",
    ),
    (
        "validate --slack nan",
        "error: --slack: expected a finite number >= 0, got NaN",
    ),
    (
        "validate --slack negative",
        "error: --slack: expected a finite number >= 0, got -1",
    ),
    (
        "validate --substeps zero",
        "error: --substeps: expected an integer > 0, got 0",
    ),
    (
        "validate --slack inf",
        "error: --slack: expected a finite number >= 0, got inf",
    ),
    (
        "validate --substeps negative",
        "error: invalid value '-4' for '--substeps <N>': -4 is not in 0..=4294967295",
    ),
    (
        "validate --scenario unknown",
        "error: fig9: not a scenario file or a built-in scenario; expected a path to a TOML or JSON file, corridor-L, or one of fig3-L200, fig3-L400",
    ),
    (
        "validate --scenario of another instance",
        "error: --scenario fig8-rotate: the trace's instance ({D}/good.csv) is not this scenario's",
    ),
    (
        "map no type line (grid)",
        "error: {D}/map-no-type-line/small.map:1: expected `type octile`, found \"height 3\"",
    ),
    (
        "map unknown type (grid)",
        "error: {D}/map-unknown-type/small.map:1: expected `type octile`, found \"type hexagonal\"",
    ),
    (
        "map height zero (grid)",
        "error: {D}/map-height-zero/small.map:2: expected `height N` with a positive integer N, found \"height 0\"",
    ),
    (
        "map height negative (grid)",
        "error: {D}/map-height-negative/small.map:2: expected `height N` with a positive integer N, found \"height -3\"",
    ),
    (
        "map height word (grid)",
        "error: {D}/map-height-word/small.map:2: expected `height N` with a positive integer N, found \"height three\"",
    ),
    (
        "map height huge (grid)",
        "error: {D}/map-height-huge/small.map:8: expected map row 4 of 1000000000 (the header's height), found \"end of file\"",
    ),
    (
        "map width huge (grid)",
        "error: {D}/map-width-huge/small.map:5: expected map row 1 of 3: 99999999999 characters of .GS@OTW (the header's width), found \"....\"",
    ),
    (
        "map width missing (grid)",
        "error: {D}/map-width-missing/small.map:3: expected `width N` with a positive integer N, found \"map\"",
    ),
    (
        "map no map line (grid)",
        "error: {D}/map-no-map-line/small.map:4: expected `map`, found \"....\"",
    ),
    (
        "map row too short (grid)",
        "error: {D}/map-row-too-short/small.map:6: expected map row 2 of 3: 4 characters of .GS@OTW, found \".@.\"",
    ),
    (
        "map row too long (grid)",
        "error: {D}/map-row-too-long/small.map:6: expected map row 2 of 3: 4 characters of .GS@OTW, found \".@...\"",
    ),
    (
        "map unknown character (grid)",
        "error: {D}/map-unknown-character/small.map:6: expected a terrain character (.GS@OTW) at column 3, found \".@x.\"",
    ),
    (
        "map one row missing (grid)",
        "error: {D}/map-one-row-missing/small.map:7: expected map row 3 of 3 (the header's height), found \"end of file\"",
    ),
    (
        "map an extra row (grid)",
        "error: {D}/map-an-extra-row/small.map:8: expected end of file after the map rows, found \"....\"",
    ),
    (
        "map header twice (grid)",
        "error: {D}/map-header-twice/small.map:3: expected `width N` with a positive integer N, found \"height 3\"",
    ),
    (
        "map empty file (grid)",
        "error: {D}/empty.map:1: expected `type octile`, found \"end of file\"",
    ),
    (
        "map row too short (scenario)",
        "error: {D}/scn-row-too-short.toml: workspace.map.file: {D}/scn-row-too-short.map:6: expected map row 2 of 3: 4 characters of .GS@OTW, found \".@.\"",
    ),
    (
        "map height huge (scenario)",
        "error: {D}/scn-height-huge.toml: workspace.map.file: {D}/scn-height-huge.map:8: expected map row 4 of 1000000000 (the header's height),",
    ),
    (
        "map unknown character (scenario)",
        "error: {D}/scn-unknown-character.toml: workspace.map.file: {D}/scn-unknown-character.map:6: expected a terrain character (.GS@OTW) at column 3,",
    ),
    (
        "scenario map cell zero",
        "error: {D}/scn-map-cell-zero.toml: workspace.map.cell: expected a finite number > 0, got 0",
    ),
    (
        "scenario map cell negative",
        "error: {D}/scn-map-cell-negative.toml: workspace.map.cell: expected a finite number > 0, got -10",
    ),
    (
        "scenario map cell nan",
        "error: {D}/scn-map-cell-nan.toml: workspace.map.cell: expected a finite number > 0, got NaN",
    ),
    (
        "scenario map cell huge",
        "error: {D}/scn-map-cell-huge.toml: workspace.map.cell: expected a length of at most 1e9, got 1e308",
    ),
    (
        "scenario map origin of three",
        "error: {D}/scn-map-origin-of-three.toml:9: invalid length 3, expected a point [x, y] of two numbers",
    ),
    (
        "scenario map unknown key",
        "error: {D}/scn-map-unknown-key.toml:9: unknown field `scale`, expected one of `file`, `cell`, `origin`",
    ),
    (
        "scen no version line",
        "error: {D}/scen/no-version-line.scen:1: expected `version 1`, found \"0\\tsmall.map\\t4\\t3\\t0\\t0\\t3\\t2\\t3.82842712\"",
    ),
    (
        "scen version 2",
        "error: {D}/scen/version-2.scen:1: expected `version 1`, found \"version 2\"",
    ),
    (
        "scen version 1.5",
        "error: {D}/scen/version-1.5.scen:1: expected `version 1`, found \"version 1.5\"",
    ),
    (
        "scen eight fields",
        "error: {D}/scen/eight-fields.scen:2: expected 9 fields: bucket map width height start-x start-y goal-x goal-y optimal,",
    ),
    (
        "scen ten fields",
        "error: {D}/scen/ten-fields.scen:2: expected 9 fields: bucket map width height start-x start-y goal-x goal-y optimal,",
    ),
    (
        "scen start x word",
        "error: {D}/scen/start-x-word.scen:2: expected the start x (a non-negative integer) in field 5, found \"0\\tsmall.map\\t4\\t3\\tx\\t0\\t3\\t2\\t3.82842712\"",
    ),
    (
        "scen start outside the map",
        "error: {D}/scen/start-outside-the-map.scen:2: expected a free start cell, found (9, 0) blocked or outside",
    ),
    (
        "scen start on a wall",
        "error: {D}/scen/start-on-a-wall.scen:2: expected a free start cell, found (1, 1) blocked or outside",
    ),
    (
        "scen goal negative",
        "error: {D}/scen/goal-negative.scen:2: expected the goal x (a non-negative integer) in field 7, found \"0\\tsmall.map\\t4\\t3\\t0\\t0\\t-3\\t2\\t3.82842712\"",
    ),
    (
        "scen another map's name",
        "error: {D}/scen/another-map's-name.scen:2: expected a row for map small.map, found one for big.map",
    ),
    (
        "scen size disagrees with the map",
        "error: {D}/scen/size-disagrees-with-the-map.scen:2: expected map size 4 x 3, found 5 x 3",
    ),
    (
        "scen optimal length nan",
        "error: {D}/scen/optimal-length-nan.scen:2: expected the optimal length (a non-negative number) in field 9, found \"0\\tsmall.map\\t4\\t3\\t0\\t0\\t3\\t2\\tnan\"",
    ),
    (
        "scen optimal length negative",
        "error: {D}/scen/optimal-length-negative.scen:2: expected the optimal length (a non-negative number) in field 9,",
    ),
    (
        "scen bucket negative",
        "error: {D}/scen/bucket-negative.scen:2: expected the bucket (a non-negative integer) in field 1, found \"-1\\tsmall.map\\t4\\t3\\t0\\t0\\t3\\t2\\t3.82842712\"",
    ),
    (
        "scen empty file",
        "error: {D}/scen/empty-file.scen:1: expected `version 1`, found \"end of file\"",
    ),
    (
        "trace empty file (render)",
        "error: {D}/trace-empty-file.csv:1: expected `# ladder trace v1`, found the end of the file",
    ),
    (
        "trace empty file (validate)",
        "error: {D}/trace-empty-file.csv:1: expected `# ladder trace v1`, found the end of the file",
    ),
    (
        "trace no magic line (render)",
        "error: {D}/trace-no-magic-line.csv:1: expected `# ladder trace v1`, found \"# scenario: fig8\"",
    ),
    (
        "trace another version (render)",
        "error: {D}/trace-another-version.csv:1: expected `# ladder trace v1`, found \"# ladder trace v2\"",
    ),
    (
        "trace no scenario line (render)",
        "error: {D}/trace-no-scenario-line.csv:2: expected `# scenario:`, found \"# policies: lss-lrta:budget=16 | lss-lrta:budget=16\"",
    ),
    (
        "trace no instance line (render)",
        "error: {D}/trace-no-instance-line.csv:5: expected `# instance:`, found \"t,ax,ay,bx,by,vax,vay,vbx,vby,offset\"",
    ),
    (
        "trace instance not JSON (render)",
        "error: {D}/trace-instance-not-JSON.csv:5: expected the instance as JSON: key must be a string",
    ),
    (
        "trace instance radius zero (render)",
        "error: {D}/trace-instance-radius-zero.csv:5: instance: robot A radius: expected a finite number > 0, got 0",
    ),
    (
        "trace instance radius zero (validate)",
        "error: {D}/trace-instance-radius-zero.csv:5: instance: robot A radius: expected a finite number > 0, got 0",
    ),
    (
        "trace instance speed negative (render)",
        "error: {D}/trace-instance-speed-negative.csv:5: instance: robot A max_speed: expected a finite number > 0, got -1",
    ),
    (
        "trace instance bounds min above max (render)",
        "error: {D}/trace-instance-bounds-min-above-max.csv:5: instance.world.bounds: expected min below max on both axes",
    ),
    (
        "trace instance missing the goal (render)",
        "error: {D}/trace-instance-missing-the-goal.csv:5: expected the instance as JSON: missing field `goal`",
    ),
    (
        "trace instance ladder nan (render)",
        "error: {D}/trace-instance-ladder-nan.csv:5: expected the instance as JSON: expected value",
    ),
    (
        "trace columns line changed (render)",
        "error: {D}/trace-columns-line-changed.csv:6: expected `t,ax,ay,bx,by,vax,vay,vbx,vby,offset`, found \"t,x,ay,bx,by,vax,vay,vbx,vby,offset\"",
    ),
    (
        "trace row of nine fields (render)",
        "error: {D}/trace-row-of-nine-fields.csv:10: expected 10 comma-separated values, found 9",
    ),
    (
        "trace row of eleven fields (render)",
        "error: {D}/trace-row-of-eleven-fields.csv:10: expected 10 comma-separated values, found 11",
    ),
    (
        "trace coordinate word (render)",
        "error: {D}/trace-coordinate-word.csv:10: column 2: expected a finite number within +-1e9, found \"left\"",
    ),
    (
        "trace coordinate nan (render)",
        "error: {D}/trace-coordinate-nan.csv:10: column 3: expected a finite number within +-1e9, found \"NaN\"",
    ),
    (
        "trace coordinate nan (validate)",
        "error: {D}/trace-coordinate-nan.csv:10: column 3: expected a finite number within +-1e9, found \"NaN\"",
    ),
    (
        "trace coordinate inf (render)",
        "error: {D}/trace-coordinate-inf.csv:10: column 4: expected a finite number within +-1e9, found \"inf\"",
    ),
    (
        "trace time negative (render)",
        "error: {D}/trace-time-negative.csv:10: t: expected an integer >= 0, found \"-3\"",
    ),
    (
        "trace time negative (validate)",
        "error: {D}/trace-time-negative.csv:10: t: expected an integer >= 0, found \"-3\"",
    ),
    (
        "trace time repeated (render)",
        "error: {D}/trace-time-repeated.csv:10: t: expected 3 (the times of a trace are 0, 1, 2, ...), found 2",
    ),
    (
        "trace first time not 0 (render)",
        "error: {D}/trace-first-time-not-0.csv:7: t: expected 0 (the times of a trace are 0, 1, 2, ...), found 1",
    ),
    (
        "trace end marker count wrong (render)",
        "error: {D}/trace-end-marker-count-wrong.csv:28: expected `# end: 21 steps` (the rows above), found \"# end: 99 steps\"",
    ),
    (
        "trace end marker count wrong (validate)",
        "error: {D}/trace-end-marker-count-wrong.csv:28: expected `# end: 21 steps` (the rows above), found \"# end: 99 steps\"",
    ),
    (
        "trace end marker garbled (render)",
        "error: {D}/trace-end-marker-garbled.csv:28: expected `# end: 21 steps` (the rows above), found \"# end: many steps\"",
    ),
    (
        "trace a row after the end (render)",
        "error: {D}/trace-a-row-after-the-end.csv:29: expected nothing after the end line (line 28), found \"21,1,1,1,1,0,0,0,0,0\"",
    ),
    (
        "trace no rows (render)",
        "error: {D}/trace-no-rows.csv:7: expected at least one step",
    ),
    (
        "merge a missing directory",
        "error: {D}/merge/none: no manifest.json: not a complete result directory of `ladder bench` (a run that was stopped leaves none)",
    ),
    (
        "merge an empty directory",
        "error: {D}/merge/empty: no manifest.json: not a complete result directory of `ladder bench` (a run that was stopped leaves none)",
    ),
    (
        "merge a file",
        "error: {R}/Cargo.toml: no manifest.json: not a complete result directory of `ladder bench` (a run that was stopped leaves none)",
    ),
    (
        "merge nothing",
        "error: the following required arguments were not provided:",
    ),
    (
        "merge one shard of two",
        "error: run 1 of 6 is in none of the directories (a shard is missing?)",
    ),
    (
        "merge one shard twice",
        "error: run 0 appears in both {D}/merge/s1 and {D}/merge/s1",
    ),
    (
        "merge no manifest",
        "error: {D}/merge/no-manifest: no manifest.json: not a complete result directory of `ladder bench` (a run that was stopped leaves none)",
    ),
    (
        "merge no records",
        "error: {D}/merge/no-records/records.jsonl: cannot read the file: No such file or directory (os error 2)",
    ),
    (
        "merge no timings",
        "error: {D}/merge/no-timings/timings.csv: cannot read the file: No such file or directory (os error 2)",
    ),
    (
        "merge manifest not JSON",
        "error: {D}/merge/bad-manifest/manifest.json:2: expected a manifest: EOF while parsing a string",
    ),
    (
        "merge manifest empty",
        "error: {D}/merge/empty-manifest/manifest.json:1: expected a manifest: EOF while parsing a value",
    ),
    (
        "merge a record not JSON",
        "error: {D}/merge/bad-record/records.jsonl:1: expected a record: invalid type: string \"run\", expected usize",
    ),
    (
        "merge a record cut",
        "error: {D}/merge/cut-record/records.jsonl:3: expected a record: EOF while parsing a string",
    ),
    (
        "merge a record repeated",
        "error: {D}/merge/twice-record: 4 records but 3 timings",
    ),
    (
        "merge a timing not a number",
        "error: {D}/merge/bad-timing/timings.csv:2: expected RUN,MS_PER_MOVE, found \"0,fast\"",
    ),
    (
        "merge --out an input",
        "error: --out: {D}/merge/s1 is one of the directories to merge, and the merged result would replace it; give --out another directory",
    ),
    // END EXPECTED
];
