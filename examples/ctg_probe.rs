//! Probe of the cost-to-go field: `cargo run --release --example ctg_probe -- CELL SCENARIO...`
//! (`CELL` 0 for the rule).
use ladder::search::ctg::{CtgField, CtgParams};
fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let cell: f64 = args[0].parse().unwrap();
    for name in &args[1..] {
        let sc = ladder::scenario::file::resolve(name).unwrap();
        let i = &sc.instance;
        let p = CtgParams {
            cell: (cell > 0.0).then_some(cell),
            ..CtgParams::default()
        };
        let f = CtgField::new(&i.pair, &i.world, &i.goal, Some(&i.start), &p);
        println!(
            "{name}: h(start) = {:.1}  stats {:?}",
            f.estimate(&i.start),
            f.stats()
        );
    }
}
