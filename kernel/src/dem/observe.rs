//! Observables into caller-provided storage: energies, momentum, binned y-profiles, and the
//! state hash that golden tests pin.
//!
//! Conventions (crate docs): theta = `<|c - u|^2>` with c the disc velocity and u the slab's mean
//! velocity (the full 2D fluctuation, twice the per-degree temperature); theta_rot =
//! (I/m) `<(omega - <omega>)^2>`. Slab k of `bins` spans y in [-Delta/2 + k h, -Delta/2 + (k+1) h),
//! h = Delta / bins, and discs are counted by their centres. The area fraction of a slab is
//! (count) (pi sigma^2 / 4) / (W h) (thesis (4.2) with centre counting).
//!
//! Profiles accumulate over snapshots: the fields of an interval are those of all the samples
//! pooled (each disc-sample weighs the same), so theta includes the slab's velocity fluctuations
//! within the interval. This is LAMMPS's `ave/chunk norm all`.

use super::model::Model;
use super::sim::Sim;
use crate::Real;

/// Kinetic energies of the free discs.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Energies<R> {
    /// sum m v^2 / 2.
    pub translational: R,
    /// sum I omega^2 / 2 (zero without rotation).
    pub rotational: R,
}

impl<R: Real> Energies<R> {
    /// Translational plus rotational.
    pub fn total(&self) -> R {
        self.translational + self.rotational
    }
}

/// The kinetic energies of `sim`'s free discs (thesis fig. 4.3's E).
pub fn energies<R: Real, M: Model>(sim: &Sim<'_, R, M>) -> Energies<R> {
    let p = sim.particles();
    let s = sim.scene();
    let v2 = p
        .vel
        .iter()
        .fold(R::ZERO, |acc, &[vx, vy]| acc + vx * vx + vy * vy);
    let w2 = p.spin.iter().fold(R::ZERO, |acc, &w| acc + w * w);
    Energies {
        translational: R::HALF * s.mass * v2,
        rotational: R::HALF * s.inertia * w2,
    }
}

/// Total momentum (p_x, p_y) of the free discs.
pub fn momentum<R: Real, M: Model>(sim: &Sim<'_, R, M>) -> (R, R) {
    let p = sim.particles();
    let m = sim.scene().mass;
    let [px, py] = p
        .vel
        .iter()
        .fold([R::ZERO; 2], |[sx, sy], &[vx, vy]| [sx + vx, sy + vy]);
    (m * px, m * py)
}

/// Running sums of a binned y-profile, in caller storage: six slices of equal length (the
/// number of slabs).
#[derive(Debug)]
pub struct ProfileSums<'a, R> {
    /// Disc-samples per slab.
    pub count: &'a mut [R],
    /// Sum of vx.
    pub vx: &'a mut [R],
    /// Sum of vy.
    pub vy: &'a mut [R],
    /// Sum of vx^2 + vy^2.
    pub v2: &'a mut [R],
    /// Sum of omega.
    pub spin: &'a mut [R],
    /// Sum of omega^2.
    pub spin2: &'a mut [R],
    /// Snapshots accumulated.
    pub snapshots: u32,
}

/// One slab's fields.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Slab<R> {
    /// Slab centre y.
    pub y: R,
    /// Area fraction nu.
    pub nu: R,
    /// Mean u_x.
    pub ux: R,
    /// Mean u_y.
    pub uy: R,
    /// theta = `<|c - u|^2>`.
    pub theta: R,
    /// Mean spin.
    pub omega: R,
    /// theta_rot = (I/m) `<(omega - <omega>)^2>`.
    pub theta_rot: R,
}

impl<'a, R: Real> ProfileSums<'a, R> {
    /// The number of reals [`from_buffer`](Self::from_buffer) needs for `bins` slabs.
    pub const fn buffer_len(bins: usize) -> usize {
        6 * bins
    }

    /// Zeroed sums over `bins` slabs carved from one caller buffer, or `None` if it is shorter
    /// than [`buffer_len`](Self::buffer_len).
    pub fn from_buffer(buffer: &'a mut [R], bins: usize) -> Option<Self> {
        let [count, vx, vy, v2, spin, spin2] = slab_slices(buffer, bins)?;
        Some(Self {
            count,
            vx,
            vy,
            v2,
            spin,
            spin2,
            snapshots: 0,
        })
    }

    /// The six slices in field order (as [`from_buffer`](Self::from_buffer) carves them).
    pub fn parts(&mut self) -> [&mut [R]; 6] {
        [
            &mut *self.count,
            &mut *self.vx,
            &mut *self.vy,
            &mut *self.v2,
            &mut *self.spin,
            &mut *self.spin2,
        ]
    }

    /// Zeroes the sums.
    pub fn clear(&mut self) {
        for a in self.parts() {
            a.fill(R::ZERO);
        }
        self.snapshots = 0;
    }

    /// The number of slabs (the shortest slice).
    pub fn bins(&self) -> usize {
        [
            self.count.len(),
            self.vx.len(),
            self.vy.len(),
            self.v2.len(),
            self.spin.len(),
            self.spin2.len(),
        ]
        .into_iter()
        .min()
        .unwrap_or(0)
    }

    /// Adds a snapshot of `sim`. Discs outside [-Delta/2, Delta/2) are not counted.
    pub fn accumulate<M: Model>(&mut self, sim: &Sim<'_, R, M>) {
        let bins = self.bins();
        if bins == 0 {
            return;
        }
        let spin = sim.particles().spin;
        discs_by_slab(sim, bins, |k, i, [vx, vy]| {
            self.count[k] += R::ONE;
            self.vx[k] += vx;
            self.vy[k] += vy;
            self.v2[k] += vx * vx + vy * vy;
            if let Some(&w) = spin.get(i) {
                self.spin[k] += w;
                self.spin2[k] += w * w;
            }
        });
        self.snapshots += 1;
    }

    /// The fields of slab `k` (zero where no disc was seen) for a scene of width `width`,
    /// height `height`, diameter `sigma` and inertia-per-mass `i_over_m`.
    pub fn slab(&self, k: usize, width: R, height: R, sigma: R, i_over_m: R) -> Slab<R> {
        let bins = self.bins();
        let h = height / R::from_u32(bins.max(1) as u32);
        let y = -height * R::HALF + (R::from_u32(k as u32) + R::HALF) * h;
        let (Some(&n), true) = (self.count.get(k), k < bins) else {
            return Slab::default();
        };
        let snaps = R::from_u32(self.snapshots.max(1));
        let nu = n / snaps * R::PI * sigma * sigma / R::from_f64(4.0) / (width * h);
        if !(n > R::ZERO) {
            return Slab {
                y,
                nu,
                ..Slab::default()
            };
        }
        let inv = R::ONE / n;
        let (ux, uy) = (self.vx[k] * inv, self.vy[k] * inv);
        let omega = self.spin[k] * inv;
        Slab {
            y,
            nu,
            ux,
            uy,
            theta: (self.v2[k] * inv - ux * ux - uy * uy).max(R::ZERO),
            omega,
            theta_rot: i_over_m * (self.spin2[k] * inv - omega * omega).max(R::ZERO),
        }
    }
}

/// The slab of a position `u` in slab units (slab k spans [k, k + 1)), if inside 0..bins.
fn slab_of<R: Real>(u: R, bins: usize) -> Option<usize> {
    let k = u.floor().to_f64();
    (k >= 0.0 && k < bins as f64).then_some(k as usize)
}

/// `(scale, y0)` of `bins` slabs over [-Delta/2, Delta/2): height y is at `(y - y0) scale` in
/// slab units.
pub(crate) fn slab_units<R: Real, M: Model>(sim: &Sim<'_, R, M>, bins: usize) -> (R, R) {
    let height = sim.scene().height;
    (R::from_u32(bins as u32) / height, -height * R::HALF)
}

/// Calls `add(k, i, velocity)` for every disc i of `sim` inside the `bins` slabs, k its slab
/// (the disc loop the profile and the stress share).
pub(crate) fn discs_by_slab<R: Real, M: Model>(
    sim: &Sim<'_, R, M>,
    bins: usize,
    mut add: impl FnMut(usize, usize, [R; 2]),
) {
    let (scale, y0) = slab_units(sim, bins);
    let p = sim.particles();
    for (i, (&[_, y], &v)) in p.pos.iter().zip(p.vel).enumerate() {
        if let Some(k) = slab_of((y - y0) * scale, bins) {
            add(k, i, v);
        }
    }
}

/// `K` zeroed slices of `bins` reals each from the front of `buffer` (the per-slab sums of a
/// profile), or `None` if it holds fewer than `K * bins`.
pub(crate) fn slab_slices<R: Real, const K: usize>(
    buffer: &mut [R],
    bins: usize,
) -> Option<[&mut [R]; K]> {
    let buffer = buffer.get_mut(..K.checked_mul(bins)?)?;
    buffer.fill(R::ZERO);
    let mut parts = buffer.chunks_exact_mut(bins.max(1));
    Some(core::array::from_fn(|_| parts.next().unwrap_or(&mut [])))
}

/// FNV-1a over every disc's identity and the bits of its position, velocity and spin (in
/// storage order), the walls and the clock: the golden hash. Equal hashes mean bit-identical states.
pub fn state_hash<R: Real, M: Model>(sim: &Sim<'_, R, M>) -> u64 {
    let mut h = 0xcbf2_9ce4_8422_2325u64;
    let mut eat = |x: u64| {
        for byte in x.to_le_bytes() {
            h ^= byte as u64;
            h = h.wrapping_mul(0x0000_0100_0000_01b3);
        }
    };
    let p = sim.particles();
    for &id in p.id {
        eat(u64::from(id));
    }
    for a in [p.pos, p.vel] {
        for &[x, y] in a {
            eat(x.to_bits_u64());
            eat(y.to_bits_u64());
        }
    }
    for &w in p.spin {
        eat(w.to_bits_u64());
    }
    let c = sim.clock();
    for w in &c.walls {
        eat(w.x.to_bits_u64());
        eat(w.u.to_bits_u64());
    }
    eat(c.seam_offset.to_bits_u64());
    eat(c.time.to_bits_u64());
    eat(c.steps);
    h
}
