//! The built-in suites and policy pairs `A[+B]`.

use crate::policy::spec::PolicySpec;

/// A built-in suite: scenario names, policy pairs, budgets, seeds, noise.
#[derive(Debug, Clone, Copy)]
pub struct Suite {
    /// Its name.
    pub name: &'static str,
    /// One line on what it measures.
    pub about: &'static str,
    /// Built-in scenario names.
    pub scenarios: &'static [&'static str],
    /// Policy pairs, `A[+B]`.
    pub policies: &'static [&'static str],
    /// Budgets for the search robots.
    pub budgets: &'static [u64],
    /// Seeds.
    pub seeds: u64,
    /// Velocity noise.
    pub noise: f64,
    /// Whether the suite is the fault study: every run of it under each
    /// case of [`crate::bench::faults::FaultCase::study`].
    pub faults: bool,
    /// (scenario, pair `A+B`) combinations the suite does not run.
    pub skip: &'static [(&'static str, &'static str)],
}

/// The built-in suites.
pub const SUITES: &[Suite] = &[
    Suite {
        name: "default",
        about: "the paper's free-space instances, Fig. 8 and a room of den312d; ALG1, ALG2, a mixed pair and two search planners",
        scenarios: &["fig3-L200", "fig4-L200", "fig6", "fig8", "den312d-room"],
        policies: &[
            "alg1",
            "alg2:estimate=3",
            "alg1+lss-lrta",
            "lss-lrta",
            "rtaa",
        ],
        budgets: &[8, 32],
        seeds: 1,
        noise: 0.0,
        faults: false,
        skip: &[],
    },
    Suite {
        name: "corridor",
        about: "paper Sec. 4: the corner of the corridor for ladder lengths 400 to 490 (slow: about a minute)",
        scenarios: &[
            "corridor-400",
            "corridor-430",
            "corridor-460",
            "corridor-490",
        ],
        policies: &["alg1", "lss-lrta:budget=8", "rtaa:budget=8"],
        budgets: &[],
        seeds: 1,
        noise: 0.0,
        faults: false,
        skip: &[],
    },
    Suite {
        name: "search-vs-vector",
        about: "search against the vector algorithms: fig8, fig8-rotate, Fig. 6 and the corridor 400..520; ALG1, ALG2 and three planners at budgets 4, 16, 64 (slow: tens of minutes on 2 cores)",
        scenarios: &[
            "fig8",
            "fig8-rotate",
            "fig6",
            "corridor-400",
            "corridor-420",
            "corridor-440",
            "corridor-460",
            "corridor-480",
            "corridor-500",
            "corridor-520",
        ],
        policies: &["alg1", "alg2:estimate=3", "lss-lrta", "rtaa", "lrta"],
        budgets: &[4, 16, 64],
        seeds: 1,
        noise: 0.0,
        faults: false,
        skip: &[],
    },
    Suite {
        name: "smoke",
        about: "a quick check: two free-space instances, ALG1 and LSS-LRTA*, two seeds with velocity noise",
        scenarios: &["fig3-L200", "fig4-L200"],
        policies: &["alg1", "lss-lrta"],
        budgets: &[4, 8],
        seeds: 2,
        noise: 0.05,
        faults: false,
        skip: &[],
    },
    Suite {
        name: "faults",
        about: "the fault study (docs/faults.md): sensing noise, slip, a stalled robot and a slower partner at 4 levels each and none, 20 seeds, on fig3-L200, fig8, fig8-rotate and corridor-460-past; ALG1, ALG2, ALG3 (corridor) and LSS-LRTA* (on fig3-L200 only, for time: with fig8 added the study ran over 22 minutes on 2 cores; about 4 minutes)",
        scenarios: &["fig3-L200", "fig8", "fig8-rotate", "corridor-460-past"],
        policies: &[
            "alg1",
            "alg2",
            "alg3:out-high-low-high+alg3:out-low-low-nonlinear",
            "lss-lrta",
        ],
        budgets: &[],
        seeds: 20,
        noise: 0.0,
        faults: true,
        skip: &[
            (
                "fig3-L200",
                "alg3:out-high-low-high+alg3:out-low-low-nonlinear",
            ),
            ("fig8", "alg3:out-high-low-high+alg3:out-low-low-nonlinear"),
            (
                "fig8-rotate",
                "alg3:out-high-low-high+alg3:out-low-low-nonlinear",
            ),
            ("fig8", "lss-lrta+lss-lrta"),
            ("fig8-rotate", "lss-lrta+lss-lrta"),
            ("corridor-460-past", "lss-lrta+lss-lrta"),
        ],
    },
];

/// Parses a policy pair `A[+B]` (B defaults to A).
///
/// ```
/// let [a, b] = ladder::bench::parse_pair("alg1+rtaa:budget=8").unwrap();
/// assert_eq!((a.to_string(), b.to_string()), ("alg1".into(), "rtaa:budget=8".into()));
/// assert!(ladder::bench::parse_pair("central:rtaa").is_ok());
/// assert!(ladder::bench::parse_pair("central:rtaa+alg1").is_err());
/// ```
pub fn parse_pair(s: &str) -> Result<[PolicySpec; 2], crate::policy::spec::RegistryError> {
    let pair = match s.split_once('+') {
        Some((a, b)) => [PolicySpec::parse(a)?, PolicySpec::parse(b)?],
        None => {
            let a = PolicySpec::parse(s)?;
            [a.clone(), a]
        }
    };
    PolicySpec::check_pair(&pair)?;
    Ok(pair)
}
