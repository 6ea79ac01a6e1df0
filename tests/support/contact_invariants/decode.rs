//! Decoding arbitrary bytes into a [`Case`] (format in the parent module docs).

use super::*;

struct Reader<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl Reader<'_> {
    fn byte(&mut self) -> Option<u8> {
        let b = self.bytes.get(self.pos).copied();
        self.pos += 1;
        b
    }
    fn byte_or_zero(&mut self) -> u8 {
        self.byte().unwrap_or(0)
    }
    fn array<const N: usize>(&mut self) -> [u8; N] {
        let mut a = [0u8; N];
        for b in &mut a {
            *b = self.byte_or_zero();
        }
        a
    }
    fn mantissa(&mut self) -> f64 {
        f64::from(i16::from_le_bytes(self.array::<2>())) / 32768.0
    }
}

/// The next representable value towards +inf (in the given precision), for finite `x`.
pub(super) fn next_up(x: f64, precision: Precision) -> f64 {
    match precision {
        Precision::F64 => {
            if x == 0.0 {
                f64::from_bits(1)
            } else if x > 0.0 {
                f64::from_bits(x.to_bits() + 1)
            } else {
                f64::from_bits(x.to_bits() - 1)
            }
        }
        Precision::F32 => {
            let y = x as f32;
            let up = if y == 0.0 {
                f32::from_bits(1)
            } else if y > 0.0 {
                f32::from_bits(y.to_bits() + 1)
            } else {
                f32::from_bits(y.to_bits() - 1)
            };
            f64::from(up)
        }
    }
}

fn step_ulps(mut x: f64, n: i8, precision: Precision) -> f64 {
    for _ in 0..n.unsigned_abs() {
        if !x.is_finite() {
            break;
        }
        x = if n > 0 {
            next_up(x, precision)
        } else {
            -next_up(-x, precision)
        };
    }
    x
}

fn special(index: u8, precision: Precision) -> f64 {
    let (min_pos, denorm, max, eps, sqrt_min, sqrt_max) = match precision {
        Precision::F64 => (
            f64::MIN_POSITIVE,
            f64::from_bits(1),
            f64::MAX,
            f64::EPSILON,
            2f64.powi(-511),
            2f64.powi(511),
        ),
        Precision::F32 => (
            f64::from(f32::MIN_POSITIVE),
            f64::from(f32::from_bits(1)),
            f64::from(f32::MAX),
            f64::from(f32::EPSILON),
            2f64.powi(-63),
            2f64.powi(63),
        ),
    };
    let b = safe_bound(precision);
    [
        min_pos,
        denorm,
        max,
        eps,
        1.0 / eps,
        sqrt_min,
        sqrt_max,
        1e100,
        b,
        1.0 / b,
        1e300,
        1e-300,
        0.5,
        1.0,
        2.0,
        core::f64::consts::PI,
    ][usize::from(index % 16)]
}

fn decode_value(
    r: &mut Reader<'_>,
    default: f64,
    diameter: f64,
    precision: Precision,
    is_param: bool,
) -> f64 {
    let Some(tag) = r.byte() else {
        return default;
    };
    let negative = tag & 0x10 != 0;
    let sign = if negative { -1.0 } else { 1.0 };
    let v = match tag & 0x0f {
        0 => default,
        1 => 0.0,
        2 => -0.0,
        3 => f64::NAN,
        4 => f64::INFINITY,
        5 => f64::NEG_INFINITY,
        6 => f64::from_bits(u64::from_le_bytes(r.array::<8>())),
        7 => {
            let m = r.mantissa();
            m * 10f64.powi(i32::from(r.byte_or_zero() % 41) - 20)
        }
        8 => {
            let m = r.mantissa();
            m * 10f64.powi(i32::from(r.byte_or_zero()) * 650 / 255 - 325)
        }
        9 => diameter * r.mantissa() * 2.0,
        10 => step_ulps(sign * diameter, r.byte_or_zero() as i8, precision),
        11 => sign * special(r.byte_or_zero(), precision),
        12 => f64::from(r.byte_or_zero() as i8) / 4.0,
        13 => default * 2f64.powi(i32::from(r.byte_or_zero() as i8)),
        14 => -default,
        _ => f64::from(f32::from_bits(u32::from_le_bytes(r.array::<4>()))),
    };
    if is_param && tag & 0x60 != 0x60 {
        if v.is_finite() {
            v.abs()
        } else {
            default
        }
    } else {
        v
    }
}

/// Turns arbitrary bytes into a case (total; see the module docs for the format).
pub fn decode(bytes: &[u8]) -> Case {
    let mut r = Reader { bytes, pos: 0 };
    let flags = r.byte_or_zero();
    let model = if flags & 1 != 0 {
        ModelKind::Smooth
    } else {
        ModelKind::Frictional
    };
    let normal_force = if flags & 2 != 0 {
        NormalForce::Repulsive
    } else {
        NormalForce::Linear
    };
    let precision = if flags & 4 != 0 {
        Precision::F32
    } else {
        Precision::F64
    };
    let mut v = DEFAULTS;
    for i in 0..13 {
        let diameter = if v[5].is_finite() && v[5] != 0.0 {
            v[5]
        } else {
            1.0
        };
        v[i] = decode_value(&mut r, DEFAULTS[i], diameter, precision, i < 6);
    }
    Case::from_values(precision, model, normal_force, v)
}
