//! The arithmetic of the batch kernels (`accelerations_batch`): `L` states evaluated at once,
//! each value a [`Lanes`] of one `f64` per state, so that every operation of the straight-line
//! program is a loop over the lanes the compiler turns into vector instructions. Values that
//! read no state (the parameters and what is built from them alone) stay plain `f64`, computed
//! once per batch. Lane `k` performs exactly the operations of the scalar kernel on state `k`,
//! in the same order, so its results are the scalar kernel's, bit for bit.

use core::fmt;
use core::ops::{Add, Div, Mul, Neg, Sub};

/// One `f64` per state of a batch.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lanes<const L: usize>(pub [f64; L]);

impl<const L: usize> From<f64> for Lanes<L> {
    /// The same value in every lane.
    #[inline(always)]
    fn from(x: f64) -> Self {
        Lanes([x; L])
    }
}

/// `f` applied to one value, or to each lane of a [`Lanes`]: how a batch kernel calls `sin`
/// and `cos` on values that may or may not read the state.
pub trait Lane: Copy {
    /// `f` of the value, lane by lane.
    fn each(self, f: fn(f64) -> f64) -> Self;
}

impl Lane for f64 {
    #[inline(always)]
    fn each(self, f: fn(f64) -> f64) -> Self {
        f(self)
    }
}

impl<const L: usize> Lane for Lanes<L> {
    #[inline(always)]
    fn each(self, f: fn(f64) -> f64) -> Self {
        Lanes(self.0.map(f))
    }
}

/// The four operations lane by lane, between two batches and between a batch and one value
/// (written `x = x op y` so that one macro serves all four).
macro_rules! lane_operation {
    ($trait:ident, $method:ident, $op:tt) => {
        impl<const L: usize> $trait for Lanes<L> {
            type Output = Lanes<L>;
            #[inline(always)]
            #[allow(clippy::assign_op_pattern)]
            fn $method(self, b: Lanes<L>) -> Lanes<L> {
                let mut r = self.0;
                for (x, y) in r.iter_mut().zip(b.0) {
                    *x = *x $op y;
                }
                Lanes(r)
            }
        }
        impl<const L: usize> $trait<f64> for Lanes<L> {
            type Output = Lanes<L>;
            #[inline(always)]
            #[allow(clippy::assign_op_pattern)]
            fn $method(self, b: f64) -> Lanes<L> {
                let mut r = self.0;
                for x in r.iter_mut() {
                    *x = *x $op b;
                }
                Lanes(r)
            }
        }
        impl<const L: usize> $trait<Lanes<L>> for f64 {
            type Output = Lanes<L>;
            #[inline(always)]
            #[allow(clippy::assign_op_pattern)]
            fn $method(self, b: Lanes<L>) -> Lanes<L> {
                let mut r = b.0;
                for x in r.iter_mut() {
                    *x = self $op *x;
                }
                Lanes(r)
            }
        }
    };
}

lane_operation!(Add, add, +);
lane_operation!(Sub, sub, -);
lane_operation!(Mul, mul, *);
lane_operation!(Div, div, /);

impl<const L: usize> Neg for Lanes<L> {
    type Output = Lanes<L>;
    #[inline(always)]
    fn neg(self) -> Lanes<L> {
        Lanes(self.0.map(|x| -x))
    }
}

/// The first state of a batch whose mass matrix is not positive definite: its lane and the
/// scalar kernel's failure value there. The batch's `qdd` is left untouched.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LaneNotPositiveDefinite {
    /// The lane, the index of the state in the batch.
    pub lane: usize,
    /// The first pivot of that state that is not positive, and its value.
    pub error: crate::NotPositiveDefinite,
}

impl fmt::Display for LaneNotPositiveDefinite {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "state {} of the batch: {}", self.lane, self.error)
    }
}

impl core::error::Error for LaneNotPositiveDefinite {}
