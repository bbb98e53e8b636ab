//! Traces one corridor run, for calibration:
//! `cargo run --release --example corner_trace -- FRONT REAR L`, e.g.
//! `-- out-high-low-high out-low-low-nonlinear 480`. Prints every 20th step
//! and the steps where the ladder passes 45 degrees: positions, angle,
//! offset, and the gaps of the ladder and both disks to the nearest wall.

use ladder::model::PairState;
use ladder::paper::sec4::{StudyParams, corner_run};

fn main() {
    let a: Vec<String> = std::env::args().skip(1).collect();
    let [front, rear, l] = &a[..] else {
        eprintln!("usage: corner_trace FRONT REAR L");
        std::process::exit(2);
    };
    let run = corner_run(
        &StudyParams::default(),
        front.parse().expect("FRONT is a robot type"),
        rear.parse().expect("REAR is a robot type"),
        l.parse().expect("L is a number"),
    )
    .expect("valid run");
    let w = &run.instance.world;
    let gap = |p: Option<ladder::world::Proximity>| p.map_or(f64::NAN, |p| p.distance);
    for s in &run.trace.steps {
        let [e0, e1] =
            PairState::new(s.pos[0], s.pos[1]).ladder_ends(run.instance.pair.ladder_length);
        let d = s.pos[0] - s.pos[1];
        let ang = d.y.atan2(d.x).to_degrees();
        if s.t % 20 == 0 || (ang - 45.0).abs() < 0.3 {
            println!(
                "t={} A=({:.1},{:.1}) B=({:.1},{:.1}) angle={:.1} offset={:.2} gaps: ladder {:.1} A {:.1} B {:.1}",
                s.t,
                s.pos[0].x,
                s.pos[0].y,
                s.pos[1].x,
                s.pos[1].y,
                ang,
                s.offset,
                gap(w.nearest_to_segment(e0, e1, 1e9)),
                gap(w.nearest_to_disk(s.pos[0], 10.0, 1e9)),
                gap(w.nearest_to_disk(s.pos[1], 10.0, 1e9)),
            );
        }
    }
    println!("{}", run.summary.outcome);
}
