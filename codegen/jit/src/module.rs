//! The compiled code and the safe handles that call it.

use std::sync::Arc;

use cranelift_jit::JITModule;

use crate::function::MAX_ARGUMENTS;

/// The machine code of a compiled function: the table of input slice pointers, the table of
/// output slice pointers; returns 0 or the code of the first failed check.
pub(crate) type Entry = unsafe extern "C" fn(*const *const f64, *const *mut f64) -> u32;

/// The executable memory of one compilation, freed when the last function using it drops.
pub(crate) struct Code {
    module: Option<JITModule>,
}

impl Code {
    pub(crate) fn new(module: JITModule) -> Code {
        Code {
            module: Some(module),
        }
    }
}

// SAFETY: after `finalize_definitions` the module is never used again except to free its
// memory in `drop`, which runs once, when the last `Arc` goes; the code it holds is immutable
// and is only executed, which any number of threads may do at once.
#[allow(unsafe_code)]
unsafe impl Send for Code {}
// SAFETY: as for `Send`: no method of `Code` reads or writes the module through `&self`.
#[allow(unsafe_code)]
unsafe impl Sync for Code {}

impl Drop for Code {
    fn drop(&mut self) {
        if let Some(module) = self.module.take() {
            // SAFETY: every function pointer into this memory is held by a `CompiledFunction`
            // together with an `Arc` of this `Code`; this is the last `Arc`, so none is left.
            #[allow(unsafe_code)]
            unsafe {
                module.free_memory()
            };
        }
    }
}

/// Why a compiled function refused a call.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum CallError {
    /// Fewer input or output slices than the function reads or writes.
    #[error("function `{function}` takes {expected} {what} slice(s), got {got}")]
    Arguments {
        /// The function.
        function: String,
        /// `input` or `output`.
        what: &'static str,
        /// How many it needs.
        expected: usize,
        /// How many were given.
        got: usize,
    },
    /// A slice shorter than the entries the function reads or writes in it.
    #[error(
        "function `{function}` needs {expected} entries in {what} slice {argument}, got {got}"
    )]
    Length {
        /// The function.
        function: String,
        /// `input` or `output`.
        what: &'static str,
        /// Which slice.
        argument: usize,
        /// The entries it needs.
        expected: usize,
        /// The length given.
        got: usize,
    },
}

/// The functions of one compilation, in the order they were given to [`crate::compile`].
pub struct Module {
    pub(crate) functions: Vec<CompiledFunction>,
}

impl Module {
    /// The compiled functions.
    pub fn functions(&self) -> &[CompiledFunction] {
        &self.functions
    }

    /// The compiled functions, the module given up (the code stays alive while any is).
    pub fn into_functions(self) -> Vec<CompiledFunction> {
        self.functions
    }
}

/// One compiled function: call it with [`CompiledFunction::call`]. Cloning is cheap (an
/// `Arc` of the code).
#[derive(Clone)]
pub struct CompiledFunction {
    pub(crate) code: Arc<Code>,
    pub(crate) entry: Entry,
    pub(crate) name: String,
    pub(crate) inputs: ([usize; MAX_ARGUMENTS], usize),
    pub(crate) outputs: ([usize; MAX_ARGUMENTS], usize),
}

impl std::fmt::Debug for CompiledFunction {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("CompiledFunction")
            .field("name", &self.name)
            .field("inputs", &&self.inputs.0[..self.inputs.1])
            .field("outputs", &&self.outputs.0[..self.outputs.1])
            .finish()
    }
}

impl CompiledFunction {
    /// Its name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The number of input slices it reads and the length each needs.
    pub fn input_lengths(&self) -> &[usize] {
        &self.inputs.0[..self.inputs.1]
    }

    /// The number of output slices it writes and the length each needs.
    pub fn output_lengths(&self) -> &[usize] {
        &self.outputs.0[..self.outputs.1]
    }

    /// Runs the function on `inputs` into `outputs`, each slice at least as long as the
    /// entries the function reads or writes in it (extra slices and entries are left alone).
    /// Returns 0, or the code of the first [`crate::Check`] that failed (then only its report
    /// was written).
    pub fn call(&self, inputs: &[&[f64]], outputs: &mut [&mut [f64]]) -> Result<u32, CallError> {
        let (need_in, n_in) = self.inputs;
        let (need_out, n_out) = self.outputs;
        self.check("input", &need_in[..n_in], inputs.iter().map(|s| s.len()))?;
        self.check(
            "output",
            &need_out[..n_out],
            outputs.iter().map(|s| s.len()),
        )?;
        let mut ins = [std::ptr::null::<f64>(); MAX_ARGUMENTS];
        for (p, s) in ins.iter_mut().zip(inputs) {
            *p = s.as_ptr();
        }
        let mut outs = [std::ptr::null_mut::<f64>(); MAX_ARGUMENTS];
        for (p, s) in outs.iter_mut().zip(outputs.iter_mut()) {
            *p = s.as_mut_ptr();
        }
        // SAFETY: the code was compiled by `crate::compile` for this signature and is kept
        // alive by `self.code`; it reads only entries `offset < need_in[argument]` of the
        // first `n_in` input pointers and writes only entries `offset < need_out[argument]` of
        // the first `n_out` output pointers, all checked above to lie inside the caller's
        // slices; the output slices are `&mut`, so they alias neither each other nor an
        // input. It touches no other memory than its own stack.
        #[allow(unsafe_code)]
        let code = unsafe { (self.entry)(ins.as_ptr(), outs.as_ptr()) };
        let _ = &self.code;
        Ok(code)
    }

    fn check(
        &self,
        what: &'static str,
        need: &[usize],
        got: impl ExactSizeIterator<Item = usize>,
    ) -> Result<(), CallError> {
        if got.len() < need.len() {
            return Err(CallError::Arguments {
                function: self.name.clone(),
                what,
                expected: need.len(),
                got: got.len(),
            });
        }
        for (argument, (&expected, got)) in need.iter().zip(got).enumerate() {
            if got < expected {
                return Err(CallError::Length {
                    function: self.name.clone(),
                    what,
                    argument,
                    expected,
                    got,
                });
            }
        }
        Ok(())
    }
}
