//! The shipped scenario files: every one validates, and those that restate a
//! built-in instance of the library equal it exactly.

use ladder::scenario::Fig2;
use ladder::scenario::file::{BUILTIN, builtin, builtin_dir, load};

#[test]
fn every_shipped_scenario_validates_and_is_listed() {
    let mut on_disk: Vec<String> = std::fs::read_dir(builtin_dir())
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .map(|p| {
            load(&p).unwrap_or_else(|e| panic!("{e}"));
            p.file_stem().unwrap().to_string_lossy().into_owned()
        })
        .collect();
    on_disk.sort();
    let mut listed: Vec<String> = BUILTIN.iter().map(|(n, _)| n.to_string()).collect();
    listed.sort();
    assert_eq!(on_disk, listed, "scenarios/ and BUILTIN disagree");
    for (name, _) in BUILTIN {
        let s = builtin(name).unwrap().unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(&s.name, name);
    }
}

/// The Fig. 8 scenes are the search comparison's only source (since the
/// library's copies went): their files hold the scene the docs describe.
#[test]
fn fig8_files_hold_the_documented_scenes() {
    use ladder::model::{PairState, Point};
    let get = |n: &str| builtin(n).unwrap().unwrap().instance;
    let p = Point::new;
    for (name, start) in [
        ("fig8", PairState::new(p(100.0, 150.0), p(100.0, 250.0))),
        (
            "fig8-rotate",
            PairState::new(p(50.0, 200.0), p(150.0, 200.0)),
        ),
    ] {
        let i = get(name);
        assert_eq!(i.start, start, "{name}");
        assert_eq!(
            i.goal,
            PairState::new(p(500.0, 150.0), p(500.0, 250.0)),
            "{name}"
        );
        assert_eq!(i.pair, ladder::model::Pair::default(), "{name}");
        let b = i.world.bounds.expect("a bounded room");
        assert_eq!((b.min, b.max), (p(0.0, 0.0), p(600.0, 400.0)), "{name}");
        assert_eq!(i.world.obstacles.len(), 1, "{name}");
        let square = ladder::world::Obstacle::rectangle(p(250.0, 150.0), p(350.0, 250.0)).unwrap();
        assert_eq!(i.world.obstacles[0], square, "{name}");
    }
}

#[test]
fn corridor_file_equals_the_corridor_builder() {
    let s = builtin("corridor-460").unwrap().unwrap();
    assert_eq!(
        s.instance,
        ladder::scenario::file::corridor(460.0).unwrap().instance
    );
    assert_eq!(s.finish_region, None);
    let generated = ladder::scenario::file::resolve("corridor-460").unwrap();
    assert_eq!(generated.name, "corridor-460");
    assert_eq!(generated.instance, s.instance);
    let other = ladder::scenario::file::resolve("corridor-430").unwrap();
    assert_eq!(
        other.instance,
        ladder::scenario::file::corridor(430.0).unwrap().instance
    );
}

#[test]
fn free_space_files_equal_the_paper_instances() {
    for (name, alpha, length, k) in [
        ("fig3-L200", 30.0, 200.0, 1.0),
        ("fig3-L400", 30.0, 400.0, 1.0),
        ("fig4-L200", 30.0, 200.0, 3.0),
        ("fig4-L400", 30.0, 400.0, 3.0),
        ("fig6", 30.0, 200.0, 1.0 / 3.0),
    ] {
        let s = builtin(name).unwrap().unwrap();
        assert_eq!(
            s.instance,
            Fig2::paper(alpha, length, k).instance().unwrap(),
            "{name}"
        );
    }
}

#[test]
fn map_scenarios_turn_cells_into_few_rectangles() {
    let s = builtin("den312d-room").unwrap().unwrap();
    let grid = ladder::scenario::movingai::load_map(
        &ladder::scenario::movingai::data_dir().join("maps/den312d.map"),
    )
    .unwrap();
    let blocked = grid.width() * grid.height() - grid.free_cells();
    let n = s.instance.world.obstacles.len();
    assert!(
        n * 4 < blocked,
        "{n} rectangles for {blocked} blocked cells"
    );
    let b = s.instance.world.bounds.unwrap();
    assert_eq!((b.max.x, b.max.y), (650.0, 810.0));
}

#[test]
fn every_suite_names_scenarios_and_policies_that_resolve() {
    for suite in ladder::bench::SUITES {
        for n in suite.scenarios {
            ladder::scenario::file::resolve(n).unwrap_or_else(|e| panic!("{}: {e}", suite.name));
        }
        for p in suite.policies {
            ladder::bench::parse_pair(p).unwrap_or_else(|e| panic!("{}: {e}", suite.name));
        }
    }
}

#[test]
fn a_json_scenario_equals_its_toml() {
    let toml = std::fs::read_to_string(builtin_dir().join("fig8.toml")).unwrap();
    let spec =
        ladder::scenario::file::parse_spec(&toml, std::path::Path::new("fig8.toml")).unwrap();
    let json = serde_json::to_string_pretty(&spec).unwrap();
    let from_json =
        ladder::scenario::file::parse_scenario(&json, std::path::Path::new("fig8.json")).unwrap();
    assert_eq!(
        from_json.instance,
        ladder::scenario::file::named("fig8").unwrap().instance
    );
}

/// A convex polygon of 100,000 vertices (a sampled circle) is a valid wall:
/// accepted, and circumscribed to at most `MAX_HULL_VERTICES` corners; the
/// same circle with one vertex pushed inwards is refused as not convex.
#[test]
fn a_convex_polygon_of_100000_vertices_is_accepted() {
    let text = |dent: bool| {
        let pts: Vec<String> = (0..100_000)
            .map(|i| {
                let a = std::f64::consts::TAU * f64::from(i) / 100_000.0;
                let r = if dent && i == 500 { 40.0 } else { 50.0 };
                format!("[{}, {}]", 300.0 + r * a.cos(), 200.0 + r * a.sin())
            })
            .collect();
        format!(
            "name = \"gon\"\nladder = 100.0\n[workspace]\nbounds = {{ min = [0.0, 0.0], max = [600.0, 400.0] }}\n\
             obstacles = [ {{ polygon = [{}] }} ]\n[start]\na = [100.0, 150.0]\nb = [100.0, 250.0]\n\
             [goal]\na = [500.0, 150.0]\nb = [500.0, 250.0]\n",
            pts.join(", ")
        )
    };
    let path = std::path::Path::new("gon.toml");
    let s =
        ladder::scenario::file::parse_scenario(&text(false), path).expect("a convex 100000-gon");
    let n = s.instance.world.obstacles[0].vertices().len();
    assert!((3..=ladder::world::MAX_HULL_VERTICES).contains(&n), "{n}");
    let e = ladder::scenario::file::parse_scenario(&text(true), path).unwrap_err();
    assert!(
        e.to_string()
            .contains("1 of the 100000 points are not corners"),
        "{e}"
    );
}
