//! Exact constants for the imported table: angles within 1e-12 of a multiple of π/4 become that
//! multiple (`pi/2`, `-3*pi/4`), lengths within 1e-13 m of zero become 0, and every other number is
//! written with the shortest decimal that reads back to it (after dropping rounding residue of at
//! most four units in the last place, so 0.7500000000000001 is written 0.75; limits and velocities
//! are kept exactly as read). Each [`Literal`]
//! carries the text the YAML shows and the exact value the loader reads back from that text.

use std::f64::consts::PI;

use crate::loader::expr::evaluate;

/// An angle this close to a multiple of π/4 (radians) is that multiple.
pub(crate) const ANGLE_SNAP: f64 = 1e-12;

/// A length this close to zero (metres) is zero: rounding residue of the geometry.
pub(crate) const LENGTH_SNAP: f64 = 1e-13;

/// A number as written in the YAML and the value the loader reads back from it.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Literal {
    pub value: f64,
    pub text: String,
}

impl Literal {
    fn from_text(text: String) -> Literal {
        // The loader's own evaluator: whatever it reads back is what the description holds.
        let value = evaluate(&text).map_or(f64::NAN, |affine| affine.constant);
        Literal { value, text }
    }
}

/// An angle in radians: a multiple of π/4 when it is one within [`ANGLE_SNAP`] (−π written as
/// `pi`), else the shortest decimal.
pub(crate) fn angle(radians: f64) -> Literal {
    let quarters = radians / (PI / 4.0);
    let k = quarters.round();
    if (radians - k * PI / 4.0).abs() <= ANGLE_SNAP && k.abs() <= 8.0 {
        let k = k as i64;
        let k = if k == -4 { 4 } else { k };
        let sign = if k < 0 { "-" } else { "" };
        let text = match k.abs() {
            0 => "0".to_string(),
            1 => format!("{sign}pi/4"),
            2 => format!("{sign}pi/2"),
            3 => format!("{sign}3*pi/4"),
            4 => format!("{sign}pi"),
            5 => format!("{sign}5*pi/4"),
            6 => format!("{sign}3*pi/2"),
            7 => format!("{sign}7*pi/4"),
            _ => format!("{sign}2*pi"),
        };
        return Literal::from_text(text);
    }
    rounded(radians)
}

/// A length in metres: zero within [`LENGTH_SNAP`], else the shortest decimal.
pub(crate) fn length(metres: f64) -> Literal {
    if metres.abs() <= LENGTH_SNAP {
        return Literal::from_text("0".into());
    }
    rounded(metres)
}

/// `value` exactly, written with the shortest decimal that reads back to it (limits and
/// velocities, carried over from the URDF as they are).
pub(crate) fn number(value: f64) -> Literal {
    Literal::from_text(text(value))
}

/// Rounding residue of computed geometry: a decimal this close (metres or radians, or four units
/// in the last place of larger values) is the same number.
const RESIDUE: f64 = 1e-15;

/// The shortest decimal within [`RESIDUE`] of `value` (computed geometry).
pub(crate) fn rounded(value: f64) -> Literal {
    let tolerance = (4.0 * f64::EPSILON * value.abs()).max(RESIDUE);
    let mut shortest = value;
    for digits in 0..17 {
        let candidate: f64 = format!("{value:.digits$e}").parse().unwrap_or(value);
        if (candidate - value).abs() <= tolerance {
            shortest = candidate;
            break;
        }
    }
    Literal::from_text(text(shortest))
}

/// The shortest text that reads back to `value`: plain decimals, exponents for tiny and huge ones.
fn text(value: f64) -> String {
    let value = if value == 0.0 { 0.0 } else { value };
    if value != 0.0 && !(1e-4..1e15).contains(&value.abs()) {
        format!("{value:e}")
    } else {
        format!("{value}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn multiples_of_a_quarter_turn_are_exact() {
        let cases = [
            (-PI / 2.0, "-pi/2"),
            (PI, "pi"),
            (-PI, "pi"),
            (PI / 4.0 + 5e-13, "pi/4"),
            (3.0 * PI / 4.0, "3*pi/4"),
            (1e-13, "0"),
            (1.25, "1.25"),
            (PI / 2.0 + 1e-11, "1.570796326804897"),
            (4.8966e-12, "4.897e-12"),
        ];
        for (value, text) in cases {
            let literal = angle(value);
            assert_eq!(literal.text, text, "{value}");
            assert_eq!(evaluate(text).unwrap().constant, literal.value);
        }
        assert_eq!(angle(-PI / 2.0).value, -PI / 2.0);
    }

    #[test]
    fn numbers_lose_rounding_residue_only() {
        assert_eq!(length(0.7500000000000001).text, "0.75");
        assert_eq!(length(-0.054).text, "-0.054");
        assert_eq!(length(1.25 + 1e-9).text, "1.250000001");
        assert_eq!(length(5e-14).text, "0");
        assert_eq!(length(-0.05400000000000005).text, "-0.054");
        assert_eq!(length(-1.730553000388013e-7).text, "-1.730553e-7");
        assert_eq!(length(0.00043624).text, "0.00043624");
        assert_eq!(length(-0.0).text, "0");
        assert_eq!(rounded(0.30000000000000004).text, "0.3");
        assert_eq!(number(0.30000000000000004).text, "0.30000000000000004");
        assert_eq!(number(2.1467550390000003).value, 2.1467550390000003);
        let third = rounded(1.0 / 3.0);
        assert!((third.value - 1.0 / 3.0).abs() <= 1e-15);
        assert_eq!(third.text, "0.333333333333333");
    }
}
