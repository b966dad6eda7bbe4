//! Gripper scenarios (§4.4): closing the jaws on a part placed anywhere in
//! the maximum ICS region of a grasp, and executing an in-hand plan step by
//! step, pin reconfiguration included.

use crate::gripper::{pose_error, FaceReader, GripperWorld, Penetration, PinSetting, PlanarConfig};
use crate::settings::EngineSettings;
use ics_core::geometry::ConvexPolyhedron;
use ics_core::math::{Pose3, Real};
use ics_gripper::GripperParams;
use serde::{Deserialize, Serialize};

/// A trajectory sample: the jaw separation and the part's planar reading.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct TracePoint {
    /// Jaw separation δ.
    pub delta: Real,
    /// The part's configuration.
    pub config: PlanarConfig,
}

/// The result of one closing.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct ClosingResult {
    /// The final pose.
    pub final_pose: Pose3,
    /// The final planar configuration.
    pub final_config: PlanarConfig,
    /// Centroid displacement from the planned pose / part size.
    pub position_error: Real,
    /// Angle of the rotation from the planned pose (radians).
    pub rotation_error: Real,
    /// The lowest `min_i C_i(x, y, θ, δ(t))` met while closing, divided by
    /// the part size: negative when a pin went into its face plane, i.e.
    /// the part left V(δ(t)) ⊂ V(δ*) (beyond the engine's contact error).
    pub min_clearance: Real,
    /// The largest tilt of the bottom face (radians).
    pub max_tilt: Real,
    /// Interpenetrations at the end.
    pub penetration: Penetration,
    /// Simulated seconds.
    pub sim_seconds: Real,
    /// Engine steps.
    pub steps: usize,
    /// Trajectory samples (when requested).
    pub trace: Vec<TracePoint>,
}

/// What the closings are checked against.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct Acceptance {
    /// Largest centroid displacement, as a fraction of the part size.
    pub position: Real,
    /// Largest rotation error (radians).
    pub rotation: Real,
    /// Largest excursion outside the planned region (fraction of the part
    /// size), to absorb the engine's contact error.
    pub region: Real,
}

impl Default for Acceptance {
    fn default() -> Self {
        Acceptance {
            position: 1e-3,
            rotation: 1e-3,
            region: 1e-3,
        }
    }
}

impl ClosingResult {
    /// Whether the run ended at the planned pose within `acc`.
    pub fn success(&self, acc: &Acceptance) -> bool {
        self.position_error <= acc.position && self.rotation_error <= acc.rotation
    }
    /// Whether the part stayed in the planned region within `acc`.
    pub fn stayed(&self, acc: &Acceptance) -> bool {
        self.min_clearance >= -acc.region
    }
}

impl InHandStep {
    /// Whether this step did what the plan says: immobilized at the
    /// planned pose, or, for a caged step, kept the part in the region.
    pub fn success(&self, acc: &Acceptance) -> bool {
        if self.caged {
            self.closing.stayed(acc)
        } else {
            self.closing.success(acc)
        }
    }
}

struct Watch<'a> {
    reader: &'a FaceReader,
    setting: &'a PinSetting,
    params: &'a GripperParams,
    near: Real,
    min_clearance: Real,
    max_tilt: Real,
    trace: Vec<TracePoint>,
    every: usize,
    count: usize,
}

impl Watch<'_> {
    fn see(&mut self, w: &GripperWorld, delta: Real) {
        let c = self.reader.read(&w.pose(), self.near);
        self.near = c.theta;
        let cl = self.setting.clearance(&c, self.params, delta) / w.scale();
        self.min_clearance = self.min_clearance.min(cl);
        self.max_tilt = self.max_tilt.max(c.tilt);
        if self.every > 0 && self.count % self.every == 0 {
            self.trace.push(TracePoint { delta, config: c });
        }
        self.count += 1;
    }
}

/// Close the jaws of `setting` on a part that starts flat at `(x, y, θ)`
/// with the jaws at δ* (the start must be in V(δ*)): δ goes from δ* to δ₀
/// at the quasi-static speed, is held there for the settle time, and the
/// final pose is compared with the planned one. `trace_every` > 0 records
/// every so many steps.
pub fn close_on(
    part: &ConvexPolyhedron,
    params: &GripperParams,
    settings: &EngineSettings,
    friction: Real,
    setting: &PinSetting,
    start: (Real, Real, Real),
    trace_every: usize,
) -> ClosingResult {
    let reader = FaceReader::new(part, setting.bottom_face);
    let pose = reader.pose(start.0, start.1, start.2);
    let ds = setting.delta_star(params);
    let d0 = setting.delta0(params) - settings.squeeze * part.diameter();
    let mut w = GripperWorld::new(part, params, *settings, friction, &pose, setting, ds);
    let mut watch = Watch {
        reader: &reader,
        setting,
        params,
        near: start.2,
        min_clearance: Real::INFINITY,
        max_tilt: 0.0,
        trace: Vec::new(),
        every: trace_every,
        count: 0,
    };
    w.drive(setting, ds, d0, &mut |w, d| watch.see(w, d));
    w.settle(setting, d0, &mut |w, d| watch.see(w, d));
    finish(part, &w, setting, d0, watch)
}

fn finish(
    part: &ConvexPolyhedron,
    w: &GripperWorld,
    setting: &PinSetting,
    d0: Real,
    watch: Watch,
) -> ClosingResult {
    let final_pose = w.pose();
    let final_config = watch.reader.read(&final_pose, setting.ics.theta0);
    let (position_error, rotation_error) = pose_error(part, &final_pose, &setting.planned);
    ClosingResult {
        final_pose,
        final_config,
        position_error,
        rotation_error,
        min_clearance: watch.min_clearance,
        max_tilt: watch.max_tilt,
        penetration: w.penetration(setting, d0),
        sim_seconds: w.time,
        steps: w.steps,
        trace: watch.trace,
    }
}

/// One step of an executed in-hand plan.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct InHandStep {
    /// Step index in the plan (0 is the start node).
    pub step: usize,
    /// `min_i C_i` of the new pins at their δ*, for the part where the
    /// previous step left it, divided by the part size: ≥ 0 when the part
    /// is in the new node's maximum ICS region as planned; `None` for the
    /// start node (no pins are changed there).
    pub entry_clearance: Option<Real>,
    /// A caged step of an ICSU plan (issue 14): the jaws stop where the
    /// part is caged, so success is staying in the region (`min_clearance`),
    /// not reaching a pose.
    #[serde(default)]
    pub caged: bool,
    /// The closing onto this node.
    pub closing: ClosingResult,
}

/// Execute an in-hand plan (§4.4.2): the part starts at the first node's
/// planned pose with its pins closed; for every next node the jaws open to
/// the current δ*, the pins are changed (retracted and set with the jaws
/// open: they cannot touch the part, which lies in the next node's maximum
/// ICS region), and the jaws close from the new δ* to the new δ₀.
pub fn run_in_hand(
    part: &ConvexPolyhedron,
    params: &GripperParams,
    settings: &EngineSettings,
    friction: Real,
    plan: &[PinSetting],
    start: Option<(Real, Real, Real)>,
    trace_every: usize,
) -> Vec<InHandStep> {
    let mut out = Vec::new();
    let Some(first) = plan.first() else {
        return out;
    };
    let squeeze = settings.squeeze * part.diameter();
    let d0 = first.close_target(params, squeeze);
    let reader0 = FaceReader::new(part, first.bottom_face);
    // The start: immobilized at the first node, or anywhere in its V(δ*)
    // with the jaws at δ*, closed onto the first node.
    let (pose, d_start, near) = match start {
        Some((x, y, th)) => (reader0.pose(x, y, th), first.delta_star(params), th),
        None => (first.planned, d0, first.ics.theta0),
    };
    let mut w = GripperWorld::new(part, params, *settings, friction, &pose, first, d_start);
    let mut watch = Watch {
        reader: &reader0,
        setting: first,
        params,
        near,
        min_clearance: Real::INFINITY,
        max_tilt: 0.0,
        trace: Vec::new(),
        every: trace_every,
        count: 0,
    };
    w.drive(first, d_start, d0, &mut |w, d| watch.see(w, d));
    w.settle(first, d0, &mut |w, d| watch.see(w, d));
    let r = finish(part, &w, first, d0, watch);
    out.push(InHandStep {
        step: 0,
        entry_clearance: None,
        caged: first.caged_at.is_some(),
        closing: r,
    });
    for (k, pair) in plan.windows(2).enumerate() {
        let (prev, next) = (&pair[0], &pair[1]);
        let reader = FaceReader::new(part, next.bottom_face);
        // Open the current jaws to their δ*.
        let (p0, ps) = (prev.close_target(params, squeeze), prev.delta_star(params));
        w.drive(prev, p0, ps, &mut |_, _| {});
        // Change the pins with the jaws open, at the new δ*.
        let ns = next.delta_star(params);
        let here = reader.read(&w.pose(), next.ics.theta0);
        let entry = next.clearance(&here, params, ns) / w.scale();
        w.teleport_pins(next, ns);
        let n0 = next.close_target(params, squeeze);
        let mut watch = Watch {
            reader: &reader,
            setting: next,
            params,
            near: here.theta,
            min_clearance: Real::INFINITY,
            max_tilt: 0.0,
            trace: Vec::new(),
            every: trace_every,
            count: 0,
        };
        let t0 = (w.time, w.steps);
        w.drive(next, ns, n0, &mut |w, d| watch.see(w, d));
        w.settle(next, n0, &mut |w, d| watch.see(w, d));
        let mut r = finish(part, &w, next, n0, watch);
        r.sim_seconds = w.time - t0.0;
        r.steps = w.steps - t0.1;
        out.push(InHandStep {
            step: k + 1,
            entry_clearance: Some(entry),
            caged: next.caged_at.is_some(),
            closing: r,
        });
    }
    out
}
