//! The split of a neighbour list into strips (module doc of [`super`]): strip bounds balanced
//! by work, each strip's crossing pairs in list order, and for each disc the crossing pairs it
//! receives.

use super::{Parallel, MAX_JOBS};
use crate::Real;

/// Work of finishing one disc, in units of one list entry (the integrator's update costs about
/// as much as two entries that do not touch).
const DISC_WORK: usize = 2;

/// Work of one wall disc in the walls' pass of the last strip's job (module `walls`: its force
/// summed and cleared, the disc placed), in the same units.
const WALL_WORK: usize = 3;

impl<R: Real> Parallel<'_, R> {
    /// Splits the list with row starts `start` (n + 1) and partners `partner` into at most
    /// `self.jobs` strips; `free` discs are particles (the rest, wall discs, join the last
    /// strip). Uses fewer strips when the crossing pairs of more would not fit.
    pub(crate) fn plan(&mut self, start: &[u32], partner: &[u32], free: usize) {
        let mut strips = self.jobs.clamp(1, MAX_JOBS);
        while strips > 1 && !self.try_plan(start, partner, free, strips) {
            strips -= 1;
        }
        if strips == 1 {
            // One strip crosses nothing; it always fits.
            self.try_plan(start, partner, free, 1);
        }
        self.strips = strips;
    }

    /// The split into `strips` strips; false if its crossing pairs exceed the room.
    fn try_plan(&mut self, start: &[u32], partner: &[u32], free: usize, strips: usize) -> bool {
        let n = start.len().saturating_sub(1);
        let free = free.min(n);
        let work = |i: usize| start[i] as usize + DISC_WORK * i.min(free);
        let total = work(free) + WALL_WORK * (n - free);
        self.bound[0] = 0;
        let mut lo = 0;
        for k in 1..strips {
            let target = total * k / strips;
            // The first disc whose work before it reaches the target.
            let b = first_at_least(lo, free, |i| work(i) >= target);
            self.bound[k] = b as u32;
            lo = b;
        }
        self.bound[strips] = n as u32;
        let mut slots = 0usize;
        self.slot_bound[0] = 0;
        for t in 0..strips {
            let (a, b) = (self.bound[t] as usize, self.bound[t + 1] as usize);
            let end = b as u32;
            let entries = start[a] as usize..start[b] as usize;
            for (p, &j) in partner[entries.clone()].iter().enumerate() {
                if j >= end {
                    let Some(slot) = self.cross_entry.get_mut(slots) else {
                        return false;
                    };
                    *slot = (entries.start + p) as u32;
                    slots += 1;
                }
            }
            self.slot_bound[t + 1] = slots as u32;
        }
        self.incoming(partner, slots, strips);
        true
    }

    /// The crossing slots as the discs receive them, sorted by disc and then slot (list
    /// order), and each strip's share of them.
    fn incoming(&mut self, partner: &[u32], slots: usize, strips: usize) {
        let incoming = &mut self.incoming[..slots];
        for (c, (&p, pair)) in self.cross_entry.iter().zip(incoming.iter_mut()).enumerate() {
            *pair = [
                partner.get(p as usize).copied().unwrap_or(u32::MAX),
                c as u32,
            ];
        }
        // Keys are distinct (one slot each), so the unstable sort has one result.
        incoming.sort_unstable();
        for t in 0..=strips {
            let first = self.bound[t];
            self.in_bound[t] = incoming.partition_point(|&[j, _]| j < first) as u32;
        }
    }
}

/// The first i in lo..=hi with `reached(i)` (monotone: false then true), or hi.
fn first_at_least(mut lo: usize, mut hi: usize, reached: impl Fn(usize) -> bool) -> usize {
    while lo < hi {
        let mid = lo + (hi - lo) / 2;
        if reached(mid) {
            hi = mid;
        } else {
            lo = mid + 1;
        }
    }
    lo
}
