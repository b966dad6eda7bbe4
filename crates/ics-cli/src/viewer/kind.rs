//! Which command produced a JSON result. This is the one place that
//! decides; the page's readers (viewer/src/readers.js) follow its answer.

use serde_json::Value;

/// The results the viewer shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// `ics fixture --json` (thesis ch. 3).
    Fixture,
    /// `ics grasp --json [--with-ics]` (§4.3).
    Grasp,
    /// `ics manipulate --json` (§4.4).
    Manipulate,
    /// `ics robots grasp --json` (§5.2–5.3).
    RobotsGrasp,
    /// `ics robots plan --json` (§5.4–5.5).
    RobotsPlan,
    /// `ics robots micad --json` (§6.2).
    RobotsMicad,
    /// `ics robots follow --json` (§6.3).
    RobotsFollow,
    /// `ics robots navigate --json` (§6.4).
    RobotsNavigate,
    /// `ics jamming --json [--sweep ...]` (§7.3–7.4).
    Jamming,
}

impl Kind {
    /// Every kind, in the order the docs list them.
    pub const ALL: [Kind; 9] = [
        Kind::Fixture,
        Kind::Grasp,
        Kind::Manipulate,
        Kind::RobotsGrasp,
        Kind::RobotsPlan,
        Kind::RobotsMicad,
        Kind::RobotsFollow,
        Kind::RobotsNavigate,
        Kind::Jamming,
    ];

    /// The subcommand path, as in the results' `command` field.
    pub fn command(self) -> &'static str {
        match self {
            Kind::Fixture => "fixture",
            Kind::Grasp => "grasp",
            Kind::Manipulate => "manipulate",
            Kind::RobotsGrasp => "robots grasp",
            Kind::RobotsPlan => "robots plan",
            Kind::RobotsMicad => "robots micad",
            Kind::RobotsFollow => "robots follow",
            Kind::RobotsNavigate => "robots navigate",
            Kind::Jamming => "jamming",
        }
    }

    /// The kind of a result: its top-level `command` (every typed result
    /// has one). Results of `ics fixture` and `ics manipulate`, which are
    /// not typed reports yet, are also recognized by their keys.
    pub fn detect(v: &Value) -> Result<Kind, String> {
        let obj = v.as_object().ok_or_else(|| {
            "not a JSON object (expected the output of an ics command with --json)".to_string()
        })?;
        if let Some(c) = obj.get("command") {
            let c = c.as_str().ok_or("\"command\" is not a string")?;
            return Kind::ALL
                .into_iter()
                .find(|k| k.command() == c)
                .ok_or_else(|| {
                    format!(
                        "the viewer does not show \"{c}\" results (it shows: {})",
                        Self::list()
                    )
                });
        }
        let has = |k: &str| obj.contains_key(k);
        if has("fixture") && has("part") {
            Ok(Kind::Fixture)
        } else if has("gripper") && has("plan") && has("graph") {
            Ok(Kind::Manipulate)
        } else {
            Err(format!(
                "not a result the viewer knows: no \"command\" field (it shows the --json output of: {})",
                Self::list()
            ))
        }
    }

    fn list() -> String {
        Kind::ALL
            .iter()
            .map(|k| format!("ics {}", k.command()))
            .collect::<Vec<_>>()
            .join(", ")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn command_field_wins_over_keys() {
        let v = json!({"command": "robots plan", "gripper": {}, "grasps": []});
        assert_eq!(Kind::detect(&v), Ok(Kind::RobotsPlan));
        for k in Kind::ALL {
            assert_eq!(Kind::detect(&json!({"command": k.command()})), Ok(k));
        }
        let e = Kind::detect(&json!({"command": "jamming four-robots"})).unwrap_err();
        assert!(
            e.contains("four-robots") && e.contains("ics robots navigate"),
            "{e}"
        );
    }

    #[test]
    fn untyped_results_by_their_keys() {
        let cases = [
            (
                json!({"part": {}, "fixture": {}, "fixtures": []}),
                Kind::Fixture,
            ),
            (
                json!({"part": {}, "gripper": {}, "graph": {}, "plan": null}),
                Kind::Manipulate,
            ),
        ];
        for (v, k) in cases {
            assert_eq!(Kind::detect(&v), Ok(k), "{v}");
        }
        // Typed results need their command: the old key forms are gone.
        assert!(Kind::detect(&json!({"part": {}, "gripper": {}, "grasps": []})).is_err());
        assert!(Kind::detect(&json!({"name": "tetrahedron"})).is_err());
        assert!(Kind::detect(&json!([1, 2])).is_err());
    }
}
