//! Traces one corridor run: `cargo run --release --example corner_trace -- FRONT REAR L`.
//! Prints every 20th step and the step where the ladder passes 45 degrees.

use ladder::corridor::Corridor;
use ladder::model::PairState;
use ladder::sim::simulate;
use ladder::study::{StudyParams, corridor_setup};

fn main() {
    let a: Vec<String> = std::env::args().skip(1).collect();
    let p = StudyParams::default();
    let c = Corridor::default();
    let (inst, [mut f, mut r], cfg) = corridor_setup(
        &c,
        &p.alg3,
        a[0].parse().unwrap(),
        a[1].parse().unwrap(),
        a[2].parse().unwrap(),
        6000,
    )
    .unwrap();
    let (sum, trace) = simulate(&inst, &cfg, [&mut f, &mut r]).unwrap();
    let w = &inst.world;
    for s in &trace.steps {
        let st = PairState::new(s.pos[0], s.pos[1]);
        let [e0, e1] = st.ladder_ends(inst.pair.ladder_length);
        let lg = w
            .nearest_to_segment(e0, e1, 1e9)
            .map_or(f64::NAN, |p| p.distance);
        let g0 = w
            .nearest_to_disk(s.pos[0], 10.0, 1e9)
            .map_or(f64::NAN, |p| p.distance);
        let g1 = w
            .nearest_to_disk(s.pos[1], 10.0, 1e9)
            .map_or(f64::NAN, |p| p.distance);
        let d = s.pos[0] - s.pos[1];
        let ang = d.y.atan2(d.x).to_degrees();
        if s.t % 20 == 0 || (ang - 45.0).abs() < 0.3 {
            println!(
                "t={} A=({:.1},{:.1}) B=({:.1},{:.1}) ang={:.1} off={:.2} ladder_gap={:.1} gapA={:.1} gapB={:.1}",
                s.t, s.pos[0].x, s.pos[0].y, s.pos[1].x, s.pos[1].y, ang, s.offset, lg, g0, g1
            );
        }
    }
    println!("{}", sum.outcome);
}
