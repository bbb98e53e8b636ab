//! Probe of the cost-to-go field: the field's value at the start and its
//! build statistics, for a scenario and field parameters:
//! `cargo run --release --example ctg_probe -- [KEY=VALUE ...] SCENARIO...`
//! with keys `cell` (0 for the rule), `nodes` (the rule's target),
//! `angle` (`angle_factor`), `dirs`, `maxcell`, `mincell`.
use ladder::search::ctg::{CtgField, CtgParams};
fn main() {
    let mut p = CtgParams::default();
    for a in std::env::args().skip(1) {
        if let Some((k, v)) = a.split_once('=') {
            let x: f64 = v.parse().expect("a number");
            match k {
                "cell" => p.cell = (x > 0.0).then_some(x),
                "nodes" => p.target_nodes = x,
                "angle" => p.angle_factor = x,
                "dirs" => p.directions = x as usize,
                "maxcell" => p.max_cell = x,
                "mincell" => p.min_cell = x,
                "da" => p.angle_steps = x as i64,
                "anyangle" => p.any_angle = x > 0.0,
                "seg" => p.max_segment = x,
                _ => panic!("key `{k}`: expected cell, nodes, angle, dirs, maxcell, mincell"),
            }
            continue;
        }
        let sc = ladder::scenario::file::resolve(&a).unwrap();
        let i = &sc.instance;
        let f = CtgField::new(&i.pair, &i.world, &i.goal, Some(&i.start), &p);
        let st = f.stats();
        println!(
            "{a}: h(start) = {:.1}  cell {:.2} angles {} reached {} bisected {} slack evals {} build {:.0} ms",
            f.estimate(&i.start),
            st.cell,
            st.angles,
            st.reached,
            st.bisected,
            st.slack_evals,
            st.build_ms
        );
    }
}
