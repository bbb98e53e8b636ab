//! The animated HTML page of a run, loaded in a headless Chromium: the page
//! plays to the end and shows the final frame. Without a Chromium on `PATH`
//! the test fails, unless `LADDER_SKIP_BROWSER=1` is set (then it says that
//! it skipped); CI installs Debian's `chromium` (see `.ci/run`).

use std::path::PathBuf;
use std::process::Command;

fn browser() -> Option<PathBuf> {
    ["chromium", "chromium-browser", "google-chrome"]
        .iter()
        .find_map(|name| {
            std::env::var_os("PATH")?
                .to_str()?
                .split(':')
                .map(|d| PathBuf::from(d).join(name))
                .find(|p| p.is_file())
        })
}

/// The value of attribute `attr` of the element with id `id` in `dom`.
fn attribute(dom: &str, id: &str, attr: &str) -> Option<String> {
    let at = dom.find(&format!("id=\"{id}\""))?;
    let start = dom[..at].rfind('<')?;
    let end = start + dom[start..].find('>')?;
    let tag = &dom[start..end];
    let key = format!("{attr}=\"");
    let v = tag.find(&key)? + key.len();
    Some(tag[v..v + tag[v..].find('"')?].to_string())
}

#[test]
fn the_animation_page_loads_and_shows_the_final_frame() {
    let Some(chromium) = browser() else {
        if std::env::var_os("LADDER_SKIP_BROWSER").is_some_and(|v| v == "1") {
            eprintln!("SKIPPED (LADDER_SKIP_BROWSER=1): no chromium binary on PATH");
            return;
        }
        panic!(
            "no chromium, chromium-browser or google-chrome on PATH: install one \
             (Debian: apt-get install -y chromium) or set LADDER_SKIP_BROWSER=1 to skip this test"
        );
    };
    let dir = std::env::temp_dir().join(format!("ladder-html-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let html = dir.join("run.html");
    let out = Command::new(env!("CARGO_BIN_EXE_ladder"))
        .args([
            "run",
            "fig4-L200",
            "--json",
            "--html",
            html.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(out.status.success());
    let report: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let finish = report["finish_time"].as_u64().unwrap();
    let profile = dir.join("profile");
    let dom = Command::new(&chromium)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--no-first-run",
            &format!("--user-data-dir={}", profile.display()),
            // Lets the page's timers run to the end of the animation at once.
            "--virtual-time-budget=30000",
            "--dump-dom",
            &format!("file://{}", html.display()),
        ])
        .output()
        .expect("chromium runs");
    let dom = String::from_utf8_lossy(&dom.stdout);
    assert_eq!(
        attribute(&dom, "status", "data-final").as_deref(),
        Some("true"),
        "the page did not reach the final frame:\n{}",
        &dom[..dom.len().min(2000)]
    );
    assert_eq!(
        attribute(&dom, "status", "data-frame"),
        Some(finish.to_string())
    );
    assert!(dom.contains("(final frame)"));
    // Robot A is drawn at its goal (200, 0): the SVG's y axis points down.
    assert_eq!(attribute(&dom, "robot-a", "cx").as_deref(), Some("200"));
    assert_eq!(attribute(&dom, "robot-a", "cy").as_deref(), Some("0"));
    std::fs::remove_dir_all(dir).ok();
}
