//! The policy registry: `NAME[:PARAM=VALUE]...` strings into a
//! [`Policy`] per robot.
//!
//! | name | parameters | what the robot knows of its partner |
//! |---|---|---|
//! | `alg1` | `c1`, `c2`, `s` | the true maximum speed (paper Sec. 3.1) |
//! | `alg2` | `c1`, `c2`, `s`, `estimate` (k* = v_B / v_A, default: the true ratio), `partner_speed` | an estimate (paper Sec. 3.1, Fig. 6) |
//! | `lss-lrta`, `rtaa` | `budget` (expansions per move, default 16), `partner_speed`, `adapt`, `deadline_ms`, `partner` (`identify` (default), `plan`, `observed`, `detect`, `alg1`: [`crate::search::PartnerModel`]), `rollout` (steps of the rollouts against a partner of a known policy, 0 for none, default 20: [`crate::search::partner::RolloutParams`]) | the true speed as its first belief, or `partner_speed` |
//! | `lrta`, `rta` | `depth` (alias `budget`, default 16), `expansions` (a cap on the expansions per move, default [`DEPTH_EXPANSION_CAP`](crate::search::DEPTH_EXPANSION_CAP)), as above | as above |
//! | `tba` | `budget` (expansions per move of Time-Bounded A*, default 16), as `lss-lrta` | as above |
//! | `alg3:TYPE` | the robot type `path-speed-adherence-reaction`, e.g. `alg3:out-high-low-nonlinear` | nothing (paper Sec. 4) |
//! | `central:PLANNER` | the planner's `budget` (or `depth`), `expansions`, `deadline_ms` | both true speeds: one planner commands both robots (give it for both) |
//! | `offline` | `weight` (of the heuristic, >= 1, default 1: A*), `expansions` (default 400000) | everything: A* on the search model plans the whole motion before the run, both robots execute it open loop (give it for both) |
//! | `greedy` | none | nothing: straight to its goal at full speed, ignoring the ladder (a baseline) |
//!
//! ALG2's `estimate` is the speed ratio k* both robots assume, as in the
//! paper: robot A believes `v_B = k* v_A`, robot B believes `v_A = v_B / k*`,
//! each from its own speed. `partner_speed` sets the belief directly.
//!
//! ALG3 follows an intended path: in the corridor of paper Sec. 4 (a
//! scenario whose walls are those of [`Corridor::default`], such as
//! `corridor-460`) the path of its type (`in`, `middle`, `out`); elsewhere
//! the straight segment from the robot's start to its goal. Its adherence and
//! reaction come from the type; its speed class does not apply here, since
//! the scenario gives the robots' speeds (`ladder run --scenario corridor
//! --front TYPE --rear TYPE` runs the Sec. 4 study's robots, speeds included).
//! In the search comparison's corridors (`corridor-L`, goals just before the
//! right cap, no finish region) ALG3 follows its path to the end of the leg
//! and touches the cap: use the study's form for ALG3 in the corridor.
//!
//! Adding a policy is one arm in [`PolicySpec::parse`] (its parameters) and
//! one in [`PolicySpec::build`].
//!
//! ```
//! use ladder::policy::spec::PolicySpec;
//! use ladder::model::Side;
//! let spec: PolicySpec = "lss-lrta:budget=32".parse().unwrap();
//! let inst = ladder::scenario::file::named("fig8").unwrap().instance;
//! let robot = spec.build(&inst, Side::A);
//! assert!(robot.name().contains("lookahead=32"), "{}", robot.name());
//! let err = "dijkstra".parse::<PolicySpec>().unwrap_err();
//! assert!(err.to_string().contains("unknown policy `dijkstra`"));
//! ```

use crate::model::{Side, Vector};
use crate::policy::spline::Polyline;
use crate::policy::{Alg1, Alg1Params, Alg2, Alg3, Alg3Params, Observation, Policy, RobotType};
use crate::scenario::corridor::Corridor;
use crate::search::{
    OfflineParams, OpenLoop, PartnerModel, PlannerKind, SearchConfig, SearchPolicy,
};
use crate::sim::Instance;

/// The policy names [`PolicySpec::parse`] knows, for messages and `--help`.
pub const NAMES: &[&str] = &[
    "alg1",
    "alg2",
    "alg3:TYPE",
    "lss-lrta",
    "rtaa",
    "lrta",
    "rta",
    "tba",
    "central:PLANNER",
    "offline",
    "greedy",
];

/// The largest expansion limit of an offline plan (`offline:expansions=N`;
/// default limit: `10000000`): about a gigabyte of search nodes.
pub const MAX_OFFLINE_EXPANSIONS: u64 = 10_000_000;

/// The largest search budget a policy string may ask for: expansions per
/// move, or the depth of LRTA*/RTA* (default limit: `1000000`). A larger
/// number would not plan within any real-time bound and could exhaust the
/// machine's memory; it is refused with a message that names this limit.
pub const MAX_BUDGET: u64 = 1_000_000;

/// The longest rollout horizon a policy string may give (key `rollout`):
/// a rollout costs about 18 simulated steps per step of its horizon and
/// move.
///
/// ```
/// use ladder::policy::spec::{MAX_ROLLOUT, PolicySpec};
/// assert!(format!("lss-lrta:rollout={MAX_ROLLOUT}").parse::<PolicySpec>().is_ok());
/// assert!(format!("lss-lrta:rollout={}", MAX_ROLLOUT + 1).parse::<PolicySpec>().is_err());
/// ```
pub const MAX_ROLLOUT: u32 = 10_000;

/// A policy string that does not parse.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{spec}: {message}")]
pub struct RegistryError {
    /// The string as given.
    pub spec: String,
    /// What is wrong and what was expected.
    pub message: String,
}

/// ALG1's constants as given in a policy string: `None` is
/// [`Alg1Params::default`]'s value.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct VectorParams {
    /// `c1` (paper Sec. 3.1).
    pub c1: Option<f64>,
    /// `c2` (paper Sec. 3.1).
    pub c2: Option<f64>,
    /// `s` (paper Sec. 3.1).
    pub s: Option<f64>,
}

impl VectorParams {
    /// The constants with the defaults filled in.
    ///
    /// ```
    /// use ladder::policy::spec::VectorParams;
    /// let p = VectorParams { c1: Some(0.5), ..VectorParams::default() }.resolve();
    /// assert_eq!(p.c1, 0.5);
    /// assert_eq!(p.c2, ladder::policy::Alg1Params::default().c2);
    /// ```
    pub fn resolve(&self) -> Alg1Params {
        let d = Alg1Params::default();
        Alg1Params {
            c1: self.c1.unwrap_or(d.c1),
            c2: self.c2.unwrap_or(d.c2),
            s: self.s.unwrap_or(d.s),
        }
    }
}

/// A search robot's parameters as given in a policy string: `None` is the
/// planner's default ([`SearchConfig::for_planner`]).
#[derive(Debug, Clone, PartialEq)]
pub struct SearchSpec {
    /// The planner (from the planner registry).
    pub planner: PlannerKind,
    /// Expansions per move, or the depth of LRTA*/RTA* (key `budget`, or
    /// `depth` for those two).
    pub budget: Option<u64>,
    /// LRTA*/RTA* only: the cap on expansions per move (key `expansions`).
    pub expansions: Option<u64>,
    /// Whether the robot revises its belief of the partner's speed (key `adapt`).
    pub adapt: Option<bool>,
    /// A wall-clock deadline per move in milliseconds (key `deadline_ms`).
    pub deadline_ms: Option<f64>,
    /// The robot's first belief of its partner's maximum speed (key `partner_speed`).
    pub partner_speed: Option<f64>,
    /// What the robot assumes its partner does (key `partner`).
    pub partner: Option<PartnerModel>,
    /// The rollout horizon against a partner of a known policy, 0 for
    /// none (key `rollout`; [`crate::search::partner::RolloutParams`]).
    pub rollout: Option<u32>,
}

impl SearchSpec {
    /// The spec of `planner` with every parameter at its default.
    pub fn new(planner: PlannerKind) -> SearchSpec {
        SearchSpec {
            planner,
            budget: None,
            expansions: None,
            adapt: None,
            deadline_ms: None,
            partner_speed: None,
            partner: None,
            rollout: None,
        }
    }

    /// The robot's configuration: the planner's defaults, then every given field.
    ///
    /// ```
    /// use ladder::policy::spec::PolicySpec;
    /// let PolicySpec::Search(s) = "lrta:depth=4".parse().unwrap() else { unreachable!() };
    /// let c = s.config();
    /// assert_eq!((c.depth, c.expansions_per_move), (4, ladder::search::DEPTH_EXPANSION_CAP));
    /// ```
    pub fn config(&self) -> SearchConfig {
        let mut config = SearchConfig::for_planner(self.planner);
        if let Some(b) = self.budget {
            config.set_budget(b);
        }
        if let Some(cap) = self.expansions {
            config.expansions_per_move = cap;
        }
        if let Some(a) = self.adapt {
            config.adapt_partner_speed = a;
        }
        config.deadline_ms = self.deadline_ms;
        if let Some(m) = &self.partner {
            config.partner = *m;
        }
        if let Some(h) = self.rollout {
            config.rollout.horizon = h;
        }
        config
    }

    /// The key of the budget in the canonical form: `depth` for the
    /// depth-limited planners (LRTA*, RTA*), else `budget`.
    pub fn budget_key(&self) -> &'static str {
        if self.planner.has_depth() {
            "depth"
        } else {
            "budget"
        }
    }
}

/// The name of a partner model as policy strings write it
/// ([`PartnerModel::parse`] reads it back).
fn partner_name(m: &PartnerModel) -> &'static str {
    match m {
        PartnerModel::Plan => "plan",
        PartnerModel::Observed { .. } => "observed",
        PartnerModel::Detect(_) => "detect",
        PartnerModel::Identify(_) => "identify",
        PartnerModel::Known(k) => k.name(),
    }
}

/// A parsed, checked policy: one variant per policy of [`NAMES`], with
/// typed parameters. Its `Display` is the canonical string: the name, then
/// the parameters that were given, in a fixed order (`c1`, `c2`, `s`,
/// `estimate`, `partner_speed` for the vector algorithms; the budget,
/// `expansions`, `adapt`, `deadline_ms`, `partner_speed`, `partner` for the
/// search robots), so `parse(display(spec)) == spec`. Flags of the command
/// line set its fields; nothing edits policy text.
///
/// ```
/// use ladder::policy::spec::PolicySpec;
/// let spec: PolicySpec = "rtaa : partner=alg1 : budget=8".parse().unwrap();
/// assert_eq!(spec.to_string(), "rtaa:budget=8:partner=alg1");
/// assert_eq!(spec.to_string().parse::<PolicySpec>().unwrap(), spec);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub enum PolicySpec {
    /// ALG1 (paper Sec. 3.1), which knows the partner's speed.
    Alg1(VectorParams),
    /// ALG2 (paper Sec. 3.1), with an estimate of the partner's speed.
    Alg2 {
        /// ALG1's constants.
        params: VectorParams,
        /// k* = v_B / v_A, which both robots assume (key `estimate`).
        estimate: Option<f64>,
        /// The belief of the partner's speed, directly (key `partner_speed`).
        partner_speed: Option<f64>,
    },
    /// A real-time search robot.
    Search(SearchSpec),
    /// ALG3 (paper Sec. 4) of one robot type.
    Alg3(RobotType),
    /// One planner commanding both robots with both true speeds
    /// (`central:PLANNER[:budget=N...]`, for comparison with the
    /// distributed robots): given for both robots of a pair, they share it.
    Central(SearchSpec),
    /// A* on the search robots' model from the start, planned before the
    /// run and executed open loop by both robots (`offline[:weight=W]
    /// [:expansions=N]`; weight 1 is A*, larger is weighted A*; the plan's
    /// time is not counted in the finish time). Where no plan is found
    /// within the expansions, both robots stand still.
    Offline {
        /// The heuristic's weight (key `weight`, default: `1`).
        weight: Option<f64>,
        /// The expansion limit (key `expansions`, default: `400000`).
        expansions: Option<u64>,
    },
    /// Straight to the goal, ignoring the ladder.
    Greedy,
}

impl std::fmt::Display for PolicySpec {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        fn vector(f: &mut std::fmt::Formatter<'_>, p: &VectorParams) -> std::fmt::Result {
            for (k, v) in [("c1", p.c1), ("c2", p.c2), ("s", p.s)] {
                if let Some(v) = v {
                    write!(f, ":{k}={v}")?;
                }
            }
            Ok(())
        }
        match self {
            PolicySpec::Alg1(p) => {
                f.write_str("alg1")?;
                vector(f, p)
            }
            PolicySpec::Alg2 {
                params,
                estimate,
                partner_speed,
            } => {
                f.write_str("alg2")?;
                vector(f, params)?;
                if let Some(e) = estimate {
                    write!(f, ":estimate={e}")?;
                }
                if let Some(v) = partner_speed {
                    write!(f, ":partner_speed={v}")?;
                }
                Ok(())
            }
            PolicySpec::Search(s) => {
                f.write_str(s.planner.cli_name())?;
                if let Some(b) = s.budget {
                    write!(f, ":{}={b}", s.budget_key())?;
                }
                if let Some(e) = s.expansions {
                    write!(f, ":expansions={e}")?;
                }
                if let Some(a) = s.adapt {
                    write!(f, ":adapt={a}")?;
                }
                if let Some(d) = s.deadline_ms {
                    write!(f, ":deadline_ms={d}")?;
                }
                if let Some(v) = s.partner_speed {
                    write!(f, ":partner_speed={v}")?;
                }
                if let Some(m) = &s.partner {
                    write!(f, ":partner={}", partner_name(m))?;
                }
                if let Some(h) = s.rollout {
                    write!(f, ":rollout={h}")?;
                }
                Ok(())
            }
            PolicySpec::Alg3(ty) => write!(f, "alg3:{ty}"),
            PolicySpec::Central(s) => write!(f, "central:{}", PolicySpec::Search(s.clone())),
            PolicySpec::Offline { weight, expansions } => {
                f.write_str("offline")?;
                if let Some(w) = weight {
                    write!(f, ":weight={w}")?;
                }
                if let Some(e) = expansions {
                    write!(f, ":expansions={e}")?;
                }
                Ok(())
            }
            PolicySpec::Greedy => f.write_str("greedy"),
        }
    }
}

impl std::str::FromStr for PolicySpec {
    type Err = RegistryError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        PolicySpec::parse(s)
    }
}

/// The parameters of one policy string, consumed as they are read.
struct Params<'a> {
    spec: &'a str,
    pairs: Vec<(&'a str, &'a str)>,
}

impl<'a> Params<'a> {
    fn err(&self, message: String) -> RegistryError {
        RegistryError {
            spec: self.spec.to_string(),
            message,
        }
    }
    fn take(&mut self, key: &str) -> Option<&'a str> {
        let i = self.pairs.iter().position(|(k, _)| *k == key)?;
        Some(self.pairs.remove(i).1)
    }
    fn number(&mut self, key: &str, min: f64, strict: bool) -> Result<Option<f64>, RegistryError> {
        let Some(v) = self.take(key) else {
            return Ok(None);
        };
        match v.parse::<f64>() {
            Ok(x) if x.is_finite() && (x > min || (!strict && x == min)) => Ok(Some(x)),
            _ => Err(self.err(format!(
                "{key}: expected a finite number {} {min}, got `{v}`",
                if strict { ">" } else { ">=" }
            ))),
        }
    }
    fn count(&mut self, keys: &[&str]) -> Result<Option<u64>, RegistryError> {
        for key in keys {
            if let Some(v) = self.take(key) {
                return match v.parse::<u64>() {
                    Ok(n) if (1..=MAX_BUDGET).contains(&n) => Ok(Some(n)),
                    _ => Err(self.err(format!(
                        "{key}: expected an integer from 1 to {MAX_BUDGET}, got `{v}`"
                    ))),
                };
            }
        }
        Ok(None)
    }
    fn flag(&mut self, key: &str) -> Result<Option<bool>, RegistryError> {
        match self.take(key) {
            None => Ok(None),
            Some("true") => Ok(Some(true)),
            Some("false") => Ok(Some(false)),
            Some(v) => Err(self.err(format!("{key}: expected true or false, got `{v}`"))),
        }
    }
    fn vector(&mut self) -> Result<VectorParams, RegistryError> {
        Ok(VectorParams {
            c1: self.number("c1", 0.0, false)?,
            c2: self.number("c2", 0.0, false)?,
            s: self.number("s", 0.0, false)?,
        })
    }
    /// Fails on any parameter left over.
    fn done(&self, known: &[&str]) -> Result<(), RegistryError> {
        match self.pairs.first() {
            None => Ok(()),
            Some((k, _)) => Err(self.err(if known.is_empty() {
                format!("unknown parameter `{k}`: this policy takes none")
            } else {
                format!(
                    "unknown parameter `{k}`: expected one of {}",
                    known.join(", ")
                )
            })),
        }
    }
}

impl PolicySpec {
    /// Parses `NAME[:PARAM=VALUE]...` and checks every parameter; a
    /// parameter given twice, and a budget above [`MAX_BUDGET`], are errors.
    ///
    /// ```
    /// use ladder::policy::spec::PolicySpec;
    /// assert!(PolicySpec::parse("alg2:estimate=3").is_ok());
    /// let e = PolicySpec::parse("alg2:estimate=-3").unwrap_err();
    /// assert_eq!(e.to_string(), "alg2:estimate=-3: estimate: expected a finite number > 0, got `-3`");
    /// assert!(PolicySpec::parse("rtaa:lookahead=3").unwrap_err().to_string().contains("expected one of budget"));
    /// let e = PolicySpec::parse("rtaa:budget=4:budget=8").unwrap_err();
    /// assert_eq!(e.to_string(), "rtaa:budget=4:budget=8: parameter `budget` given twice");
    /// ```
    pub fn parse(text: &str) -> Result<PolicySpec, RegistryError> {
        let mut parts = text.split(':');
        let name = parts.next().unwrap_or_default().trim();
        let mut params = Params {
            spec: text,
            pairs: Vec::new(),
        };
        if name == "alg3" {
            return match (parts.next(), parts.next()) {
                (Some(t), None) => t
                    .trim()
                    .parse::<RobotType>()
                    .map(PolicySpec::Alg3)
                    .map_err(|e| params.err(e.to_string())),
                _ => Err(params.err(
                    "expected alg3:TYPE with TYPE = path-speed-adherence-reaction, e.g. alg3:out-high-low-nonlinear".into(),
                )),
            };
        }
        if name == "central" {
            let rest = text.trim().split_once(':').map_or("", |(_, r)| r);
            let planner = rest.split(':').next().unwrap_or_default().trim();
            if PlannerKind::parse(planner).is_none() {
                return Err(params.err(format!(
                    "expected central:PLANNER with PLANNER one of {}",
                    PlannerKind::ALL.map(|k| k.cli_name()).join(", ")
                )));
            }
            return match PolicySpec::parse(rest).map_err(|e| params.err(e.message))? {
                PolicySpec::Search(inner)
                    if inner.partner_speed.is_none()
                        && inner.partner.is_none()
                        && inner.rollout.is_none()
                        && inner.adapt.is_none() =>
                {
                    Ok(PolicySpec::Central(inner))
                }
                _ => Err(params.err(
                    "central: the central planner knows both true speeds and plans for both robots; partner_speed, partner, rollout and adapt do not apply".into(),
                )),
            };
        }
        for p in parts {
            let Some((k, v)) = p.split_once('=') else {
                return Err(params.err(format!("parameter `{}`: expected KEY=VALUE", p.trim())));
            };
            let k = k.trim();
            if params.pairs.iter().any(|(seen, _)| *seen == k) {
                return Err(params.err(format!("parameter `{k}` given twice")));
            }
            params.pairs.push((k, v.trim()));
        }
        let spec = match name {
            "alg1" => {
                let p = params.vector()?;
                params.done(&["c1", "c2", "s"])?;
                PolicySpec::Alg1(p)
            }
            "alg2" => {
                let p = params.vector()?;
                let estimate = params.number("estimate", 0.0, true)?;
                let partner_speed = params.number("partner_speed", 0.0, true)?;
                params.done(&["c1", "c2", "s", "estimate", "partner_speed"])?;
                PolicySpec::Alg2 {
                    params: p,
                    estimate,
                    partner_speed,
                }
            }
            name if PlannerKind::parse(name).is_some() => {
                let planner = PlannerKind::parse(name).expect("a planner of the registry");
                let depth_like = planner.has_depth();
                let keys: &[&str] = if depth_like {
                    &["depth", "budget"]
                } else {
                    &["budget"]
                };
                if depth_like
                    && params
                        .pairs
                        .iter()
                        .filter(|(k, _)| keys.contains(k))
                        .count()
                        > 1
                {
                    return Err(params.err(
                        "give the depth once: `depth` and `budget` are the same parameter".into(),
                    ));
                }
                let mut s = SearchSpec::new(planner);
                s.budget = params.count(keys)?;
                if depth_like {
                    s.expansions = params.count(&["expansions"])?;
                }
                s.adapt = params.flag("adapt")?;
                s.deadline_ms = params.number("deadline_ms", 0.0, true)?;
                s.partner_speed = params.number("partner_speed", 0.0, true)?;
                if let Some(m) = params.take("partner") {
                    s.partner = Some(PartnerModel::parse(m).ok_or_else(|| {
                        params.err(format!(
                            "partner: expected one of {}, got `{m}`",
                            PartnerModel::NAMES.join(", ")
                        ))
                    })?);
                }
                let mut known = keys.to_vec();
                if depth_like {
                    known.push("expansions");
                }
                if let Some(v) = params.take("rollout") {
                    s.rollout = Some(match v.parse::<u32>() {
                        Ok(n) if n <= MAX_ROLLOUT => n,
                        _ => {
                            return Err(params.err(format!(
                                "rollout: expected an integer from 0 (no rollouts) to {MAX_ROLLOUT}, got `{v}`"
                            )));
                        }
                    });
                }
                known.extend([
                    "partner_speed",
                    "adapt",
                    "deadline_ms",
                    "partner",
                    "rollout",
                ]);
                params.done(&known)?;
                PolicySpec::Search(s)
            }
            "offline" => {
                let weight = params.number("weight", 1.0, false)?;
                let expansions = match params.take("expansions") {
                    None => None,
                    Some(v) => match v.parse::<u64>() {
                        Ok(n) if (1..=MAX_OFFLINE_EXPANSIONS).contains(&n) => Some(n),
                        _ => {
                            return Err(params.err(format!(
                                "expansions: expected an integer from 1 to {MAX_OFFLINE_EXPANSIONS}, got `{v}`"
                            )));
                        }
                    },
                };
                params.done(&["weight", "expansions"])?;
                PolicySpec::Offline { weight, expansions }
            }
            "greedy" => {
                params.done(&[])?;
                PolicySpec::Greedy
            }
            _ => {
                return Err(params.err(format!(
                    "unknown policy `{name}`; expected one of {}",
                    NAMES.join(", ")
                )));
            }
        };
        Ok(spec)
    }

    /// Whether the policy plans with a search budget (so `--budgets` applies).
    pub fn has_budget(&self) -> bool {
        matches!(self, PolicySpec::Search(_) | PolicySpec::Central(_))
    }

    /// The search budget, if the policy has one (the planner's default
    /// where the string gave none).
    pub fn budget(&self) -> Option<u64> {
        match self {
            PolicySpec::Search(s) | PolicySpec::Central(s) => Some(s.config().budget()),
            _ => None,
        }
    }

    /// Whether the policy plans under a wall-clock deadline (`deadline_ms`),
    /// so that its runs are not reproducible (the bench records'
    /// `deterministic` column is `false` for a pair with one).
    ///
    /// ```
    /// use ladder::policy::spec::PolicySpec;
    /// assert!("rtaa:deadline_ms=5".parse::<PolicySpec>().unwrap().has_deadline());
    /// assert!(!"rtaa:budget=5".parse::<PolicySpec>().unwrap().has_deadline());
    /// ```
    pub fn has_deadline(&self) -> bool {
        match self {
            PolicySpec::Search(s) | PolicySpec::Central(s) => s.deadline_ms.is_some(),
            _ => false,
        }
    }

    /// Whether the policy drives both robots of a pair (`central`, `offline`).
    pub fn drives_both(&self) -> bool {
        matches!(self, PolicySpec::Central(_) | PolicySpec::Offline { .. })
    }

    /// Checks that a pair of policies can run together: a policy that
    /// drives both robots (`central`, `offline`) must be given for both.
    ///
    /// ```
    /// use ladder::policy::spec::PolicySpec;
    /// let c: PolicySpec = "central:rtaa:budget=8".parse().unwrap();
    /// assert!(PolicySpec::check_pair(&[c.clone(), c.clone()]).is_ok());
    /// let e = PolicySpec::check_pair(&[c, "alg1".parse().unwrap()]).unwrap_err();
    /// assert!(e.message.contains("drives both robots"), "{e}");
    /// ```
    pub fn check_pair(pair: &[PolicySpec; 2]) -> Result<(), RegistryError> {
        match pair.iter().find(|p| p.drives_both()) {
            Some(p) if pair[0] != pair[1] => Err(RegistryError {
                spec: format!("{}+{}", pair[0], pair[1]),
                message: format!(
                    "`{p}` drives both robots: give it for both (A+B the same) or alone"
                ),
            }),
            _ => Ok(()),
        }
    }

    /// Builds the two robots of a pair on `instance`: each by
    /// [`PolicySpec::build`], except that a `central` pair shares one
    /// planner ([`crate::search::central_pair`]) and an `offline` pair one
    /// plan. A pair that fails [`PolicySpec::check_pair`] is built robot by
    /// robot.
    ///
    /// ```
    /// use ladder::policy::spec::PolicySpec;
    /// let inst = ladder::scenario::file::named("fig8").unwrap().instance;
    /// let c: PolicySpec = "central:lss-lrta:budget=8".parse().unwrap();
    /// let [a, b] = PolicySpec::build_pair(&[c.clone(), c], &inst);
    /// assert!(a.name().starts_with("central[") && b.name().starts_with("central["));
    /// ```
    pub fn build_pair(pair: &[PolicySpec; 2], instance: &Instance) -> [Box<dyn Policy>; 2] {
        if pair[0] == pair[1] {
            match &pair[0] {
                PolicySpec::Central(s) => {
                    let speeds = instance.pair.robots.map(|r| r.max_speed);
                    let (a, b) = crate::search::central_pair(s.config(), speeds);
                    return [Box::new(a), Box::new(b)];
                }
                PolicySpec::Offline { .. } => {
                    let plan = pair[0].offline_plan(instance);
                    return [Side::A, Side::B].map(|side| -> Box<dyn Policy> {
                        Box::new(OpenLoop {
                            actions: plan.clone(),
                            side,
                        })
                    });
                }
                _ => {}
            }
        }
        [
            pair[0].build(instance, Side::A),
            pair[1].build(instance, Side::B),
        ]
    }

    /// The plan of an `offline` spec (empty for any other policy, or when
    /// none is found within the expansions).
    fn offline_plan(&self, instance: &Instance) -> std::sync::Arc<Vec<crate::search::PairAction>> {
        let PolicySpec::Offline { weight, expansions } = self else {
            return std::sync::Arc::new(Vec::new());
        };
        let d = OfflineParams::default();
        let params = OfflineParams {
            weight: weight.unwrap_or(d.weight),
            max_expansions: expansions.unwrap_or(d.max_expansions),
            ..d
        };
        let plan = crate::search::offline_plan(instance, &SearchConfig::default(), &params);
        std::sync::Arc::new(plan.actions.unwrap_or_default())
    }

    /// The same policy with the search budget replaced (no change for policies without one).
    ///
    /// ```
    /// use ladder::policy::spec::PolicySpec;
    /// let s = PolicySpec::parse("rtaa:budget=8").unwrap().with_budget(64);
    /// assert_eq!(s.budget(), Some(64));
    /// assert_eq!(s.to_string(), "rtaa:budget=64");
    /// ```
    pub fn with_budget(&self, budget: u64) -> PolicySpec {
        let mut out = self.clone();
        if let PolicySpec::Search(s) | PolicySpec::Central(s) = &mut out {
            s.budget = Some(budget);
        }
        out
    }

    /// The same policy without a budget parameter: the name a sweep's rows
    /// share across its budgets (`rtaa:budget=8` and `rtaa:budget=64` are
    /// both `rtaa`).
    ///
    /// ```
    /// use ladder::policy::spec::PolicySpec;
    /// let s = PolicySpec::parse("lrta:depth=8:expansions=300").unwrap();
    /// assert_eq!(s.without_budget().to_string(), "lrta:expansions=300");
    /// ```
    pub fn without_budget(&self) -> PolicySpec {
        let mut out = self.clone();
        if let PolicySpec::Search(s) | PolicySpec::Central(s) = &mut out {
            s.budget = None;
        }
        out
    }

    /// ALG1's constants, for ALG1 and ALG2 (the command line's `--c1`, `--c2`, `--s` set them).
    pub fn vector_params_mut(&mut self) -> Option<&mut VectorParams> {
        match self {
            PolicySpec::Alg1(p) | PolicySpec::Alg2 { params: p, .. } => Some(p),
            _ => None,
        }
    }

    /// Builds the policy for robot `side` of `instance` (the partner's true
    /// speed goes to those policies that are allowed to know it).
    pub fn build(&self, instance: &Instance, side: Side) -> Box<dyn Policy> {
        let own = instance.pair.robot(side).max_speed;
        let partner = instance.pair.robot(side.partner()).max_speed;
        match self {
            PolicySpec::Alg1(p) => Box::new(Alg1::new(p.resolve(), partner)),
            PolicySpec::Alg2 {
                params,
                estimate,
                partner_speed,
            } => {
                let belief = match (partner_speed, estimate) {
                    (Some(v), _) => *v,
                    (None, Some(k)) => match side {
                        Side::A => k * own,
                        Side::B => own / k,
                    },
                    (None, None) => partner,
                };
                Box::new(Alg2::new(params.resolve(), belief))
            }
            PolicySpec::Search(s) => Box::new(SearchPolicy::new(
                s.config(),
                s.partner_speed.unwrap_or(partner),
            )),
            PolicySpec::Alg3(ty) => {
                let params = Alg3Params::default();
                if let Some(corridor) = corridor_of(&instance.world) {
                    Box::new(Alg3::for_corridor(*ty, &corridor, &params))
                } else {
                    let i = side.index();
                    let path = Polyline::new(vec![instance.start.pos[i], instance.goal.pos[i]]);
                    Box::new(Alg3::new(*ty, path, params))
                }
            }
            PolicySpec::Central(_) | PolicySpec::Offline { .. } => {
                // Alone (its partner something else), a central or offline
                // robot plans for the pair and executes its own half.
                let [a, b] = PolicySpec::build_pair(&[self.clone(), self.clone()], instance);
                match side {
                    Side::A => a,
                    Side::B => b,
                }
            }
            PolicySpec::Greedy => Box::new(Greedy),
        }
    }
}

/// The corridor whose walls `world` has: [`Corridor::default`] with any
/// length of the right leg (the search comparison shortens it).
fn corridor_of(world: &crate::world::World) -> Option<Corridor> {
    let d = Corridor::default();
    let cap = world.obstacles.get(4)?;
    let right = cap
        .vertices()
        .iter()
        .map(|p| p.x)
        .fold(f64::INFINITY, f64::min);
    let c = Corridor {
        right_leg: right - d.width,
        ..d
    };
    (c.right_leg > 0.0 && c.world().obstacles == world.obstacles).then_some(c)
}

/// Drives straight to its goal at full speed and ignores the ladder: the
/// baseline that shows what coordination buys.
#[derive(Debug, Clone, Copy, Default)]
pub struct Greedy;

impl Policy for Greedy {
    fn name(&self) -> String {
        "greedy".into()
    }
    fn decide(&mut self, obs: &Observation<'_>) -> Vector {
        let d = obs.goal - obs.position;
        let n = d.norm();
        if n == 0.0 {
            Vector::zeros()
        } else {
            d * (obs.max_speed.min(n) / n)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn alg2_estimate_gives_each_robot_the_papers_beliefs() {
        // Paper Fig. 6: k = 1/3, k* = 3: A believes v_B = 3, B believes v_A = 1/9.
        let inst = crate::scenario::Fig2::paper(30.0, 200.0, 1.0 / 3.0)
            .instance()
            .unwrap();
        let spec = PolicySpec::parse("alg2:estimate=3").unwrap();
        let PolicySpec::Alg2 { estimate, .. } = spec else {
            panic!()
        };
        assert_eq!(estimate, Some(3.0));
        let names = [Side::A, Side::B].map(|s| spec.build(&inst, s).name());
        assert!(names[0].ends_with("partner_estimate=3)"), "{names:?}");
        assert!(names[1].contains("partner_estimate=0.111"), "{names:?}");
    }

    #[test]
    fn every_listed_name_parses() {
        for n in NAMES {
            let n = n
                .replace("TYPE", "out-high-low-nonlinear")
                .replace("PLANNER", "lss-lrta");
            assert!(PolicySpec::parse(&n).is_ok(), "{n}");
        }
        assert!(PolicySpec::parse("alg3").is_err());
        assert!(PolicySpec::parse("alg3:out-fast-low-high").is_err());
        assert!(PolicySpec::parse("alg1:c9=1").is_err());
        assert!(PolicySpec::parse("lrta:depth=0").is_err());
        assert!(PolicySpec::parse("greedy:x=1").is_err());
        assert!(PolicySpec::parse("alg1:c1").is_err());
    }

    #[test]
    fn search_takes_a_partner_model() {
        let PolicySpec::Search(s) = PolicySpec::parse("rtaa:partner=alg1").unwrap() else {
            panic!()
        };
        assert_eq!(
            s.config().partner,
            crate::search::PartnerModel::parse("alg1").unwrap()
        );
        let e = PolicySpec::parse("lss-lrta:partner=psychic").unwrap_err();
        assert_eq!(
            e.to_string(),
            "lss-lrta:partner=psychic: partner: expected one of plan, observed, detect, identify, alg1, got `psychic`"
        );
    }

    #[test]
    fn depth_planners_take_a_depth_and_a_separate_expansion_cap() {
        use crate::search::DEPTH_EXPANSION_CAP;
        let config = |text: &str| match PolicySpec::parse(text).unwrap() {
            PolicySpec::Search(s) => (s.config().depth, s.config().expansions_per_move),
            _ => unreachable!(),
        };
        assert_eq!(config("lrta:depth=4"), (4, DEPTH_EXPANSION_CAP));
        assert_eq!(config("rta:depth=64:expansions=300"), (64, 300));
        assert_eq!(config("lss-lrta:budget=8").1, 8);
        assert!(PolicySpec::parse("lss-lrta:expansions=8").is_err());
        let swept = PolicySpec::parse("lrta:depth=4:expansions=300")
            .unwrap()
            .with_budget(16);
        assert_eq!(swept.budget(), Some(16));
        assert!(
            matches!(swept, PolicySpec::Search(ref s) if s.config().expansions_per_move == 300)
        );
    }

    #[test]
    fn alg3_finds_the_corridor_of_any_right_leg() {
        let long = crate::scenario::corridor::Corridor::default();
        assert_eq!(corridor_of(&long.world()), Some(long));
        let short = crate::scenario::file::corridor(460.0).unwrap().instance;
        assert_eq!(corridor_of(&short.world).map(|c| c.right_leg), Some(610.0));
        assert_eq!(
            corridor_of(&crate::scenario::file::named("fig8").unwrap().instance.world),
            None
        );
    }
}
