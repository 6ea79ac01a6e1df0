//! The physical checks of a resumed state ([`Sim::resume`]): what the hot loops assume of the
//! numbers, beyond the indices.
//!
//! - every free disc finite and inside the box: 0 <= x <= W (positions are wrapped into
//!   [0, W); the bound is closed for the rounding of x + W), and -Delta/2 < y < Delta/2 between
//!   walls ([`Sim::step`]'s escape check), -Delta/2 <= y <= Delta/2 with Lees-Edwards;
//! - speeds below the step's resolution: |v| dt <= sigma / 2 and |omega| dt <= 1 (a disc
//!   moving half a diameter per step, or its rim by half a diameter, passes through contacts
//!   without resolving them: no state a run of this scene reaches is that fast), the walls
//!   too;
//! - the previous forces, torques and tangential histories finite, and the clock finite
//!   (time >= 0, the seam offset in [0, W], the displacement bounds >= 0).

use super::*;

impl<R: Real, M: Model, L: ContactLaw<R>> Sim<'_, R, M, L> {
    /// The checks of the module doc.
    pub(super) fn check_physical(&self) -> Result<(), SetupError> {
        let bad = |what| Err(SetupError::BadCheckpoint { what });
        let s = &self.scene;
        let (half, width) = (s.height * R::HALF, s.width);
        let walls = matches!(s.boundary, Boundary::Walls(_));
        let v_max = s.diameter() * R::HALF / s.dt;
        let spin_max = R::ONE / s.dt;
        let f = self.free;
        let d = &self.b.discs;
        for (&[x, y], &[vx, vy]) in d.pos[..f].iter().zip(&d.vel[..f]) {
            let inside_y = if walls {
                y > -half && y < half
            } else {
                y >= -half && y <= half
            };
            if !(x >= R::ZERO && x <= width && inside_y) {
                return bad("a disc is outside the box (or not finite)");
            }
            if !(vx * vx + vy * vy <= v_max * v_max) {
                return bad("a disc moves more than half a diameter per step (or is not finite)");
            }
        }
        if !d.spin[..].iter().take(f).all(|w| w.abs() <= spin_max) {
            return bad("a disc spins by more than a radian per step (or is not finite)");
        }
        let n = self.n;
        let finite2 = |a: &[[R; 2]]| {
            a.iter()
                .take(n)
                .all(|p| p[0].is_finite() && p[1].is_finite())
        };
        let finite = |a: &[R]| a.iter().all(|v| v.is_finite());
        if !(finite2(&d.pos[..]) && finite2(&d.vel[..]) && finite2(&d.force_prev[..])) {
            return bad("a wall disc or a previous force is not finite");
        }
        if !(finite(&d.torque_prev[..])
            && finite(&self.b.history[0][..])
            && finite(&self.b.history[1][..]))
        {
            return bad("a previous torque or a tangential history is not finite");
        }
        let c = &self.clock;
        let wall_ok = c.walls.iter().all(|w| {
            w.x.is_finite() && w.a_prev.is_finite() && w.f_ex.is_finite() && w.u.abs() <= v_max
        });
        if !(c.time >= R::ZERO && c.time.is_finite() && wall_ok) {
            return bad("the clock's time or a wall's state is not finite (or a wall is too fast)");
        }
        let seam_ok = c.seam_offset >= R::ZERO && c.seam_offset <= width;
        let bound = |x: R| x >= R::ZERO && x.is_finite();
        if !(seam_ok && bound(c.displacement) && bound(c.seam_drift)) {
            return bad("the seam offset or a displacement bound is out of range");
        }
        Ok(())
    }
}
