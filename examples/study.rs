//! Runs the Sec. 4 study (or a subset) and prints the success table.
//!
//! `cargo run --release --example study [-- PAIRS [LENGTHS...]]`, e.g.
//! `cargo run --release --example study -- 100 400 480 490`.
//!
//! This is the calibration tool of `docs/alg3-calibration.md`: it runs on the
//! calibration seed 4 (`STUDY_SEED=5` ... `8` for the checks), never on the
//! claim seeds 100..109 of `ladder reproduce`. `ALG3_SET` overrides fields of
//! `Alg3Params`, comma-separated `key=value` with JSON values
//! (`guide.distance=[30,100,160]`; commas inside brackets belong to the value).

use ladder::paper::sec4::{
    StudyParams, Variant, run_study, section4_claims, success_table, table_markdown,
};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut params = StudyParams::default();
    if let Some(n) = args.first() {
        params.pairs = n.parse().expect("PAIRS is a number");
    }
    if args.len() > 1 {
        params.lengths = args[1..]
            .iter()
            .map(|a| a.parse().expect("a length"))
            .collect();
    }
    if let Ok(seed) = std::env::var("STUDY_SEED") {
        params.seed = seed.parse().expect("STUDY_SEED is a number");
    }
    // Calibration overrides: ALG3_SET="wall_margin=20,ladder_gain=2".
    if let Ok(set) = std::env::var("ALG3_SET") {
        let mut v = serde_json::to_value(params.alg3).expect("params serialize");
        for kv in split_top_level(&set).into_iter().filter(|s| !s.is_empty()) {
            let (k, x) = kv.split_once('=').expect("key=value");
            let x: serde_json::Value = serde_json::from_str(x).expect("a JSON value");
            match k.split_once('.') {
                Some((a, b)) => v[a][b] = x,
                None => v[k] = x,
            }
        }
        params.alg3 = serde_json::from_value(v).expect("valid overrides");
    }
    let t0 = std::time::Instant::now();
    let records = run_study(&params, &Variant::ALL).expect("study runs");
    let table = success_table(&records);
    print!("{}", table_markdown(&table));
    for c in section4_claims(&table, &[params.seed]) {
        println!(
            "{} paper {:?} measured {:.2} {}",
            c.id,
            c.paper,
            c.measured,
            c.verdict()
        );
    }
    if std::env::var_os("STUDY_DUMP").is_some() {
        for r in &records {
            println!(
                "{} l={} #{} {} / {}: {:?} steps {} max offset {:.2}",
                r.variant.id(),
                r.ladder,
                r.pair,
                r.front,
                r.rear,
                r.failure,
                r.steps,
                r.max_offset
            );
        }
    }
    eprintln!("{} runs in {:.1?}", records.len(), t0.elapsed());
}

/// Splits `a=1,b=[2,3]` at the commas outside brackets.
fn split_top_level(s: &str) -> Vec<&str> {
    let (mut parts, mut depth, mut start) = (Vec::new(), 0i32, 0);
    for (i, ch) in s.char_indices() {
        match ch {
            '[' => depth += 1,
            ']' => depth -= 1,
            ',' if depth == 0 => {
                parts.push(&s[start..i]);
                start = i + 1;
            }
            _ => {}
        }
    }
    parts.push(&s[start..]);
    parts
}
