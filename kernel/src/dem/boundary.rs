//! Boundaries: periodic in x always; in y either two bumpy walls with their own equation of
//! motion (thesis sec. 4.2, (4.1)) or Lees-Edwards sliding periodic images (sec. 9.2).
//!
//! Geometry. x is periodic on [0, W). With walls, the walls are rows of discs of the particles'
//! diameter with centres on y = -Delta/2 (lower wall, driven towards -U/2) and y = +Delta/2
//! (upper wall, towards +U/2), spaced W / round(W / sigma) apart; they move rigidly in x and do
//! not spin. With Lees-Edwards, y is periodic on [-Delta/2, Delta/2) and the image of the box
//! above moves at +U relative to it (the same shear as walls at +-U/2 with no slip).
//!
//! Wall equation of motion (4.1), read as a relaxation rate (SPEC 3):
//!
//! ```text
//! du/dt = -gamma_w (u - u_target) + F_ex / M_w,   M_w = mass_ratio * m * (discs in the wall)
//! ```
//!
//! starting from rest, so the wall is at speed after a few 1/gamma_w. The walls are integrated
//! with the particles' scheme ([`WallState`]'s steps for Adams-Bashforth-2 and velocity Verlet). F_ex is the x force of the
//! particles on the wall's discs. The reduced mass of a particle-wall contact is then ~m, not
//! m/2: the same k_n, eta_n give a higher restitution against the wall (e_wall = 0.9175 for the
//! thesis's parameters), which is what granshear does; it does not "correct" the wall damping.

use crate::Real;

/// The y boundary of a scene.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Boundary<R> {
    /// Bumpy walls at y = -+Delta/2 (thesis sec. 4.2).
    Walls(WallParams<R>),
    /// Lees-Edwards sliding periodic images; `speed` is U/2, so images one box height apart
    /// move at 2 * speed relative to each other.
    LeesEdwards {
        /// U/2 (1 in the thesis's units).
        speed: R,
    },
}

/// The parameters of the bumpy walls.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct WallParams<R> {
    /// Terminal wall speed U/2 (the upper wall moves at +speed, the lower at -speed). Thesis: 1.
    pub speed: R,
    /// Relaxation rate gamma_w of (4.1). Thesis: 10.
    pub gamma: R,
    /// Wall mass per wall disc over the particle mass. Thesis: 5e6.
    pub mass_ratio: R,
}

impl<R: Real> WallParams<R> {
    /// The thesis's walls: speed 1, gamma_w = 10, mass ratio 5e6.
    pub fn thesis() -> Self {
        Self {
            speed: R::ONE,
            gamma: R::from_f64(10.0),
            mass_ratio: R::from_f64(5e6),
        }
    }
}

/// The motion of one wall.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct WallState<R> {
    /// Displacement of the wall in x since the start (not wrapped).
    pub x: R,
    /// Wall velocity u.
    pub u: R,
    /// The wall's acceleration at the previous step (for Adams-Bashforth-2).
    pub a_prev: R,
    /// The x force F_ex of the particles on the wall in the last force computation.
    pub f_ex: R,
}

impl<R: Real> WallState<R> {
    /// One Adams-Bashforth-2 step of the wall (the particles' scheme, thesis (2.39)-(2.40)) with
    /// its acceleration `a` at the step's start (Euler on the `first` step); returns the
    /// displacement.
    #[inline(always)]
    pub(crate) fn ab2_step(&mut self, a: R, first: bool, half_dt: R) -> R {
        if first {
            self.a_prev = a;
        }
        let u_new = self.u + half_dt * (R::from_f64(3.0) * a - self.a_prev);
        let dx = half_dt * (self.u + u_new);
        self.x += dx;
        self.u = u_new;
        self.a_prev = a;
        dx
    }

    /// The velocity-Verlet drift with the predicted velocity: x += dt u + dt^2 a / 2,
    /// u += dt a; returns the displacement.
    #[inline(always)]
    pub(crate) fn vv_drift(&mut self, a: R, dt: R) -> R {
        let dx = dt * self.u + dt * R::HALF * dt * a;
        self.x += dx;
        self.u += dt * a;
        dx
    }

    /// The velocity-Verlet correction u += dt (a_new - a_old) / 2.
    #[inline(always)]
    pub(crate) fn vv_correct(&mut self, a_old: R, a_new: R, dt: R) {
        self.u += dt * R::HALF * (a_new - a_old);
    }
}

/// How the pair loop finds the minimum image of a pair: the one generic seam between the
/// boundaries, so each boundary compiles to its own branch-light loop.
pub trait Images<R: Real>: Copy {
    /// Minimum image of (dx, dy) = x_i - x_j with the relative x velocity dvx of that image.
    fn image(&self, dx: R, dy: R, dvx: R) -> (R, R, R);
    /// A disc moved to (x, y) with x velocity vx, put back into the primary box (x within a
    /// box width of it, y within a box height).
    fn wrap(&self, x: R, y: R, vx: R) -> (R, R, R);
    /// Whether (x, y) lies in the primary box, where [`wrap`](Self::wrap) changes nothing (false
    /// for NaN). The integrators store a move and wrap only outside, the rare case.
    fn inside(&self, x: R, y: R) -> bool;
}

/// Periodic in x only (the wall scenes). Positions are kept in [0, W), so |dx| < W.
#[derive(Clone, Copy, Debug)]
pub struct PeriodicX<R> {
    /// W.
    pub lx: R,
    /// W / 2.
    pub half_lx: R,
}

impl<R: Real> Images<R> for PeriodicX<R> {
    #[inline(always)]
    fn image(&self, mut dx: R, dy: R, dvx: R) -> (R, R, R) {
        if dx > self.half_lx {
            dx -= self.lx;
        } else if dx < -self.half_lx {
            dx += self.lx;
        }
        (dx, dy, dvx)
    }

    #[inline(always)]
    fn wrap(&self, x: R, y: R, vx: R) -> (R, R, R) {
        (wrap(x, self.lx), y, vx)
    }

    #[inline(always)]
    fn inside(&self, x: R, _: R) -> bool {
        x >= R::ZERO && x < self.lx
    }
}

/// Lees-Edwards: periodic in x, and in y with the image above shifted by `offset` in x and
/// moving at `du` (= 2 U/2) in x.
#[derive(Clone, Copy, Debug)]
pub struct LeesEdwards<R> {
    /// W.
    pub lx: R,
    /// W / 2.
    pub half_lx: R,
    /// 1 / W.
    pub inv_lx: R,
    /// Delta.
    pub ly: R,
    /// Delta / 2.
    pub half_ly: R,
    /// x shift of the upper image, in [0, W).
    pub offset: R,
    /// x velocity of the upper image relative to the box.
    pub du: R,
}

impl<R: Real> Images<R> for LeesEdwards<R> {
    #[inline(always)]
    fn image(&self, mut dx: R, mut dy: R, mut dvx: R) -> (R, R, R) {
        if dy > self.half_ly {
            dy -= self.ly;
            dx -= self.offset;
            dvx -= self.du;
        } else if dy < -self.half_ly {
            dy += self.ly;
            dx += self.offset;
            dvx += self.du;
        }
        // The nearest x image: dx - W floor(dx / W + 1/2). Most pairs are within half a box
        // width, where the floor is 0 and dx stays as it is (bit for bit: dx - 0 = dx), so the
        // floor (a libm call) is taken only outside [0, 1).
        let t = dx * self.inv_lx + R::HALF;
        if !(t >= R::ZERO && t < R::ONE) {
            dx -= self.lx * t.floor();
        }
        (dx, dy, dvx)
    }

    #[inline(always)]
    fn wrap(&self, mut x: R, mut y: R, mut vx: R) -> (R, R, R) {
        if y >= self.half_ly {
            y -= self.ly;
            x -= self.offset;
            vx -= self.du;
        } else if y < -self.half_ly {
            y += self.ly;
            x += self.offset;
            vx += self.du;
        }
        (wrap(x, self.lx), y, vx)
    }

    #[inline(always)]
    fn inside(&self, x: R, y: R) -> bool {
        y >= -self.half_ly && y < self.half_ly && x >= R::ZERO && x < self.lx
    }
}

/// Puts x back into [0, lx) after a move of less than lx.
#[inline(always)]
pub(crate) fn wrap<R: Real>(x: R, lx: R) -> R {
    if x >= lx {
        x - lx
    } else if x < R::ZERO {
        x + lx
    } else {
        x
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 10 x 8 Lees-Edwards box whose upper image is shifted by 3 and moves at 2.
    fn seam() -> LeesEdwards<f64> {
        LeesEdwards {
            lx: 10.0,
            half_lx: 5.0,
            inv_lx: 0.1,
            ly: 8.0,
            half_ly: 4.0,
            offset: 3.0,
            du: 2.0,
        }
    }

    #[test]
    fn lees_edwards_image_of_a_pair_across_the_seam() {
        let le = seam();
        // i near the top at x = 1, j near the bottom at x = 9.5: j's upper image sits at
        // x = 12.5 -> 2.5, y + 8.
        let (dx, dy, dvx) = le.image(1.0 - 9.5, 3.9 - (-3.9), 0.0);
        assert!((dy - (-0.2)).abs() < 1e-12);
        assert!((dx - (1.0 - 2.5)).abs() < 1e-12);
        assert_eq!(dvx, -2.0);
    }

    /// The shortcut inside half a box width gives the floor formula's bits everywhere.
    #[test]
    fn lees_edwards_x_image_is_the_floor_formula_bit_for_bit() {
        let le = seam();
        let check = |dx: f64| {
            let (got, _, _) = le.image(dx, 0.0, 0.0);
            let want = dx - le.lx * (dx * le.inv_lx + 0.5).floor();
            assert_eq!(got.to_bits(), want.to_bits(), "dx = {dx:e}");
        };
        for dx in [
            -0.0, 0.0, 1e-300, -1e-300, 5.0, -5.0, 10.0, -10.0, 15.0, -15.0,
        ] {
            check(dx);
        }
        for k in -4000..=4000 {
            let dx = f64::from(k) * 0.00625;
            for dx in [dx, dx.next_up(), dx.next_down()] {
                check(dx);
            }
        }
    }

    /// `inside` is exactly where `wrap` is the identity: the integrators skip `wrap` there.
    #[test]
    fn inside_is_where_wrap_changes_nothing() {
        let le = seam();
        let px = PeriodicX {
            lx: 10.0,
            half_lx: 5.0,
        };
        let edges = [
            -10.5, -4.0, -1e-300, -0.0, 0.0, 1e-300, 3.9, 4.0, 9.99, 10.0, 10.5,
        ];
        let same = |a: (f64, f64, f64), b: (f64, f64, f64)| {
            a.0.to_bits() == b.0.to_bits() && a.1.to_bits() == b.1.to_bits() && a.2 == b.2
        };
        for x in edges {
            for y in edges {
                let v = 0.25;
                assert_eq!(
                    le.inside(x, y),
                    same(le.wrap(x, y, v), (x, y, v)),
                    "LE ({x}, {y})"
                );
                assert_eq!(
                    px.inside(x, y),
                    same(px.wrap(x, y, v), (x, y, v)),
                    "x ({x}, {y})"
                );
            }
        }
        assert!(!le.inside(f64::NAN, 0.0) && !le.inside(0.0, f64::NAN));
        assert!(!px.inside(f64::NAN, 0.0));
    }
}
