//! A validated setting with everything the jamming computations share: the
//! contact curve of ch. 5 (§5.2.1), the three-contact configuration at each
//! orientation, and the orientation range of the maximum ICS (§5.2.5).

use crate::equilibrium::{equilibrium_exists, Contact, SupportPolygon};
use crate::error::FrictionError;
use crate::setting::{JammingSetting, Support};
use crate::trig::{sub, Trig};
use ics_core::math::{cross2, rotate2, Point2, Real, Vector2};
use ics_core::roots::TrigQuadratic;
use ics_robots::grasp::GrownEdge;
use ics_robots::{analyze_cage, CageAnalysis};

/// The configuration at which the polygon, at orientation θ, touches all
/// three robots while robot 0 is on its line (thesis §7.3; everything in
/// the world frame, which is the polygon frame at θ = 0).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ThreeContact {
    /// Object orientation.
    pub theta: Real,
    /// Opening of robot 0 along the outward line direction (the thesis's δ).
    pub delta: Real,
    /// Robot centres.
    pub robots: [Point2; 3],
    /// Inward unit normals of the three edges (the friction cone axes).
    pub normals: [Vector2; 3],
    /// Contact points on the polygon (`robot + r · normal`).
    pub contacts: [Point2; 3],
    /// The polygon's translation: a polygon point `p` is at `R(θ) p + t`.
    pub translation: Vector2,
}

impl ThreeContact {
    /// A polygon-frame point in the world.
    pub fn world(&self, p: &Point2) -> Point2 {
        Point2::from(rotate2(&p.coords, self.theta) + self.translation)
    }
    /// The three frictional contacts.
    pub fn frictional(&self) -> [Contact; 3] {
        [0, 1, 2].map(|i| Contact {
            point: self.contacts[i],
            normal: self.normals[i],
        })
    }
}

/// Three robots on three grown edges, robots 1 and 2 fixed and robot 0
/// moving along a line (thesis §5.2.1, §7.3): the contact curve
/// `F0(θ) + δ G(θ) = 0` and the friction analysis along it. The robots need
/// not immobilize the polygon (the four-robot strategy uses off-centre
/// pushers).
#[derive(Clone, Debug, PartialEq)]
pub struct PushLine {
    /// Grown edges, robot order.
    pub lines: [GrownEdge; 3],
    /// Equilibrium weights of the normals (`Σ w_i n_i = 0`, `Σ w_i = 1`).
    pub weights: [Real; 3],
    /// Robot centres with robot 0 at opening 0 (world = polygon frame at θ = 0).
    pub robots: [Point2; 3],
    /// Unit opening direction v of robot 0 (robot 0 at `robots[0] + δ v`).
    pub open: Vector2,
    /// Robot radius.
    pub radius: Real,
    /// `F0` of the contact curve.
    pub f0: Trig,
    /// `G` of the contact curve.
    pub g: Trig,
    /// A length of the part (scales the LP's moment equation).
    pub scale: Real,
}

impl PushLine {
    /// The push line of robots at `robots` on `lines` with weights `w`.
    pub fn new(
        lines: [GrownEdge; 3],
        weights: [Real; 3],
        robots: [Point2; 3],
        open: Vector2,
        radius: Real,
        scale: Real,
    ) -> Self {
        let mut f0 = Trig::default();
        for i in 0..3 {
            f0 = f0
                .plus(Trig::constant(weights[i] * lines[i].offset))
                .plus(Trig::rotated_dot(&lines[i].normal, &robots[i].coords).scale(-weights[i]));
        }
        let g = Trig::rotated_dot(&lines[0].normal, &open).scale(-weights[0]);
        PushLine {
            lines,
            weights,
            robots,
            open,
            radius,
            f0,
            g,
            scale,
        }
    }

    /// The opening δ on the contact curve at θ (`None` where robot 0 cannot
    /// touch its edge, G ≤ 0).
    pub fn contact_delta(&self, theta: Real) -> Option<Real> {
        let g = self.g.eval(theta);
        (g > 1e-14).then(|| -self.f0.eval(theta) / g)
    }

    /// The three-contact configuration at orientation θ.
    pub fn configuration(&self, theta: Real) -> Option<ThreeContact> {
        let delta = self.contact_delta(theta)?;
        let mut robots = self.robots;
        robots[0] += self.open * delta;
        Some(configuration_of(
            &self.lines,
            robots,
            self.radius,
            theta,
            delta,
        ))
    }

    /// `Q_φ = (A + C) G − B F0` for cone edges rotated by `phi[i]` at
    /// contact i, the forces weighted by the force balance of those
    /// directions (`λ = (d_1 × d_2, d_2 × d_0, d_0 × d_1)`): its sign is the
    /// sign of their moment `Σ λ_i p_i × d_i` on the contact curve (G > 0).
    /// With all `phi` equal it is the quartic of §7.3.2 (times a positive
    /// constant).
    pub fn vertex_quartic(&self, phi: [Real; 3]) -> TrigQuadratic {
        let d = [0, 1, 2].map(|i| rotate2(&self.lines[i].normal, phi[i]));
        let l = [
            cross2(&d[1], &d[2]),
            cross2(&d[2], &d[0]),
            cross2(&d[0], &d[1]),
        ];
        let mut a = Trig::constant(self.radius * (0..3).map(|i| l[i] * phi[i].sin()).sum::<Real>());
        for i in 0..3 {
            a = a.plus(
                Trig::cross_rotated(&self.robots[i].coords, &self.lines[i].normal, phi[i])
                    .scale(l[i]),
            );
        }
        let b = Trig::cross_rotated(&self.open, &self.lines[0].normal, phi[0]).scale(l[0]);
        sub(a.times(self.g), b.times(self.f0))
    }

    /// The general quartic `Q_φ = (A + r sin φ) G − B F0` of §7.3.2 for the
    /// three cone edges rotated by the same φ.
    pub fn quartic(&self, phi: Real) -> TrigQuadratic {
        let w = self.weights;
        let mut a = Trig::constant(self.radius * phi.sin());
        for i in 0..3 {
            a = a.plus(
                Trig::cross_rotated(&self.robots[i].coords, &self.lines[i].normal, phi).scale(w[i]),
            );
        }
        let b = Trig::cross_rotated(&self.open, &self.lines[0].normal, phi).scale(w[0]);
        sub(a.times(self.g), b.times(self.f0))
    }

    /// Whether an equilibrium exists at orientation θ (on the contact
    /// curve), by the LP of §7.3.3 with cones of half-angle `alpha_f`
    /// (`support = None`: W = 0; `apothem` as in [`SupportPolygon`]).
    pub fn equilibrium_at(
        &self,
        theta: Real,
        alpha_f: Real,
        support: Option<&Support>,
        apothem: Real,
    ) -> bool {
        let Some(c) = self.configuration(theta) else {
            return false;
        };
        let poly = support.map(|s| SupportPolygon {
            centre: c.world(&s.pressure_centre),
            w: 1.0,
            sides: s.polygon_sides,
            apothem,
        });
        let force = support.map_or(1.0, |s| s.force_ratio);
        equilibrium_exists(
            &c.frictional(),
            &[0],
            alpha_f,
            force,
            poly.as_ref(),
            self.scale,
        )
    }

    /// Whether no two of the three friction cones (half-angle `alpha_f`)
    /// contain opposite directions (H1 of docs/theory.md): every pair of
    /// edge normals is less than `π − 2α_f` apart.
    pub fn no_two_contact_equilibrium(&self, alpha_f: Real) -> bool {
        let n = self.lines.map(|l| l.normal);
        self.max_normal_angle(&n) < std::f64::consts::PI - 2.0 * alpha_f
    }

    fn max_normal_angle(&self, n: &[Vector2; 3]) -> Real {
        let ang = |a: usize, b: usize| n[a].dot(&n[b]).clamp(-1.0, 1.0).acos();
        ang(0, 1).max(ang(1, 2)).max(ang(0, 2))
    }

    /// The largest α_f for which H1 holds: `(π − max pair angle) / 2`.
    pub fn two_contact_limit(&self) -> Real {
        let n = self.lines.map(|l| l.normal);
        0.5 * (std::f64::consts::PI - self.max_normal_angle(&n))
    }

    /// The orientations in `[lo, hi]` (on the contact curve, G > 0) where
    /// some vertex quartic `Q_σ` (`σ ∈ {±α_f}³`) vanishes, sorted. Under H1
    /// every end of an interval of equilibrium orientations is among them
    /// (docs/theory.md), so equilibrium existence is constant between
    /// consecutive ones.
    pub fn breakpoints(&self, alpha_f: Real, lo: Real, hi: Real) -> Vec<Real> {
        let mut out = Vec::new();
        for mask in 0..8u32 {
            let phi = [0, 1, 2].map(|i| {
                if mask >> i & 1 == 1 {
                    alpha_f
                } else {
                    -alpha_f
                }
            });
            let (roots, n) = crate::trig::form_roots(&self.vertex_quartic(phi));
            for &t in &roots[..n] {
                if t > lo && t < hi && self.g.eval(t) > 0.0 {
                    out.push(t);
                }
            }
        }
        out.sort_by(|a, b| a.total_cmp(b));
        out.dedup_by(|a, b| (*a - *b).abs() < 1e-12);
        out
    }

    /// The orientations in `[lo, hi]` at which a W = 0 equilibrium exists
    /// (thesis §7.3), as disjoint closed intervals: the breakpoints split
    /// `[lo, hi]` and one LP at the middle of each piece decides it.
    /// Requires H1 ([`PushLine::no_two_contact_equilibrium`]).
    pub fn equilibrium_intervals(&self, alpha_f: Real, lo: Real, hi: Real) -> Vec<[Real; 2]> {
        let mut cuts = vec![lo];
        cuts.extend(self.breakpoints(alpha_f, lo, hi));
        cuts.push(hi);
        let mut out: Vec<[Real; 2]> = Vec::new();
        for w in cuts.windows(2) {
            if w[1] - w[0] <= 0.0 {
                continue;
            }
            let mid = 0.5 * (w[0] + w[1]);
            if self.equilibrium_at(mid, alpha_f, None, 1.0) {
                match out.last_mut() {
                    Some(last) if last[1] == w[0] => last[1] = w[1],
                    _ => out.push([w[0], w[1]]),
                }
            }
        }
        out
    }
}

/// A validated [`JammingSetting`] with its shared quantities.
#[derive(Clone, Debug)]
pub struct JammingProblem {
    /// The setting.
    pub setting: JammingSetting,
    /// The push line of the setting's three robots.
    pub line: PushLine,
    /// Where the contact normals meet at θ = 0.
    pub concurrency: Point2,
    /// Unit push direction u.
    pub push: Vector2,
    /// `Λ = Σ w_i |c − q_i|` (c the concurrency point): the contact curve
    /// is `F0(θ) = Λ (cos θ − 1)`.
    pub lambda: Real,
    /// The ch. 5 cage analysis along this line (its orientation range at δ*
    /// brackets the LP bisection), or why it failed.
    pub cage: Result<CageAnalysis, String>,
}

impl JammingProblem {
    /// Validate `setting` and prepare it.
    pub fn new(setting: &JammingSetting) -> Result<Self, FrictionError> {
        let grasp = setting.grasp()?;
        let c = grasp.concurrency;
        let q = setting.robots;
        let push = setting.push();
        let scale = setting.polygon.diameter().max(1e-12);
        let line = PushLine::new(
            grasp.lines,
            grasp.weights,
            q,
            -push,
            setting.robot_radius,
            scale,
        );
        let lambda = (0..3).map(|i| grasp.weights[i] * (c - q[i]).norm()).sum();
        let cage = analyze_cage(&grasp, -push).map_err(|e| e.to_string());
        Ok(JammingProblem {
            setting: setting.clone(),
            line,
            concurrency: c,
            push,
            lambda,
            cage,
        })
    }

    /// The unit opening direction v = −u (robot 0 at `q0 + δ v`).
    pub fn open(&self) -> Vector2 {
        -self.push
    }

    /// The grown edges.
    pub fn lines(&self) -> &[GrownEdge; 3] {
        &self.line.lines
    }

    /// The opening δ on the contact curve at θ.
    pub fn contact_delta(&self, theta: Real) -> Option<Real> {
        self.line.contact_delta(theta)
    }

    /// The orientation range of the maximum ICS region of ch. 5 (relative to
    /// the immobilized orientation), when the cage exists.
    pub fn ics_range(&self) -> Option<[Real; 2]> {
        self.cage.as_ref().ok().map(|a| a.theta_range)
    }

    /// The three-contact configuration at orientation θ.
    pub fn configuration(&self, theta: Real) -> Option<ThreeContact> {
        self.line.configuration(theta)
    }

    /// The general quartic of §7.3.2 for cone edges rotated by φ.
    pub fn quartic(&self, phi: Real) -> TrigQuadratic {
        self.line.quartic(phi)
    }

    /// Whether an equilibrium exists at θ by the LP of §7.3.3.
    pub fn equilibrium_at(&self, theta: Real, support: Option<&Support>, apothem: Real) -> bool {
        self.line
            .equilibrium_at(theta, self.setting.friction_angle, support, apothem)
    }
}

/// The configuration of a polygon at orientation θ touching the lines of
/// `lines[1]` and `lines[2]` with robots at `robots` (and `lines[0]` when
/// the robots are on the contact curve).
pub fn configuration_of(
    lines: &[GrownEdge; 3],
    robots: [Point2; 3],
    radius: Real,
    theta: Real,
    delta: Real,
) -> ThreeContact {
    let normals = lines.map(|l| rotate2(&l.normal, theta));
    // N_i · t = N_i · q_i − g_i for i = 1, 2.
    let b1 = normals[1].dot(&robots[1].coords) - lines[1].offset;
    let b2 = normals[2].dot(&robots[2].coords) - lines[2].offset;
    let (n1, n2) = (normals[1], normals[2]);
    let det = n1.x * n2.y - n1.y * n2.x;
    let translation = Vector2::new((b1 * n2.y - b2 * n1.y) / det, (n1.x * b2 - n2.x * b1) / det);
    let contacts = [0, 1, 2].map(|i| robots[i] + normals[i] * radius);
    ThreeContact {
        theta,
        delta,
        robots,
        normals,
        contacts,
        translation,
    }
}
