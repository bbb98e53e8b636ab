//! The policy registry: `NAME[:PARAM=VALUE]...` strings into a
//! [`Policy`] per robot.
//!
//! | name | parameters | what the robot knows of its partner |
//! |---|---|---|
//! | `alg1` | `c1`, `c2`, `s` | the true maximum speed (paper Sec. 3.1) |
//! | `alg2` | `c1`, `c2`, `s`, `estimate` (k* = v_B / v_A, default: the true ratio), `partner_speed` | an estimate (paper Sec. 3.1, Fig. 6) |
//! | `lss-lrta`, `rtaa` | `budget` (expansions per move, default 16), `partner_speed`, `adapt`, `deadline_ms`, `partner` (`plan` (default), `observed`, `detect`, `alg1`: [`crate::search::PartnerModel`]) | the true speed as its first belief, or `partner_speed` |
//! | `lrta`, `rta` | `depth` (alias `budget`, default 16), `expansions` (a cap on the expansions per move, default [`DEPTH_EXPANSION_CAP`](crate::search::DEPTH_EXPANSION_CAP)), as above | as above |
//! | `tba` | `budget` (expansions per move of Time-Bounded A*, default 16), as `lss-lrta` | as above |
//! | `alg3:TYPE` | the robot type `path-speed-adherence-reaction`, e.g. `alg3:out-high-low-nonlinear` | nothing (paper Sec. 4) |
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
//! use ladder::registry::PolicySpec;
//! use ladder::model::Side;
//! let spec: PolicySpec = "lss-lrta:budget=32".parse().unwrap();
//! let inst = ladder::search::scenarios::fig8();
//! let robot = spec.build(&inst, Side::A);
//! assert!(robot.name().contains("lookahead=32"), "{}", robot.name());
//! let err = "dijkstra".parse::<PolicySpec>().unwrap_err();
//! assert!(err.to_string().contains("unknown policy `dijkstra`"));
//! ```

use crate::corridor::Corridor;
use crate::model::{Side, Vector};
use crate::policy::spline::Polyline;
use crate::policy::{Alg1, Alg1Params, Alg2, Alg3, Alg3Params, Observation, Policy, RobotType};
use crate::search::{PlannerKind, SearchConfig, SearchPolicy};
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
    "greedy",
];

/// A policy string that does not parse.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{spec}: {message}")]
pub struct RegistryError {
    /// The string as given.
    pub spec: String,
    /// What is wrong and what was expected.
    pub message: String,
}

#[derive(Debug, Clone, PartialEq)]
enum Kind {
    Alg1(Alg1Params),
    Alg2 {
        params: Alg1Params,
        estimate: Option<f64>,
        partner_speed: Option<f64>,
    },
    Search {
        config: Box<SearchConfig>,
        partner_speed: Option<f64>,
    },
    Alg3(RobotType),
    Greedy,
}

/// A parsed, checked policy string.
#[derive(Debug, Clone, PartialEq)]
pub struct PolicySpec {
    text: String,
    kind: Kind,
}

impl std::fmt::Display for PolicySpec {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.text)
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
                    Ok(n) if n > 0 => Ok(Some(n)),
                    _ => Err(self.err(format!("{key}: expected an integer > 0, got `{v}`"))),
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
    fn alg1(&mut self) -> Result<Alg1Params, RegistryError> {
        let d = Alg1Params::default();
        Ok(Alg1Params {
            c1: self.number("c1", 0.0, false)?.unwrap_or(d.c1),
            c2: self.number("c2", 0.0, false)?.unwrap_or(d.c2),
            s: self.number("s", 0.0, false)?.unwrap_or(d.s),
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
    /// Parses `NAME[:PARAM=VALUE]...` and checks every parameter.
    ///
    /// ```
    /// use ladder::registry::PolicySpec;
    /// assert!(PolicySpec::parse("alg2:estimate=3").is_ok());
    /// let e = PolicySpec::parse("alg2:estimate=-3").unwrap_err();
    /// assert_eq!(e.to_string(), "alg2:estimate=-3: estimate: expected a finite number > 0, got `-3`");
    /// assert!(PolicySpec::parse("rtaa:lookahead=3").unwrap_err().to_string().contains("expected one of budget"));
    /// ```
    pub fn parse(text: &str) -> Result<PolicySpec, RegistryError> {
        let mut parts = text.split(':');
        let name = parts.next().unwrap_or_default().trim();
        let mut params = Params {
            spec: text,
            pairs: Vec::new(),
        };
        if name == "alg3" {
            let ty = match (parts.next(), parts.next()) {
                (Some(t), None) => t
                    .trim()
                    .parse::<RobotType>()
                    .map_err(|e| params.err(e.to_string()))?,
                _ => {
                    return Err(params.err(
                        "expected alg3:TYPE with TYPE = path-speed-adherence-reaction, e.g. alg3:out-high-low-nonlinear".into(),
                    ));
                }
            };
            return Ok(PolicySpec {
                text: text.trim().to_string(),
                kind: Kind::Alg3(ty),
            });
        }
        for p in parts {
            let Some((k, v)) = p.split_once('=') else {
                return Err(params.err(format!("parameter `{p}`: expected KEY=VALUE")));
            };
            params.pairs.push((k.trim(), v.trim()));
        }
        let kind = match name {
            "alg1" => {
                let p = params.alg1()?;
                params.done(&["c1", "c2", "s"])?;
                Kind::Alg1(p)
            }
            "alg2" => {
                let p = params.alg1()?;
                let estimate = params.number("estimate", 0.0, true)?;
                let partner_speed = params.number("partner_speed", 0.0, true)?;
                params.done(&["c1", "c2", "s", "estimate", "partner_speed"])?;
                Kind::Alg2 {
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
                let mut config = SearchConfig::for_planner(planner);
                if let Some(b) = params.count(keys)? {
                    config.set_budget(b);
                }
                if depth_like && let Some(cap) = params.count(&["expansions"])? {
                    config.expansions_per_move = cap;
                }
                if let Some(a) = params.flag("adapt")? {
                    config.adapt_partner_speed = a;
                }
                config.deadline_ms = params.number("deadline_ms", 0.0, true)?;
                let partner_speed = params.number("partner_speed", 0.0, true)?;
                if let Some(m) = params.take("partner") {
                    config.partner = crate::search::PartnerModel::parse(m).ok_or_else(|| {
                        params.err(format!(
                            "partner: expected one of {}, got `{m}`",
                            crate::search::PartnerModel::NAMES.join(", ")
                        ))
                    })?;
                }
                let mut known = keys.to_vec();
                if depth_like {
                    known.push("expansions");
                }
                known.extend(["partner_speed", "adapt", "deadline_ms", "partner"]);
                params.done(&known)?;
                Kind::Search {
                    config: Box::new(config),
                    partner_speed,
                }
            }
            "greedy" => {
                params.done(&[])?;
                Kind::Greedy
            }
            _ => {
                return Err(params.err(format!(
                    "unknown policy `{name}`; expected one of {}",
                    NAMES.join(", ")
                )));
            }
        };
        Ok(PolicySpec {
            text: text.trim().to_string(),
            kind,
        })
    }

    /// Whether the policy plans with a search budget (so `--budgets` applies).
    pub fn has_budget(&self) -> bool {
        matches!(self.kind, Kind::Search { .. })
    }

    /// The search budget, if the policy has one.
    pub fn budget(&self) -> Option<u64> {
        match &self.kind {
            Kind::Search { config, .. } => Some(config.budget()),
            _ => None,
        }
    }

    /// The same policy with the search budget replaced (no change for policies without one).
    ///
    /// ```
    /// use ladder::registry::PolicySpec;
    /// let s = PolicySpec::parse("rtaa:budget=8").unwrap().with_budget(64);
    /// assert_eq!(s.budget(), Some(64));
    /// assert_eq!(s.to_string(), "rtaa:budget=64");
    /// ```
    pub fn with_budget(&self, budget: u64) -> PolicySpec {
        let Kind::Search {
            config,
            partner_speed,
        } = &self.kind
        else {
            return self.clone();
        };
        let key = if config.planner.has_depth() {
            "depth"
        } else {
            "budget"
        };
        let mut parts: Vec<String> = self
            .text
            .split(':')
            .filter(|p| !p.trim().starts_with("budget=") && !p.trim().starts_with("depth="))
            .map(str::to_string)
            .collect();
        parts.insert(1, format!("{key}={budget}"));
        let mut config = config.clone();
        config.set_budget(budget);
        PolicySpec {
            text: parts.join(":"),
            kind: Kind::Search {
                config,
                partner_speed: *partner_speed,
            },
        }
    }

    /// Builds the policy for robot `side` of `instance` (the partner's true
    /// speed goes to those policies that are allowed to know it).
    pub fn build(&self, instance: &Instance, side: Side) -> Box<dyn Policy> {
        let own = instance.pair.robot(side).max_speed;
        let partner = instance.pair.robot(side.partner()).max_speed;
        match &self.kind {
            Kind::Alg1(p) => Box::new(Alg1::new(*p, partner)),
            Kind::Alg2 {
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
                Box::new(Alg2::new(*params, belief))
            }
            Kind::Search {
                config,
                partner_speed,
            } => Box::new(SearchPolicy::new(
                (**config).clone(),
                partner_speed.unwrap_or(partner),
            )),
            Kind::Alg3(ty) => {
                let params = Alg3Params::default();
                if let Some(corridor) = corridor_of(&instance.world) {
                    Box::new(Alg3::for_corridor(*ty, &corridor, &params))
                } else {
                    let i = side.index();
                    let path = Polyline::new(vec![instance.start.pos[i], instance.goal.pos[i]]);
                    Box::new(Alg3::new(*ty, path, params))
                }
            }
            Kind::Greedy => Box::new(Greedy),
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
        let Kind::Alg2 { estimate, .. } = spec.kind else {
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
            let n = n.replace("TYPE", "out-high-low-nonlinear");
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
        let Kind::Search { config, .. } = PolicySpec::parse("rtaa:partner=alg1").unwrap().kind
        else {
            panic!()
        };
        assert_eq!(
            config.partner,
            crate::search::PartnerModel::parse("alg1").unwrap()
        );
        let e = PolicySpec::parse("lss-lrta:partner=psychic").unwrap_err();
        assert_eq!(
            e.to_string(),
            "lss-lrta:partner=psychic: partner: expected one of plan, observed, detect, alg1, got `psychic`"
        );
    }

    #[test]
    fn depth_planners_take_a_depth_and_a_separate_expansion_cap() {
        use crate::search::DEPTH_EXPANSION_CAP;
        let config = |text: &str| match PolicySpec::parse(text).unwrap().kind {
            Kind::Search { config, .. } => (config.depth, config.expansions_per_move),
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
            matches!(swept.kind, Kind::Search { ref config, .. } if config.expansions_per_move == 300)
        );
    }

    #[test]
    fn alg3_finds_the_corridor_of_any_right_leg() {
        let long = crate::corridor::Corridor::default();
        assert_eq!(corridor_of(&long.world()), Some(long));
        let short = crate::search::scenarios::corridor(460.0).unwrap();
        assert_eq!(corridor_of(&short.world).map(|c| c.right_leg), Some(610.0));
        assert_eq!(corridor_of(&crate::search::scenarios::fig8().world), None);
    }
}
