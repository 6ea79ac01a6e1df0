//! Caller-provided storage: capacities, the sizes they need, and carving two flat buffers (one
//! of reals, one of indices) into the simulation's structure-of-arrays.
//!
//! The kernel never allocates. A host sizes the buffers from a [`Capacity`] with
//! [`Capacity::storage`] (a 5,000-disc shear cell, say) and allocates them; an embedded caller
//! uses two static arrays (a 64-disc scene). Models without rotation get zero-length spin,
//! torque and history arrays.
//!
//! A running simulation may hold its force and previous-force arrays (and its torque arrays) in
//! each other's places; dropping the [`Sim`](super::Sim) puts them back. A host that saves the
//! buffers (a checkpoint for [`Sim::resume`](super::Sim::resume)) does so after the `Sim` that
//! borrowed them is dropped, which the borrow checker enforces.

use super::integrate::Discs;
use super::model::Model;
use crate::Real;

/// Fixed capacities of a simulation. Exceeding any of them is a [`CapacityError`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Capacity {
    /// Discs, free particles and wall discs together.
    pub particles: usize,
    /// Neighbour-list entries per particle: pairs within the cutoff sigma + skin that a
    /// particle's row can hold. Every contact is such a pair (its tangential history lives in
    /// the entry), so this bounds a particle's contacts too.
    pub neighbours: usize,
    /// Cells of the cell list.
    pub cells: usize,
}

/// How many reals and indices a [`Capacity`] needs for a model.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StorageSize {
    /// Length of the real buffer.
    pub reals: usize,
    /// Length of the index buffer.
    pub indices: usize,
}

/// Per-particle reals of every model: position, velocity, force and previous force (2 each).
const TRANSLATIONAL_ARRAYS: usize = 8;
/// Per-particle real arrays of rotating models: spin, torque, previous torque.
const ROTATIONAL_ARRAYS: usize = 3;

impl Capacity {
    /// A capacity of `particles` discs, `neighbours` list entries per disc and `cells` cells.
    pub const fn new(particles: usize, neighbours: usize, cells: usize) -> Self {
        Self {
            particles,
            neighbours,
            cells,
        }
    }

    /// Neighbour-list entries in all (one list; the rebuild keeps two for the history hand-over).
    pub const fn pairs(&self) -> usize {
        self.particles.saturating_mul(self.neighbours)
    }

    /// The buffer sizes this capacity needs for model `M`. A `const fn`, so an embedded caller
    /// can size static arrays with it. A capacity whose sizes overflow `usize` (see
    /// [`try_storage`](Self::try_storage)) gets `usize::MAX` for both, which no buffer
    /// reaches, so [`Sim::new`](super::Sim::new) refuses it with a
    /// [`CapacityError::Storage`].
    pub const fn storage<M: Model>(&self) -> StorageSize {
        match self.try_storage::<M>() {
            Ok(size) => size,
            Err(_) => StorageSize {
                reals: usize::MAX,
                indices: usize::MAX,
            },
        }
    }

    /// The buffer sizes this capacity needs for model `M`, or [`CapacityError::Overflow`] if
    /// they do not fit in `usize`.
    pub const fn try_storage<M: Model>(&self) -> Result<StorageSize, CapacityError> {
        // The neighbour-list rebuild uses a pair list as scratch of length n.
        let neighbours = if self.neighbours > 0 {
            self.neighbours
        } else {
            1
        };
        let this = Self {
            particles: self.particles,
            neighbours,
            cells: self.cells,
        };
        this.storage_exact::<M>()
    }

    /// reals = n (8 + 3 rot) + 2 rot P, indices = 3 n + 2 (cells + 1) + 2 (n + 1) + 3 P with
    /// P = n K entries per list, every operation checked.
    const fn storage_exact<M: Model>(&self) -> Result<StorageSize, CapacityError> {
        let overflow = Err(CapacityError::Overflow {
            particles: self.particles,
            neighbours: self.neighbours,
            cells: self.cells,
        });
        let n = self.particles;
        let rot = if M::ROTATION { 1 } else { 0 };
        let Some(pairs) = n.checked_mul(self.neighbours) else {
            return overflow;
        };
        let Some(per_disc) = n.checked_mul(TRANSLATIONAL_ARRAYS + rot * ROTATIONAL_ARRAYS) else {
            return overflow;
        };
        let Some(histories) = pairs.checked_mul(2 * rot) else {
            return overflow;
        };
        let Some(reals) = per_disc.checked_add(histories) else {
            return overflow;
        };
        // identity, the rebuild's order, cell members, free and wall cell starts, two CSR row
        // starts, two pair lists, the current list's row of each entry
        let Some(cells) = self.cells.checked_add(1) else {
            return overflow;
        };
        let (Some(cell_starts), Some(discs), Some(lists)) =
            (cells.checked_mul(2), n.checked_mul(5), pairs.checked_mul(3))
        else {
            return overflow;
        };
        let Some(a) = discs.checked_add(2) else {
            return overflow;
        };
        let Some(b) = a.checked_add(cell_starts) else {
            return overflow;
        };
        let Some(indices) = b.checked_add(lists) else {
            return overflow;
        };
        Ok(StorageSize { reals, indices })
    }
}

/// A capacity was exceeded, or the storage given is too small.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum CapacityError {
    /// The scene has more discs (particles plus wall discs) than the particle capacity.
    Particles {
        /// Discs the scene needs.
        needed: usize,
        /// The capacity.
        capacity: usize,
    },
    /// The box needs more cells than the cell capacity.
    Cells {
        /// Cells the box needs.
        needed: usize,
        /// The capacity.
        capacity: usize,
    },
    /// A particle has more neighbours within the cutoff than its neighbour-list row holds.
    Neighbours {
        /// The particle whose row overflowed (its identity; wall discs count after the
        /// particles).
        particle: usize,
        /// Entries per particle.
        capacity: usize,
    },
    /// The capacity's buffer sizes do not fit in `usize` ([`Capacity::try_storage`]).
    Overflow {
        /// The particle capacity.
        particles: usize,
        /// Entries per particle.
        neighbours: usize,
        /// The cell capacity.
        cells: usize,
    },
    /// A buffer handed to the kernel is shorter than [`Capacity::storage`] says.
    Storage {
        /// Which buffer: "reals" or "indices".
        buffer: &'static str,
        /// Length needed.
        needed: usize,
        /// Length given.
        given: usize,
    },
}

impl core::fmt::Display for CapacityError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match *self {
            Self::Particles { needed, capacity } => write!(
                f,
                "the scene needs {needed} discs (particles and wall discs) but the particle capacity is {capacity}"
            ),
            Self::Cells { needed, capacity } => write!(
                f,
                "the box needs {needed} cells but the cell capacity is {capacity}"
            ),
            Self::Neighbours { particle, capacity } => write!(
                f,
                "particle {particle} has more than {capacity} neighbours within the cutoff; raise the neighbour capacity"
            ),
            Self::Overflow {
                particles,
                neighbours,
                cells,
            } => write!(
                f,
                "a capacity of {particles} discs, {neighbours} neighbours per disc and {cells} cells needs buffers larger than the address space"
            ),
            Self::Storage {
                buffer,
                needed,
                given,
            } => write!(
                f,
                "the {buffer} buffer holds {given} elements but the capacity needs {needed}"
            ),
        }
    }
}

/// The simulation's arrays, carved from the caller's buffers. Vectors are stored as `[x, y]`
/// pairs, one array per quantity: a disc's x and y are used together everywhere, and the pair
/// keeps the hot loop's number of array pointers low (x86-64 has 16 registers) and lets both
/// components be computed as one SSE2 operation.
#[derive(Debug)]
pub struct Buffers<'a, R> {
    pub(crate) discs: Discs<'a, R>,
    pub(crate) history: [&'a mut [R]; 2],
    pub(crate) id: &'a mut [u32],
    pub(crate) cell_of: &'a mut [u32],
    pub(crate) cell_items: &'a mut [u32],
    pub(crate) cell_start: &'a mut [u32],
    pub(crate) wall_start: &'a mut [u32],
    pub(crate) row_start: [&'a mut [u32]; 2],
    pub(crate) partner: [&'a mut [u32]; 2],
    /// The row (first disc) of each entry of the current list.
    pub(crate) owner: &'a mut [u32],
    /// Whether the force and previous-force arrays (and the torque arrays) have traded their
    /// places in the caller's buffer ([`Discs::trade_forces`]); traded back when the buffers
    /// are released, so that a saved buffer always has the layout [`carve`](Self::carve) reads.
    pub(crate) traded: bool,
}

impl<R> Buffers<'_, R> {
    /// Trades the accumulators and the previous forces ([`Discs::trade_forces`]) after a step.
    pub(crate) fn trade_forces(&mut self) {
        self.discs.trade_forces();
        self.traded = !self.traded;
    }
}

impl<R> Drop for Buffers<'_, R> {
    /// Puts each array's contents back where [`Buffers::carve`] finds it (an O(N) copy once per
    /// simulation), so that a host can save the buffers and resume from them.
    fn drop(&mut self) {
        if self.traded {
            let d = &mut self.discs;
            d.force.swap_with_slice(d.force_prev);
            d.torque.swap_with_slice(d.torque_prev);
        }
    }
}

fn take<'a, T>(rest: &mut &'a mut [T], n: usize) -> &'a mut [T] {
    let all = core::mem::take(rest);
    let n = n.min(all.len());
    let (head, tail) = all.split_at_mut(n);
    *rest = tail;
    head
}

fn take_pairs<'a, T>(rest: &mut &'a mut [T], n: usize) -> &'a mut [[T; 2]] {
    take(rest, 2 * n).as_chunks_mut::<2>().0
}

impl<'a, R: Real> Buffers<'a, R> {
    /// Splits `reals` and `indices` (at least [`Capacity::storage`] long) into the arrays.
    pub fn carve<M: Model>(
        cap: &Capacity,
        mut reals: &'a mut [R],
        mut indices: &'a mut [u32],
    ) -> Result<Self, CapacityError> {
        let size = cap.storage::<M>();
        if reals.len() < size.reals {
            return Err(CapacityError::Storage {
                buffer: "reals",
                needed: size.reals,
                given: reals.len(),
            });
        }
        if indices.len() < size.indices {
            return Err(CapacityError::Storage {
                buffer: "indices",
                needed: size.indices,
                given: indices.len(),
            });
        }
        let n = cap.particles;
        let nr = if M::ROTATION { n } else { 0 };
        let np = if M::ROTATION { cap.pairs() } else { 0 };
        let r = &mut reals;
        let i = &mut indices;
        Ok(Self {
            discs: Discs {
                pos: take_pairs(r, n),
                vel: take_pairs(r, n),
                force: take_pairs(r, n),
                force_prev: take_pairs(r, n),
                spin: take(r, nr),
                torque: take(r, nr),
                torque_prev: take(r, nr),
            },
            history: [take(r, np), take(r, np)],
            id: take(i, n),
            cell_of: take(i, n),
            cell_items: take(i, n),
            cell_start: take(i, cap.cells + 1),
            wall_start: take(i, cap.cells + 1),
            row_start: [take(i, n + 1), take(i, n + 1)],
            partner: [take(i, cap.pairs()), take(i, cap.pairs())],
            owner: take(i, cap.pairs()),
            traded: false,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dem::model::{Frictional, Smooth};

    #[test]
    fn short_buffers_are_refused_with_sizes() {
        let cap = Capacity::new(4, 2, 9);
        let size = cap.storage::<Frictional>();
        let mut r = [0.0f64; 200];
        let mut i = [0u32; 200];
        assert!(size.reals <= 200 && size.indices <= 200);
        assert!(Buffers::carve::<Frictional>(&cap, &mut r, &mut i).is_ok());
        let err = Buffers::carve::<Frictional>(&cap, &mut r[..size.reals - 1], &mut i);
        assert_eq!(
            err.err(),
            Some(CapacityError::Storage {
                buffer: "reals",
                needed: size.reals,
                given: size.reals - 1
            })
        );
    }

    #[test]
    fn smooth_discs_store_no_rotation() {
        let cap = Capacity::new(100, 8, 50);
        let (s, f) = (cap.storage::<Smooth>(), cap.storage::<Frictional>());
        assert_eq!(f.reals - s.reals, 100 * 3 + 2 * 800);
        assert_eq!(f.indices, s.indices);
    }
}
