//! Bounds on the sizes a user sets on the command line (grid points, steps per contact, map
//! cells, seeds), checked while the arguments are parsed, before anything is allocated or
//! computed; and the parsing of counts and lengths (`1e6` is accepted for 1000000, a negative
//! value gets a message rather than being taken for a flag).
//!
//! The bounds are far beyond any useful value and well below what would exhaust memory or run
//! for hours: a bound is named with its reason in each flag's `value_parser`. The scene's own
//! sizes (particles, box, cells, capacities) are bounded by the memory estimate of
//! `Resolved::storage`.

/// A parser for a whole number in `min..=max` (plain or in `1e6` notation); `why` says what
/// the bound protects, for the message.
pub fn count<T>(
    min: u64,
    max: u64,
    why: &'static str,
) -> impl Fn(&str) -> Result<T, String> + Clone + Send + Sync + 'static
where
    T: TryFrom<u64> + Clone + Send + Sync + 'static,
{
    move |s: &str| {
        let v = whole(s)?;
        if v < min || v > max {
            return Err(format!(
                "{v} is out of range: at least {min} and at most {max} ({why})"
            ));
        }
        T::try_from(v).map_err(|_| format!("{v} does not fit"))
    }
}

/// A parser for a whole number of at least `min`, without an upper bound (a run's steps).
pub fn at_least(min: u64) -> impl Fn(&str) -> Result<u64, String> + Clone + Send + Sync + 'static {
    move |s: &str| {
        let v = whole(s)?;
        if v < min {
            return Err(format!("{v}: must be at least {min}"));
        }
        Ok(v)
    }
}

/// A parser for a real number in `(min, max]`; `why` says what the bound protects.
pub fn real(
    min: f64,
    max: f64,
    why: &'static str,
) -> impl Fn(&str) -> Result<f64, String> + Clone + Send + Sync + 'static {
    move |s: &str| {
        let v: f64 = s
            .trim()
            .parse()
            .map_err(|_| format!("{s:?} is not a number"))?;
        if !(v > min && v <= max) {
            return Err(format!(
                "{v} is out of range: above {min} and at most {max} ({why})"
            ));
        }
        Ok(v)
    }
}

/// `123` or `1e6` (a whole value in floating-point notation) as a u64.
fn whole(s: &str) -> Result<u64, String> {
    let t = s.trim();
    if let Ok(v) = t.parse::<u64>() {
        return Ok(v);
    }
    match t.parse::<f64>() {
        Ok(v) if v < 0.0 => Err(format!("{t}: must not be negative")),
        Ok(v) if v.is_finite() && v.fract() == 0.0 && v <= u64::MAX as f64 => Ok(v as u64),
        _ => Err(format!("{t:?} is not a whole number")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_are_parsed_and_bounded() {
        let p = count::<usize>(1, 1000, "test");
        assert_eq!(p("250"), Ok(250));
        assert_eq!(p("1e3"), Ok(1000));
        assert!(p("1e9").unwrap_err().contains("at most 1000 (test)"));
        assert!(p("0").unwrap_err().contains("at least 1"));
        assert!(p("-5").unwrap_err().contains("must not be negative"));
        assert!(p("2.5").unwrap_err().contains("not a whole number"));
        assert!(p("x").unwrap_err().contains("not a whole number"));
        let r = real(10.0, 1e5, "test");
        assert_eq!(r("1000"), Ok(1000.0));
        assert!(r("1e9").unwrap_err().contains("at most 100000"));
        assert!(r("NaN").unwrap_err().contains("out of range"));
        assert!(r("10").is_err());
    }
}
