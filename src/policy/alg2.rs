//! ALG2 of paper Sec. 3.1: neither robot knows its partner's maximum speed.
//!
//! Each robot runs ALG1 with its own true speed and a constant estimate of
//! its partner's, then clamps the result to its own maximum speed (Step 2).
//!
//! In this reading Step 2 never binds (ALG1's Step 5 already scales the
//! output to at most the own speed), so ALG2 is ALG1 run with the believed
//! partner speed. The paper's remark that ALG2's output coincides with
//! ALG1's when the estimates are at most the true speeds does not hold:
//! a robot that underestimates its partner believes the partner arrives
//! later and slows itself by ALG1's Step 1 factor. On the Fig. 2 grid such
//! runs never finish before ALG1's and most finish later
//! (`tests/invariants.rs`, `docs/reproduction.md`).

use crate::model::Vector;
use crate::policy::alg1::{Alg1, Alg1Params};
use crate::policy::{Observation, Policy, clamp_length};

/// ALG2 as one robot's policy.
///
/// In Fig. 6 of the paper both robots assume k* = 3: robot A (speed 1) uses
/// the estimate 3 for B, robot B (speed 1/3) uses 1/9 for A.
///
/// ```
/// use ladder::policy::{Alg2, Policy};
/// let a = Alg2::new(Default::default(), 3.0);
/// assert_eq!(a.name(), "ALG2(c1=3,c2=0.5,s=0.1,partner_estimate=3)");
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Alg2 {
    /// The ALG1 constants.
    pub params: Alg1Params,
    /// The constant estimate of the partner's maximum speed (v'_B for A, v'_A for B).
    pub partner_estimate: f64,
}

impl Alg2 {
    /// ALG2 for a robot that believes its partner's maximum speed is `partner_estimate`.
    pub fn new(params: Alg1Params, partner_estimate: f64) -> Alg2 {
        Alg2 {
            params,
            partner_estimate,
        }
    }
}

impl Policy for Alg2 {
    fn name(&self) -> String {
        let p = &self.params;
        format!(
            "ALG2(c1={},c2={},s={},partner_estimate={})",
            p.c1, p.c2, p.s, self.partner_estimate
        )
    }

    fn decide(&mut self, obs: &Observation<'_>) -> Vector {
        // Step 1: ALG1 with the own true speed and the partner's estimate.
        let v = Alg1::new(self.params, self.partner_estimate).decide(obs);
        // Step 2: clamp to the own maximum speed.
        clamp_length(v, obs.max_speed)
    }
}
