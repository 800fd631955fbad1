//! The physics parameters as the Cart-pole view edits them: each with its
//! id, label (with the unit), slider range and step, and the page's units
//! (degrees for the angle limit).

use crate::cartpole::lab::MAX_UI_STEPS;
use crate::cartpole::physics::{MAX_FORCE, MAX_GRAVITY, MAX_HALF_LENGTH, MAX_MASS, MAX_TAU, MAX_X_THRESHOLD};
use crate::cartpole::Params;
use crate::number::NumberSpec;

/// A physics parameter edited with a slider and a typed value.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Field {
    Gravity,
    CartMass,
    PoleMass,
    HalfLength,
    Force,
    Tau,
    /// Shown in degrees.
    ThetaThreshold,
    XThreshold,
    MaxSteps,
    StartRange,
}

/// How a field is shown: id, visible label (its catalogue id), slider bounds and step.
pub struct FieldSpec {
    pub field: Field,
    pub id: &'static str,
    pub label: &'static str,
    pub min: f64,
    pub max: f64,
    pub step: f64,
    /// What a typed value may be, in the page's units: the range
    /// [`Params::validate`] admits (the slider's is narrower), so a refusal
    /// says it in the field's own units ("720° is out of range: it must
    /// lie in (0°, 90°]").
    pub typed: NumberSpec,
}

pub const FIELDS: [FieldSpec; 10] = [
    FieldSpec {
        field: Field::Gravity,
        id: "cp-gravity",
        label: "cp-field-gravity",
        min: 0.0,
        max: 30.0,
        step: 0.1,
        typed: NumberSpec::range(0.0, MAX_GRAVITY).with_unit(" m/s²"),
    },
    FieldSpec {
        field: Field::CartMass,
        id: "cp-cart-mass",
        label: "cp-field-cart-mass",
        min: 0.1,
        max: 10.0,
        step: 0.1,
        typed: NumberSpec::range(0.0, MAX_MASS).min_exclusive().with_unit(" kg"),
    },
    FieldSpec {
        field: Field::PoleMass,
        id: "cp-pole-mass",
        label: "cp-field-pole-mass",
        min: 0.01,
        max: 5.0,
        step: 0.01,
        typed: NumberSpec::range(0.0, MAX_MASS).min_exclusive().with_unit(" kg"),
    },
    FieldSpec {
        field: Field::HalfLength,
        id: "cp-half-length",
        label: "cp-field-half-length",
        min: 0.05,
        max: 5.0,
        step: 0.05,
        typed: NumberSpec::range(0.0, MAX_HALF_LENGTH).min_exclusive().with_unit(" m"),
    },
    FieldSpec {
        field: Field::Force,
        id: "cp-force",
        label: "cp-field-force",
        min: 0.5,
        max: 50.0,
        step: 0.5,
        typed: NumberSpec::range(0.0, MAX_FORCE).min_exclusive().with_unit(" N"),
    },
    FieldSpec {
        field: Field::Tau,
        id: "cp-tau",
        label: "cp-field-tau",
        min: 0.002,
        max: 0.1,
        step: 0.002,
        typed: NumberSpec::range(0.0, MAX_TAU).min_exclusive().with_unit(" s"),
    },
    FieldSpec {
        field: Field::ThetaThreshold,
        id: "cp-theta-threshold",
        label: "cp-field-theta-threshold",
        min: 1.0,
        max: 90.0,
        step: 1.0,
        typed: NumberSpec::range(0.0, 90.0).min_exclusive().with_unit("°"),
    },
    FieldSpec {
        field: Field::XThreshold,
        id: "cp-x-threshold",
        label: "cp-field-x-threshold",
        min: 0.5,
        max: 10.0,
        step: 0.1,
        typed: NumberSpec::range(0.0, MAX_X_THRESHOLD).min_exclusive().with_unit(" m"),
    },
    FieldSpec {
        field: Field::MaxSteps,
        id: "cp-max-steps",
        label: "cp-field-max-steps",
        min: 10.0,
        max: 5000.0,
        step: 10.0,
        typed: NumberSpec::whole(1.0, MAX_UI_STEPS as f64),
    },
    FieldSpec {
        field: Field::StartRange,
        id: "cp-start-range",
        label: "cp-field-start-range",
        min: 0.0,
        max: 0.2,
        step: 0.005,
        typed: NumberSpec::range(0.0, 1.0),
    },
];

const DEG: f64 = std::f64::consts::PI / 180.0;

impl Field {
    pub fn spec(self) -> &'static FieldSpec {
        FIELDS.iter().find(|s| s.field == self).unwrap_or(&FIELDS[0])
    }
    /// The value as the page shows it.
    pub fn get(self, p: &Params) -> f64 {
        match self {
            Field::Gravity => p.gravity,
            Field::CartMass => p.cart_mass,
            Field::PoleMass => p.pole_mass,
            Field::HalfLength => p.half_length,
            Field::Force => p.force_magnitude,
            Field::Tau => p.tau,
            Field::ThetaThreshold => p.theta_threshold / DEG,
            Field::XThreshold => p.x_threshold,
            Field::MaxSteps => p.max_steps as f64,
            Field::StartRange => p.start_range,
        }
    }
    /// `p` with the field set to `v` (in the page's units); not validated.
    pub fn set(self, p: &Params, v: f64) -> Params {
        let mut q = *p;
        match self {
            Field::Gravity => q.gravity = v,
            Field::CartMass => q.cart_mass = v,
            Field::PoleMass => q.pole_mass = v,
            Field::HalfLength => q.half_length = v,
            Field::Force => q.force_magnitude = v,
            Field::Tau => q.tau = v,
            Field::ThetaThreshold => {
                // 90° exactly is π/2, the largest angle limit allowed.
                q.theta_threshold = if (v - 90.0).abs() < 1e-12 {
                    std::f64::consts::FRAC_PI_2
                } else {
                    v * DEG
                }
            }
            Field::XThreshold => q.x_threshold = v,
            Field::MaxSteps => {
                q.max_steps = if v.is_finite() && v >= 0.0 {
                    v.round() as usize
                } else {
                    0
                }
            }
            Field::StartRange => q.start_range = v,
        }
        q
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::parse_number;

    /// A typed value the field admits is one the physics accepts, and the
    /// field's bounds are the physics' own: just inside is accepted, just
    /// outside refused (in the field's units).
    #[test]
    fn a_typed_value_is_refused_by_the_field_exactly_where_the_physics_refuses_it() {
        // No start range: it must lie below the limits, a check across fields.
        let p = Params {
            start_range: 0.0,
            ..Params::default()
        };
        for s in FIELDS.iter().filter(|s| s.field != Field::StartRange) {
            let spec = s.typed;
            for v in [
                spec.min,
                spec.max,
                spec.max * 0.999,
                spec.min + 1e-9,
                (spec.min + spec.max) / 2.0,
            ] {
                let v = if spec.whole { v.round() } else { v };
                if spec.admits(v) {
                    let q = s.field.set(&p, v);
                    assert!(q.validate().is_ok(), "{} = {v}: {:?}", s.id, q.validate());
                }
            }
            assert!(!spec.admits(spec.max * 1.001 + 1e-9), "{}", s.id);
            assert!(
                s.min >= spec.min && s.max <= spec.max,
                "{}: the slider inside the typed range",
                s.id
            );
        }
    }

    #[test]
    fn refusals_are_in_the_fields_units_with_short_numbers() {
        let theta = Field::ThetaThreshold.spec().typed;
        assert_eq!(
            parse_number("720", &theta).unwrap_err().to_string(),
            "720° is out of range: it must lie in (0°, 90°]"
        );
        assert_eq!(
            parse_number("1e308", &theta).unwrap_err().to_string(),
            "1e+308° is out of range: it must lie in (0°, 90°]"
        );
        assert_eq!(
            parse_number("abc", &theta).unwrap_err().to_string(),
            "`abc` is not a number"
        );
        let steps = Field::MaxSteps.spec().typed;
        assert_eq!(
            parse_number("1.5", &steps).unwrap_err().to_string(),
            "1.5 is not a whole number"
        );
    }
}
