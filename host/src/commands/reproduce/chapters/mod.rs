//! The chapters of the reproduction, one module each with the same interface: the steps it
//! needs ([`Piece::steps`]) and the report section it makes from their files
//! ([`Piece::section`]). Steps shared between chapters (the scene files, the DEM run of the
//! thesis cell) live in [`dem`] and are pulled in by the chapters that read them.

use std::fs;
use std::path::Path;

use anyhow::{Context, Result};

use super::report::Section;
use super::step::Step;

pub mod ch3;
pub mod ch4;
pub mod ch5;
pub mod ch6;
pub mod ch7;
pub mod ch8;
pub mod ch9;
pub mod dem;

/// How much to compute.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Size {
    /// Short runs, coarse maps: the whole report in minutes (CI).
    Quick,
    /// The thesis's lengths.
    Full,
}

impl Size {
    /// `quick` or `full`.
    pub fn pick<T>(self, quick: T, full: T) -> T {
        match self {
            Size::Quick => quick,
            Size::Full => full,
        }
    }
}

/// One chapter: its name, the steps it needs and how it reads them into a section.
pub struct Piece {
    /// Short name, used by `--only` (e.g. `ch3`).
    pub id: &'static str,
    /// The steps this chapter runs itself.
    pub steps: fn(Size) -> Vec<Step>,
    /// The shared steps of [`dem`] it reads.
    pub needs: &'static [&'static str],
    /// The report section from the steps' files under the report's folder.
    pub section: fn(&Path, Size) -> Result<Section>,
}

/// Every chapter, in the thesis's order.
pub const ALL: [Piece; 7] = [
    Piece {
        id: "ch3",
        steps: ch3::steps,
        needs: &[],
        section: ch3::section,
    },
    Piece {
        id: "ch4",
        steps: ch4::steps,
        needs: &[dem::RUN, dem::AGGREGATE],
        section: ch4::section,
    },
    Piece {
        id: "ch5",
        steps: ch5::steps,
        needs: &[],
        section: ch5::section,
    },
    Piece {
        id: "ch6",
        steps: ch6::steps,
        needs: &[dem::RUN],
        section: ch6::section,
    },
    Piece {
        id: "ch7",
        steps: ch7::steps,
        needs: &[],
        section: ch7::section,
    },
    Piece {
        id: "ch8",
        steps: ch8::steps,
        needs: &[dem::RUN],
        section: ch8::section,
    },
    Piece {
        id: "ch9",
        steps: ch9::steps,
        needs: &[],
        section: ch9::section,
    },
];

/// The text of a file a step wrote, with the path in the error.
pub fn read_text(root: &Path, rel: &str) -> Result<String> {
    let p = root.join(rel);
    fs::read_to_string(&p).with_context(|| format!("cannot read {}", p.display()))
}

/// The first line of `text` that starts with `prefix` (after leading spaces), without it.
pub fn line_after<'a>(text: &'a str, prefix: &str) -> Option<&'a str> {
    text.lines()
        .map(str::trim_start)
        .find_map(|l| l.strip_prefix(prefix))
        .map(str::trim)
}

/// `x` with four significant digits.
pub fn sig(x: f64) -> String {
    if x == 0.0 {
        "0".into()
    } else if (1e-3..1e4).contains(&x.abs()) {
        let digits = (3 - x.abs().log10().floor() as i32).max(0) as usize;
        format!("{x:.digits$}")
    } else {
        format!("{x:.3e}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lines_are_read_after_their_prefix() {
        assert_eq!(line_after("a\n  energy: 5\n", "energy:"), Some("5"));
    }

    #[test]
    fn four_significant_digits() {
        assert_eq!(sig(0.8853567), "0.8854");
        assert_eq!(sig(51.234), "51.23");
        assert_eq!(sig(2.76e-4), "2.760e-4");
    }
}
