//! The typed result of `ics grasp` (docs/json.md).

use crate::grasp::Grasp;
use crate::{GraspCounts, GraspIcs, GripperParams, Pruning};
use ics_core::report::PartReport;
use schemars::JsonSchema;
use serde::ser::SerializeStruct;
use serde::{Deserialize, Serialize, Serializer};

/// δ* and the orientation range of a grasp's maximum ICS region (thesis
/// §4.4.1.3), added by `ics grasp --with-ics`. Both are `null` when no
/// inescapable region was found.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct GraspIcsSummary {
    /// δ*: the largest jaw opening (above the immobilizing separation) from
    /// which the part cannot escape.
    pub delta_star: Option<f64>,
    /// `[θ_min, θ_max]` of V(δ*) (radians).
    pub theta_range: Option<[f64; 2]>,
}

impl GraspIcsSummary {
    /// The summary of an optional region.
    pub fn of(ics: Option<&GraspIcs>) -> Self {
        match ics {
            Some(r) => GraspIcsSummary {
                delta_star: Some(r.delta_star),
                theta_range: Some([r.theta_range.0, r.theta_range.1]),
            },
            None => GraspIcsSummary {
                delta_star: None,
                theta_range: None,
            },
        }
    }
}

/// One listed grasp: the [`Grasp`] and, with `--with-ics`, its ICS summary.
/// Serialized by hand (the same keys as the derived form, which the schema
/// describes) because `flatten` would make every grasp a map and the
/// output several times slower.
#[derive(Clone, Debug, PartialEq, Deserialize, JsonSchema)]
pub struct GraspEntry {
    /// The grasp.
    #[serde(flatten)]
    pub grasp: Grasp,
    /// With `--with-ics`: `delta_star` and `theta_range`.
    #[serde(flatten, default, skip_serializing_if = "Option::is_none")]
    pub ics: Option<GraspIcsSummary>,
}

/// The result of `ics grasp` (thesis §4.3): every immobilizing grasp.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct GraspReport {
    /// The part as used.
    pub part: PartReport,
    /// The gripper.
    pub gripper: GripperParams,
    /// The pruning mode used (every mode gives the same grasps).
    pub pruning: Pruning,
    /// The grasps (absent with `--count-only`), by quadruple (bottom face,
    /// then pin faces), then by pin offsets and heights.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub grasps: Option<Vec<GraspEntry>>,
    /// Counts.
    pub counts: GraspCounts,
    /// Wall-clock seconds of the enumeration (not reproducible).
    pub seconds: f64,
}

impl Serialize for GraspEntry {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let g = &self.grasp;
        let n = 11 + if self.ics.is_some() { 2 } else { 0 };
        let mut st = s.serialize_struct("GraspEntry", n)?;
        st.serialize_field("bottom_face", &g.bottom_face)?;
        st.serialize_field("pin_faces", &g.pin_faces)?;
        st.serialize_field("pins", &g.pins)?;
        st.serialize_field("pin_tips", &g.pin_tips)?;
        st.serialize_field("jaw_separation", &g.jaw_separation)?;
        st.serialize_field("pose", &g.pose)?;
        st.serialize_field("theta", &g.theta)?;
        st.serialize_field("object_xy", &g.object_xy)?;
        st.serialize_field("contacts", &g.contacts)?;
        st.serialize_field("equilibrium_weights", &g.equilibrium_weights)?;
        st.serialize_field("immobility_margin", &g.immobility_margin)?;
        if let Some(ics) = &self.ics {
            st.serialize_field("delta_star", &ics.delta_star)?;
            st.serialize_field("theta_range", &ics.theta_range)?;
        }
        st.end()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The hand-written serialization has exactly the keys, in the order,
    /// of the derived `Grasp` plus the ICS summary.
    #[test]
    fn hand_serialization_matches_the_derived_fields() {
        let tet = ics_core::shapes::regular_tetrahedron(4.0);
        let p = GripperParams::default();
        let g = crate::enumerate_grasps(&tet, &p, Pruning::Full, &|_| {})
            .unwrap()
            .grasps
            .remove(0);
        let derived = serde_json::to_value(&g).unwrap();
        for ics in [
            None,
            Some(GraspIcsSummary::of(GraspIcs::new(&tet, &g, &p).as_ref())),
        ] {
            let e = GraspEntry {
                grasp: g.clone(),
                ics,
            };
            let v = serde_json::to_value(&e).unwrap();
            let mut keys: Vec<&String> = derived.as_object().unwrap().keys().collect();
            if ics.is_some() {
                let d = String::from("delta_star");
                let t = String::from("theta_range");
                let mut k2: Vec<String> = keys.iter().map(|s| s.to_string()).collect();
                k2.push(d);
                k2.push(t);
                let got: Vec<String> = v.as_object().unwrap().keys().cloned().collect();
                assert_eq!(got, k2);
            } else {
                let got: Vec<&String> = v.as_object().unwrap().keys().collect();
                keys.truncate(got.len());
                assert_eq!(got, keys);
            }
            for (k, x) in derived.as_object().unwrap() {
                assert_eq!(&v[k], x, "{k}");
            }
            let back: GraspEntry = serde_json::from_value(v).unwrap();
            assert_eq!(back.grasp, g);
        }
    }
}
