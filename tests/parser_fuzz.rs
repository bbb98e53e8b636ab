//! Fuzz-style property tests of the parsers: any input gives a value or an
//! error that names the file, never a panic.

use ladder::scenario::file::{grid_rectangles, parse_scenario};
use proptest::prelude::*;
use std::path::Path;

/// Fragments of scenario files, so that generated inputs get past the
/// first syntax error often enough to exercise validation.
fn toml_fragment() -> impl Strategy<Value = String> {
    let number = prop_oneof![
        Just("nan".to_string()),
        Just("inf".to_string()),
        Just("-1e308".to_string()),
        Just("1e-320".to_string()),
        (-1000.0f64..1000.0).prop_map(|x| format!("{x:?}")),
        (0u32..1000).prop_map(|x| x.to_string()),
    ];
    let pt = (number.clone(), number.clone()).prop_map(|(x, y)| format!("[{x}, {y}]"));
    prop_oneof![
        number.clone().prop_map(|n| format!("ladder = {n}\n")),
        (pt.clone(), pt.clone()).prop_map(|(a, b)| format!("[start]\na = {a}\nb = {b}\n")),
        (pt.clone(), pt.clone()).prop_map(|(a, b)| format!("[goal]\na = {a}\nb = {b}\n")),
        (number.clone(), number.clone())
            .prop_map(|(r, v)| format!("[robots]\na = {{ radius = {r}, max_speed = {v} }}\n")),
        (pt.clone(), pt.clone())
            .prop_map(|(a, b)| format!("[workspace]\nbounds = {{ min = {a}, max = {b} }}\n")),
        (pt.clone(), pt.clone()).prop_map(|(a, b)| format!(
            "[[workspace.obstacles]]\nrectangle = {{ min = {a}, max = {b} }}\n"
        )),
        (pt.clone(), number.clone(), 0usize..40).prop_map(|(c, r, n)| format!(
            "[[workspace.obstacles]]\ncircle = {{ center = {c}, radius = {r}, sides = {n} }}\n"
        )),
        prop::collection::vec(pt.clone(), 0..6).prop_map(|v| format!(
            "[[workspace.obstacles]]\npolygon = [{}]\n",
            v.join(", ")
        )),
        (number.clone(), pt).prop_map(|(c, o)| format!(
            "[workspace]\nmap = {{ file = \"../data/movingai/maps/empty-32-32.map\", cell = {c}, origin = {o} }}\n"
        )),
        "[a-z_\\[\\]={}\",. \n0-9-]{0,40}",
        Just("[run]\npolicy = \"lss-lrta:budget=0\"\nstep_limit = -3\n".to_string()),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    #[test]
    fn scenario_parser_never_panics_on_fragments(parts in prop::collection::vec(toml_fragment(), 0..8)) {
        let text = parts.concat();
        let file = ladder::scenario::file::builtin_dir().join("fuzz.toml");
        if let Err(e) = parse_scenario(&text, &file) {
            prop_assert!(e.to_string().starts_with(&file.display().to_string()), "{e}");
        }
    }

    #[test]
    fn scenario_parser_never_panics_on_any_text(text in "\\PC{0,200}") {
        for name in ["any.toml", "any.json"] {
            if let Err(e) = parse_scenario(&text, Path::new(name)) {
                prop_assert!(e.to_string().starts_with(name), "{e}");
            }
        }
    }

    #[test]
    fn map_parser_never_panics(
        header in prop::collection::vec(
            prop_oneof![
                Just("type octile".to_string()),
                (0usize..6).prop_map(|n| format!("height {n}")),
                (0usize..6).prop_map(|n| format!("width {n}")),
                Just("map".to_string()),
                "[a-z0-9 ]{0,12}",
            ],
            0..6,
        ),
        rows in prop::collection::vec("[.@TGSWO#x]{0,7}", 0..7),
    ) {
        let text = [header, rows].concat().join("\n");
        match ladder::scenario::movingai::parse_map(&text, Path::new("fuzz.map")) {
            Ok(grid) => {
                // Every blocked cell is covered by exactly one rectangle.
                let mut cover = vec![0u32; grid.width() * grid.height()];
                for (x0, x1, y0, y1) in grid_rectangles(&grid) {
                    for y in y0..y1 {
                        for x in x0..x1 {
                            cover[y * grid.width() + x] += 1;
                        }
                    }
                }
                for y in 0..grid.height() {
                    for x in 0..grid.width() {
                        let blocked = !grid.is_free(x as i64, y as i64);
                        prop_assert_eq!(cover[y * grid.width() + x], u32::from(blocked));
                    }
                }
            }
            Err(e) => prop_assert!(e.to_string().starts_with("fuzz.map"), "{e}"),
        }
    }
}

#[test]
fn degenerate_shapes_are_errors_not_panics() {
    let base = "ladder = 100\nstart = { a = [0, 0], b = [100, 0] }\ngoal = { a = [0, 50], b = [100, 50] }\n";
    for (obstacle, field) in [
        (
            "rectangle = { min = [0.0, 0.0], max = [1e-320, 1e-320] }",
            "workspace.obstacles[0].rectangle",
        ),
        (
            "circle = { center = [500.0, 500.0], radius = 1e-320 }",
            "workspace.obstacles[0].circle",
        ),
        (
            "polygon = [[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]]",
            "workspace.obstacles[0].polygon",
        ),
        (
            "polygon = [[0.0, 0.0], [4.0, 0.0], [1.0, 1.0], [0.0, 4.0]]",
            "workspace.obstacles[0].polygon",
        ),
    ] {
        let text = format!("{base}[[workspace.obstacles]]\n{obstacle}\n");
        let err = parse_scenario(&text, Path::new("d.toml"))
            .unwrap_err()
            .to_string();
        assert!(
            err.starts_with(&format!("d.toml: {field}: expected")),
            "{err}"
        );
    }
}
