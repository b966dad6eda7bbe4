//! The documented results of `ics jamming` and `ics jamming four-robots`
//! (docs/json.md): typed, serialized by the workspace's rounding writer.

use crate::four::{self, FourRobotCheck, FourRobotPlan, FourRobotSearch, FourRobotSetting};
use crate::range::JammingRange;
use crate::setting::JammingSetting;
use crate::sweep::{SweepParameter, SweepRow};
use crate::FrictionError;
use ics_core::math::{Pose2, Real};
use ics_core::report::PartReport;
use ics_core::watch::Watch;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// The device parameters: the friction model (thesis §7.3).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct FrictionParams {
    /// Half friction-cone angle α_f at the robot contacts (radians).
    pub friction_angle: Real,
    /// Robot radius.
    pub robot_radius: Real,
    /// `F/W` (null: no support friction, W = 0).
    pub force_ratio: Option<Real>,
    /// Centre of pressure (polygon frame; null without support friction).
    pub pressure_centre: Option<[Real; 2]>,
    /// Sides of the n-gon replacing the support's friction disc.
    pub polygon_sides: Option<usize>,
    /// Bisection tolerance (radians).
    pub tolerance: Real,
}

impl FrictionParams {
    /// The parameters of a setting.
    pub fn of(s: &JammingSetting) -> Self {
        FrictionParams {
            friction_angle: s.friction_angle,
            robot_radius: s.robot_radius,
            force_ratio: s.support.map(|x| x.force_ratio),
            pressure_centre: s
                .support
                .map(|x| [x.pressure_centre.x, x.pressure_centre.y]),
            polygon_sides: s.support.map(|x| x.polygon_sides),
            tolerance: s.tolerance,
        }
    }
}

/// Counts of a jamming result.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct JammingCounts {
    /// LP feasibility problems solved for the range.
    pub lp_solves: usize,
    /// Rows of the sweep (0 without `--sweep`).
    pub sweep_rows: usize,
}

/// The result of `ics jamming` (docs/json.md): the echoed setting, the
/// range and, with `--sweep`, its rows.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct JammingReport {
    /// The polygon.
    pub part: PartReport,
    /// The friction model.
    pub friction: FrictionParams,
    /// The three edges; the first is pushed.
    pub edges: [usize; 3],
    /// The immobilizing robot centres (polygon frame).
    pub robots: [[Real; 2]; 3],
    /// Push direction of robot 0 (radians, absolute in the polygon frame).
    pub direction: Real,
    /// The range.
    #[serde(flatten)]
    pub range: JammingRange,
    /// The swept parameter, with `--sweep`.
    pub sweep_parameter: Option<SweepParameter>,
    /// The sweep's rows (empty without `--sweep`).
    pub sweep: Vec<SweepRow>,
    /// Counts.
    pub counts: JammingCounts,
    /// Wall time (seconds).
    pub seconds: Real,
}

impl JammingReport {
    /// The report of `setting` with its range.
    pub fn new(name: &str, setting: &JammingSetting, range: JammingRange) -> Self {
        JammingReport {
            part: PartReport::polygon(name, &setting.polygon),
            friction: FrictionParams::of(setting),
            edges: setting.edges,
            robots: setting.robots.map(|p| [p.x, p.y]),
            direction: setting.direction,
            counts: JammingCounts {
                lp_solves: range.bracket.map_or(0, |b| b.lp_solves),
                sweep_rows: 0,
            },
            seconds: 0.0,
            range,
            sweep_parameter: None,
            sweep: Vec::new(),
        }
    }
}

/// Counts of a four-robot result.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct FourRobotCounts {
    /// Placements checked.
    pub placements: usize,
    /// Jam-free among them.
    pub jam_free: usize,
}

/// The result of `ics jamming four-robots` (docs/json.md).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct FourRobotReport {
    /// The polygon.
    pub part: PartReport,
    /// The friction model (support friction is not used here).
    pub friction: FrictionParams,
    /// The three edges of the ch. 5 grasp; the pushers share the first.
    pub edges: [usize; 3],
    /// The ch. 5 immobilizing robot centres (polygon frame); robots 1 and
    /// 2 are the fixed robots.
    pub robots: [[Real; 2]; 3],
    /// Push direction (radians, absolute).
    pub direction: Real,
    /// The fraction of the grasped edge at the foot of the concurrency
    /// point (pushers go on either side).
    pub foot_fraction: Real,
    /// The check of the placement given with `--pushers`.
    pub check: Option<FourRobotCheck>,
    /// The search over placements.
    pub search: FourRobotSearch,
    /// The plan with the chosen placement (`--pushers` when jam-free,
    /// else the search's best), `null` when none is jam-free.
    pub plan: Option<FourRobotPlan>,
    /// Counts.
    pub counts: FourRobotCounts,
    /// Wall time (seconds).
    pub seconds: Real,
}

impl FourRobotReport {
    /// The four-robot push grasp of §7.5, timed: the check of `pushers`
    /// (fractions `t1,t2` of the grasped edge) when given, the search over
    /// `grid` placements per side of the foot, and the plan with the chosen
    /// placement (`pushers` when jam-free, else the search's best) leaving
    /// the polygon immobilized at `pose`. `plan` is `None` when no chosen
    /// placement is jam-free.
    pub fn compute(
        name: &str,
        setting: &JammingSetting,
        pushers: Option<[Real; 2]>,
        grid: usize,
        start_fraction: Real,
        pose: Pose2,
    ) -> Result<FourRobotReport, FrictionError> {
        Self::compute_watched(
            name,
            setting,
            pushers,
            grid,
            start_fraction,
            pose,
            &Watch::none(),
        )
    }

    /// [`FourRobotReport::compute`] reporting the search's placements to
    /// `watch` and stopping with [`FrictionError::Cancelled`] when asked to.
    pub fn compute_watched(
        name: &str,
        setting: &JammingSetting,
        pushers: Option<[Real; 2]>,
        grid: usize,
        start_fraction: Real,
        pose: Pose2,
        watch: &Watch,
    ) -> Result<FourRobotReport, FrictionError> {
        let t0 = std::time::Instant::now();
        let with = |p: [Real; 2]| FourRobotSetting {
            base: setting.clone(),
            pushers: p,
            start_fraction,
        };
        let check = pushers.map(|p| four::check(&with(p))).transpose()?;
        let search = four::search_watched(setting, grid, start_fraction, watch)?;
        let chosen = match &check {
            Some(c) if c.jam_free => Some(c.clone()),
            Some(_) => None,
            None => search.best.map(|i| search.placements[i].clone()),
        };
        let plan = chosen
            .as_ref()
            .map(|c| four::plan(&with(c.pushers), c, pose));
        Ok(FourRobotReport {
            part: PartReport::polygon(name, &setting.polygon),
            friction: FrictionParams::of(setting),
            edges: setting.edges,
            robots: setting.robots.map(|p| [p.x, p.y]),
            direction: setting.direction,
            foot_fraction: four::foot_fraction(setting),
            counts: FourRobotCounts {
                placements: search.placements.len(),
                jam_free: search.jam_free.len(),
            },
            seconds: t0.elapsed().as_secs_f64(),
            check,
            search,
            plan,
        })
    }

    /// The placement the plan uses: the checked one when jam-free, else the
    /// search's best; `None` when there is no plan.
    pub fn chosen(&self) -> Option<&FourRobotCheck> {
        self.plan.as_ref()?;
        match &self.check {
            Some(c) => Some(c),
            None => self.search.best.map(|i| &self.search.placements[i]),
        }
    }
}
