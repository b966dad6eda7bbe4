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
}

impl Kind {
    /// Every kind, in the order the docs list them.
    pub const ALL: [Kind; 5] = [
        Kind::Fixture,
        Kind::Grasp,
        Kind::Manipulate,
        Kind::RobotsGrasp,
        Kind::RobotsPlan,
    ];

    /// The subcommand path, as in the results' `command` field.
    pub fn command(self) -> &'static str {
        match self {
            Kind::Fixture => "fixture",
            Kind::Grasp => "grasp",
            Kind::Manipulate => "manipulate",
            Kind::RobotsGrasp => "robots grasp",
            Kind::RobotsPlan => "robots plan",
        }
    }

    /// The kind of a result: its top-level `command` (the conventions'
    /// typed output), or else its keys (docs/json.md before `command`).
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
        let kind = if has("fixture") && has("part") {
            Kind::Fixture
        } else if has("gripper") && has("grasps") {
            Kind::Grasp
        } else if has("gripper") && has("plan") && has("graph") {
            Kind::Manipulate
        } else if has("polygon") && has("capture_triangle") && has("execution") {
            Kind::RobotsGrasp
        } else if has("polygon") && has("steps") && has("roles") {
            Kind::RobotsPlan
        } else {
            return Err(format!(
                "not a result the viewer knows (it shows the --json output of: {})",
                Self::list()
            ));
        };
        Ok(kind)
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
        let e = Kind::detect(&json!({"command": "jamming"})).unwrap_err();
        assert!(e.contains("jamming"), "{e}");
    }

    #[test]
    fn keys_of_each_documented_result() {
        let cases = [
            (
                json!({"part": {}, "fixture": {}, "fixtures": []}),
                Kind::Fixture,
            ),
            (
                json!({"part": {}, "gripper": {}, "grasps": []}),
                Kind::Grasp,
            ),
            (
                json!({"part": {}, "gripper": {}, "graph": {}, "plan": null}),
                Kind::Manipulate,
            ),
            (
                json!({"polygon": {}, "capture_triangle": [], "execution": {}}),
                Kind::RobotsGrasp,
            ),
            (
                json!({"polygon": {}, "steps": [], "roles": []}),
                Kind::RobotsPlan,
            ),
        ];
        for (v, k) in cases {
            assert_eq!(Kind::detect(&v), Ok(k), "{v}");
        }
        assert!(Kind::detect(&json!({"name": "tetrahedron"})).is_err());
        assert!(Kind::detect(&json!([1, 2])).is_err());
    }
}
