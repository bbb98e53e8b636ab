//! The success-rate study of paper Sec. 4: ALG3 pairs through the corridor's corner.
//!
//! 100 pairs (front, rear) are drawn with replacement from the pool of robot
//! types by a seeded RNG (ChaCha8); the same pairs are run for every ladder
//! length l = 400, 410, ..., 490. Three variants:
//!
//! | variant | pool | adherence |
//! |---|---|---|
//! | `all` | the 36 types | high / low |
//! | `noin` | the 24 types without `in` paths | high / low |
//! | `noin.higher` | the same 24 types (the same pairs as `noin`) | "even higher" replaces high |
//!
//! A run succeeds when both robot centres are past the corner and out along
//! the right leg ([`Corridor::past_corner`]) with no collision and the
//! offset never above the radius 10, within [`StudyParams::step_limit`]
//! steps. Failures are counted by cause: offset, robot-wall, ladder-wall,
//! step limit. Runs are independent and deterministic, so the results do not
//! depend on the number of rayon threads.
//!
//! The claims are measured on seeds never used in calibration
//! ([`StudyParams::claim_seeds`], default 100 to 109, 100 pairs each): each
//! is the mean over those seeds with the spread (min, max) over them. The
//! seven calibrated constants of [`Alg3Params`] were fitted on seed 4 and
//! checked on seeds 5 to 8 ([`StudyParams::seed`], `docs/alg3-calibration.md`).
//! Only the cells the claims read are run on every claim seed
//! ([`CLAIM_CELLS`]); the full success table (every variant and length) is
//! run on the first claim seed. Claims (tolerance 0.15 on rates):
//!
//! | id | paper | expected |
//! |---|---|---|
//! | `alg3.l400.all` | 1.00 | holds |
//! | `alg3.l480.all` | 0.75 | holds |
//! | `alg3.l480.noin` | 1.00 | holds |
//! | `alg3.l480.noin.higher` | 0.57 | holds |
//! | `alg3.l490.all` | 0.00 ("the robots always fail when l = 490") | holds |
//! | `alg3.l480.noin_gain` | 0.25 (noin minus all at 480, per seed) | known deviation ([`NOIN_GAIN_DEVIATION`]) |

use crate::bench::run::run_policies;
use crate::model::Point;
use crate::paper::sec3::{Claim, Tolerance, mean_and_spread};
use crate::policy::alg3::{Alg3, Alg3Params, RobotType};
use crate::scenario::corridor::{Corridor, PathChoice};
use crate::sim::{Instance, NoObserver, Outcome, RunSummary, SimConfig, SimError, Trace};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// One of the study's three variants.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Variant {
    /// All paths allowed.
    All,
    /// No `in` paths.
    NoIn,
    /// No `in` paths, and high adherence replaced by "even higher".
    NoInEvenHigher,
}

impl Variant {
    /// The three variants in the paper's order.
    pub const ALL: [Variant; 3] = [Variant::All, Variant::NoIn, Variant::NoInEvenHigher];

    /// The id used in claim ids: `all`, `noin`, `noin.higher`.
    ///
    /// ```
    /// use ladder::paper::sec4::Variant;
    /// assert_eq!(Variant::NoInEvenHigher.id(), "noin.higher");
    /// ```
    pub fn id(self) -> &'static str {
        match self {
            Variant::All => "all",
            Variant::NoIn => "noin",
            Variant::NoInEvenHigher => "noin.higher",
        }
    }

    /// The robot types a pair is drawn from.
    ///
    /// ```
    /// use ladder::paper::sec4::Variant;
    /// assert_eq!(Variant::All.pool().len(), 36);
    /// assert_eq!(Variant::NoIn.pool().len(), 24);
    /// ```
    pub fn pool(self) -> Vec<RobotType> {
        let all = RobotType::all();
        match self {
            Variant::All => all,
            Variant::NoIn | Variant::NoInEvenHigher => all
                .into_iter()
                .filter(|t| t.path != PathChoice::In)
                .collect(),
        }
    }

    /// The ALG3 constants of the variant.
    ///
    /// ```
    /// use ladder::paper::sec4::Variant;
    /// use ladder::policy::Alg3Params;
    /// let base = Alg3Params::default();
    /// assert_eq!(Variant::NoIn.params(&base), base);
    /// assert_eq!(Variant::NoInEvenHigher.params(&base).lookahead_high, base.lookahead_even_higher);
    /// ```
    pub fn params(self, base: &Alg3Params) -> Alg3Params {
        match self {
            Variant::NoInEvenHigher => base.with_even_higher_adherence(),
            _ => *base,
        }
    }

    /// Seed stream of the variant's pairs: `noin` and `noin.higher` share theirs.
    fn stream(self) -> u64 {
        match self {
            Variant::All => 0,
            Variant::NoIn | Variant::NoInEvenHigher => 1,
        }
    }
}

/// Parameters of the study.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StudyParams {
    /// Number of random pairs (default: `100`, paper Sec. 4).
    pub pairs: usize,
    /// Seed of the pair draws of [`run_study`] (default: `4`; ours: the
    /// calibration seed of [`Alg3Params`], checked on 5 to 8; the `study`
    /// example's default). [`section4`] does not use it.
    pub seed: u64,
    /// Seeds the claims of [`section4`] are measured on, never used in
    /// calibration; the full success table runs on the first (default:
    /// `100, 101, ..., 109`; ours).
    pub claim_seeds: Vec<u64>,
    /// Ladder lengths (default: `400, 410, ..., 490`, paper Sec. 4).
    pub lengths: Vec<f64>,
    /// Steps before a run counts as a step-limit failure (default: `6000`;
    /// ours: a slow pair needs about 1100).
    pub step_limit: u64,
    /// The corridor (default: [`Corridor::default`], width 200 as in paper Sec. 4).
    pub corridor: Corridor,
    /// The ALG3 constants (default: [`Alg3Params::default`]).
    pub alg3: Alg3Params,
}

impl Default for StudyParams {
    fn default() -> Self {
        StudyParams {
            pairs: 100,
            seed: 4,
            claim_seeds: (100..110).collect(),
            lengths: (0..10).map(|i| 400.0 + 10.0 * f64::from(i)).collect(),
            step_limit: 6000,
            corridor: Corridor::default(),
            alg3: Alg3Params::default(),
        }
    }
}

/// Why a run failed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Failure {
    /// The offset exceeded 10.
    Offset,
    /// A robot's disk hit a wall.
    RobotWall,
    /// The ladder hit a wall.
    LadderWall,
    /// The step limit came first.
    StepLimit,
    /// The harness's independent check rejected a reported success
    /// ([`Outcome::Invalid`]; the study's runs refuse it with an error first).
    Invalid,
}

impl Failure {
    /// The cause of a finished run's failure; `None` if it succeeded.
    ///
    /// ```
    /// use ladder::paper::sec4::Failure;
    /// use ladder::sim::Outcome;
    /// assert_eq!(Failure::of(&Outcome::StepLimit { t: 5 }), Some(Failure::StepLimit));
    /// assert_eq!(Failure::of(&Outcome::Reached { finish_time: 5 }), None);
    /// ```
    pub fn of(outcome: &Outcome) -> Option<Failure> {
        match outcome {
            Outcome::Reached { .. } => None,
            Outcome::OffsetExceeded { .. } => Some(Failure::Offset),
            Outcome::Collision { contact, .. } if contact.is_robot() => Some(Failure::RobotWall),
            Outcome::Collision { .. } => Some(Failure::LadderWall),
            Outcome::StepLimit { .. } => Some(Failure::StepLimit),
            Outcome::Invalid { .. } => Some(Failure::Invalid),
        }
    }
}

/// Draws `n` (front, rear) pairs with replacement from `pool` with ChaCha8 seeded by `seed`.
///
/// ```
/// use ladder::paper::sec4::{draw_pairs, Variant};
/// let a = draw_pairs(&Variant::All.pool(), 100, 7);
/// assert_eq!(a.len(), 100);
/// assert_eq!(a, draw_pairs(&Variant::All.pool(), 100, 7));
/// ```
pub fn draw_pairs(pool: &[RobotType], n: usize, seed: u64) -> Vec<(RobotType, RobotType)> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..n)
        .map(|_| {
            let f = pool[rng.random_range(0..pool.len())];
            let r = pool[rng.random_range(0..pool.len())];
            (f, r)
        })
        .collect()
}

/// The pairs of a variant: `noin` and `noin.higher` get the same ones.
///
/// ```
/// use ladder::paper::sec4::{variant_pairs, StudyParams, Variant};
/// let p = StudyParams::default();
/// assert_eq!(variant_pairs(&p, Variant::NoIn), variant_pairs(&p, Variant::NoInEvenHigher));
/// ```
pub fn variant_pairs(params: &StudyParams, v: Variant) -> Vec<(RobotType, RobotType)> {
    draw_pairs(
        &v.pool(),
        params.pairs,
        params.seed.wrapping_mul(2).wrapping_add(v.stream()),
    )
}

/// One corridor run: the instance (A in front), the two ALG3 policies and
/// the config (finish region past the corner, the step limit).
///
/// ```
/// use ladder::paper::sec4::corridor_setup;
/// use ladder::scenario::corridor::Corridor;
/// let (inst, [a, b], cfg) = corridor_setup(&Corridor::default(), &Default::default(),
///     "in-high-high-low".parse().unwrap(), "out-low-low-high".parse().unwrap(), 450.0, 6000).unwrap();
/// assert_eq!(inst.pair.robots[0].max_speed, 2.0);
/// assert_eq!((a.ty.to_string(), b.ty.to_string()), ("in-high-high-low".into(), "out-low-low-high".into()));
/// assert!(cfg.finish_region.is_some());
/// ```
pub fn corridor_setup(
    corridor: &Corridor,
    alg3: &Alg3Params,
    front: RobotType,
    rear: RobotType,
    ladder: f64,
    step_limit: u64,
) -> Result<(Instance, [Alg3; 2], SimConfig), SimError> {
    let inst = corridor.instance(
        (alg3.robot(front), front.path),
        (alg3.robot(rear), rear.path),
        &alg3.guide,
        ladder,
    )?;
    let policies = [
        Alg3::for_corridor(front, corridor, alg3),
        Alg3::for_corridor(rear, corridor, alg3),
    ];
    let config = SimConfig {
        step_limit,
        finish_region: Some(corridor.past_corner()),
        ..SimConfig::default()
    };
    Ok((inst, policies, config))
}

/// Runs one pair through the corner.
///
/// ```
/// use ladder::paper::sec4::study_run;
/// use ladder::scenario::corridor::Corridor;
/// let s = study_run(&Corridor::default(), &Default::default(),
///     "out-high-low-high".parse().unwrap(), "out-low-low-nonlinear".parse().unwrap(),
///     400.0, 6000).unwrap();
/// assert!(s.outcome.finish_time().is_some(), "{}", s.outcome);
/// ```
pub fn study_run(
    corridor: &Corridor,
    alg3: &Alg3Params,
    front: RobotType,
    rear: RobotType,
    ladder: f64,
    step_limit: u64,
) -> Result<RunSummary, SimError> {
    let (inst, [mut a, mut b], config) =
        corridor_setup(corridor, alg3, front, rear, ladder, step_limit)?;
    Ok(
        run_policies(&inst, &config, [&mut a, &mut b], &mut NoObserver)?
            .checked()?
            .summary,
    )
}

/// One run of the study.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StudyRecord {
    /// The seed of the pair draw.
    pub seed: u64,
    /// The variant.
    pub variant: Variant,
    /// Ladder length.
    pub ladder: f64,
    /// Index of the pair in the variant's draw.
    pub pair: usize,
    /// Front robot's type.
    pub front: String,
    /// Rear robot's type.
    pub rear: String,
    /// The cause of failure; `None` on success.
    pub failure: Option<Failure>,
    /// Steps simulated.
    pub steps: u64,
    /// Largest offset of the run.
    pub max_offset: f64,
}

/// One row of the success table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SuccessRow {
    /// The seed of the pair draw.
    pub seed: u64,
    /// The variant.
    pub variant: Variant,
    /// Ladder length.
    pub ladder: f64,
    /// Number of runs.
    pub runs: usize,
    /// Successful runs / runs.
    pub rate: f64,
    /// Failures with the offset above 10.
    pub offset: usize,
    /// Failures by a robot hitting a wall.
    pub robot_wall: usize,
    /// Failures by the ladder hitting a wall.
    pub ladder_wall: usize,
    /// Failures by the step limit.
    pub step_limit: usize,
}

/// Runs the given variants at every length on all pairs, in parallel; the
/// records come back ordered by variant, length and pair whatever the number of threads.
///
/// ```
/// use ladder::paper::sec4::{run_study, success_table, table_markdown, StudyParams, Variant};
/// let p = StudyParams { pairs: 3, lengths: vec![400.0], ..Default::default() };
/// let recs = run_study(&p, &[Variant::All]).unwrap();
/// assert_eq!(recs.len(), 3);
/// let table = success_table(&recs);
/// assert_eq!((table.len(), table[0].runs), (1, 3));
/// assert!(table_markdown(&table).contains("| all | 400 |"));
/// ```
pub fn run_study(params: &StudyParams, variants: &[Variant]) -> Result<Vec<StudyRecord>, SimError> {
    let cells: Vec<(Variant, f64)> = variants
        .iter()
        .flat_map(|&v| params.lengths.iter().map(move |&l| (v, l)))
        .collect();
    run_cells(params, &[(params.seed, cells)])
}

/// Runs, for each `(seed, cells)`, every pair of the seed's draw on each
/// (variant, length) cell, in parallel; the records come back in the order
/// of the input (seed, cell, pair) whatever the number of threads.
/// [`StudyParams::seed`] and [`StudyParams::lengths`] are not used.
///
/// ```
/// use ladder::paper::sec4::{run_cells, StudyParams, Variant};
/// let p = StudyParams { pairs: 2, ..Default::default() };
/// let recs = run_cells(&p, &[(100, vec![(Variant::All, 400.0)]), (101, vec![(Variant::NoIn, 480.0)])]).unwrap();
/// assert_eq!(recs.iter().map(|r| (r.seed, r.variant)).collect::<Vec<_>>(),
///     [(100, Variant::All), (100, Variant::All), (101, Variant::NoIn), (101, Variant::NoIn)]);
/// ```
pub fn run_cells(
    params: &StudyParams,
    plan: &[(u64, Vec<(Variant, f64)>)],
) -> Result<Vec<StudyRecord>, SimError> {
    let mut jobs = Vec::new();
    for (seed, cells) in plan {
        let seeded = StudyParams {
            seed: *seed,
            ..params.clone()
        };
        for &(v, l) in cells {
            let pairs = variant_pairs(&seeded, v);
            for (i, &(f, r)) in pairs.iter().enumerate() {
                jobs.push((*seed, v, l, i, f, r));
            }
        }
    }
    jobs.par_iter()
        .map(|&(seed, v, l, i, f, r)| {
            let s = study_run(
                &params.corridor,
                &v.params(&params.alg3),
                f,
                r,
                l,
                params.step_limit,
            )?;
            Ok(StudyRecord {
                seed,
                variant: v,
                ladder: l,
                pair: i,
                front: f.to_string(),
                rear: r.to_string(),
                failure: Failure::of(&s.outcome),
                steps: s.steps,
                max_offset: s.max_offset,
            })
        })
        .collect()
}

/// The success table of a study's records, ordered as the records.
pub fn success_table(records: &[StudyRecord]) -> Vec<SuccessRow> {
    let mut rows: Vec<SuccessRow> = Vec::new();
    for r in records {
        let row = match rows.last_mut() {
            Some(row)
                if row.seed == r.seed && row.variant == r.variant && row.ladder == r.ladder =>
            {
                row
            }
            _ => {
                rows.push(SuccessRow {
                    seed: r.seed,
                    variant: r.variant,
                    ladder: r.ladder,
                    runs: 0,
                    rate: 0.0,
                    offset: 0,
                    robot_wall: 0,
                    ladder_wall: 0,
                    step_limit: 0,
                });
                rows.last_mut().expect("just pushed")
            }
        };
        row.runs += 1;
        match r.failure {
            None => row.rate += 1.0,
            Some(Failure::Offset) => row.offset += 1,
            Some(Failure::RobotWall) => row.robot_wall += 1,
            Some(Failure::LadderWall) => row.ladder_wall += 1,
            Some(Failure::StepLimit) => row.step_limit += 1,
            // Never recorded: an invalid run stops the study with an error.
            Some(Failure::Invalid) => {}
        }
    }
    for row in &mut rows {
        row.rate /= row.runs as f64;
    }
    rows
}

/// The table as Markdown.
pub fn table_markdown(rows: &[SuccessRow]) -> String {
    let mut s = String::from(
        "| variant | l | success | offset | robot-wall | ladder-wall | step-limit |\n|---|---|---|---|---|---|---|\n",
    );
    for r in rows {
        s.push_str(&format!(
            "| {} | {} | {:.2} | {} | {} | {} | {} |\n",
            r.variant.id(),
            r.ladder,
            r.rate,
            r.offset,
            r.robot_wall,
            r.ladder_wall,
            r.step_limit
        ));
    }
    s
}

/// A Fig. 7-like run: the instance, the trace and the intended paths.
#[derive(Debug, Clone)]
pub struct CornerFigure {
    /// File stem, `fig7_corner`.
    pub name: String,
    /// Caption.
    pub title: String,
    /// The instance.
    pub instance: Instance,
    /// Its summary.
    pub summary: RunSummary,
    /// Its trace.
    pub trace: Trace,
    /// The intended paths of A (front) and B (rear), as their spline's control points.
    pub paths: [Vec<Point>; 2],
    /// Outlines of the walls.
    pub walls: Vec<Vec<Point>>,
}

/// One pair through the corner with its trace, intended paths and walls
/// (what `ladder run --scenario corridor` runs and draws).
///
/// ```
/// use ladder::paper::sec4::{corner_run, StudyParams};
/// let r = corner_run(&StudyParams::default(), "middle-low-low-high".parse().unwrap(),
///     "middle-low-low-high".parse().unwrap(), 420.0).unwrap();
/// assert!(r.summary.outcome.finish_time().is_some());
/// assert_eq!(r.trace.steps.len() as u64, r.summary.steps + 1);
/// ```
pub fn corner_run(
    params: &StudyParams,
    front: RobotType,
    rear: RobotType,
    ladder: f64,
) -> Result<CornerFigure, SimError> {
    let (inst, [mut a, mut b], config) = corridor_setup(
        &params.corridor,
        &params.alg3,
        front,
        rear,
        ladder,
        params.step_limit,
    )?;
    let mut trace = Trace::default();
    let summary = run_policies(&inst, &config, [&mut a, &mut b], &mut trace)?
        .checked()?
        .summary;
    let paths = [front, rear].map(|t| params.corridor.control_points(t.path, &params.alg3.guide));
    Ok(CornerFigure {
        name: format!("corridor_{front}_{rear}_l{ladder}"),
        title: format!("ALG3 through the corner, l = {ladder}: front {front}, rear {rear}"),
        walls: inst.world.obstacle_outlines(),
        instance: inst,
        summary,
        trace,
        paths,
    })
}

/// The run of Fig. 7: both robots on the `out` path with low adherence; the
/// front one fast with high reaction, the rear one slow with nonlinear
/// reaction (paper Sec. 4; the paper does not give l).
///
/// ```
/// let f = ladder::paper::sec4::fig7(&Default::default(), 420.0).unwrap();
/// assert_eq!(f.name, "fig7_corner");
/// ```
pub fn fig7(params: &StudyParams, ladder: f64) -> Result<CornerFigure, SimError> {
    let front: RobotType = "out-high-low-high".parse().expect("valid type");
    let rear: RobotType = "out-low-low-nonlinear".parse().expect("valid type");
    let mut fig = corner_run(params, front, rear, ladder)?;
    fig.name = "fig7_corner".into();
    Ok(fig)
}

/// Everything `ladder reproduce` computes for paper Sec. 4.
#[derive(Debug, Clone)]
pub struct Section4 {
    /// The checked claims (means over [`Section4::claim_seeds`]).
    pub claims: Vec<Claim>,
    /// The seeds the claims are measured on.
    pub claim_seeds: Vec<u64>,
    /// The claim cells' rows on every claim seed, ordered by seed and [`CLAIM_CELLS`].
    pub claim_rows: Vec<SuccessRow>,
    /// The seed of the full success table (the first claim seed).
    pub table_seed: u64,
    /// The success table (variants x lengths) on [`Section4::table_seed`].
    pub table: Vec<SuccessRow>,
    /// Every run (the table's, then the claim cells' on the other claim seeds).
    pub records: Vec<StudyRecord>,
    /// The Fig. 7-like run.
    pub figure: CornerFigure,
}

/// The (variant, length) cells the claims read.
pub const CLAIM_CELLS: [(Variant, f64); 5] = [
    (Variant::All, 400.0),
    (Variant::All, 480.0),
    (Variant::NoIn, 480.0),
    (Variant::NoInEvenHigher, 480.0),
    (Variant::All, 490.0),
];

/// Why `alg3.l480.noin_gain` is a known deviation (the experiments are in
/// `docs/alg3-calibration.md`, "The `in` paths' cost").
pub const NOIN_GAIN_DEVIATION: &str = "our wall and ladder pushes squeeze every pair onto one line at the corner, so the intended path barely matters";

fn rate(rows: &[SuccessRow], seed: u64, v: Variant, l: f64) -> f64 {
    rows.iter()
        .find(|r| r.seed == seed && r.variant == v && r.ladder == l)
        .map_or(f64::NAN, |r| r.rate)
}

/// The claims of paper Sec. 4 from success rows covering [`CLAIM_CELLS`] on
/// each of `seeds`: every claim is the mean over the seeds with their
/// spread (NaN where a row is missing, so the claim does not hold).
///
/// ```
/// use ladder::paper::sec4::section4_claims;
/// let claims = section4_claims(&[], &[100, 101]);
/// assert_eq!(claims.len(), 6);
/// assert!(claims.iter().all(|c| !c.holds));
/// assert!(claims.iter().all(|c| c.spread.is_some()));
/// ```
pub fn section4_claims(rows: &[SuccessRow], seeds: &[u64]) -> Vec<Claim> {
    let over_seeds = |value: &dyn Fn(u64) -> f64| {
        let v: Vec<f64> = seeds.iter().map(|&s| value(s)).collect();
        mean_and_spread(&v)
    };
    let seeds_text = match seeds {
        [] => "no seeds".to_string(),
        [s] => format!("seed {s}"),
        [first, .., last] => format!("mean over seeds {first}..{last}"),
    };
    let mut claims: Vec<Claim> = [
        ("alg3.l400.all", Variant::All, 400.0, 1.00),
        ("alg3.l480.all", Variant::All, 480.0, 0.75),
        ("alg3.l480.noin", Variant::NoIn, 480.0, 1.00),
        (
            "alg3.l480.noin.higher",
            Variant::NoInEvenHigher,
            480.0,
            0.57,
        ),
        ("alg3.l490.all", Variant::All, 490.0, 0.00),
    ]
    .into_iter()
    .map(|(id, v, l, paper)| {
        let (mean, spread) = over_seeds(&|s| rate(rows, s, v, l));
        Claim::against_paper(
            id,
            &format!(
                "ALG3 success rate, variant {}, l = {l} ({seeds_text})",
                v.id()
            ),
            paper,
            mean,
            Tolerance::Absolute(0.15),
        )
        .with_spread(spread)
    })
    .collect();
    let (gain, spread) =
        over_seeds(&|s| rate(rows, s, Variant::NoIn, 480.0) - rate(rows, s, Variant::All, 480.0));
    claims.insert(
        3,
        Claim::against_paper(
            "alg3.l480.noin_gain",
            &format!(
                "success rate at l = 480 without in paths minus with them (noin - all, per seed; {seeds_text}; paper: 1.00 - 0.75)"
            ),
            0.25,
            gain,
            Tolerance::Absolute(0.15),
        )
        .with_spread(spread)
        .known_deviation(NOIN_GAIN_DEVIATION),
    );
    claims
}

/// Runs the study of paper Sec. 4 and checks its claims: the claim cells
/// ([`CLAIM_CELLS`]) on every seed of [`StudyParams::claim_seeds`], the full
/// table (all variants and lengths) on the first of them; the figure is the
/// Fig. 7 pair at l = 460 (the paper gives no l).
///
/// ```no_run
/// let s = ladder::paper::sec4::section4(&Default::default()).unwrap();
/// assert_eq!(s.table.len(), 30);
/// assert_eq!(s.records.len(), 3000 + 9 * 500);
/// ```
pub fn section4(params: &StudyParams) -> Result<Section4, SimError> {
    let seeds = &params.claim_seeds;
    let table_seed = *seeds.first().ok_or_else(|| {
        SimError::Model(crate::model::ModelError::Invalid {
            field: "StudyParams::claim_seeds".into(),
            expected: "at least one seed",
            value: f64::NAN,
        })
    })?;
    let mut full: Vec<(Variant, f64)> = Variant::ALL
        .iter()
        .flat_map(|&v| params.lengths.iter().map(move |&l| (v, l)))
        .collect();
    for cell in CLAIM_CELLS {
        if !full.contains(&cell) {
            full.push(cell);
        }
    }
    let mut plan = vec![(table_seed, full)];
    for &s in &seeds[1..] {
        plan.push((s, CLAIM_CELLS.to_vec()));
    }
    let records = run_cells(params, &plan)?;
    let all_rows = success_table(&records);
    let table: Vec<SuccessRow> = all_rows
        .iter()
        .filter(|r| r.seed == table_seed)
        .cloned()
        .collect();
    let claim_rows: Vec<SuccessRow> = seeds
        .iter()
        .flat_map(|&s| {
            CLAIM_CELLS.iter().filter_map({
                let all_rows = &all_rows;
                move |&(v, l)| {
                    all_rows
                        .iter()
                        .find(|r| r.seed == s && r.variant == v && r.ladder == l)
                        .cloned()
                }
            })
        })
        .collect();
    Ok(Section4 {
        claims: section4_claims(&claim_rows, seeds),
        claim_seeds: seeds.clone(),
        claim_rows,
        table_seed,
        figure: fig7(params, 460.0)?,
        table,
        records,
    })
}
