//! Particle dumps in LAMMPS's text dump format, which OVITO and ParaView open directly; one file
//! holds every frame.
//!
//! Each frame is
//!
//! ```text
//! ITEM: TIME
//! <simulated time>
//! ITEM: TIMESTEP
//! <step>
//! ITEM: NUMBER OF ATOMS
//! <free discs + wall discs>
//! ITEM: BOX BOUNDS pp ff pp
//! 0 W
//! -Delta/2 Delta/2
//! -0.5 0.5
//! ITEM: ATOMS id type x y z vx vy omegaz radius
//! ...
//! ```
//!
//! `id` is the disc's permanent identity (the kernel's `ParticleView::id`, not its storage slot,
//! which changes at every neighbour-list rebuild); wall discs follow the free discs with ids
//! N, N+1, ... and type 2 (free discs are type 1). `omegaz` is the spin omega (OVITO maps it to
//! its angular velocity); z is 0 (two dimensions). The y bounds are "ff" (fixed) for walls and
//! "pp" for Lees-Edwards.

use anyhow::{bail, Context, Result};
use std::io::{BufRead, BufReader, BufWriter, Write};
use std::path::Path;

/// One disc of a frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Disc {
    /// Identity.
    pub id: u32,
    /// 1: free disc; 2: wall disc.
    pub kind: u8,
    /// Centre.
    pub pos: [f64; 2],
    /// Velocity.
    pub vel: [f64; 2],
    /// Spin.
    pub omega: f64,
}

/// One frame.
#[derive(Clone, Debug, PartialEq)]
pub struct Frame {
    /// Simulated time.
    pub time: f64,
    /// Step.
    pub step: u64,
    /// Box width W.
    pub width: f64,
    /// Box height Delta.
    pub height: f64,
    /// Whether y is periodic (Lees-Edwards).
    pub periodic_y: bool,
    /// Disc diameter.
    pub diameter: f64,
    /// The discs.
    pub discs: Vec<Disc>,
}

/// Appends frames to a dump file.
pub struct DumpWriter {
    w: BufWriter<std::fs::File>,
    path: std::path::PathBuf,
}

impl DumpWriter {
    /// Creates (truncates) the dump at `path`.
    pub fn create(path: &Path) -> Result<Self> {
        let f = std::fs::File::create(path)
            .with_context(|| format!("cannot create {}", path.display()))?;
        Ok(Self {
            w: BufWriter::new(f),
            path: path.to_path_buf(),
        })
    }

    /// Appends to an open file (a run continued from a checkpoint) named `path` in messages.
    pub fn from_file(f: std::fs::File, path: &Path) -> Self {
        Self {
            w: BufWriter::new(f),
            path: path.to_path_buf(),
        }
    }

    /// The file, everything written so far handed to the operating system.
    pub fn flushed_file(&mut self) -> Result<&std::fs::File> {
        self.w
            .flush()
            .with_context(|| format!("cannot write {}", self.path.display()))?;
        Ok(self.w.get_ref())
    }

    /// Writes one frame and flushes it.
    pub fn write(&mut self, f: &Frame) -> Result<()> {
        self.write_inner(f)
            .with_context(|| format!("cannot write {}", self.path.display()))
    }

    fn write_inner(&mut self, f: &Frame) -> std::io::Result<()> {
        let w = &mut self.w;
        writeln!(w, "ITEM: TIME\n{}", f.time)?;
        writeln!(w, "ITEM: TIMESTEP\n{}", f.step)?;
        writeln!(w, "ITEM: NUMBER OF ATOMS\n{}", f.discs.len())?;
        let yb = if f.periodic_y { "pp" } else { "ff" };
        writeln!(w, "ITEM: BOX BOUNDS pp {yb} pp")?;
        writeln!(w, "0 {}", f.width)?;
        writeln!(w, "{} {}", -0.5 * f.height, 0.5 * f.height)?;
        writeln!(w, "-0.5 0.5")?;
        writeln!(w, "ITEM: ATOMS id type x y z vx vy omegaz radius")?;
        let r = 0.5 * f.diameter;
        for d in &f.discs {
            writeln!(
                w,
                "{} {} {} {} 0 {} {} {} {r}",
                d.id, d.kind, d.pos[0], d.pos[1], d.vel[0], d.vel[1], d.omega
            )?;
        }
        w.flush()
    }
}

/// Reads every frame of a dump written by [`DumpWriter`].
pub fn read(path: &Path) -> Result<Vec<Frame>> {
    let file =
        std::fs::File::open(path).with_context(|| format!("cannot open {}", path.display()))?;
    let mut lines = BufReader::new(file).lines().enumerate();
    let mut frames = Vec::new();
    let mut next = |what: &str| -> Result<Option<(usize, String)>> {
        match lines.next() {
            None => Ok(None),
            Some((k, l)) => Ok(Some((
                k + 1,
                l.with_context(|| format!("{}: cannot read {what}", path.display()))?,
            ))),
        }
    };
    let bad = |k: usize, msg: &str| anyhow::anyhow!("{}: line {k}: {msg}", path.display());
    fn num<T: std::str::FromStr>(s: Option<&str>) -> Option<T> {
        s.and_then(|s| s.parse().ok())
    }
    loop {
        let Some((k, l)) = next("a frame header")? else {
            break;
        };
        if l.trim().is_empty() {
            continue;
        }
        if l != "ITEM: TIME" {
            bail!(bad(k, "expected 'ITEM: TIME'"));
        }
        let mut value = |what: &str| -> Result<(usize, String)> {
            next(what)?
                .ok_or_else(|| anyhow::anyhow!("{}: truncated frame ({what})", path.display()))
        };
        let (k, t) = value("the time")?;
        let time: f64 = t.trim().parse().map_err(|_| bad(k, "expected a time"))?;
        value("ITEM: TIMESTEP")?;
        let (k, s) = value("the step")?;
        let step: u64 = s.trim().parse().map_err(|_| bad(k, "expected a step"))?;
        value("ITEM: NUMBER OF ATOMS")?;
        let (k, n) = value("the number of discs")?;
        let n: usize = n.trim().parse().map_err(|_| bad(k, "expected a count"))?;
        let (k, bounds) = value("ITEM: BOX BOUNDS")?;
        let periodic_y = match bounds.split_whitespace().nth(4) {
            Some("pp") => true,
            Some("ff") => false,
            _ => bail!(bad(k, "expected 'ITEM: BOX BOUNDS pp ff pp' or 'pp pp pp'")),
        };
        let (k, xb) = value("the x bounds")?;
        let width: f64 =
            num(xb.split_whitespace().nth(1)).ok_or_else(|| bad(k, "expected '0 W'"))?;
        let (k, yb) = value("the y bounds")?;
        let y1: f64 =
            num(yb.split_whitespace().nth(1)).ok_or_else(|| bad(k, "expected '-H/2 H/2'"))?;
        value("the z bounds")?;
        value("ITEM: ATOMS")?;
        let mut discs = Vec::with_capacity(n);
        let mut diameter = 1.0;
        for _ in 0..n {
            let (k, l) = value("a disc")?;
            let f: Vec<&str> = l.split_whitespace().collect();
            if f.len() != 9 {
                bail!(bad(
                    k,
                    "expected 9 columns: id type x y z vx vy omegaz radius"
                ));
            }
            let g =
                |i: usize| -> Result<f64> { f[i].parse().map_err(|_| bad(k, "expected a number")) };
            diameter = 2.0 * g(8)?;
            discs.push(Disc {
                id: f[0].parse().map_err(|_| bad(k, "expected an id"))?,
                kind: f[1].parse().map_err(|_| bad(k, "expected a type"))?,
                pos: [g(2)?, g(3)?],
                vel: [g(5)?, g(6)?],
                omega: g(7)?,
            });
        }
        frames.push(Frame {
            time,
            step,
            width,
            height: 2.0 * y1,
            periodic_y,
            diameter,
            discs,
        });
    }
    Ok(frames)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frames_round_trip() {
        let p =
            std::env::temp_dir().join(format!("granshear-dump-{}.lammpstrj", std::process::id()));
        let frame = |t: f64| Frame {
            time: t,
            step: 7,
            width: 10.0,
            height: 8.0,
            periodic_y: false,
            diameter: 1.0,
            discs: vec![
                Disc {
                    id: 1,
                    kind: 1,
                    pos: [0.25, -1.5],
                    vel: [0.1, -0.2],
                    omega: 0.3,
                },
                Disc {
                    id: 0,
                    kind: 2,
                    pos: [3.0, -4.0],
                    vel: [-1.0, 0.0],
                    omega: 0.0,
                },
            ],
        };
        let mut w = DumpWriter::create(&p).unwrap();
        w.write(&frame(0.5)).unwrap();
        w.write(&frame(1.5)).unwrap();
        drop(w);
        let back = read(&p).unwrap();
        assert_eq!(back, vec![frame(0.5), frame(1.5)]);
        std::fs::remove_file(&p).unwrap();
    }
}
