//! Binned stress: the pressure tensor of each y-slab, kinetic plus contact (virial) parts
//! (thesis (6.22), SPEC 3), accumulated over snapshots in caller storage.
//!
//! Convention: P is the pressure tensor, positive in compression (P = -sigma), with the sign of
//! the kinetic theory's P_ij (5.46): simple shear with du_x/dy > 0 has P_xy < 0. For slab k (the
//! slabs of module [`observe`](super::observe), area A = W h), averaged over the snapshots,
//!
//! ```text
//! P_ab = (1/A) [ sum over discs in k of m C_a C_b  +  sum over contacts of w_k r_a F_b ]
//! ```
//!
//! with C = c - u_k the velocity relative to the slab's mean (pooled over the snapshots, as the
//! profiles' theta), r = x_i - x_j the branch vector of a contact, F the force on i (the law at
//! the current state, [`Sim::for_each_contact`]) and w_k the fraction of the branch's y-extent
//! inside slab k (Irving-Kirkwood: a contact's momentum flux crosses every slab the line of
//! centres crosses; a horizontal branch counts in its own slab; across a Lees-Edwards seam the
//! line continues in the periodic image). The weights of a contact sum to one, so
//! sum_k A P_ab(k) is the total virial of the snapshot. The thesis prints the contact term per
//! disc as (sigma/2) n F; the branch vector is exact for overlapping discs too (SPEC 3).
//! P_xy and P_yx differ by the contacts' couple (friction).
//!
//! Units: the scene's (mass m, length sigma, its time), a 2D stress (force per length). The
//! kinetic theory's stresses are per particle density rho_p = m / (pi sigma^2 / 4): divide by
//! it to compare (docs/theory.md).

use super::boundary::Boundary;
use super::model::Model;
use super::observe::{discs_by_slab, slab_slices, slab_units};
use super::sim::Sim;
use crate::Real;

/// Running sums of the binned stress, in caller storage: ten slices of equal length (the number
/// of slabs).
#[derive(Debug)]
pub struct StressSums<'a, R> {
    /// Disc-samples per slab.
    pub count: &'a mut [R],
    /// Sum of vx.
    pub vx: &'a mut [R],
    /// Sum of vy.
    pub vy: &'a mut [R],
    /// Sum of vx vx.
    pub vxx: &'a mut [R],
    /// Sum of vx vy.
    pub vxy: &'a mut [R],
    /// Sum of vy vy.
    pub vyy: &'a mut [R],
    /// Sum of w r_x F_x over contacts.
    pub cxx: &'a mut [R],
    /// Sum of w r_x F_y.
    pub cxy: &'a mut [R],
    /// Sum of w r_y F_x.
    pub cyx: &'a mut [R],
    /// Sum of w r_y F_y.
    pub cyy: &'a mut [R],
    /// Snapshots accumulated.
    pub snapshots: u32,
}

/// One slab's pressure tensor.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SlabStress<R> {
    /// Slab centre y.
    pub y: R,
    /// P_xx, kinetic plus contact.
    pub xx: R,
    /// P_xy (the x momentum flux in y), kinetic plus contact.
    pub xy: R,
    /// P_yx, kinetic plus contact.
    pub yx: R,
    /// P_yy, kinetic plus contact.
    pub yy: R,
    /// The kinetic part's P_xx, P_xy (= P_yx) and P_yy.
    pub kinetic: [R; 3],
}

impl<'a, R: Real> StressSums<'a, R> {
    /// The number of reals [`from_buffer`](Self::from_buffer) needs for `bins` slabs.
    pub const fn buffer_len(bins: usize) -> usize {
        10 * bins
    }

    /// Zeroed sums over `bins` slabs carved from one caller buffer, or `None` if it is shorter
    /// than [`buffer_len`](Self::buffer_len).
    pub fn from_buffer(buffer: &'a mut [R], bins: usize) -> Option<Self> {
        let [count, vx, vy, vxx, vxy, vyy, cxx, cxy, cyx, cyy] = slab_slices(buffer, bins)?;
        Some(Self {
            count,
            vx,
            vy,
            vxx,
            vxy,
            vyy,
            cxx,
            cxy,
            cyx,
            cyy,
            snapshots: 0,
        })
    }

    /// The ten slices in field order (as [`from_buffer`](Self::from_buffer) carves them).
    pub fn parts(&mut self) -> [&mut [R]; 10] {
        [
            &mut *self.count,
            &mut *self.vx,
            &mut *self.vy,
            &mut *self.vxx,
            &mut *self.vxy,
            &mut *self.vyy,
            &mut *self.cxx,
            &mut *self.cxy,
            &mut *self.cyx,
            &mut *self.cyy,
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
            self.vxx.len(),
            self.vxy.len(),
            self.vyy.len(),
            self.cxx.len(),
            self.cxy.len(),
            self.cyx.len(),
            self.cyy.len(),
        ]
        .into_iter()
        .min()
        .unwrap_or(0)
    }

    /// Adds a snapshot of `sim`: its discs (those outside [-Delta/2, Delta/2) are not counted)
    /// and its contacts.
    pub fn accumulate<M: Model>(&mut self, sim: &Sim<'_, R, M>) {
        let bins = self.bins();
        if bins == 0 {
            return;
        }
        discs_by_slab(sim, bins, |k, _, [vx, vy]| {
            self.count[k] += R::ONE;
            self.vx[k] += vx;
            self.vy[k] += vy;
            self.vxx[k] += vx * vx;
            self.vxy[k] += vx * vy;
            self.vyy[k] += vy * vy;
        });
        let (scale, y0) = slab_units(sim, bins);
        let periodic = matches!(sim.scene().boundary, Boundary::LeesEdwards { .. });
        let (cxx, cxy, cyx, cyy) = (
            &mut *self.cxx,
            &mut *self.cxy,
            &mut *self.cyx,
            &mut *self.cyy,
        );
        let pos = sim.particles().pos;
        sim.for_each_contact(|c| {
            let [rx, ry] = c.branch;
            let (fx, fy) = (c.force.fx, c.force.fy);
            let Some(&[_, yi]) = pos.get(c.i) else {
                return;
            };
            let (ui, uj) = ((yi - y0) * scale, (yi - ry - y0) * scale);
            spread(ui, uj, bins, periodic, |k, w| {
                cxx[k] += w * rx * fx;
                cxy[k] += w * rx * fy;
                cyx[k] += w * ry * fx;
                cyy[k] += w * ry * fy;
            });
        });
        self.snapshots += 1;
    }

    /// The pressure tensor of slab `k` (zero where nothing was seen) for a scene of width
    /// `width`, height `height` and disc mass `mass`.
    pub fn slab(&self, k: usize, width: R, height: R, mass: R) -> SlabStress<R> {
        let bins = self.bins();
        let h = height / R::from_u32(bins.max(1) as u32);
        let y = -height * R::HALF + (R::from_u32(k as u32) + R::HALF) * h;
        if k >= bins {
            return SlabStress::default();
        }
        let per = R::ONE / (width * h * R::from_u32(self.snapshots.max(1)));
        let n = self.count[k];
        let kinetic = if n > R::ZERO {
            let (ux, uy) = (self.vx[k] / n, self.vy[k] / n);
            [
                mass * (self.vxx[k] - n * ux * ux) * per,
                mass * (self.vxy[k] - n * ux * uy) * per,
                mass * (self.vyy[k] - n * uy * uy) * per,
            ]
        } else {
            [R::ZERO; 3]
        };
        SlabStress {
            y,
            xx: kinetic[0] + self.cxx[k] * per,
            xy: kinetic[1] + self.cxy[k] * per,
            yx: kinetic[1] + self.cyx[k] * per,
            yy: kinetic[2] + self.cyy[k] * per,
            kinetic,
        }
    }
}

/// Distributes weight 1 over the slabs the segment between `a` and `b` (slab units) crosses,
/// in proportion to the length inside each (all of it to the slab of `a` if a = b). With
/// `periodic` the slabs wrap around; otherwise parts outside 0..bins are dropped.
fn spread<R: Real>(a: R, b: R, bins: usize, periodic: bool, mut add: impl FnMut(usize, R)) {
    let (lo, hi) = if a <= b { (a, b) } else { (b, a) };
    let (k0, k1) = (lo.floor().to_f64(), hi.floor().to_f64());
    if !(k0.is_finite() && k1.is_finite()) || k1 - k0 > bins as f64 {
        return;
    }
    let place = |k: f64| -> Option<usize> {
        let b = bins as f64;
        let k = if periodic { k - b * (k / b).floor() } else { k };
        (k >= 0.0 && k < b).then_some(k as usize)
    };
    let len = hi - lo;
    if !(len > R::ZERO) {
        if let Some(k) = place(a.floor().to_f64()) {
            add(k, R::ONE);
        }
        return;
    }
    let mut k = k0;
    while k <= k1 {
        let edge = R::from_f64(k);
        let inside = hi.min(edge + R::ONE) - lo.max(edge);
        if let Some(slab) = place(k) {
            if inside > R::ZERO {
                add(slab, inside / len);
            }
        }
        k += 1.0;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spread_all(a: f64, b: f64, bins: usize, periodic: bool) -> [f64; 4] {
        let mut w = [0.0; 4];
        spread(a, b, bins, periodic, |k, x| w[k] += x);
        w
    }

    #[test]
    fn a_branch_is_split_by_the_length_in_each_slab() {
        assert_eq!(spread_all(1.25, 1.75, 4, false), [0.0, 1.0, 0.0, 0.0]);
        let w = spread_all(2.5, 1.75, 4, false);
        assert!((w[1] - 1.0 / 3.0).abs() < 1e-15 && (w[2] - 2.0 / 3.0).abs() < 1e-15);
        // Horizontal: all in its slab.
        assert_eq!(spread_all(3.2, 3.2, 4, false), [0.0, 0.0, 0.0, 1.0]);
        // Across the periodic seam: 3.5..4.5 is half in slab 3, half in slab 0.
        assert_eq!(spread_all(3.5, 4.5, 4, true), [0.5, 0.0, 0.0, 0.5]);
        // With walls the part outside is dropped.
        assert_eq!(spread_all(3.5, 4.5, 4, false), [0.0, 0.0, 0.0, 0.5]);
    }
}
