//! The study ([`study`]): sweep, Pareto front, Monte Carlo confirmation of the candidates and
//! of the paper's design, and the recommendation ([`recommend`]).

use super::DesignSpec;
use super::TILT_RUN_S;
use super::bias::DESIGN_TEMPERATURE_CHANGE_K;
use super::candidate::{Design, PAPER_INDEX, paper_design};
use super::constraints::Constraints;
use super::monte_carlo::{McSettings, monte_carlo, monte_carlo_with, tilt_runs};
use super::sweep::{pareto, sweep};
use std::time::Instant;

/// Everything the study computes (`cargo xtask design` writes it out).
pub struct Study {
    pub designs: Vec<Design>,
    pub paper: Design,
    pub pareto: Vec<usize>,
    /// The Pareto designs confirmed by Monte Carlo.
    pub candidates: Vec<usize>,
    pub recommended: Option<usize>,
    pub sweep_seconds: f64,
    pub mc_seconds: f64,
}

/// Monte Carlo candidates: the Pareto designs whose analytic figures meet every requirement,
/// cheapest, thinnest, shortest first; up to `max_mc` of them.
pub fn candidates(designs: &[Design], front: &[usize], max_mc: usize) -> Vec<usize> {
    let mut c: Vec<usize> = front.iter().copied().filter(|&i| designs[i].meets().all()).collect();
    c.sort_by(|&a, &b| {
        let k = |d: &Design| (d.cost_rank(), d.handle_diameter_m, d.handle_length_m, d.worst_8_12_m());
        k(&designs[a]).partial_cmp(&k(&designs[b])).expect("finite")
    });
    c.truncate(max_mc);
    c
}

/// Whether design `d` is inside the envelope of a recommendation.
fn in_envelope(d: &Design, c: &Constraints) -> bool {
    d.handle_diameter_m <= c.max_recommended_diameter_m + 1e-12
        && d.handle_length_m <= c.max_recommended_length_m + 1e-12
}

/// Ordering key of a recommendation: the cheapest, then the thinnest, then the one with the
/// most margin (lowest worst-axis upper 95 % bound).
fn recommendation_key(d: &Design) -> (u32, f64, f64) {
    (d.cost_rank(), d.handle_diameter_m, d.worst_upper95_m())
}

/// The recommended design among the confirmed `candidates`: within the envelope and meeting
/// everything on the Monte Carlo and the tilt runs, the least [`recommendation_key`].
pub fn recommend(designs: &[Design], candidates: &[usize], c: &Constraints) -> Option<usize> {
    candidates
        .iter()
        .copied()
        .filter(|&i| designs[i].monte_carlo.is_some() && designs[i].tilt_sim.is_some())
        .filter(|&i| designs[i].meets().all() && in_envelope(&designs[i], c))
        .min_by(|&a, &b| {
            recommendation_key(&designs[a])
                .partial_cmp(&recommendation_key(&designs[b]))
                .expect("finite")
        })
}

/// Monte Carlo and tilt runs of design number `index` (in place).
fn confirm(d: &mut Design, index: usize, mc: &McSettings) {
    d.monte_carlo = Some(monte_carlo(d, index, mc));
    d.tilt_sim = Some(tilt_runs(d, index, TILT_RUN_S, DESIGN_TEMPERATURE_CHANGE_K));
}

/// Sweep, Pareto set, Monte Carlo and tilt runs of the candidates and of the paper's design,
/// recommendation, and the paper estimator's Monte Carlo of the paper's and the recommended
/// design.
pub fn study(c: &Constraints, mc: &McSettings, max_mc: usize) -> Study {
    let t0 = Instant::now();
    let mut designs = sweep(c);
    let sweep_seconds = t0.elapsed().as_secs_f64();
    let front = pareto(&designs);
    let candidates = candidates(&designs, &front, max_mc);
    let t1 = Instant::now();
    let mut paper = paper_design();
    // The paper's design gets twice the runs: it is the reference of every comparison.
    let paper_mc = McSettings {
        runs: 2 * mc.runs,
        ..*mc
    };
    paper.monte_carlo = Some(monte_carlo(&paper, PAPER_INDEX, &paper_mc));
    paper.monte_carlo_paper_estimator = Some(monte_carlo_with(
        &paper,
        &paper.point().paper_estimator_config(),
        PAPER_INDEX,
        &paper_mc,
    ));
    paper.tilt_sim = Some(tilt_runs(&paper, PAPER_INDEX, TILT_RUN_S, DESIGN_TEMPERATURE_CHANGE_K));
    for &i in &candidates {
        confirm(&mut designs[i], i, mc);
    }
    let recommended = recommend(&designs, &candidates, c);
    if let Some(i) = recommended {
        let d = &designs[i];
        let m = monte_carlo_with(d, &d.point().paper_estimator_config(), i, mc);
        designs[i].monte_carlo_paper_estimator = Some(m);
    }
    let mc_seconds = t1.elapsed().as_secs_f64();
    Study {
        designs,
        paper,
        pareto: front,
        candidates,
        recommended,
        sweep_seconds,
        mc_seconds,
    }
}

/// The recommendation of [`study`] with the fewest Monte Carlo runs: candidates are confirmed
/// in order of (cost rank, handle diameter) groups, and the first group with a design that
/// meets everything within the envelope holds the recommendation (no later candidate can
/// have a smaller key; within the group the key's margin decides, as in [`recommend`]). Same
/// seeds as [`study`], so the same figures.
pub fn recommended_lazily(c: &Constraints, mc: &McSettings, max_mc: usize) -> Option<Design> {
    let mut designs = sweep(c);
    let front = pareto(&designs);
    let cands = candidates(&designs, &front, max_mc);
    let mut group: Vec<usize> = Vec::new();
    let mut k = 0;
    while k < cands.len() {
        let key = |i: usize| (designs[i].cost_rank(), designs[i].handle_diameter_m);
        let g0 = key(cands[k]);
        group.clear();
        while k < cands.len() && key(cands[k]) == g0 {
            group.push(cands[k]);
            k += 1;
        }
        // Only designs inside the envelope can be recommended: confirm just those.
        group.retain(|&i| in_envelope(&designs[i], c));
        for &i in &group {
            confirm(&mut designs[i], i, mc);
        }
        if let Some(i) = recommend(&designs, &group, c) {
            return Some(designs.swap_remove(i));
        }
    }
    None
}

/// The design's spec, as the checked-in file holds it.
pub fn spec(d: &Design) -> DesignSpec {
    DesignSpec::of(&d.id, &d.point())
}
