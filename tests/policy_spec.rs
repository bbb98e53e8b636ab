//! Policy specs are typed: every spec shows as its canonical string, and
//! that string parses back to the same spec (property-tested over every
//! policy and parameter); any order and spacing of the parameters parses to
//! the same spec; a parameter given twice or a budget above the limit is
//! an error that names it.

use ladder::policy::alg3::RobotType;
use ladder::policy::spec::{MAX_BUDGET, MAX_ROLLOUT, PolicySpec, SearchSpec, VectorParams};
use ladder::search::{PartnerModel, PlannerKind};
use proptest::prelude::*;

fn number() -> impl Strategy<Value = Option<f64>> {
    prop_oneof![
        Just(None),
        (1u32..100_000).prop_map(|n| Some(f64::from(n) / 1000.0)),
        (0.001f64..1e6).prop_map(Some),
    ]
}

fn vector() -> impl Strategy<Value = VectorParams> {
    (number(), number(), number()).prop_map(|(c1, c2, s)| VectorParams { c1, c2, s })
}

fn search() -> impl Strategy<Value = SearchSpec> {
    let planner = prop::sample::select(PlannerKind::ALL.to_vec());
    let partner = prop::sample::select(PartnerModel::NAMES.to_vec())
        .prop_map(|n| PartnerModel::parse(n).unwrap());
    (
        planner,
        prop::option::of(1..=MAX_BUDGET),
        prop::option::of(1..=MAX_BUDGET),
        prop::option::of(any::<bool>()),
        number(),
        number(),
        prop::option::of(partner),
        prop::option::of(0..=MAX_ROLLOUT),
    )
        .prop_map(
            |(planner, budget, expansions, adapt, deadline_ms, partner_speed, partner, rollout)| {
                SearchSpec {
                    planner,
                    budget,
                    // Only the depth-limited planners take an expansion cap.
                    expansions: expansions.filter(|_| planner.has_depth()),
                    adapt,
                    deadline_ms,
                    partner_speed,
                    partner,
                    rollout,
                }
            },
        )
}

fn spec() -> impl Strategy<Value = PolicySpec> {
    prop_oneof![
        vector().prop_map(PolicySpec::Alg1),
        (vector(), number(), number()).prop_map(|(params, estimate, partner_speed)| {
            PolicySpec::Alg2 {
                params,
                estimate,
                partner_speed,
            }
        }),
        search().prop_map(PolicySpec::Search),
        search()
            .prop_map(|s| SearchSpec {
                partner_speed: None,
                partner: None,
                rollout: None,
                adapt: None,
                ..s
            })
            .prop_map(PolicySpec::Central),
        (
            prop::option::of((1u32..100).prop_map(|w| 1.0 + f64::from(w) / 10.0)),
            prop::option::of(1..=ladder::policy::spec::MAX_OFFLINE_EXPANSIONS)
        )
            .prop_map(|(weight, expansions)| PolicySpec::Offline { weight, expansions }),
        prop::sample::select(RobotType::all()).prop_map(PolicySpec::Alg3),
        Just(PolicySpec::Greedy),
    ]
}

proptest! {
    #[test]
    fn display_parses_back_to_the_same_spec(s in spec()) {
        let text = s.to_string();
        let back = PolicySpec::parse(&text);
        prop_assert_eq!(back.as_ref(), Ok(&s), "{}", text);
        prop_assert_eq!(back.unwrap().to_string(), text);
    }

    #[test]
    fn parameters_parse_the_same_in_any_order(s in spec(), rot in 0usize..8) {
        let text = s.to_string();
        let mut parts: Vec<&str> = text.split(':').collect();
        // `alg3:TYPE` and `central:PLANNER` have a positional second part.
        let fixed = if matches!(parts[0], "alg3" | "central") { 2 } else { 1 };
        if parts.len() > fixed + 1 {
            let n = parts.len() - fixed;
            parts[fixed..].rotate_left(rot % n);
        }
        let shuffled = parts.join(" : ");
        prop_assert_eq!(PolicySpec::parse(&shuffled), Ok(s), "{}", shuffled);
    }
}

#[test]
fn a_parameter_given_twice_is_named() {
    let e = PolicySpec::parse("lss-lrta:budget=4:budget=8").unwrap_err();
    assert_eq!(e.message, "parameter `budget` given twice");
    let e = PolicySpec::parse("lrta:depth=4:budget=8").unwrap_err();
    assert!(e.message.contains("give the depth once"), "{e}");
}

#[test]
fn budgets_above_the_limit_are_refused_with_the_limit() {
    let e = PolicySpec::parse("lss-lrta:budget=18446744073709551615").unwrap_err();
    assert_eq!(
        e.message,
        format!("budget: expected an integer from 1 to {MAX_BUDGET}, got `18446744073709551615`")
    );
    assert!(PolicySpec::parse("lrta:depth=4294967296").is_err());
    assert!(PolicySpec::parse(&format!("rtaa:budget={MAX_BUDGET}")).is_ok());
}

#[test]
fn setting_the_budget_sets_a_field_not_text() {
    let s = PolicySpec::parse("lrta:expansions=300:partner=alg1").unwrap();
    assert_eq!(
        s.with_budget(16).to_string(),
        "lrta:depth=16:expansions=300:partner=alg1"
    );
    assert_eq!(s.with_budget(16).without_budget(), s);
}

#[test]
fn central_and_offline_drive_both_robots() {
    let c = PolicySpec::parse("central:lrta:depth=8").unwrap();
    assert_eq!(c.to_string(), "central:lrta:depth=8");
    assert!(PolicySpec::check_pair(&[c.clone(), c.clone()]).is_ok());
    assert!(PolicySpec::check_pair(&[c, PolicySpec::Greedy]).is_err());
    let e = PolicySpec::parse("central:rtaa:partner=alg1").unwrap_err();
    assert!(e.message.contains("do not apply"), "{e}");
    let e = PolicySpec::parse("central:dijkstra").unwrap_err();
    assert!(e.message.starts_with("expected central:PLANNER"), "{e}");
    let o = PolicySpec::parse("offline:weight=1.5").unwrap();
    assert_eq!(
        o,
        PolicySpec::Offline {
            weight: Some(1.5),
            expansions: None
        }
    );
    assert!(PolicySpec::parse("offline:weight=0.5").is_err());
}
