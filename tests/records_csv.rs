//! records.csv through the `csv` crate: names with commas, quotes and line
//! breaks read back as written, and plain fields are written unquoted.

use ladder::bench::{Manifest, Record, Results, Timing};

fn record(run: usize, scenario: &str, policy: &str) -> Record {
    Record {
        run,
        scenario: scenario.into(),
        ladder: 100.0,
        policy_a: policy.into(),
        policy_b: "alg1".into(),
        budget: Some(16),
        seed: 3,
        outcome: "reached".into(),
        finish_time: Some(481),
        steps: 481,
        lower_bound: Some(400.0),
        pair_bound: None,
        ratio: None,
        max_offset: 0.25,
        expansions_per_move: Some(15.5),
        fault: None,
        fault_level: None,
        deterministic: true,
    }
}

#[test]
fn names_with_commas_and_quotes_round_trip() {
    let names = [
        ("plain", "lss-lrta:budget=16"),
        ("a, b", "say \"hi\""),
        ("line\nbreak", "x,\"y\",z"),
    ];
    let results = Results {
        manifest: Manifest {
            sweep: "t".into(),
            runs: names.len(),
            shard: "1/1".into(),
            fingerprint: None,
        },
        records: names
            .iter()
            .enumerate()
            .map(|(i, (s, p))| record(i, s, p))
            .collect(),
        timings: (0..names.len())
            .map(|run| Timing {
                run,
                ms_per_move: Some(0.5),
            })
            .collect(),
    };
    let text = results.records_csv();
    // Plain fields are not quoted: the first record's line is as before.
    assert!(
        text.lines().nth(1).unwrap().starts_with(
            "0,plain,100,lss-lrta:budget=16,alg1,16,3,reached,481,481,400,,,0.25,15.5,"
        ),
        "{text}"
    );
    let mut reader = csv::Reader::from_reader(text.as_bytes());
    let header: Vec<String> = reader.headers().unwrap().iter().map(String::from).collect();
    let (si, pi) = (
        header.iter().position(|h| h == "scenario").unwrap(),
        header.iter().position(|h| h == "policy_a").unwrap(),
    );
    let rows: Vec<csv::StringRecord> = reader.records().map(Result::unwrap).collect();
    assert_eq!(rows.len(), names.len());
    for (row, (s, p)) in rows.iter().zip(names) {
        assert_eq!((&row[si], &row[pi]), (s, p));
        assert_eq!(row.len(), header.len());
    }
}
