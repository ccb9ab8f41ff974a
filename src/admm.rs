//! ADMM between the MIP and the per-knot NLPs (the paper's Algorithm 1, with
//! the corrected dual update w ← w + (var1 − var2)).
//!
//! Consensus runs in scaled units (positions in m, forces / f_max, latch
//! moments / τ_max) over the quantities both sides constrain: box positions,
//! joint points, contact forces and latch moments. The MIP gets an L1
//! penalty W·|var1 − var2 + w| (open-source MIP solvers take no quadratic
//! objective with integers), the NLPs the quadratic W·‖var2 − (var1 + w)‖².

use rayon::prelude::*;
use serde::Serialize;

use crate::formulation::mip::MipFormulation;
use crate::formulation::nlp::{KnotState, NlpBuilder};
use crate::formulation::{BoxMode, StepModes};
use crate::model::{World, BOX_FACES, FRAMES, LINKS};
use crate::output::plan::EarlyStop;
use crate::progress::{Progress, Stage};
use crate::scenario::Scenario;
use crate::solve::relax_fix::{fix_and_optimize, relax_and_fix};
use crate::solve::MipStatus;
use crate::solve::{
    CompiledNlp, Expr, MipBackend, MipSettings, MipSolution, NlpBackend, NlpSettings, NlpStatus,
    Var,
};
use crate::{Error, Result};

/// Settings of the ADMM loop, with documented defaults.
#[derive(Debug, Clone, PartialEq)]
pub struct AdmmSettings {
    /// Maximum ADMM iterations (default 15, as in the paper).
    pub iterations: usize,
    /// ρ: growth of the consensus weights per iteration (default 1.3).
    pub rho: f64,
    /// W⁰: initial consensus weight (default 1).
    pub initial_weight: f64,
    /// Stop when the mean box and joint position residuals are below this, m
    /// (default 1e-3), and every knot NLP of the iteration converged.
    pub tolerance: f64,
    /// MIP settings of every warm-started ADMM MIP solve (all but the
    /// search for a first solution).
    pub mip: MipSettings,
    /// MIP settings of the first solve, which has no warm start (default:
    /// 100 nodes, 120 s safety limit). When it ends without a solution it is
    /// repeated to the first solution found, without a node limit.
    pub first_mip: MipSettings,
    /// Seed the first MIP with a plan of a smaller team (default true): the
    /// MIP is solved with units k.. parked (free and still) for the smallest
    /// k the pre-checks allow, then k + 1, … until one has a solution; that
    /// plan, extra units idle, starts the full MIP.
    pub grow_team: bool,
    /// Find the first MIP solution of a large model by relax-and-fix
    /// (default: windows of 2 knots, for models with at least 2 000
    /// binaries), after the smaller-team seed and before the direct search;
    /// the mode searches of such a model then improve the point by
    /// fix-and-optimize over the same windows, one small MIP per window.
    /// `None` searches the whole MIP directly, as the paper did.
    pub relax_and_fix: Option<RelaxAndFix>,
    /// Start every MIP solve after the first from the previous iterate
    /// (default true). `false` makes each iteration search from scratch,
    /// as the paper's runs did.
    pub warm_start: bool,
    /// When the MIP step may change the modes (default
    /// [`ModeSearch::WhenStalled`] with 10 %).
    pub mode_search: ModeSearch,
    /// NLP settings of every per-knot solve (a whole-horizon solve gets
    /// T times the time limit and the same iteration limit).
    pub nlp: NlpSettings,
    /// How the NLP step is split (default [`NlpSplit::PerKnot`]).
    pub nlp_split: NlpSplit,
    /// Whether every knot NLP holds the static joint torques to
    /// `robot.joint_torque` ([`crate::formulation::nlp::JointMoment`];
    /// default true, and `limms check` then counts them; false leaves them
    /// free and the checker only reports them). Polish then holds them
    /// too.
    pub joint_torque: bool,
}

/// How the NLP step of an ADMM iteration is solved. Without couplings
/// between knots on the NLP side the two give the same problem; they differ
/// in cost and in what one solver status covers.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum NlpSplit {
    /// One NLP per knot, solved in parallel (DESIGN.md's decomposition).
    #[default]
    PerKnot,
    /// One NLP over the whole horizon, as in the paper: its status is every
    /// knot's status.
    WholeHorizon,
}

/// Relax-and-fix for the first MIP solution ([`crate::solve::relax_fix`]):
/// the knots are taken `window` at a time, integral in their window, fixed
/// before it and relaxed after it. On the heavy-box MIP (3 097 binaries) it
/// finds a first solution in about 40 s where the direct search finds none in
/// 240 s; on the throwing MIP (823 binaries) the direct search is faster and
/// its plan better, hence the size threshold.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RelaxAndFix {
    /// Knots per window (default 2).
    pub window: usize,
    /// Smallest number of binaries at which it is used (default 2 000).
    pub min_binaries: usize,
}

impl RelaxAndFix {
    /// The windows to use on `model`: `settings` when the model is large
    /// enough for them, else `None`.
    fn for_model(settings: Option<RelaxAndFix>, model: &crate::solve::MipModel) -> Option<Self> {
        settings.filter(|rf| model.integer_count() >= rf.min_binaries)
    }
}

impl Default for RelaxAndFix {
    fn default() -> Self {
        RelaxAndFix {
            window: 2,
            min_binaries: 2000,
        }
    }
}

/// When an ADMM iteration's MIP step may change the binaries (modes,
/// connections, regions).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ModeSearch {
    /// Every iteration solves the MIP, as in the paper's Algorithm 1.
    EveryIteration,
    /// Iteration 0 solves the MIP. Later iterations hold its binaries and
    /// solve only the LP that remains (the same consensus objective, about
    /// 100× cheaper), until an iteration lowers the position residual
    /// r_pB + r_pL (means) by less than `stall` of its previous value or an
    /// NLP knot reports local infeasibility: the next iteration then solves
    /// the MIP again, warm-started, so the modes can follow the NLPs.
    WhenStalled {
        /// Smallest relative decrease that counts as progress (0..1).
        stall: f64,
    },
}

impl ModeSearch {
    /// Whether iteration `it` solves the MIP, given the previous two
    /// position residuals and whether the last NLP step had an infeasible knot.
    fn solves_mip(self, it: usize, last: Option<(f64, f64)>, infeasible_knot: bool) -> bool {
        match self {
            ModeSearch::EveryIteration => true,
            ModeSearch::WhenStalled { stall } => {
                it == 0
                    || infeasible_knot
                    || last.is_some_and(|(before, now)| now > (1.0 - stall) * before)
            }
        }
    }
}

impl Default for AdmmSettings {
    fn default() -> Self {
        AdmmSettings {
            iterations: 15,
            rho: 1.3,
            initial_weight: 1.0,
            tolerance: 1e-3,
            mip: MipSettings::default(),
            first_mip: MipSettings {
                time_limit: 120.0,
                node_limit: Some(100),
                solution_limit: None,
                ..MipSettings::default()
            },
            grow_team: true,
            relax_and_fix: Some(RelaxAndFix::default()),
            warm_start: true,
            mode_search: ModeSearch::WhenStalled { stall: 0.1 },
            nlp: NlpSettings {
                time_limit: 30.0,
                max_iterations: 200,
                tolerance: 1e-6,
                constraint_tolerance: 1e-8,
                restoration: true,
                warm_start: false,
                log: false,
                give_up: None,
            },
            nlp_split: NlpSplit::PerKnot,
            joint_torque: true,
        }
    }
}

/// Mean and max of a residual over its entries.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, serde::Deserialize)]
pub struct Stat {
    /// Mean.
    pub mean: f64,
    /// Max.
    pub max: f64,
}

impl Stat {
    fn of(values: &[f64]) -> Stat {
        if values.is_empty() {
            return Stat::default();
        }
        Stat {
            mean: values.iter().sum::<f64>() / values.len() as f64,
            max: values.iter().cloned().fold(0.0, f64::max),
        }
    }
}

/// The paper's residuals r_pB, r_pL, r_RL between the MIP and NLP copies.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, serde::Deserialize)]
pub struct Residuals {
    /// r_pB: ‖p_B,MIP − p_B,NLP‖ per box and knot, m.
    pub box_position: Stat,
    /// r_pL: ‖p_L,MIP − p_L,NLP‖ per joint point and knot, m.
    pub joint_position: Stat,
    /// r_RL: ‖x_MIP − x_NLP‖ of every link axis, where the MIP's copy of the
    /// axis is (p[j+1] − p[j]) / ℓ_j (the MIP holds no rotation matrices).
    pub joint_rotation: Stat,
    /// Consensus residual of forces, scaled by 1/f_max.
    pub force: Stat,
}

/// What one ADMM iteration did.
#[derive(Debug, Clone, PartialEq, Serialize, serde::Deserialize)]
pub struct IterationReport {
    /// Iteration index (0-based).
    pub iteration: usize,
    /// Residuals after the NLP step.
    pub residuals: Residuals,
    /// Whether the MIP step searched the modes (`true`) or held the last
    /// ones and solved the remaining LP (`false`, see [`ModeSearch`]).
    #[serde(default = "searched_modes_default")]
    pub searched_modes: bool,
    /// MIP solver status.
    pub mip_status: String,
    /// MIP objective value.
    pub mip_objective: f64,
    /// MIP wall-clock seconds.
    pub mip_seconds: f64,
    /// Wall-clock seconds of the NLP step.
    pub nlp_seconds: f64,
    /// Knots whose NLP did not converge (all of them when one whole-horizon
    /// NLP did not).
    pub nlp_failures: usize,
    /// NLP solves stopped by their wall-clock limit (whatever point they
    /// returned): where they stop depends on the machine's speed, so a run
    /// with any is not reproducible to the digit.
    #[serde(default)]
    pub nlp_time_limits: usize,
    /// Consensus weight W of this iteration.
    pub weight: f64,
}

/// Plans written before `searched_modes` existed searched every iteration.
fn searched_modes_default() -> bool {
    true
}

/// Result of the ADMM loop.
#[derive(Debug, Clone)]
pub struct AdmmOutcome {
    /// The last MIP solution.
    pub mip_solution: Vec<f64>,
    /// Modes and connections of every knot from the last MIP.
    pub modes: Vec<StepModes>,
    /// NLP solution of every knot from the last iteration.
    pub states: Vec<KnotState>,
    /// Box velocities of every knot from the last MIP `[t][b]`.
    pub box_velocity: Vec<Vec<[f64; 3]>>,
    /// Box positions of every knot from the last MIP `[t][b]`.
    pub mip_box_position: Vec<Vec<[f64; 3]>>,
    /// The last MIP's values of every knot (box states, points, forces).
    pub mip_states: Vec<KnotState>,
    /// Box velocities arriving at every knot from the last MIP `[t][b]`.
    pub box_arrival: Vec<Vec<[f64; 3]>>,
    /// Per-iteration report.
    pub history: Vec<IterationReport>,
    /// Total MIP seconds.
    pub mip_seconds: f64,
    /// Total NLP seconds.
    pub nlp_seconds: f64,
    /// Whether the loop stopped on the residual threshold.
    pub converged: bool,
    /// Whether the knot NLPs held the static joint torques
    /// ([`AdmmSettings::joint_torque`]).
    pub joint_torque: bool,
}

/// One consensus pair: MIP column, knot, quantity, scale.
#[derive(Debug, Clone, Copy)]
struct Entry {
    mip: Var,
    t: usize,
    what: Quantity,
    k: usize,
    scale: f64,
}

#[derive(Debug, Clone, Copy)]
enum Quantity {
    BoxPosition(usize),
    Point(usize, usize),
    /// Force on box b through face s (from whichever unit is latched there).
    Force(usize, usize),
    LatchMoment(usize, usize),
}

/// Cost of one N·m of a linearised leg moment imbalance in the MIP
/// objective, per unit of the consensus weight (which costs one metre of
/// position residual): a body's balance outweighs the consensus.
const LEG_MOMENT_COST: f64 = 10.0;

fn layout(mip: &MipFormulation, s: &Scenario) -> Vec<Entry> {
    let v = &mip.vars;
    let mut out = Vec::new();
    let fs = 1.0 / s.limits.force_max;
    let ts = 1.0 / s.limits.latch_moment_max.max(1e-9);
    for t in 0..mip.horizon {
        for b in 0..s.boxes.len() {
            for k in 0..3 {
                out.push(Entry {
                    mip: v.box_position[b][t][k],
                    t,
                    what: Quantity::BoxPosition(b),
                    k,
                    scale: 1.0,
                });
            }
            for face in 0..BOX_FACES {
                for k in 0..3 {
                    out.push(Entry {
                        mip: v.force[b][face][t][k],
                        t,
                        what: Quantity::Force(b, face),
                        k,
                        scale: fs,
                    });
                }
                for k in 0..3 {
                    out.push(Entry {
                        mip: v.latch_moment[b][face][t][k],
                        t,
                        what: Quantity::LatchMoment(b, face),
                        k,
                        scale: ts,
                    });
                }
            }
        }
        for l in 0..s.units.count {
            for j in 0..FRAMES {
                for k in 0..3 {
                    out.push(Entry {
                        mip: v.point[l][t][j][k],
                        t,
                        what: Quantity::Point(l, j),
                        k,
                        scale: 1.0,
                    });
                }
            }
        }
    }
    out
}

fn nlp_value(state: &KnotState, q: Quantity, k: usize) -> f64 {
    match q {
        Quantity::BoxPosition(b) => state.box_position[b][k],
        Quantity::Point(l, j) => state.points[l][j][k],
        Quantity::Force(b, s) => state
            .forces
            .iter()
            .filter(|((fb, fs, _), _)| *fb == b && *fs == s)
            .map(|(_, f)| f[k])
            .sum(),
        Quantity::LatchMoment(b, s) => state.latch_moments.get(&(b, s)).map_or(0.0, |f| f[k]),
    }
}

/// The MIP's values of knot t as a warm start for the NLP.
fn mip_state(mip: &MipFormulation, s: &Scenario, x: &[f64], t: usize) -> KnotState {
    let v = &mip.vars;
    let v3 = |a: &[Var; 3]| [x[a[0].index()], x[a[1].index()], x[a[2].index()]];
    let mut st = KnotState {
        box_position: (0..s.boxes.len())
            .map(|b| v3(&v.box_position[b][t]))
            .collect(),
        box_velocity: (0..s.boxes.len())
            .map(|b| v3(&v.box_velocity[b][t]))
            .collect(),
        points: (0..s.units.count)
            .map(|l| std::array::from_fn(|j| v3(&v.point[l][t][j])))
            .collect(),
        ..KnotState::default()
    };
    // The MIP's face force belongs to the unit latched on that face.
    for &(l, _, b, face, _) in mip.step_modes(x, t).loaded_latches() {
        st.forces.insert((b, face, l), v3(&v.force[b][face][t]));
    }
    for b in 0..s.boxes.len() {
        for face in 0..BOX_FACES {
            st.latch_moments
                .insert((b, face), v3(&v.latch_moment[b][face][t]));
        }
    }
    st.derive_rotations();
    st
}

fn residuals(entries: &[Entry], x: &[f64], states: &[KnotState]) -> Residuals {
    let mut pb = Vec::new();
    let mut pl = Vec::new();
    let mut force = Vec::new();
    let mut acc: std::collections::BTreeMap<(usize, u8, usize, usize, usize), f64> =
        Default::default();
    for e in entries {
        let d = x[e.mip.index()] * e.scale - nlp_value(&states[e.t], e.what, e.k) * e.scale;
        let key = match e.what {
            Quantity::BoxPosition(b) => (e.t, 0, b, 0, 0),
            Quantity::Point(l, j) => (e.t, 1, l, j, 0),
            Quantity::Force(b, f) => (e.t, 2, b, f, 0),
            Quantity::LatchMoment(b, f) => (e.t, 3, b, f, 0),
        };
        *acc.entry(key).or_default() += d * d;
    }
    for (key, sq) in acc {
        match key.1 {
            0 => pb.push(sq.sqrt()),
            1 => pl.push(sq.sqrt()),
            _ => force.push(sq.sqrt()),
        }
    }
    Residuals {
        box_position: Stat::of(&pb),
        joint_position: Stat::of(&pl),
        joint_rotation: Stat::default(),
        force: Stat::of(&force),
    }
}

/// r_RL: link-axis residuals between MIP points and NLP axes.
fn rotation_residuals(mip: &MipFormulation, s: &Scenario, x: &[f64], states: &[KnotState]) -> Stat {
    let mut out = Vec::new();
    for (t, st) in states.iter().enumerate() {
        for l in 0..s.units.count {
            for k in 0..LINKS {
                let a = mip.vars.point[l][t][k];
                let b = mip.vars.point[l][t][k + 1];
                let len = s.robot.link_lengths[k];
                let mut sq = 0.0;
                for c in 0..3 {
                    let xm = (x[b[c].index()] - x[a[c].index()]) / len;
                    let d = xm - st.axes[l][k][c];
                    sq += d * d;
                }
                out.push(f64::sqrt(sq));
            }
        }
    }
    Stat::of(&out)
}

/// One NLP solve of the NLP step: per knot its state and the solve's status
/// (after the violation check), and whether the solve ended on its time limit.
struct KnotsSolved {
    knots: Vec<(KnotState, NlpStatus)>,
    timed_out: bool,
}

/// Builds and solves one NLP over `knots` (one knot, or the whole horizon),
/// each with its `modes`, warm start `guesses` and consensus `targets`
/// (all indexed by knot t); returns each knot's result.
#[allow(clippy::too_many_arguments)]
fn solve_knots(
    s: &Scenario,
    world: &World,
    knots: &[usize],
    modes: &[StepModes],
    guesses: &[KnotState],
    targets: &[Vec<(Quantity, usize, f64, f64)>],
    backend: &dyn NlpBackend,
    settings: &NlpSettings,
    joint_torque: bool,
) -> KnotsSolved {
    let mut nb = NlpBuilder::new(s, world);
    nb.joint_torque = joint_torque;
    for &t in knots {
        let idx = nb.add_knot(t, &modes[t], &guesses[t]);
        let before = t.checked_sub(1).map(|u| &modes[u].box_pair_sides[..]);
        nb.boxes_apart_at(
            idx,
            before
                .unwrap_or_default()
                .iter()
                .chain(&modes[t].box_pair_sides),
        );
        let kv = nb.knots[idx].clone();
        for &(q, k, target, weight) in &targets[t] {
            let var = match q {
                Quantity::BoxPosition(b) => Some(kv.box_position[b][k]),
                Quantity::Point(l, j) => Some(kv.points[l][j][k]),
                Quantity::Force(b, f) => kv
                    .forces
                    .iter()
                    .find(|((fb, fs, _), _)| *fb == b && *fs == f)
                    .map(|(_, v)| v[k]),
                Quantity::LatchMoment(b, f) => kv.latch_moments.get(&(b, f)).map(|v| v[k]),
            };
            // A box stable at t − 1 and t stands where it stood: the MIP
            // has it so, and a knot NLP that moved it (e.g. out of a moving
            // box's way) would ask of the MIP what no mode allows.
            let standing = |b: usize| {
                t > 0
                    && modes[t].box_modes[b] == BoxMode::Stable
                    && modes[t - 1].box_modes[b] == BoxMode::Stable
            };
            match (var, q) {
                (Some(v), Quantity::BoxPosition(b)) if standing(b) => nb.model.fix(v, target),
                (Some(v), _) => nb.track(v, target, weight),
                (None, _) => {}
            }
        }
    }
    nb.add_proximal();
    let compiled = CompiledNlp::new(&nb.model);
    let sol = backend.solve(&compiled, settings);
    let v = nb.model.violations(
        &sol.x,
        crate::formulation::Family::ALL.len(),
        crate::formulation::Family::Bounds.index(),
    );
    let worst = v.iter().cloned().fold(0.0, f64::max);
    if tracing::enabled!(tracing::Level::DEBUG) {
        let label = match knots {
            [t] => format!("knot {t}"),
            _ => format!("knots {}-{}", knots[0], knots[knots.len() - 1]),
        };
        let (t0, m) = (knots[0], &modes[knots[0]]);
        tracing::debug!(
            "{label}: {:?} it {} {:.2}s n={} m={} viol {:?} modes@{t0} {:?} {:?} wall {:?} box {:?}",
            sol.status,
            sol.iterations,
            sol.seconds,
            compiled.num_variables(),
            compiled.num_constraints(),
            v.iter().map(|x| format!("{x:.1e}")).collect::<Vec<_>>(),
            m.unit_modes,
            m.box_modes,
            m.wall,
            m.box_anchor
        );
    }
    // A point that satisfies every constraint is usable whatever the status
    // (ripopt reports tiny-step stops on converged points).
    let timed_out = sol.status == NlpStatus::TimeLimit;
    let status = if worst <= 1e-6 {
        NlpStatus::Acceptable.max_with(sol.status)
    } else {
        sol.status
    };
    KnotsSolved {
        knots: nb
            .knots
            .iter()
            .map(|kv| (kv.read(&sol.x), status.clone()))
            .collect(),
        timed_out,
    }
}

/// The continuous part with the modes held: with every binary fixed the MIP
/// is an LP; solve it for the box trajectory, forces and latch moments
/// closest (L1) to the NLPs' box positions. Its solution satisfies the
/// dynamics, force limits and arm moment balance exactly. Returns the outcome
/// with the MIP-side fields filled (modes, states and history are the caller's).
#[allow(clippy::too_many_arguments)]
fn finish(
    s: &Scenario,
    mip: &MipFormulation,
    entries: &[Entry],
    aux: &[(Var, usize)],
    base_objective: &[f64],
    nlp_scaled: &[f64],
    x: &[f64],
    mip_backend: &dyn MipBackend,
    settings: &MipSettings,
) -> AdmmOutcome {
    let mut last_x = x.to_vec();
    let mut lp = fixed_modes(&mip.model, &last_x);
    // Columns added since (the leg moments' slacks) keep their cost.
    for (c, &base) in lp.columns.iter_mut().zip(base_objective) {
        c.objective = base;
    }
    for (i, e) in entries.iter().enumerate() {
        if let Quantity::BoxPosition(_) = e.what {
            let (a, row) = aux[i];
            let c = nlp_scaled[i];
            lp.rows[row].lower = -c;
            lp.rows[row + 1].lower = c;
            lp.columns[a.index()].objective = base_objective[a.index()] + 10.0;
        }
    }
    let lp_sol = mip_backend.solve(&lp, None, settings);
    if let Some(y) = lp_sol.values {
        last_x = y;
    }
    let v = &mip.vars;
    let v3 = |a: &[Var; 3]| {
        [
            last_x[a[0].index()],
            last_x[a[1].index()],
            last_x[a[2].index()],
        ]
    };
    let per_box = |f: &dyn Fn(usize, usize) -> [f64; 3]| -> Vec<Vec<[f64; 3]>> {
        (0..mip.horizon)
            .map(|t| (0..s.boxes.len()).map(|b| f(b, t)).collect())
            .collect()
    };
    AdmmOutcome {
        box_velocity: per_box(&|b, t| v3(&v.box_velocity[b][t])),
        mip_box_position: per_box(&|b, t| v3(&v.box_position[b][t])),
        box_arrival: per_box(&|b, t| v3(&v.box_arrival[b][t])),
        mip_states: (0..mip.horizon)
            .map(|t| mip_state(mip, s, &last_x, t))
            .collect(),
        mip_solution: last_x,
        modes: Vec::new(),
        states: Vec::new(),
        history: Vec::new(),
        mip_seconds: lp_sol.seconds,
        nlp_seconds: 0.0,
        converged: false,
        joint_torque: false,
    }
}

/// The model with every integer column fixed to its (rounded) value in `x`.
fn fixed_modes(model: &crate::solve::MipModel, x: &[f64]) -> crate::solve::MipModel {
    let mut lp = model.clone();
    lp.fix_integers(x);
    lp
}

/// The error of a MIP solve that returned no point: infeasibility (with the
/// model's size) in the first iteration, a solver failure otherwise (one
/// stopped by its `time_limit` says so, and how to raise it).
fn mip_error(
    mip: &MipFormulation,
    backend: &dyn MipBackend,
    sol: &crate::solve::MipSolution,
    it: usize,
    time_limit: f64,
) -> Error {
    match sol.status {
        MipStatus::Infeasible | MipStatus::InfeasibleOrUnbounded if it == 0 => {
            Error::Infeasible(crate::error::Infeasibility {
                family: "mode plan".into(),
                detail: format!(
                    "the MIP ({} columns, {} binary, {} rows) has no feasible assignment of modes, connections and regions; {} reports {}",
                    mip.model.columns.len(),
                    mip.model.integer_count(),
                    mip.model.rows.len(),
                    backend.name(),
                    sol.status
                ),
            })
        }
        MipStatus::TimeLimitNoSolution => Error::Solver {
            solver: backend.name().into(),
            stage: format!(
                "ADMM iteration {it} MIP, stopped by its {time_limit} s time limit before any solution (`--time-limit SECONDS` raises it)"
            ),
            status: sol.status.to_string(),
        },
        ref st => Error::Solver {
            solver: backend.name().into(),
            stage: format!("ADMM iteration {it} MIP"),
            status: st.to_string(),
        },
    }
}

/// The last two entries of `v`, oldest first.
fn last_two(v: &[f64]) -> Option<(f64, f64)> {
    match v {
        [.., a, b] => Some((*a, *b)),
        _ => None,
    }
}

/// `settings` changed to stop at the first solution, with no node limit.
fn until_first_solution(settings: &MipSettings) -> MipSettings {
    MipSettings {
        node_limit: None,
        solution_limit: Some(1),
        ..settings.clone()
    }
}

/// A start for the first MIP from the smallest team that can do the job:
/// the MIP with units k.. parked, for k from [`crate::precheck::seed_team`]
/// (the smallest team the pre-checks allow, raised to what a first lift
/// needs) up to one less than the whole team. Each team is tried by
/// relax-and-fix over its knots (with `relax`'s window, whatever the
/// model's size; each window ends on its first solution, not on the clock)
/// and, when that finds none, by a direct search for a first solution.
/// Returns the first solution (a feasible point of the full MIP, as parked
/// units are merely idle) and the seconds spent.
fn seed_from_smaller_team(
    s: &Scenario,
    mip: &MipFormulation,
    backend: &dyn MipBackend,
    settings: &MipSettings,
    relax: Option<RelaxAndFix>,
    stop: &std::sync::atomic::AtomicBool,
) -> (Option<Vec<f64>>, f64) {
    let mut seconds = 0.0;
    for k in crate::precheck::seed_team(s)..s.units.count {
        if stop.load(std::sync::atomic::Ordering::Relaxed) {
            break;
        }
        let mut parked = mip.clone();
        parked.park_units(k);
        if let Some(rf) = relax {
            let out = relax_and_fix(
                &parked.model,
                &parked.binaries_by_knot(),
                rf.window,
                backend,
                &until_first_solution(settings),
                stop,
            );
            seconds += out.seconds;
            tracing::debug!(
                "seed with {k} of {} units by relax-and-fix, {} knot(s) per window: {} after {} solve(s) in {:.1} s",
                s.units.count,
                rf.window,
                out.status,
                out.solves,
                out.seconds
            );
            if let Some(x) = out.values {
                return (Some(x), seconds);
            }
            if matches!(
                out.status,
                MipStatus::Infeasible | MipStatus::InfeasibleOrUnbounded
            ) {
                // Only its first window (merged down from later ones) ends
                // infeasible, and it relaxes the team's MIP: this team
                // cannot do the job.
                continue;
            }
        }
        // Searched even after a stop that cut relax-and-fix short: a spent
        // time budget ends the run after its iteration in progress, and
        // iteration 0 needs a first solution.
        let sol = backend.solve(&parked.model, None, &until_first_solution(settings));
        seconds += sol.seconds;
        tracing::debug!(
            "seed with {k} of {} units: {} in {:.1} s",
            s.units.count,
            sol.status,
            sol.seconds
        );
        if let Some(x) = sol.values {
            return (Some(x), seconds);
        }
    }
    (None, seconds)
}

/// The first MIP start: from the smallest team that can do the job
/// ([`seed_from_smaller_team`], with `grow_team`), else by relax-and-fix on
/// a large model, else none (the loop then searches the whole model). Returns
/// the start and the seconds spent.
fn first_start(
    s: &Scenario,
    mip: &MipFormulation,
    mip_backend: &dyn MipBackend,
    settings: &AdmmSettings,
    stop: &std::sync::atomic::AtomicBool,
) -> (Option<Vec<f64>>, f64) {
    let mut start = None;
    let mut first_seconds = 0.0;
    if settings.grow_team {
        let (seed, seconds) = seed_from_smaller_team(
            s,
            mip,
            mip_backend,
            &settings.first_mip,
            settings.relax_and_fix,
            stop,
        );
        start = seed;
        first_seconds = seconds;
    }
    if start.is_none() {
        if let Some(rf) = RelaxAndFix::for_model(settings.relax_and_fix, &mip.model) {
            let out = relax_and_fix(
                &mip.model,
                &mip.binaries_by_knot(),
                rf.window,
                mip_backend,
                &until_first_solution(&settings.first_mip),
                stop,
            );
            tracing::debug!(
                "relax-and-fix, {} knot(s) per window: {} after {} solve(s) in {:.1} s",
                rf.window,
                out.status,
                out.solves,
                out.seconds
            );
            first_seconds += out.seconds;
            start = out.values;
        }
    }
    (start, first_seconds)
}

/// Runs ADMM. `stop` is polled between solver calls (Ctrl-C); when it is set the
/// loop ends after the current call with what it has.
#[allow(clippy::too_many_arguments)]
pub fn run(
    s: &Scenario,
    world: &World,
    mip: &mut MipFormulation,
    mip_backend: &dyn MipBackend,
    nlp_backend: &dyn NlpBackend,
    settings: &AdmmSettings,
    stop: &std::sync::atomic::AtomicBool,
    progress: &mut dyn FnMut(Progress<'_>),
    on_iterate: &mut dyn FnMut(&AdmmOutcome) -> bool,
) -> Result<AdmmOutcome> {
    let entries = layout(mip, s);
    // Consensus aux columns e_i ≥ |scale·x_i − c_i| and their two rows each.
    let mut aux = Vec::with_capacity(entries.len());
    for e in &entries {
        let a = mip.model.continuous(0.0, f64::INFINITY);
        let row = mip.model.rows.len();
        mip.model
            .range(Expr::from(a) - e.scale * e.mip, 0.0, f64::INFINITY);
        mip.model
            .range(Expr::from(a) + e.scale * e.mip, 0.0, f64::INFINITY);
        aux.push((a, row));
    }
    let mut base_objective: Vec<f64> = mip.model.columns.iter().map(|c| c.objective).collect();
    let mut clearance_on = false;
    let mut dual = vec![0.0; entries.len()];
    let mut nlp_scaled = vec![0.0; entries.len()];
    let mut weight = 0.0;
    let mut history = Vec::new();
    let mut states: Vec<KnotState> = Vec::new();
    let (mut mip_total, mut nlp_total) = (0.0, 0.0);
    let mut converged = false;
    let mut last_candidate: Option<AdmmOutcome> = None;
    let mut position_residuals: Vec<f64> = Vec::new();
    let mut infeasible_knot = false;
    let (mut start, mut first_seconds) = first_start(s, mip, mip_backend, settings, stop);
    'iterations: for it in 0..settings.iterations.max(1) {
        if !settings.warm_start {
            start = None;
        }
        let mut rows_added = false;
        let (x, sol, search) = loop {
            // MIP step: minimise f_obj + W·|var1 − var2 + w|₁.
            for i in 0..entries.len() {
                let c = nlp_scaled[i] - dual[i];
                let (a, row) = aux[i];
                mip.model.rows[row].lower = -c;
                mip.model.rows[row + 1].lower = c;
                mip.model.columns[a.index()].objective = base_objective[a.index()] + weight;
            }
            if let Some(x) = start.as_mut() {
                for (i, e) in entries.iter().enumerate() {
                    let c = nlp_scaled[i] - dual[i];
                    x[aux[i].0.index()] = (e.scale * x[e.mip.index()] - c).abs();
                }
            }
            progress(Progress::Stage {
                iteration: it,
                stage: Stage::Mip,
            });
            // Without a start, first find any solution (long limit, stop at the
            // first), then improve it like every later iteration.
            // A stop before any MIP solution leaves nothing to return.
            let stopped = || {
                stop.load(std::sync::atomic::Ordering::SeqCst)
                    .then(|| Error::Stopped {
                        cause: EarlyStop::Interrupted,
                        stage: "the search for a first MIP solution".into(),
                    })
            };
            if start.is_none() {
                if let Some(e) = stopped() {
                    // After a lazy row, an earlier iterate is the best so far.
                    if last_candidate.is_some() {
                        break 'iterations;
                    }
                    return Err(e);
                }
                let mut first = mip_backend.solve(&mip.model, None, &settings.first_mip);
                first_seconds += first.seconds;
                if first.values.is_none()
                    && !matches!(
                        first.status,
                        MipStatus::Infeasible | MipStatus::InfeasibleOrUnbounded
                    )
                {
                    if let Some(e) = stopped() {
                        if last_candidate.is_some() {
                            break 'iterations;
                        }
                        return Err(e);
                    }
                    first = mip_backend.solve(
                        &mip.model,
                        None,
                        &until_first_solution(&settings.first_mip),
                    );
                    first_seconds += first.seconds;
                }
                if first.values.is_some() {
                    start = first.values;
                } else if stopped().is_some() && last_candidate.is_some() {
                    break 'iterations;
                } else {
                    return Err(stopped().unwrap_or_else(|| {
                        mip_error(mip, mip_backend, &first, it, settings.first_mip.time_limit)
                    }));
                }
            }
            // From the first solution on, moving boxes keep their path
            // clearance (the search for it met the model without).
            if !clearance_on {
                for short in mip.enable_path_clearance() {
                    base_objective[short.index()] = mip.model.columns[short.index()].objective;
                }
                clearance_on = true;
            }
            let search = rows_added
                || settings.mode_search.solves_mip(
                    it,
                    last_two(&position_residuals),
                    infeasible_knot,
                );
            let large = RelaxAndFix::for_model(settings.relax_and_fix, &mip.model);
            let mut sol = if let (true, Some(rf), Some(x0)) = (search, large, start.as_deref()) {
                // A large model: improve window by window, so that each solve
                // ends on its work limit, not on the clock.
                let out = fix_and_optimize(
                    &mip.model,
                    &mip.binaries_by_knot(),
                    rf.window,
                    mip_backend,
                    &settings.mip,
                    x0,
                    stop,
                );
                let values = out.values.expect("fix-and-optimize keeps its start");
                MipSolution {
                    status: out.status,
                    objective: mip.model.objective_value(&values),
                    values: Some(values),
                    seconds: out.seconds,
                }
            } else if search {
                mip_backend.solve(&mip.model, start.as_deref(), &settings.mip)
            } else {
                let held = start
                    .as_deref()
                    .expect("set by the first-solution search above");
                mip_backend.solve(&fixed_modes(&mip.model, held), Some(held), &settings.mip)
            };
            sol.seconds += std::mem::take(&mut first_seconds);
            // With the modes held the rest is an LP: solve it to optimality so the
            // continuous copies are the best the MIP's modes allow, even when the
            // MIP itself stopped at its time limit.
            if let Some(x) = sol.values.as_ref().filter(|_| search) {
                let lp = fixed_modes(&mip.model, x);
                let lp_sol = mip_backend.solve(&lp, Some(x), &settings.mip);
                sol.seconds += lp_sol.seconds;
                if let Some(y) = lp_sol.values {
                    if lp_sol.objective <= sol.objective + 1e-9 {
                        sol.objective = lp_sol.objective;
                        sol.values = Some(y);
                    }
                }
            }
            mip_total += sol.seconds;
            let Some(x) = sol.values.clone() else {
                return Err(mip_error(
                    mip,
                    mip_backend,
                    &sol,
                    it,
                    settings.mip.time_limit,
                ));
            };
            // Lazy rows: the planar-arm rows this solution breaks join the model
            // and the MIP step runs again, from a new first solution (x breaks
            // them, so it is no start). Each round adds at least one of finitely
            // many (anchor, face) pairs, so the loop ends.
            let added = mip.add_broken_planar_rows(s, world, &x);
            if added == 0 {
                break (x, sol, search);
            }
            tracing::debug!(
                "iteration {it}: planar-arm rows of {added} (anchor, face) pair(s) added; MIP step again"
            );
            rows_added = true;
            let (seed, seconds) = first_start(s, mip, mip_backend, settings, stop);
            start = seed;
            first_seconds += seconds;
        };
        let modes: Vec<StepModes> = (0..mip.horizon).map(|t| mip.step_modes(&x, t)).collect();
        // NLP step: per knot, in parallel.
        progress(Progress::Stage {
            iteration: it,
            stage: Stage::Nlp,
        });
        let clock = std::time::Instant::now();
        let guesses: Vec<KnotState> = (0..mip.horizon)
            .map(|t| {
                if states.len() == mip.horizon {
                    let mut g = states[t].clone();
                    g.forces = mip_state(mip, s, &x, t).forces;
                    g
                } else {
                    mip_state(mip, s, &x, t)
                }
            })
            .collect();
        let w_nlp = weight.max(settings.initial_weight);
        let mut targets: Vec<Vec<(Quantity, usize, f64, f64)>> = vec![Vec::new(); mip.horizon];
        for (i, e) in entries.iter().enumerate() {
            let target = (e.scale * x[e.mip.index()] + dual[i]) / e.scale;
            targets[e.t].push((e.what, e.k, target, w_nlp * e.scale * e.scale));
        }
        let solves: Vec<KnotsSolved> = match settings.nlp_split {
            NlpSplit::PerKnot => (0..mip.horizon)
                .into_par_iter()
                .map(|t| {
                    solve_knots(
                        s,
                        world,
                        &[t],
                        &modes,
                        &guesses,
                        &targets,
                        nlp_backend,
                        &settings.nlp,
                        settings.joint_torque,
                    )
                })
                .collect(),
            NlpSplit::WholeHorizon => {
                let whole = NlpSettings {
                    time_limit: settings.nlp.time_limit * mip.horizon as f64,
                    ..settings.nlp.clone()
                };
                let all: Vec<usize> = (0..mip.horizon).collect();
                vec![solve_knots(
                    s,
                    world,
                    &all,
                    &modes,
                    &guesses,
                    &targets,
                    nlp_backend,
                    &whole,
                    settings.joint_torque,
                )]
            }
        };
        let nlp_time_limits = solves.iter().filter(|r| r.timed_out).count();
        let results: Vec<(KnotState, NlpStatus)> =
            solves.into_iter().flat_map(|r| r.knots).collect();
        let nlp_seconds = clock.elapsed().as_secs_f64();
        nlp_total += nlp_seconds;
        let failures = results.iter().filter(|r| !r.1.converged()).count();
        infeasible_knot = results.iter().any(|r| r.1 == NlpStatus::Infeasible);
        let results_status: Vec<String> = results.iter().map(|r| format!("{:?}", r.1)).collect();
        states = results.into_iter().map(|r| r.0).collect();
        for (i, e) in entries.iter().enumerate() {
            nlp_scaled[i] = e.scale * nlp_value(&states[e.t], e.what, e.k);
            // A NaN or ∞ would poison the next MIP's consensus rows: stop here
            // and say where it came from.
            if !nlp_scaled[i].is_finite() {
                return Err(Error::Solver {
                    solver: nlp_backend.name().into(),
                    stage: format!("ADMM iteration {it} NLP of knot {}", e.t),
                    status: format!(
                        "non-finite value in the iterate: {:?}[{}] = {} ({})",
                        e.what, e.k, nlp_scaled[i], results_status[e.t]
                    ),
                });
            }
        }
        if tracing::enabled!(tracing::Level::DEBUG) {
            for t in 0..mip.horizon {
                let mut worst = (0.0f64, String::new());
                for (i, e) in entries.iter().enumerate().filter(|(_, e)| e.t == t) {
                    let d = (e.scale * x[e.mip.index()] - nlp_scaled[i]).abs();
                    if d > worst.0 {
                        worst = (d, format!("{:?}[{}]", e.what, e.k));
                    }
                }
                tracing::debug!("residual knot {t}: {:.3} at {}", worst.0, worst.1);
            }
        }
        let mut res = residuals(&entries, &x, &states);
        res.joint_rotation = rotation_residuals(mip, s, &x, &states);
        position_residuals.push(res.box_position.mean + res.joint_position.mean);
        let report = IterationReport {
            iteration: it,
            residuals: res,
            searched_modes: search,
            mip_status: sol.status.to_string(),
            mip_objective: sol.objective,
            mip_seconds: sol.seconds,
            nlp_seconds,
            nlp_failures: failures,
            nlp_time_limits,
            weight,
        };
        progress(Progress::Iteration(&report));
        history.push(report);
        // Dual update and weight schedule.
        for (i, e) in entries.iter().enumerate() {
            dual[i] += e.scale * x[e.mip.index()] - nlp_scaled[i];
        }
        if it == 0 {
            weight = settings.initial_weight;
        } else {
            weight *= settings.rho;
            dual.iter_mut().for_each(|w| *w /= settings.rho);
        }
        // The knot NLPs' moment balance of bodies on legs, linearised about
        // their solution, for the next MIP step (and this iterate's finish).
        let mut x = x;
        for t in 0..mip.horizon {
            mip.linearise_leg_moments(
                s,
                t,
                &modes[t],
                &states[t],
                LEG_MOMENT_COST * weight,
                &mut x,
            );
        }
        let last_x = x.clone();
        start = Some(x);
        // Offer this iterate (e.g. to polish); the caller may end the loop.
        progress(Progress::Stage {
            iteration: it,
            stage: Stage::Iterate,
        });
        let mut candidate = finish(
            s,
            mip,
            &entries,
            &aux,
            &base_objective,
            &nlp_scaled,
            &last_x,
            mip_backend,
            &settings.mip,
        );
        mip_total += candidate.mip_seconds;
        candidate.modes = modes;
        candidate.states = states.clone();
        candidate.history = history.clone();
        candidate.mip_seconds = mip_total;
        candidate.nlp_seconds = nlp_total;
        candidate.joint_torque = settings.joint_torque;
        if on_iterate(&candidate) {
            return Ok(candidate);
        }
        last_candidate = Some(candidate);
        // Consensus with a knot NLP that did not converge is consensus with
        // a point that breaks the NLP's constraints: not converged.
        if failures == 0
            && res.box_position.mean < settings.tolerance
            && res.joint_position.mean < settings.tolerance
        {
            converged = true;
            break;
        }
        if stop.load(std::sync::atomic::Ordering::SeqCst) {
            break;
        }
    }
    let mut out = last_candidate.expect("the loop runs at least once");
    out.converged = converged;
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mode_search_holds_modes_while_the_residual_falls() {
        let when = ModeSearch::WhenStalled { stall: 0.1 };
        // Iteration 0 always searches; iteration 1 has one residual only.
        assert!(when.solves_mip(0, None, false));
        assert!(!when.solves_mip(1, None, false));
        // A 50 % drop is progress, a 5 % drop is a stall, a rise is a stall.
        assert!(!when.solves_mip(2, Some((1.0, 0.5)), false));
        assert!(when.solves_mip(2, Some((1.0, 0.95)), false));
        assert!(when.solves_mip(2, Some((1.0, 1.2)), false));
        // An infeasible knot re-opens the modes whatever the residual.
        assert!(when.solves_mip(2, Some((1.0, 0.5)), true));
        // The paper's schedule searches every time.
        assert!(ModeSearch::EveryIteration.solves_mip(3, Some((1.0, 0.1)), false));
        assert_eq!(last_two(&[3.0, 2.0, 1.0]), Some((2.0, 1.0)));
        assert_eq!(last_two(&[1.0]), None);
    }
}
