//! A two-body collision measured with the real DEM pipeline.
//!
//! Two free discs in a doubly periodic box (Lees-Edwards at zero speed, side [`BOX`], centred at
//! (W/2, 0)) are set on
//! straight-line courses that touch a chosen fraction of a step after a few free steps, and the
//! ordinary [`Sim::step`] (the contact law, neighbour list and integrator the shear cell uses, no
//! special path) runs until the first step without contact. Before the touch and after that step
//! no force acts, so the velocities read there are exactly the pre- and post-collision ones.
//!
//! ## The impact
//!
//! At first touch the line of centres is n_0 = (1, 0) (disc 1 to disc 0) and the contact-point
//! relative velocity G = (G_n, G_t) in the frame (n_0, t_0 = (0, 1)) is given by its magnitude
//! |G| = `speed` and cot(gamma) = |G_n|/|G_t| (3.11), with G_n < 0 (approach) and G_t > 0. The
//! translational relative velocity is then dv = (G_n, G_t + (sigma/2)(w_0 + w_1)) for the given
//! spins, split equally between the discs (centre of mass at rest).
//!
//! ## The collision frame
//!
//! During the contact the line of centres turns, by about G_t t_c / sigma (0.03 rad at
//! |G| = 1 near the crossover): "the" normal of (3.1) is not unique. granshear measures each
//! velocity in the contact law's own frame at that instant: the pre-collision G in the frame of
//! first touch (n_0, t_0), the post-collision G' in the frame at separation (n_1, t_1), with n_1
//! the line of centres when the overlap closes (found by back-extrapolating the free flight after
//! the last step to |d| = sigma). This is the co-rotating frame in which the contact law, and the
//! oscillators of [`normal`](super::normal) and [`tangential`](super::tangential), are written,
//! and the one in which a frictionless collision has beta = -1 exactly at any speed (a central
//! force conserves the pair's angular momentum d x g, and |d| = sigma at both ends):
//!
//! ```text
//! e = -G'_n(n_1) / G_n(n_0),     beta = -G'_t(t_1) / G_t(t_0)
//! ```
//!
//! The literal fixed-frame reading (both velocities projected on n_0) is reported beside it
//! ([`Outcome::e_fixed`], [`Outcome::beta_fixed`]); the two differ by the turn angle theta:
//! beta_fixed - beta ~ theta e cot(gamma) and e_fixed - e ~ -theta beta / cot(gamma), both
//! proportional to the impact speed (theta is), so at small speed the frame does not matter.
//!
//! ## Slip
//!
//! The pipeline does not expose per-contact slip, so the experiment re-evaluates the same pure
//! contact law ([`ContactLaw::force`]) on the state each force evaluation sees (the state before an
//! Adams-Bashforth-2 step; for velocity Verlet the drifted position with the predicted velocity
//! v + dt F/m, rebuilt bit for bit), carrying its own copy of the tangential history. Its
//! touching/not-touching verdict is checked against the step's report every step
//! ([`ExperimentError::ShadowMismatch`] otherwise). A step counts as sliding when the Coulomb cap
//! is active with a non-zero normal force (a repulsive law at zero force also "caps" a zero
//! tangential force, which is no slip).

use crate::dem::contact::{ContactLaw, LinearSpringDashpot, PairKinematics};
use crate::dem::{Boundary, Capacity, Integrator, Model, Scene, SetupError, Sim, StepError};
use crate::Real;

use super::normal::{reduced_mass, EndOfContact, NormalRestitution, RestitutionError};
use super::tangential::{inertia_factor, TangentialRestitution};

/// Side of the periodic box the two discs collide in (in diameters of 1; scaled with sigma).
pub const BOX: f64 = 10.0;
/// Free steps before the touch (plus the impact's phase).
pub const LEAD_STEPS: u32 = 3;

/// What defines a collision experiment besides the impact: the contact law `L` (the thesis's
/// linear spring-dashpot unless named) and its parameters, the disc's mass and inertia, the
/// integrator and the step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CollisionSetup<R: Real, L: ContactLaw<R> = LinearSpringDashpot<R>> {
    /// The contact law's parameters.
    pub contact: L::Params,
    /// Mass of each disc (> 0).
    pub mass: R,
    /// Moment of inertia of each disc (> 0); m sigma^2/8 for a disc, m sigma^2/10 for the
    /// sphere-like inertia of the thesis's (3.31).
    pub inertia: R,
    /// The integrator.
    pub integrator: Integrator,
    /// The time step (below t_c/10, as for any scene).
    pub dt: R,
    /// Steps after which an unfinished collision is an error.
    pub max_steps: u32,
}

impl<R: Real> CollisionSetup<R> {
    /// The thesis's contact law and disc with `steps_per_contact` steps per t_c.
    pub fn thesis(integrator: Integrator, steps_per_contact: R) -> Self {
        let mut scene = Scene::thesis();
        scene.integrator = integrator;
        scene.dt = scene.contact_time() / steps_per_contact;
        Self::from_scene(&scene)
    }

    /// The analytic normal restitution for this setup's force law (its end criterion).
    pub fn normal_theory(&self) -> Result<NormalRestitution<R>, RestitutionError> {
        let c = &self.contact;
        NormalRestitution::new(
            c.k_n,
            c.eta_n,
            reduced_mass(self.mass, self.mass),
            EndOfContact::of(c.normal_force),
        )
    }

    /// The analytic tangential restitution (beta_0, Walton's slope, gamma_0).
    pub fn tangential_theory(&self) -> Result<TangentialRestitution<R>, RestitutionError> {
        let c = &self.contact;
        let n = self.normal_theory()?;
        TangentialRestitution::new(
            c.k_t,
            c.eta_t,
            c.mu,
            reduced_mass(self.mass, self.mass),
            inertia_factor(self.mass, c.diameter, self.inertia),
            &n,
        )
    }
}

impl<R: Real, L: ContactLaw<R>> CollisionSetup<R, L> {
    /// The contact law, mass, inertia, integrator and dt of a scene (the shear cell's, say).
    pub fn from_scene(scene: &Scene<R, L>) -> Self {
        let mut s = Self {
            contact: scene.contact,
            mass: scene.mass,
            inertia: scene.inertia,
            integrator: scene.integrator,
            dt: scene.dt,
            max_steps: 0,
        };
        s.max_steps = s.default_max_steps();
        s
    }

    /// Sets dt to t_c / `steps_per_contact` (t_c of [`Scene::contact_time`]) and resets
    /// `max_steps` to its default.
    pub fn with_steps_per_contact(mut self, steps_per_contact: R) -> Self {
        self.dt = self.scene().contact_time() / steps_per_contact;
        self.max_steps = self.default_max_steps();
        self
    }

    /// 100 contact times' worth of steps, and at least 1,000.
    fn default_max_steps(&self) -> u32 {
        let n = (R::from_f64(100.0) * self.scene().contact_time() / self.dt).to_f64();
        if n.is_finite() && n > 1000.0 {
            n.min(4e9) as u32
        } else {
            1000
        }
    }

    /// The two-disc scene the experiment runs.
    pub fn scene(&self) -> Scene<R, L> {
        let mut s = Scene::with_contact(self.contact);
        let sigma = L::diameter(&self.contact);
        let side = R::from_f64(BOX) * sigma;
        s.mass = self.mass;
        s.inertia = self.inertia;
        s.particles = 2;
        s.width = side;
        s.height = side;
        s.boundary = Boundary::LeesEdwards { speed: R::ZERO };
        s.integrator = self.integrator;
        s.dt = self.dt;
        s.skin = R::from_f64(0.4) * sigma;
        s
    }

    /// The capacity the caller sizes the storage with (`capacity().storage::<M>()`).
    pub fn capacity() -> Capacity {
        Capacity::new(2, 4, 64)
    }
}

/// The impact: contact-point relative velocity at first touch, and spins.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Impact<R> {
    /// |G|, the contact-point relative speed (> 0).
    pub speed: R,
    /// cot(gamma) = |G_n|/|G_t| (> 0, finite): large is head-on, small is grazing.
    pub cot_gamma: R,
    /// Spins of discs 0 and 1 before the collision.
    pub spins: [R; 2],
    /// When in a step the touch happens, as a fraction in [0, 1). Avoid 0: a touch exactly on
    /// a step leaves the overlap at zero there, which the contact law counts as no contact,
    /// and its end-of-contact weighting then misses half a step of dashpot (an O(dt) error in
    /// e, 1e-3 at t_c/100; a DEM-core boundary case, see docs/restitution.md).
    pub phase: R,
}

impl<R: Real> Impact<R> {
    /// An impact of speed `speed` at `cot_gamma`, no spin, touching a quarter of a step in.
    pub fn new(speed: R, cot_gamma: R) -> Self {
        Self {
            speed,
            cot_gamma,
            spins: [R::ZERO; 2],
            phase: R::from_f64(0.25),
        }
    }
}

/// What a collision did.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Outcome<R> {
    /// Normal restitution in the co-rotating contact frame (module docs).
    pub e: R,
    /// Tangential restitution in the co-rotating contact frame.
    pub beta: R,
    /// Normal restitution with both velocities on the first-touch normal n_0.
    pub e_fixed: R,
    /// Tangential restitution with both velocities on the first-touch tangent t_0.
    pub beta_fixed: R,
    /// The angle the line of centres turned from touch to separation (radians, positive
    /// counter-clockwise).
    pub turn: R,
    /// Time from first touch to the overlap closing.
    pub duration: R,
    /// Steps whose force evaluation had the discs touching.
    pub contact_steps: u32,
    /// Of those, steps in which the contact slid (Coulomb cap active at non-zero normal force).
    pub sliding_steps: u32,
    /// Time from first touch of the first and of the last sliding force evaluation, if any.
    pub sliding_span: Option<(R, R)>,
}

impl<R: Real> Outcome<R> {
    /// Whether the contact slid at all.
    pub fn slid(&self) -> bool {
        self.sliding_steps > 0
    }

    /// The fraction of the contact's force evaluations that slid, in [0, 1].
    pub fn sliding_fraction(&self) -> R {
        if self.contact_steps == 0 {
            R::ZERO
        } else {
            R::from_u32(self.sliding_steps) / R::from_u32(self.contact_steps)
        }
    }
}

/// Why an experiment failed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum ExperimentError {
    /// The scene is invalid (a parameter, or dt above t_c/10).
    Setup(SetupError),
    /// A step failed.
    Step(StepError),
    /// The impact's speed, cot(gamma), spins or phase is out of range (named).
    Impact(&'static str),
    /// The discs were still in contact after `max_steps` steps (a critically or overdamped
    /// linear law never lets them go; a strongly overdamped repulsive one lets them coast apart
    /// over eta_n/k_n after the force vanishes, which can exceed the default limit).
    DidNotSeparate {
        /// The step limit.
        steps: u32,
    },
    /// The discs never touched (cannot happen for a valid impact; reported, not assumed).
    NoContact,
    /// The experiment's replay of the contact law disagreed with the pipeline about whether
    /// the discs touch (a bug: please report it).
    ShadowMismatch {
        /// The step.
        step: u32,
    },
}

impl From<SetupError> for ExperimentError {
    fn from(e: SetupError) -> Self {
        Self::Setup(e)
    }
}

impl From<StepError> for ExperimentError {
    fn from(e: StepError) -> Self {
        Self::Step(e)
    }
}

impl core::fmt::Display for ExperimentError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            Self::Setup(e) => write!(f, "collision setup: {e}"),
            Self::Step(e) => write!(f, "collision step: {e}"),
            Self::Impact(what) => write!(f, "impact: {what}"),
            Self::DidNotSeparate { steps } => write!(
                f,
                "the discs were still in contact after {steps} steps (a critically or overdamped linear law never separates; \
                 a strongly overdamped repulsive one coasts apart slowly, for eta_n/k_n: raise max_steps)"
            ),
            Self::NoContact => write!(f, "the discs never touched"),
            Self::ShadowMismatch { step } => write!(
                f,
                "internal: the slip replay disagreed with the pipeline at step {step}"
            ),
        }
    }
}

/// The state one force evaluation sees: positions, velocities, spins of both discs.
#[derive(Clone, Copy, Default)]
struct Pair<R> {
    x: [R; 2],
    y: [R; 2],
    vx: [R; 2],
    vy: [R; 2],
    w: [R; 2],
}

impl<R: Real> Pair<R> {
    /// Discs 0 and 1 by identity (the kernel may store them either way round).
    fn read<M: Model, L: ContactLaw<R>>(sim: &Sim<'_, R, M, L>) -> Self {
        let p = sim.particles();
        let (a, b) = if p.id.first() == Some(&0) {
            (0, 1)
        } else {
            (1, 0)
        };
        let w = if M::ROTATION {
            [p.spin[a], p.spin[b]]
        } else {
            [R::ZERO; 2]
        };
        Self {
            x: [p.pos[a][0], p.pos[b][0]],
            y: [p.pos[a][1], p.pos[b][1]],
            vx: [p.vel[a][0], p.vel[b][0]],
            vy: [p.vel[a][1], p.vel[b][1]],
            w,
        }
    }

    fn kinematics(&self) -> PairKinematics<R> {
        PairKinematics {
            dx: self.x[0] - self.x[1],
            dy: self.y[0] - self.y[1],
            dvx: self.vx[0] - self.vx[1],
            dvy: self.vy[0] - self.vy[1],
            spin_sum: self.w[0] + self.w[1],
        }
    }
}

/// The replay of the contact law that detects slip (module docs).
struct Shadow<R> {
    u_t: R,
    /// Force (x, y) and torque on disc 0 from the last evaluation (velocity Verlet's
    /// prediction needs it; disc 1 feels -f and the same torque).
    f: [R; 3],
}

impl<R: Real> Shadow<R> {
    /// Evaluates the law on `p`; returns (touching, sliding).
    fn eval<M: Model, L: ContactLaw<R>>(&mut self, law: &L, p: &Pair<R>, dt: R) -> (bool, bool) {
        match law.force::<M>(&p.kinematics(), self.u_t, dt) {
            Some(c) => {
                self.u_t = c.u_t;
                self.f = [c.fx, c.fy, c.torque];
                (true, c.sliding && c.f_n != R::ZERO)
            }
            None => {
                self.u_t = R::ZERO;
                self.f = [R::ZERO; 3];
                (false, false)
            }
        }
    }
}

/// Runs one collision of `setup` and `impact` through [`Sim`] in the caller's storage (sized by
/// [`CollisionSetup::capacity`]`.storage::<M>()`), and measures it (module docs).
///
/// ```
/// use granshear_kernel::collision::experiment::{collide, CollisionSetup, Impact};
/// use granshear_kernel::dem::{Frictional, Integrator};
/// let setup = CollisionSetup::<f64>::thesis(Integrator::AdamsBashforth2, 200.0);
/// let size = CollisionSetup::<f64>::capacity().storage::<Frictional>();
/// let (mut reals, mut indices) = (vec![0.0; size.reals], vec![0u32; size.indices]);
/// let out = collide::<f64, Frictional>(&setup, &Impact::new(0.1, 0.3), &mut reals, &mut indices)
///     .unwrap();
/// // Grazing: slides throughout, on Walton's line -1 + mu (1 + e) A cot(gamma).
/// assert!(out.slid() && (out.beta - (-1.0 + 1.1344 * 0.3)).abs() < 5e-3);
/// ```
pub fn collide<R: Real, M: Model>(
    setup: &CollisionSetup<R, impl ContactLaw<R>>,
    impact: &Impact<R>,
    reals: &mut [R],
    indices: &mut [u32],
) -> Result<Outcome<R>, ExperimentError> {
    run::<R, M, _>(setup, impact, reals, indices)
}

/// [`collide`] with the law named.
fn run<R: Real, M: Model, L: ContactLaw<R>>(
    setup: &CollisionSetup<R, L>,
    impact: &Impact<R>,
    reals: &mut [R],
    indices: &mut [u32],
) -> Result<Outcome<R>, ExperimentError> {
    let scene = setup.scene();
    let law = scene.validate()?;
    let (speed, cot) = (impact.speed, impact.cot_gamma);
    if !(speed.is_finite() && speed > R::ZERO) {
        return Err(ExperimentError::Impact("speed must be a positive number"));
    }
    if !(cot.is_finite() && cot > R::ZERO) {
        return Err(ExperimentError::Impact(
            "cot(gamma) must be a positive finite number",
        ));
    }
    if !(impact.spins[0].is_finite() && impact.spins[1].is_finite()) {
        return Err(ExperimentError::Impact("spins must be finite"));
    }
    if !(impact.phase >= R::ZERO && impact.phase < R::ONE) {
        return Err(ExperimentError::Impact("phase must lie in [0, 1)"));
    }
    let sigma = L::diameter(&setup.contact);
    let half_d = sigma * R::HALF;
    let spin_sum = if M::ROTATION {
        impact.spins[0] + impact.spins[1]
    } else {
        R::ZERO
    };
    let norm = R::ONE.hypot(cot);
    let g_n = -speed * (cot / norm);
    let g_t = speed / norm;
    if !(g_t > R::ZERO && g_n < R::ZERO) {
        return Err(ExperimentError::Impact(
            "cot(gamma) is too extreme for the float type",
        ));
    }
    // Touch geometry: disc 0 right of disc 1 at the box centre; straight lines back to t = 0.
    let (dvx, dvy) = (g_n, g_t + half_d * spin_sum);
    let t_touch = (R::from_u32(LEAD_STEPS) + impact.phase) * setup.dt;
    // x is periodic on [0, W), y on [-H/2, H/2): the centre is (W/2, 0).
    let c = scene.width * R::HALF;
    let v = [
        (dvx * R::HALF, dvy * R::HALF),
        (-dvx * R::HALF, -dvy * R::HALF),
    ];
    let at_touch = [(c + half_d, R::ZERO), (c - half_d, R::ZERO)];

    let cap = CollisionSetup::<R>::capacity();
    let mut sim = Sim::<R, M, L>::new(&scene, &cap, reals, indices)?;
    for k in 0..2 {
        let pos = (
            at_touch[k].0 - v[k].0 * t_touch,
            at_touch[k].1 - v[k].1 * t_touch,
        );
        sim.set_particle(k, pos, v[k], impact.spins[k]);
    }

    let dt = setup.dt;
    let dt_over_m = dt / setup.mass;
    let dt_over_i = dt / setup.inertia;
    let mut shadow = Shadow {
        u_t: R::ZERO,
        f: [R::ZERO; 3],
    };
    let (mut contact_steps, mut sliding_steps) = (0u32, 0u32);
    let mut sliding_span: Option<(R, R)> = None;
    let mut touched = false;
    let mut finished = false;
    let mut steps = 0u32;
    while steps < setup.max_steps {
        let before = Pair::read(&sim);
        let report = sim.step()?;
        steps += 1;
        // The state the step's (last) force evaluation saw, and when.
        let (seen, when) = match setup.integrator {
            Integrator::AdamsBashforth2 => (before, R::from_u32(steps - 1) * dt),
            Integrator::VelocityVerlet => {
                let mut p = Pair::read(&sim);
                for k in 0..2 {
                    let sign = if k == 0 { R::ONE } else { -R::ONE };
                    p.vx[k] = before.vx[k] + dt_over_m * (sign * shadow.f[0]);
                    p.vy[k] = before.vy[k] + dt_over_m * (sign * shadow.f[1]);
                    if M::ROTATION {
                        p.w[k] = before.w[k] + dt_over_i * shadow.f[2];
                    }
                }
                (p, R::from_u32(steps) * dt)
            }
        };
        let (touching, sliding) = shadow.eval::<M, L>(&law, &seen, dt);
        if touching != (report.contacts > 0) {
            return Err(ExperimentError::ShadowMismatch { step: steps });
        }
        if touching {
            touched = true;
            contact_steps += 1;
            if sliding {
                sliding_steps += 1;
                let t = when - t_touch;
                sliding_span = Some(match sliding_span {
                    None => (t, t),
                    Some((first, _)) => (first, t),
                });
            }
        } else if touched {
            finished = true;
            break;
        }
    }
    if !touched {
        return Err(ExperimentError::NoContact);
    }
    if !finished {
        return Err(ExperimentError::DidNotSeparate {
            steps: setup.max_steps,
        });
    }

    // After the first contact-free step no force acts (module docs): these are the final values.
    let p = Pair::read(&sim);
    let k = p.kinematics();
    let spin_after = k.spin_sum;
    // Back to the instant the overlap closed: |d - g tau| = sigma, smaller root tau >= 0.
    let (dx, dy, gx, gy) = (k.dx, k.dy, k.dvx, k.dvy);
    let g2 = gx * gx + gy * gy;
    let dg = dx * gx + dy * gy;
    let excess = dx * dx + dy * dy - sigma * sigma;
    let tau = if g2 > R::ZERO {
        let disc = (dg * dg - g2 * excess).max(R::ZERO);
        ((dg - disc.sqrt()) / g2).max(R::ZERO)
    } else {
        R::ZERO
    };
    let (sx, sy) = (dx - gx * tau, dy - gy * tau);
    let r = sx.hypot(sy);
    let (n1x, n1y) = (sx / r, sy / r);
    let (t1x, t1y) = (-n1y, n1x);
    let post_n = gx * n1x + gy * n1y;
    let post_t = gx * t1x + gy * t1y - half_d * spin_after;
    // First-touch frame: n_0 = (1, 0), t_0 = (0, 1).
    let post_n_fixed = gx;
    let post_t_fixed = gy - half_d * spin_after;
    let now = R::from_u32(steps) * dt;
    Ok(Outcome {
        e: -post_n / g_n,
        beta: -post_t / g_t,
        e_fixed: -post_n_fixed / g_n,
        beta_fixed: -post_t_fixed / g_t,
        turn: n1y.atan2(n1x),
        duration: now - tau - t_touch,
        contact_steps,
        sliding_steps,
        sliding_span,
    })
}
