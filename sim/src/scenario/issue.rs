use serde::Serialize;

/// One problem found in a scenario or layout, located by the path of the field.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Issue {
    /// Path of the offending field, e.g. `operators[2].body.leg_mass_kg`.
    pub field: String,
    /// What is wrong, with the offending value.
    pub message: String,
    /// Where on the floor it is, m, when it has a place (for the editor to draw).
    pub at_m: Option<[f64; 2]>,
}

impl std::fmt::Display for Issue {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: {}", self.field, self.message)
    }
}

/// Problems collected while checking a document: errors make it unusable,
/// warnings are worth a look.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Issues {
    /// Problems that make the document unusable.
    pub errors: Vec<Issue>,
    /// Problems worth a look that do not stop a run.
    pub warnings: Vec<Issue>,
}

impl Issues {
    /// Records an error.
    pub fn error(&mut self, field: impl Into<String>, message: impl Into<String>) {
        self.errors.push(Issue {
            field: field.into(),
            message: message.into(),
            at_m: None,
        });
    }

    /// Records an error with a place on the floor.
    pub fn error_at(&mut self, field: impl Into<String>, message: impl Into<String>, at_m: [f64; 2]) {
        self.errors.push(Issue {
            field: field.into(),
            message: message.into(),
            at_m: Some(at_m),
        });
    }

    /// Records a warning with an optional place on the floor.
    pub fn warning(&mut self, field: impl Into<String>, message: impl Into<String>, at_m: Option<[f64; 2]>) {
        self.warnings.push(Issue {
            field: field.into(),
            message: message.into(),
            at_m,
        });
    }

    /// Whether there are no errors.
    pub fn is_ok(&self) -> bool {
        self.errors.is_empty()
    }

    /// Errors a finite number must not have, as `field: must be …, got …`.
    pub fn finite(&mut self, field: &str, value: f64) -> bool {
        if value.is_finite() {
            return true;
        }
        self.error(field, format!("must be a finite number, got {value}"));
        false
    }

    /// Requires `value > 0` (and finite).
    pub fn positive(&mut self, field: &str, value: f64) {
        if self.finite(field, value) && value <= 0.0 {
            self.error(field, format!("must be positive, got {value}"));
        }
    }

    /// Requires `value ≥ 0` (and finite).
    pub fn non_negative(&mut self, field: &str, value: f64) {
        if self.finite(field, value) && value < 0.0 {
            self.error(field, format!("must not be negative, got {value}"));
        }
    }

    /// Requires `low ≤ value ≤ high`; `hint` says what a value outside
    /// probably means (often a unit mix-up).
    pub fn within(&mut self, field: &str, value: f64, low: f64, high: f64, hint: &str) {
        if self.finite(field, value) && !(low..=high).contains(&value) {
            let hint = if hint.is_empty() {
                String::new()
            } else {
                format!(" ({hint})")
            };
            self.error(field, format!("must be between {low} and {high}, got {value}{hint}"));
        }
    }
}
