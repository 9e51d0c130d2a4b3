//! The translation of [`Function`]s to Cranelift IR and machine code.

use std::sync::Arc;

use cranelift_codegen::ir::condcodes::FloatCC;
use cranelift_codegen::ir::{types, AbiParam, FuncRef, InstBuilder, MemFlagsData, Value};
use cranelift_codegen::settings::{self, Configurable};
use cranelift_frontend::{FunctionBuilder, FunctionBuilderContext};
use cranelift_jit::{JITBuilder, JITModule};
use cranelift_module::{default_libcall_names, FuncId, Linkage, Module as _};
use flexlink_codegen::ir::Node;

use crate::function::{Function, StoreKind, MAX_ARGUMENTS};
use crate::module::{Code, CompiledFunction, Entry, Module};

/// The most nodes one function may have: far above any model's (two hundred to a few
/// thousand), low enough that a runaway program is an error, not minutes of compilation.
pub const MAX_NODES: usize = 1 << 20;

/// The environment variable that lowers [`MAX_NODES`] for the process: a function with more
/// nodes is refused ([`JitError::TooLarge`]) and the runtime interprets the model, so a test
/// (or a user bounding compile time) can take that path with a model of any size.
pub const MAX_NODES_VARIABLE: &str = "FLEXLINK_JIT_MAX_NODES";

/// The node limit in force: [`MAX_NODES`], or the lower value of [`MAX_NODES_VARIABLE`].
fn node_limit() -> Result<usize, JitError> {
    match std::env::var(MAX_NODES_VARIABLE) {
        Err(_) => Ok(MAX_NODES),
        Ok(text) => match text.trim().parse::<usize>() {
            Ok(limit) => Ok(limit.min(MAX_NODES)),
            Err(_) => Err(JitError::Limit { value: text }),
        },
    }
}

/// Why functions could not be compiled. The runtime then interprets the same programs.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum JitError {
    /// The machine this runs on is not one Cranelift generates code for.
    #[error("cannot compile for this machine: {0}")]
    Target(String),
    /// A function's program has more nodes than [`MAX_NODES`] (or the lower limit of
    /// [`MAX_NODES_VARIABLE`]).
    #[error("function `{function}` has {nodes} nodes, more than the {limit} a compiled function may have")]
    TooLarge {
        /// The function.
        function: String,
        /// Its nodes.
        nodes: usize,
        /// The limit in force.
        limit: usize,
    },
    /// [`MAX_NODES_VARIABLE`] is set to something that is not a number of nodes.
    #[error("`FLEXLINK_JIT_MAX_NODES` = `{value}` is not a number of nodes")]
    Limit {
        /// The value as set.
        value: String,
    },
    /// A function that does not describe a program: a child that is not an earlier node, an
    /// input without a place, an output that does not exist, too many argument slices.
    #[error("function `{function}` is malformed: {reason}")]
    Malformed {
        /// The function.
        function: String,
        /// What is wrong.
        reason: String,
    },
    /// Cranelift refused the function.
    #[error("cannot compile function `{function}`: {message}")]
    Compile {
        /// The function.
        function: String,
        /// Cranelift's message.
        message: String,
    },
}

/// The platform's `sin`, the one the emitted Rust kernels call through `f64::sin`.
extern "C" fn sin(x: f64) -> f64 {
    x.sin()
}

/// The platform's `cos`.
extern "C" fn cos(x: f64) -> f64 {
    x.cos()
}

/// Compiles `functions` into one module of native code, in their order.
pub fn compile(functions: &[Function<'_>]) -> Result<Module, JitError> {
    let limit = node_limit()?;
    for f in functions {
        validate(f, limit)?;
    }
    let mut flags = settings::builder();
    let target = |e: &dyn std::fmt::Display| JitError::Target(e.to_string());
    flags.set("opt_level", "speed").map_err(|e| target(&e))?;
    flags
        .set("use_colocated_libcalls", "false")
        .map_err(|e| target(&e))?;
    flags.set("is_pic", "false").map_err(|e| target(&e))?;
    let isa = cranelift_native::builder()
        .map_err(|e| target(&e))?
        .finish(settings::Flags::new(flags))
        .map_err(|e| target(&e))?;
    let mut builder = JITBuilder::with_isa(isa, default_libcall_names());
    builder.symbol("flexlink_sin", sin as *const u8);
    builder.symbol("flexlink_cos", cos as *const u8);
    let mut module = JITModule::new(builder);
    let failed = |function: &str, e: &dyn std::fmt::Display| JitError::Compile {
        function: function.to_string(),
        message: e.to_string(),
    };

    let ptr = module.target_config().pointer_type();
    let mut unary = module.make_signature();
    unary.params.push(AbiParam::new(types::F64));
    unary.returns.push(AbiParam::new(types::F64));
    let sin_id = module
        .declare_function("flexlink_sin", Linkage::Import, &unary)
        .map_err(|e| failed("sin", &e))?;
    let cos_id = module
        .declare_function("flexlink_cos", Linkage::Import, &unary)
        .map_err(|e| failed("cos", &e))?;
    let mut signature = module.make_signature();
    signature.params.push(AbiParam::new(ptr));
    signature.params.push(AbiParam::new(ptr));
    signature.returns.push(AbiParam::new(types::I32));

    let mut ids: Vec<FuncId> = Vec::with_capacity(functions.len());
    let mut ctx = module.make_context();
    let mut fctx = FunctionBuilderContext::new();
    for (i, f) in functions.iter().enumerate() {
        let id = module
            .declare_function(&format!("f{i}"), Linkage::Local, &signature)
            .map_err(|e| failed(&f.name, &e))?;
        ctx.func.signature = signature.clone();
        {
            let mut b = FunctionBuilder::new(&mut ctx.func, &mut fctx);
            let sin_ref = module.declare_func_in_func(sin_id, b.func);
            let cos_ref = module.declare_func_in_func(cos_id, b.func);
            translate(&mut b, f, ptr, (sin_ref, cos_ref));
            b.finalize(module.target_config());
        }
        module
            .define_function(id, &mut ctx)
            .map_err(|e| failed(&f.name, &e))?;
        module.clear_context(&mut ctx);
        ids.push(id);
    }
    module
        .finalize_definitions()
        .map_err(|e| failed("module", &e))?;
    let entries: Vec<*const u8> = ids
        .iter()
        .map(|&id| module.get_finalized_function(id))
        .collect();
    let code = Arc::new(Code::new(module));
    let functions = functions
        .iter()
        .zip(entries)
        .map(|(f, entry)| {
            // SAFETY: `entry` is the finalized code of a function declared with `signature`,
            // two pointers in and an `i32` out in the platform's default calling
            // convention, which is `extern "C"`.
            #[allow(unsafe_code)]
            let entry = unsafe { std::mem::transmute::<*const u8, Entry>(entry) };
            CompiledFunction {
                code: Arc::clone(&code),
                entry,
                name: f.name.clone(),
                inputs: fixed(&f.input_lengths()),
                outputs: fixed(&f.output_lengths()),
            }
        })
        .collect();
    Ok(Module { functions })
}

/// Lengths as the fixed array a call checks.
fn fixed(lengths: &[usize]) -> ([usize; MAX_ARGUMENTS], usize) {
    let mut a = [0; MAX_ARGUMENTS];
    a[..lengths.len()].copy_from_slice(lengths);
    (a, lengths.len())
}

/// Checks everything the translation and the call's safety rely on.
fn validate(f: &Function<'_>, limit: usize) -> Result<(), JitError> {
    let malformed = |reason: String| JitError::Malformed {
        function: f.name.clone(),
        reason,
    };
    let nodes = f.dag.nodes();
    if nodes.len() > limit {
        return Err(JitError::TooLarge {
            function: f.name.clone(),
            nodes: nodes.len(),
            limit,
        });
    }
    if f.inputs.len() < f.dag.input_len() {
        return Err(malformed(format!(
            "{} input place(s) for {} program input(s)",
            f.inputs.len(),
            f.dag.input_len()
        )));
    }
    for (i, n) in nodes.iter().enumerate() {
        if n.children().any(|c| c >= i) {
            return Err(malformed(format!(
                "node {i} reads a node that is not earlier"
            )));
        }
        if let Node::Input(k) = *n {
            if k >= f.inputs.len() {
                return Err(malformed(format!(
                    "node {i} reads input {k}, which has no place"
                )));
            }
        }
    }
    let outputs = f.dag.outputs().len();
    let output_ok = |o: usize| o < outputs && f.dag.outputs()[o] < nodes.len();
    for s in &f.stores {
        if !output_ok(s.output) {
            return Err(malformed(format!(
                "a store of output {} of {outputs}",
                s.output
            )));
        }
    }
    for c in &f.checks {
        if !output_ok(c.value) || c.scale.is_some_and(|s| !output_ok(s)) || c.code == 0 {
            return Err(malformed(format!("the check of output {}", c.value)));
        }
    }
    let places = f
        .inputs
        .iter()
        .chain(f.stores.iter().map(|s| &s.place))
        .chain(f.checks.iter().map(|c| &c.report));
    for p in places {
        if p.argument >= MAX_ARGUMENTS {
            return Err(malformed(format!(
                "argument {} past the {MAX_ARGUMENTS} a function takes",
                p.argument
            )));
        }
        if p.offset > (i32::MAX as usize) / 8 {
            return Err(malformed(format!("offset {} too large", p.offset)));
        }
    }
    Ok(())
}

/// The body of one function: the argument pointers loaded once, the nodes in order, the
/// checks, the stores.
fn translate(
    b: &mut FunctionBuilder<'_>,
    f: &Function<'_>,
    ptr: types::Type,
    (sin_ref, cos_ref): (FuncRef, FuncRef),
) {
    let entry = b.create_block();
    b.append_block_params_for_function_params(entry);
    b.switch_to_block(entry);
    b.seal_block(entry);
    let (ins, outs) = (b.block_params(entry)[0], b.block_params(entry)[1]);
    let flags = MemFlagsData::trusted();
    let slot = |offset: usize| (offset * 8) as i32;
    let mut in_ptr: [Option<Value>; MAX_ARGUMENTS] = [None; MAX_ARGUMENTS];
    let mut out_ptr: [Option<Value>; MAX_ARGUMENTS] = [None; MAX_ARGUMENTS];
    let mut values: Vec<Value> = Vec::with_capacity(f.dag.nodes().len());
    for node in f.dag.nodes() {
        let v = match *node {
            Node::Input(k) => {
                let p = f.inputs[k];
                let base = *in_ptr[p.argument].get_or_insert_with(|| {
                    b.ins()
                        .load(ptr, flags, ins, (p.argument as i32) * (ptr.bytes() as i32))
                });
                b.ins().load(types::F64, flags, base, slot(p.offset))
            }
            Node::Const(c) => b.ins().f64const(c),
            Node::Add(x, y) => b.ins().fadd(values[x], values[y]),
            Node::Sub(x, y) => b.ins().fsub(values[x], values[y]),
            Node::Mul(x, y) => b.ins().fmul(values[x], values[y]),
            Node::Div(x, y) => b.ins().fdiv(values[x], values[y]),
            Node::Neg(x) => b.ins().fneg(values[x]),
            Node::Sin(x) => {
                let call = b.ins().call(sin_ref, &[values[x]]);
                b.inst_results(call)[0]
            }
            Node::Cos(x) => {
                let call = b.ins().call(cos_ref, &[values[x]]);
                b.inst_results(call)[0]
            }
        };
        values.push(v);
    }
    let output = |o: usize| values[f.dag.outputs()[o]];
    let out_base = |b: &mut FunctionBuilder<'_>, out_ptr: &mut [Option<Value>], argument: usize| {
        *out_ptr[argument].get_or_insert_with(|| {
            b.ins()
                .load(ptr, flags, outs, (argument as i32) * (ptr.bytes() as i32))
        })
    };
    if !f.checks.is_empty() {
        let zero = b.ins().f64const(0.0);
        for c in &f.checks {
            let value = output(c.value);
            let positive = b.ins().fcmp(FloatCC::GreaterThan, value, zero);
            let pass = b.create_block();
            let fail = b.create_block();
            b.ins().brif(positive, pass, &[], fail, &[]);
            b.seal_block(fail);
            b.switch_to_block(fail);
            let reported = match c.scale {
                Some(s) => b.ins().fdiv(value, output(s)),
                None => value,
            };
            let base = out_base(b, &mut out_ptr, c.report.argument);
            b.ins().store(flags, reported, base, slot(c.report.offset));
            let code = b.ins().iconst(types::I32, i64::from(c.code));
            b.ins().return_(&[code]);
            b.seal_block(pass);
            b.switch_to_block(pass);
            // A pointer loaded in a failure block does not dominate what follows.
            out_ptr = [None; MAX_ARGUMENTS];
        }
    }
    for s in &f.stores {
        let base = out_base(b, &mut out_ptr, s.place.argument);
        let mut v = output(s.output);
        if s.kind == StoreKind::Add {
            let old = b.ins().load(types::F64, flags, base, slot(s.place.offset));
            v = b.ins().fadd(old, v);
        }
        b.ins().store(flags, v, base, slot(s.place.offset));
    }
    let ok = b.ins().iconst(types::I32, 0);
    b.ins().return_(&[ok]);
}
