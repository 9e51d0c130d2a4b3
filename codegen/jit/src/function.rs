//! What a compiled function computes and where its values come from and go: a consumer of the
//! lowered programs that knows nothing of models.

use flexlink_codegen::{ir::Dag, ir::Node};

/// The most argument slices a function reads, and the most it writes.
pub const MAX_ARGUMENTS: usize = 8;

/// An entry of one argument slice: `slices[argument][offset]`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Place {
    /// Which argument slice.
    pub argument: usize,
    /// The entry in it.
    pub offset: usize,
}

impl Place {
    /// Entry `offset` of argument `argument`.
    pub fn new(argument: usize, offset: usize) -> Place {
        Place { argument, offset }
    }
}

/// How a [`Store`] writes its value.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StoreKind {
    /// `place = value`.
    Set,
    /// `place += value` (the terms of a mesh element added to the shared terms).
    Add,
}

/// One write of a program output into an output slice.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Store {
    /// The index into [`Dag::outputs`].
    pub output: usize,
    /// Where it goes among the output slices.
    pub place: Place,
    /// Set or add.
    pub kind: StoreKind,
}

/// A sign check made before any store: when output `value` is not positive (NaN included),
/// the function writes `value / scale` (or `value` without a scale) to `report` among the
/// output slices, stores nothing else, and returns `code`. The checks run in their order, the
/// first failing one decides: the pivots of the fused solve, in factorization order.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Check {
    /// The output whose sign is checked.
    pub value: usize,
    /// An output, positive by construction, that `value` is a multiple of.
    pub scale: Option<usize>,
    /// Where the failing value is written.
    pub report: Place,
    /// What the function returns on failure; never 0, which means success.
    pub code: u32,
}

/// One function to compile.
#[derive(Clone, Debug)]
pub struct Function<'a> {
    /// Its name, for errors.
    pub name: String,
    /// The program.
    pub dag: &'a Dag,
    /// Where input `k` of the program is read, one place per program input.
    pub inputs: Vec<Place>,
    /// The writes, in order.
    pub stores: Vec<Store>,
    /// The checks, made before every store.
    pub checks: Vec<Check>,
}

impl Function<'_> {
    /// The number of input slices it reads and the length each needs (the places of inputs
    /// the program reads; an input it does not read needs no slice).
    pub(crate) fn input_lengths(&self) -> Vec<usize> {
        lengths(self.dag.nodes().iter().filter_map(|n| match *n {
            Node::Input(k) => self.inputs.get(k).copied(),
            _ => None,
        }))
    }

    /// The number of output slices it writes and the length each needs.
    pub(crate) fn output_lengths(&self) -> Vec<usize> {
        lengths(
            self.stores
                .iter()
                .map(|s| s.place)
                .chain(self.checks.iter().map(|c| c.report)),
        )
    }
}

/// For places over several arguments, one more than the largest offset of each argument.
fn lengths(places: impl Iterator<Item = Place>) -> Vec<usize> {
    let mut lengths = Vec::new();
    for p in places {
        if lengths.len() <= p.argument {
            lengths.resize(p.argument + 1, 0);
        }
        lengths[p.argument] = lengths[p.argument].max(p.offset + 1);
    }
    lengths
}
