//! The walls' part of a step after the pair loop: each wall's F_ex summed from its discs'
//! accumulators, the wall's equation of motion (thesis (4.1), SPEC sec. 3)
//!
//! ```text
//! du/dt = -gamma_w (u - u_w) + F_ex / M_w,   M_w = mass_ratio x m x (discs per wall),
//! ```
//!
//! advanced by the step's scheme, and the wall's discs placed where the wall now is (and, for
//! velocity Verlet, the walls' drift before the pair loop, with their discs placed). The serial
//! step runs it after its pair loop (and drift); the parallel step in the job of the last strip,
//! which holds the wall discs (module [`parallel`](super::parallel)), so that it is not a serial
//! tail of every step. The arithmetic is the same in both, so the results are.
//!
//! Storage (module [`sim`](super::sim)): the lower wall's discs, then the upper wall's, each
//! `per_wall` of them evenly spaced in x, after the free discs.

use super::boundary::{wrap, Images, WallParams, WallState};
use super::integrate::{vv_drift, Discs};
use super::model::Model;
use crate::Real;

/// Velocity Verlet's drift of the first `free` discs of `d` ([`vv_drift`], `coefficients` =
/// (dt, dt/m, dt/I)) and, with `walls`, of the walls, whose discs follow them in `d`; returns
/// the discs' largest squared displacement. The serial drift and the last strip's drift job.
pub(crate) fn drift_with_walls<R: Real, W: Images<R>, M: Model>(
    d: &mut Discs<'_, R>,
    free: usize,
    coefficients: (R, R, R),
    wrap: &W,
    walls: Option<&mut WallPass<R>>,
) -> R {
    let max_d2 = vv_drift::<R, W, M>(d, free, coefficients, wrap);
    if let (Some(p), Some(pos), Some(vel)) = (walls, d.pos.get_mut(free..), d.vel.get_mut(free..)) {
        p.drift(coefficients.0, pos, vel);
    }
    max_d2
}

/// How the walls move after the pair loop.
#[derive(Clone, Copy, Debug)]
pub(crate) enum WallMove<R> {
    /// Not at all: only F_ex is summed (velocity Verlet's first force computation).
    Hold,
    /// One Adams-Bashforth-2 step with the acceleration from this loop's F_ex (Euler on the
    /// `first` step), as the particles.
    AdamsBashforth2 { first: bool, half_dt: R },
    /// Velocity Verlet's correction u += dt (a_new - a_old) / 2, with the drift's `a_old`.
    VerletCorrect { a_old: [R; 2], dt: R },
}

/// The walls' state and what the pass needs of the scene; the pass updates `walls` and
/// reports the largest wall displacement in `moved`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct WallPass<R> {
    pub walls: [WallState<R>; 2],
    pub params: WallParams<R>,
    /// The particle mass m.
    pub particle_mass: R,
    pub per_wall: usize,
    /// Box width W and height Delta.
    pub width: R,
    pub height: R,
    pub motion: WallMove<R>,
    /// Largest |x displacement| of a wall in the pass.
    pub moved: R,
    /// Each wall's acceleration at the start of velocity Verlet's drift ([`drift`](Self::drift)).
    pub a_old: [R; 2],
}

impl<R: Real> WallPass<R> {
    /// The pass over discs `d` whose wall discs start at index `first`: F_ex summed in index
    /// order (the accumulators cleared for the next step), the walls moved, their discs placed.
    pub fn run(&mut self, d: &mut Discs<'_, R>, first: usize, rotation: bool) {
        let nw = self.per_wall;
        for (w, wall) in self.walls.iter_mut().enumerate() {
            let discs = first + w * nw..first + (w + 1) * nw;
            // One pass: the sum in index order from zero, each accumulator cleared after it is read.
            let mut f_ex = R::ZERO;
            if let Some(forces) = d.force.get_mut(discs.clone()) {
                for f in forces {
                    f_ex += f[0];
                    *f = [R::ZERO; 2];
                }
            }
            wall.f_ex = f_ex;
            if let (true, Some(torques)) = (rotation, d.torque.get_mut(discs)) {
                for t in torques {
                    *t = R::ZERO;
                }
            }
        }
        match self.motion {
            WallMove::Hold => return,
            WallMove::AdamsBashforth2 { first, half_dt } => {
                for w in 0..2 {
                    let a = self.acceleration(w, self.walls[w].u);
                    let dx = self.walls[w].ab2_step(a, first, half_dt);
                    self.moved = self.moved.max(dx.abs());
                }
            }
            WallMove::VerletCorrect { a_old, dt } => {
                for (w, a_old) in a_old.into_iter().enumerate() {
                    let a_new = self.acceleration(w, self.walls[w].u);
                    self.walls[w].vv_correct(a_old, a_new, dt);
                }
            }
        }
        let discs = first..first + 2 * nw;
        if let (Some(pos), Some(vel)) = (d.pos.get_mut(discs.clone()), d.vel.get_mut(discs)) {
            place(&self.walls, nw, self.width, self.height, pos, vel);
        }
    }

    /// Velocity Verlet's drift of the walls (x += dt u + dt^2 a / 2, u += dt a, with a from the
    /// last pair loop's F_ex, kept in `a_old`) and their discs `pos`, `vel` placed.
    pub fn drift(&mut self, dt: R, pos: &mut [[R; 2]], vel: &mut [[R; 2]]) {
        for w in 0..2 {
            let a = self.acceleration(w, self.walls[w].u);
            let dx = self.walls[w].vv_drift(a, dt);
            self.moved = self.moved.max(dx.abs());
            self.a_old[w] = a;
        }
        place(
            &self.walls,
            self.per_wall,
            self.width,
            self.height,
            pos,
            vel,
        );
    }

    /// The acceleration (4.1) of wall w (0 lower, 1 upper) at velocity `u` with its F_ex.
    pub fn acceleration(&self, w: usize, u: R) -> R {
        let p = self.params;
        let target = if w == 0 { -p.speed } else { p.speed };
        let mass = p.mass_ratio * self.particle_mass * R::from_u32(self.per_wall as u32);
        -p.gamma * (u - target) + self.walls[w].f_ex / mass
    }
}

/// Puts the `2 per_wall` wall discs `pos`, `vel` where their walls are (evenly spaced from the
/// wall's x displacement, at y = -+Delta/2), with their walls' velocity.
pub(crate) fn place<R: Real>(
    walls: &[WallState<R>; 2],
    per_wall: usize,
    width: R,
    height: R,
    pos: &mut [[R; 2]],
    vel: &mut [[R; 2]],
) {
    if per_wall == 0 {
        return;
    }
    let lx = width;
    let spacing = lx / R::from_u32(per_wall as u32);
    let half = height * R::HALF;
    let discs = pos.chunks_mut(per_wall).zip(vel.chunks_mut(per_wall));
    for ((w, wall), (pos, vel)) in walls.iter().enumerate().zip(discs) {
        let shift = wall.x - lx * (wall.x / lx).floor();
        let y = if w == 0 { -half } else { half };
        // A flat loop over the two slices (no index checks).
        for (k, (p, v)) in pos.iter_mut().zip(vel.iter_mut()).enumerate() {
            *p = [wrap(R::from_u32(k as u32) * spacing + shift, lx), y];
            *v = [wall.u, R::ZERO];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pass(walls: [WallState<f64>; 2], per_wall: usize, motion: WallMove<f64>) -> WallPass<f64> {
        WallPass {
            walls,
            params: WallParams::thesis(),
            particle_mass: 1.0,
            per_wall,
            width: 10.0,
            height: 6.0,
            motion,
            moved: 0.0,
            a_old: [0.0; 2],
        }
    }

    fn wall(x: f64, u: f64) -> WallState<f64> {
        WallState {
            x,
            u,
            ..WallState::default()
        }
    }

    #[test]
    fn wall_discs_are_evenly_spaced_from_the_wall_and_wrapped_into_the_box() {
        // W = 10, 4 discs per wall: spacing 2.5; the lower wall at x = -2.5, the upper at 13.
        let walls = [wall(-2.5, -1.0), wall(13.0, 1.0)];
        let (mut pos, mut vel) = ([[9.0; 2]; 8], [[9.0; 2]; 8]);
        place(&walls, 4, 10.0, 6.0, &mut pos, &mut vel);
        let x = pos.map(|p| p[0]);
        // (x_wall + k W / n) mod W, in storage order k = 0..n
        assert_eq!(x, [7.5, 0.0, 2.5, 5.0, 3.0, 5.5, 8.0, 0.5]);
        assert!(pos[..4].iter().all(|p| p[1] == -3.0) && pos[4..].iter().all(|p| p[1] == 3.0));
        assert!(vel[..4].iter().all(|v| *v == [-1.0, 0.0]));
        assert!(vel[4..].iter().all(|v| *v == [1.0, 0.0]));
    }

    #[test]
    fn the_pass_sums_each_walls_force_and_clears_the_accumulators() {
        const N: usize = 2 + 2 * 3;
        let mut force: [[f64; 2]; N] = core::array::from_fn(|k| [k as f64, 1.0]);
        let (mut pos, mut vel, mut prev) = ([[0.0; 2]; N], [[0.0; 2]; N], [[0.0; 2]; N]);
        let (mut spin, mut torque, mut torque_prev) = ([0.0; N], [5.0; N], [0.0; N]);
        let mut d = Discs {
            pos: &mut pos,
            vel: &mut vel,
            force: &mut force,
            force_prev: &mut prev,
            spin: &mut spin,
            torque: &mut torque,
            torque_prev: &mut torque_prev,
        };
        let start = [wall(1.0, -1.0), wall(2.0, 1.0)];
        let mut p = pass(start, 3, WallMove::Hold);
        p.run(&mut d, 2, true);
        // discs 2, 3, 4 are the lower wall's, 5, 6, 7 the upper's
        assert_eq!([p.walls[0].f_ex, p.walls[1].f_ex], [9.0, 18.0]);
        assert!(force[2..].iter().all(|f| *f == [0.0; 2]) && torque[2..].iter().all(|&t| t == 0.0));
        assert_eq!(
            force[..2],
            [[0.0, 1.0], [1.0, 1.0]],
            "the free discs are not touched"
        );
        assert_eq!(
            (p.walls[0].x, p.walls[1].x),
            (1.0, 2.0),
            "Hold does not move the walls"
        );
    }

    #[test]
    fn a_wall_at_its_terminal_speed_without_force_moves_uniformly() {
        // (4.1) with u = u_w and F_ex = 0: du/dt = 0, so each step moves the wall by dt u_w.
        let speed = WallParams::<f64>::thesis().speed;
        let dt = 0.125;
        let motion = WallMove::AdamsBashforth2 {
            first: true,
            half_dt: dt / 2.0,
        };
        let mut p = pass([wall(0.0, -speed), wall(0.0, speed)], 1, motion);
        let (mut pos, mut vel) = ([[0.0; 2]; 2], [[0.0; 2]; 2]);
        let (mut force, mut prev) = ([[0.0; 2]; 2], [[0.0; 2]; 2]);
        let mut d = Discs {
            pos: &mut pos,
            vel: &mut vel,
            force: &mut force,
            force_prev: &mut prev,
            spin: &mut [],
            torque: &mut [],
            torque_prev: &mut [],
        };
        for step in 1..=4 {
            p.run(&mut d, 0, false);
            p.motion = WallMove::AdamsBashforth2 {
                first: false,
                half_dt: dt / 2.0,
            };
            let t = step as f64 * dt;
            assert_eq!((p.walls[0].x, p.walls[1].x), (-speed * t, speed * t));
            assert_eq!((p.walls[0].u, p.walls[1].u), (-speed, speed));
        }
        assert_eq!(p.moved, dt * speed);
        // the discs follow: x = wall.x mod W
        assert_eq!(pos, [[10.0 - 0.5, -3.0], [0.5, 3.0]]);
    }
}
