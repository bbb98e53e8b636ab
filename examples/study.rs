//! Runs the Sec. 4 study (or a subset) and prints the success table.
//!
//! `cargo run --release --example study [-- PAIRS [LENGTHS...]]`, e.g.
//! `cargo run --release --example study -- 100 400 480 490`.

use ladder::study::{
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
    let t0 = std::time::Instant::now();
    let records = run_study(&params, &Variant::ALL).expect("study runs");
    let table = success_table(&records);
    print!("{}", table_markdown(&table));
    for c in section4_claims(&table) {
        println!(
            "{} paper {:?} measured {:.2} holds {}",
            c.id, c.paper, c.measured, c.holds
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
