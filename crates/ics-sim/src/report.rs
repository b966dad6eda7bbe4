//! The typed result of `ics simulate` (documented in docs/json.md).

use crate::closing::{Acceptance, InHandStep, TracePoint};
use crate::friction::{JamRange, PushOutcome};
use crate::settings::EngineSettings;
use ics_core::math::{Pose2, Real};
use serde::{Deserialize, Serialize};

/// The scenario that was simulated.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Scenario {
    /// Jaws closing on parts placed in V(δ*) of `ics grasp --with-ics` grasps (§4.4).
    GripperClosing,
    /// A whole `ics manipulate` plan (§4.4.3).
    InHandPlan,
    /// Perturbed executions of an `ics robots plan` plan (ch. 5).
    RobotsPlan,
    /// Perturbed executions of an `ics robots navigate` or `ics robots
    /// follow` plan (ch. 6).
    RobotsNavigation,
    /// Push grasps with robot–object friction (ch. 7).
    PushGrasps,
}

/// The engine and its own contact error.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct EngineReport {
    /// `"rapier3d-f64 0.36.1"` or `"rapier2d-f64 0.36.1"`.
    pub engine: String,
    /// The settings (lengths × L, times in s).
    pub settings: EngineSettings,
    /// L: the length every relative setting and error is measured in.
    pub scale: Real,
    /// rapier's geometric slop, absolute (`allowed_linear_error × L`).
    pub allowed_linear_error: Real,
    /// rapier's prediction distance, absolute.
    pub prediction_distance: Real,
    /// The deepest interpenetration measured at a settled pose over all
    /// runs (absolute, part units): the engine's actual contact error.
    pub measured_penetration: Real,
}

/// Summary statistics of a sample.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct Quantiles {
    /// Smallest.
    pub min: Real,
    /// Median.
    pub median: Real,
    /// 99th percentile (nearest rank).
    pub p99: Real,
    /// Largest.
    pub max: Real,
}

impl Quantiles {
    /// Of a non-empty sample (zeros when empty).
    pub fn of(v: &[Real]) -> Self {
        if v.is_empty() {
            return Quantiles::default();
        }
        let mut s = v.to_vec();
        s.sort_by(|a, b| a.total_cmp(b));
        let at = |q: Real| s[((q * s.len() as Real).ceil() as usize).clamp(1, s.len()) - 1];
        Quantiles {
            min: s[0],
            median: at(0.5),
            p99: at(0.99),
            max: s[s.len() - 1],
        }
    }
}

/// One run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct RunRecord {
    /// Run index.
    pub run: usize,
    /// Its own seed: `ics simulate FILE --replay SEED` runs it again.
    pub seed: u64,
    /// The grasp (index in the input file) for gripper closings.
    pub grasp: Option<usize>,
    /// Start configuration `[x, y, θ]` of the part (gripper: its bottom
    /// face's object frame; robots: the polygon's pose).
    pub start: [Real; 3],
    /// Robot 0's start for robot plans.
    pub robot0: Option<[Real; 2]>,
    /// Navigation plans: the three robots' starts (in their capture discs).
    pub robots_start: Option<[[Real; 2]; 3]>,
    /// Final position error / L (the largest over the immobilized poses
    /// of a plan).
    pub position_error: Real,
    /// Final rotation error (radians; the largest over a plan's poses).
    pub rotation_error: Real,
    /// The lowest margin inside the planned region (fraction of L).
    pub region_margin: Real,
    /// The smallest obstacle distance (fraction of L; robot plans among
    /// obstacles only).
    pub obstacle_distance: Option<Real>,
    /// Ended at the planned pose(s) within the acceptance.
    pub success: bool,
    /// Stayed in the planned region (within the acceptance's region slack).
    pub stayed: bool,
    /// Gripper: whether the part rests stably on the bottom face under
    /// gravity alone (the centroid projects inside it).
    pub bottom_stable: Option<bool>,
    /// Gripper: the largest tilt of the bottom face off the plate (radians).
    pub max_tilt: Option<Real>,
    /// Push grasps: the outcome.
    pub push: Option<PushOutcome>,
    /// Push grasps: the polygon's orientation at its first three-contact.
    pub three_contact_theta: Option<Real>,
    /// Push grasps: the final orientation.
    pub final_theta: Option<Real>,
    /// Simulated seconds.
    pub sim_seconds: Real,
}

/// The jam table of ch. 7.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct JamTable {
    /// μ = tan α_f.
    pub friction: Real,
    /// The predicted jamming range the runs are classified by: the
    /// friction library's `ics_friction::jamming_range` (thesis §7.3),
    /// unless an explicit range was given.
    pub predicted: Option<JamRange>,
    /// The brute-force LP scan of ics-sim over the same push, beside the
    /// prediction (an independent check of it).
    pub lp_scan: Option<JamRange>,
    /// The largest difference between the ends of `predicted` and
    /// `lp_scan` (radians).
    pub lp_scan_difference: Option<Real>,
    /// Runs that started inside the predicted range.
    pub started_inside: usize,
    /// Of those, how many jammed.
    pub started_inside_jammed: usize,
    /// Runs that started outside.
    pub started_outside: usize,
    /// Of those, how many jammed.
    pub started_outside_jammed: usize,
    /// Jammed runs.
    pub jammed: usize,
    /// Fraction of the jammed runs that started inside the range.
    pub jammed_started_inside: Real,
    /// Fraction of the jammed runs whose orientation at three contacts was
    /// inside the range.
    pub jammed_three_contact_inside: Real,
    /// Fraction of the jammed runs whose final orientation is inside the
    /// range (the equilibrium the prediction describes).
    pub jammed_final_inside: Real,
    /// Runs that neither jammed nor ended immobilized.
    pub unfinished: usize,
}

/// Trajectories for pictures.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub enum Trace {
    /// Gripper: jaw separation and planar configurations.
    Gripper {
        /// The run.
        run: usize,
        /// The grasp (index in the file).
        grasp: usize,
        /// Samples.
        points: Vec<TracePoint>,
    },
    /// Robots: polygon poses and robot centres.
    Robots {
        /// The run.
        run: usize,
        /// Samples.
        #[schemars(with = "Vec<(Pose2, [[f64; 2]; 3])>")]
        points: Vec<(Pose2, [ics_core::math::Point2; 3])>,
    },
}

/// The result of `ics simulate`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct SimReport {
    /// The planner whose result was read (`"grasp"`, `"manipulate"`,
    /// `"robots plan"`, `"robots navigate"`, `"robots follow"`).
    pub input: String,
    /// What was simulated.
    pub scenario: Scenario,
    /// The master seed.
    pub seed: u64,
    /// Runs requested.
    pub samples: usize,
    /// Robot/pin–part Coulomb coefficient (0: frictionless).
    pub friction: Real,
    /// The engine.
    pub engine: EngineReport,
    /// The success criteria.
    pub acceptance: Acceptance,
    /// Runs made.
    pub runs: usize,
    /// Runs that ended at the planned pose(s).
    pub successes: usize,
    /// `successes / runs`.
    pub success_rate: Real,
    /// Runs in which the part left the planned region.
    pub left_region: usize,
    /// Runs that touched an obstacle.
    pub touched_obstacle: usize,
    /// Distribution of the position errors (fraction of L).
    pub position_error: Quantiles,
    /// Distribution of the rotation errors (radians).
    pub rotation_error: Quantiles,
    /// With friction: the jam table.
    pub jam_table: Option<JamTable>,
    /// In-hand plans: the nominal execution, step by step (traces omitted).
    pub in_hand_steps: Option<Vec<InHandStep>>,
    /// Gripper: runs on bottom faces the part does not rest on stably, and
    /// how many of them failed.
    pub unstable_bottom: [usize; 2],
    /// Gripper closings: grasps left out because their V(δ*) is a single
    /// point (δ* = δ₀), which cannot be sampled.
    pub degenerate_grasps: usize,
    /// Failed runs (kept with their seed and start to reproduce them).
    pub failures: Vec<RunRecord>,
    /// Every run.
    pub records: Vec<RunRecord>,
    /// Trajectories of the first few runs (for the pictures; omitted from
    /// the JSON).
    #[serde(skip)]
    pub traces: Vec<Trace>,
    /// Wall-clock seconds (not reproducible).
    pub seconds: Real,
}
