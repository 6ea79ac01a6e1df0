//! Resuming from a checkpoint ([`Sim::resume`]) and its validation: the indices the hot loops
//! rely on (the module doc of [`super`]), and the physical checks, what the hot loops assume of
//! the numbers beyond the indices:
//!
//! - every free disc finite and inside the box: 0 <= x <= W (positions are wrapped into
//!   [0, W); the bound is closed for the rounding of x + W), and -Delta/2 < y < Delta/2 between
//!   walls ([`Sim::step`]'s escape check), -Delta/2 <= y <= Delta/2 with Lees-Edwards;
//! - speeds below the step's resolution: |v| dt <= sigma / 2 and |omega| dt <= 1 (a disc
//!   moving half a diameter per step, or its rim by half a diameter, passes through contacts
//!   without resolving them: no state a run of this scene reaches is that fast), the walls
//!   too;
//! - the previous forces, torques and tangential histories finite, and the previous force and
//!   torque of each free disc within the same resolution: |F| dt^2 / m <= sigma / 2 and
//!   |tau| dt^2 / I <= 1 (the Adams-Bashforth step extrapolates from them: a larger one would on
//!   its own move the disc half a diameter, or turn it a radian, in one step; a contact's force
//!   k_n delta with delta << sigma stays far below), and the clock finite (time >= 0, the seam
//!   offset in [0, W], the displacement bounds >= 0).

use super::*;

impl<'a, R: Real, M: Model, L: ContactLaw<R>> Sim<'a, R, M, L> {
    /// Continues a simulation from a checkpoint: `reals` and `indices` hold the buffers of a
    /// `Sim` of the same scene, capacity and model (saved between steps, after that `Sim` was
    /// dropped: module [`storage`](crate::dem::storage)) and `clock` its [`Clock`]. The run then continues bit-identically: the buffers hold every disc, the
    /// neighbour lists with their tangential histories and the previous forces the integrator
    /// needs.
    pub fn resume(
        scene: &Scene<R, L>,
        cap: &Capacity,
        reals: &'a mut [R],
        indices: &'a mut [u32],
        clock: Clock<R>,
    ) -> Result<Self, SetupError> {
        let (law, grid) = Self::check(scene, cap)?;
        let b = Buffers::carve::<M>(cap, reals, indices)?;
        let mut sim = Self::assemble(scene, law, b, grid, cap, clock);
        sim.check_resumed()?;
        Ok(sim)
    }

    /// The checks of [`resume`](Self::resume): everything the hot loops index with must be in
    /// range (the identities a permutation, the current neighbour list well formed: rows
    /// increasing and within the capacity, every entry (i, j) with i < j < n, no two wall
    /// discs, at most the capacity per row), and the physical state (`validate`'s module doc:
    /// finite, inside the box, below the speed bound). The rows' entry owners are derived data
    /// and are rebuilt here rather than trusted.
    fn check_resumed(&mut self) -> Result<(), SetupError> {
        let bad = |what| Err(SetupError::BadCheckpoint { what });
        let (n, free) = (self.n, self.free);
        if self.clock.list > 1 {
            return bad("the clock's current list is neither 0 nor 1");
        }
        // Identities: a permutation of 0..free. `cell_of` holds the last rebuild's order
        // (values < n); each identity is marked in its top bit, which is cleared again, so the
        // state is left exactly as saved and a run resumed at any step stays bit-identical.
        const MARK: u32 = 1 << 31;
        let seen = &mut self.b.cell_of[..free];
        if seen.iter().any(|&c| c & MARK != 0) {
            return bad("the rebuild order holds values beyond any disc index");
        }
        let mut permutation = true;
        for &id in &self.b.id[..free] {
            match seen.get_mut(id as usize) {
                Some(s) if *s & MARK == 0 => *s |= MARK,
                _ => {
                    permutation = false;
                    break;
                }
            }
        }
        for s in seen.iter_mut() {
            *s &= !MARK;
        }
        if !permutation {
            return bad("the disc identities are not a permutation of the particles");
        }
        self.check_physical()?;
        if !self.clock.list_valid {
            return Ok(());
        }
        let l = self.clock.list as usize;
        let (start, partner) = (&self.b.row_start[l][..=n], &self.b.partner[l]);
        if start[0] != 0 || start[n] as usize > partner.len() {
            return bad("the neighbour list's rows lie outside its storage");
        }
        for (i, row) in start.windows(2).enumerate() {
            let (a, z) = (row[0] as usize, row[1] as usize);
            if z < a || z - a > self.per_row {
                return bad("a neighbour-list row is decreasing or longer than the capacity");
            }
            for &j in &partner[a..z] {
                let j = j as usize;
                if j <= i || j >= n || (i >= free && j >= free) {
                    return bad("a neighbour-list entry is not a pair (i, j) with i < j < n");
                }
            }
        }
        fill_owners(start, self.b.owner);
        Ok(())
    }

    /// The physical checks of the module doc.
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
        let dt2 = s.dt * s.dt;
        let (f_max, t_max) = (s.diameter() * R::HALF * s.mass / dt2, s.inertia / dt2);
        let force_ok = d.force_prev[..]
            .iter()
            .take(f)
            .all(|p| p[0] * p[0] + p[1] * p[1] <= f_max * f_max);
        let torque_ok = d.torque_prev[..].iter().take(f).all(|t| t.abs() <= t_max);
        if !(force_ok && torque_ok) {
            return bad("a disc's previous force or torque would move it more than half a diameter, or turn it more than a radian, in one step");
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
