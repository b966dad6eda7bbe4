//! What the viewer needs for `ics jamming` results (thesis §7.3): the
//! three-contact configurations of the push grasp across its orientations,
//! computed by the library from the typed report, so that the page can
//! draw the polygon at each orientation with its friction cones and mark
//! the jamming range [θ′, θ″] on it.

use super::extra::polygon;
use ics_core::math::{Point2, Real};
use ics_friction::report::JammingReport;
use ics_friction::{JammingProblem, JammingSetting, Support};
use serde::Serialize;

/// Orientations sampled on each side of the immobilized one.
const PER_SIDE: usize = 20;

/// The polygon at one orientation, touching the three robots (robots 1 and
/// 2 where they immobilize it, robot 0 opened along its push line).
#[derive(Serialize, Debug, Clone, PartialEq)]
pub struct ContactOut {
    /// θ, relative to the immobilized orientation.
    pub theta: Real,
    /// Whether θ is in the jamming range [θ′, θ″] (an equilibrium with
    /// friction exists: the push can jam there).
    pub jams: bool,
    /// Robot 0's opening δ along its line.
    pub delta: Real,
    /// The polygon's translation (a polygon point p is at R(θ) p + t).
    pub translation: [Real; 2],
    /// Robot centres.
    pub robots: [[Real; 2]; 3],
    /// Contact points on the polygon.
    pub contacts: [[Real; 2]; 3],
    /// Inward unit normals at the contacts (friction cone axes).
    pub normals: [[Real; 2]; 3],
}

/// The configurations of a jamming result.
#[derive(Serialize, Debug, Clone, PartialEq)]
pub struct JammingOut {
    /// At evenly spaced θ over the ch. 5 orientation range (where the
    /// polygon stays caged; the jamming range when that is unknown), with
    /// θ′, 0 and θ″ among them, increasing. Orientations where the three
    /// contacts cannot all hold are left out.
    pub contacts: Vec<ContactOut>,
}

fn xy(p: &Point2) -> [Real; 2] {
    [p.x, p.y]
}

/// The setting of a report (the polygon immobilized at the identity).
fn setting_of(r: &JammingReport) -> Result<JammingSetting, String> {
    let poly = polygon(&r.part)?;
    let f = &r.friction;
    let support = match (f.force_ratio, f.pressure_centre, f.polygon_sides) {
        (None, _, _) => None,
        (Some(force_ratio), Some(c), Some(polygon_sides)) => Some(Support {
            force_ratio,
            pressure_centre: Point2::new(c[0], c[1]),
            polygon_sides,
        }),
        _ => {
            return Err(
                "friction: \"force_ratio\" needs \"pressure_centre\" and \"polygon_sides\"".into(),
            )
        }
    };
    let s = JammingSetting {
        polygon: poly,
        edges: r.edges,
        robot_radius: f.robot_radius,
        robots: r.robots.map(|q| Point2::new(q[0], q[1])),
        direction: r.direction,
        friction_angle: f.friction_angle,
        support,
        tolerance: f.tolerance,
    };
    // Among others, the robots must touch their grown edges.
    s.validate()
        .map_err(|e| format!("{e} (is the JSON from another polygon or radius?)"))?;
    Ok(s)
}

/// The configurations of a jamming result, checked against its range.
pub fn jamming_contacts(r: &JammingReport) -> Result<JammingOut, String> {
    let s = setting_of(r)?;
    let p = JammingProblem::new(&s).map_err(|e| e.to_string())?;
    let (cw, ccw) = (r.range.theta_cw, r.range.theta_ccw);
    if !(cw <= 1e-12 && ccw >= -1e-12) {
        return Err(format!(
            "theta_cw = {cw} and theta_ccw = {ccw} do not bracket the immobilized orientation 0"
        ));
    }
    let [lo, hi] = match r.range.ics_range {
        Some([a, b]) => [a.min(cw), b.max(ccw)],
        None => [cw, ccw],
    };
    let mut thetas: Vec<Real> = (0..=PER_SIDE)
        .map(|k| lo * (1.0 - k as Real / PER_SIDE as Real))
        .chain((1..=PER_SIDE).map(|k| hi * k as Real / PER_SIDE as Real))
        .chain([cw, ccw])
        .collect();
    thetas.sort_by(Real::total_cmp);
    thetas.dedup_by(|a, b| (*a - *b).abs() < 1e-12);
    let tol = 1e-9;
    let contacts = thetas
        .into_iter()
        .filter_map(|th| p.configuration(th))
        .map(|c| ContactOut {
            theta: c.theta,
            jams: c.theta >= cw - tol && c.theta <= ccw + tol,
            delta: c.delta,
            translation: [c.translation.x, c.translation.y],
            robots: c.robots.each_ref().map(xy),
            contacts: c.contacts.each_ref().map(xy),
            normals: c.normals.map(|n| [n.x, n.y]),
        })
        .collect::<Vec<_>>();
    if !contacts.iter().any(|c| c.theta == 0.0) {
        return Err("the push grasp has no three-contact configuration at θ = 0".into());
    }
    Ok(JammingOut { contacts })
}

#[cfg(test)]
mod tests {
    use super::*;
    use ics_core::output::{to_value, Document};

    fn report(force_ratio: Option<Real>) -> JammingReport {
        let (name, tri) = ics_io::load_polygon("triangle").unwrap();
        let mut s = JammingSetting::new(&tri, [0, 1, 2], 5.0, 20f64.to_radians()).unwrap();
        if let Some(f) = force_ratio {
            s = s.with_force_ratio(f);
        }
        let range = JammingProblem::new(&s).unwrap().range().unwrap();
        let r = JammingReport::new(&name, &s, range);
        serde_json::from_value(to_value(&Document::new("jamming", &r)).unwrap()).unwrap()
    }

    /// Every configuration touches the three robots: each contact point is
    /// on the placed polygon's boundary, at the robot radius from its robot
    /// along the normal, and robots 1 and 2 stay where they immobilize.
    #[test]
    fn configurations_touch_the_robots_and_mark_the_range() {
        for f in [None, Some(2.0)] {
            let r = report(f);
            let out = jamming_contacts(&r).unwrap();
            assert!(
                out.contacts.len() > 2 * PER_SIDE - 5,
                "{}",
                out.contacts.len()
            );
            let poly = polygon(&r.part).unwrap();
            let mut jams = 0;
            for c in &out.contacts {
                let pose = ics_core::math::Pose2::new(c.translation[0], c.translation[1], c.theta);
                let placed: Vec<Point2> = poly.vertices().iter().map(|v| pose.apply(v)).collect();
                for i in 0..3 {
                    let q = Point2::new(c.contacts[i][0], c.contacts[i][1]);
                    // On the boundary: on some edge's segment.
                    let on = (0..placed.len()).any(|k| {
                        let (a, b) = (placed[k], placed[(k + 1) % placed.len()]);
                        let ab = b - a;
                        let t = (q - a).dot(&ab) / ab.norm_squared();
                        (-1e-9..=1.0 + 1e-9).contains(&t) && (a + ab * t - q).norm() < 1e-6
                    });
                    assert!(on, "contact {i} at θ = {} is not on the polygon", c.theta);
                    let d = (q - Point2::new(c.robots[i][0], c.robots[i][1])).norm();
                    assert!((d - 5.0).abs() < 1e-6, "robot {i} at {d} from its contact");
                }
                for i in 1..3 {
                    assert!((c.robots[i][0] - r.robots[i][0]).abs() < 1e-9);
                }
                let inside =
                    c.theta >= r.range.theta_cw - 1e-9 && c.theta <= r.range.theta_ccw + 1e-9;
                assert_eq!(c.jams, inside);
                jams += c.jams as usize;
            }
            assert!(jams >= 3 && jams < out.contacts.len(), "{jams}");
            let first = out.contacts.iter().find(|c| c.jams).unwrap();
            assert!((first.theta - r.range.theta_cw).abs() < 1e-12);
        }
    }

    #[test]
    fn a_report_of_another_polygon_is_refused() {
        let mut r = report(None);
        r.robots[1][0] += 3.0;
        let e = jamming_contacts(&r).unwrap_err();
        assert!(e.contains("robot 1") && e.contains("grown edge"), "{e}");
        let mut r = report(None);
        r.range.theta_cw = 0.2;
        assert!(jamming_contacts(&r).unwrap_err().contains("bracket"));
    }
}
