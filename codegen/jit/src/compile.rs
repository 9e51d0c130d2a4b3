//! The translation of [`Function`]s to Cranelift IR and machine code.

use std::sync::Arc;

use cranelift_codegen::ir::condcodes::FloatCC;
use cranelift_codegen::ir::{
    types, AbiParam, FuncRef, InstBuilder, MemFlagsData, StackSlotData, StackSlotKind, Value,
};
use cranelift_codegen::settings::{self, Configurable};
use cranelift_frontend::{FunctionBuilder, FunctionBuilderContext};
use cranelift_jit::{JITBuilder, JITModule};
use cranelift_module::{default_libcall_names, FuncId, Linkage, Module as _};
use flexlink_codegen::ir::Node;

use crate::function::{Function, StoreKind, MAX_ARGUMENTS};
use crate::module::{Code, CompiledFunction, Entry, Module};
use crate::schedule::{Action, Schedule};

/// The most nodes one function may have: far above any model's (two hundred to a few
/// thousand), low enough that a runaway program is an error, not minutes of compilation.
pub const MAX_NODES: usize = 1 << 20;

/// The environment variable that lowers [`MAX_NODES`] for the process: a function with more
/// nodes is refused ([`JitError::TooLarge`]) and the runtime interprets the model, so a test
/// (or a user bounding compile time) can take that path with a model of any size.
pub const MAX_NODES_VARIABLE: &str = "FLEXLINK_JIT_MAX_NODES";

/// The environment variable naming functions (by a part of their name) whose machine code is
/// printed to stderr as they are compiled, to read what the backend made of a program.
pub const DUMP_VARIABLE: &str = "FLEXLINK_JIT_DUMP";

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

/// The platform's `sin` and `cos` of one argument in one call (`sincos` where the platform
/// has it, as the Rust compiler makes of a kernel's `sin x` and `cos x`).
extern "C" fn sin_cos(x: f64, out: &mut [f64; 2]) {
    let (s, c) = x.sin_cos();
    *out = [s, c];
}

/// The functions a compiled function may call.
#[derive(Clone, Copy)]
struct Calls {
    sin: FuncRef,
    cos: FuncRef,
    sin_cos: FuncRef,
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
    // The IR verifier costs a third of the compile time; the translation it checks is tested
    // in debug builds.
    flags
        .set(
            "enable_verifier",
            if cfg!(debug_assertions) {
                "true"
            } else {
                "false"
            },
        )
        .map_err(|e| target(&e))?;
    let isa = cranelift_native::builder()
        .map_err(|e| target(&e))?
        .finish(settings::Flags::new(flags))
        .map_err(|e| target(&e))?;
    let mut builder = JITBuilder::with_isa(isa, default_libcall_names());
    builder.symbol("flexlink_sin", sin as *const u8);
    builder.symbol("flexlink_cos", cos as *const u8);
    builder.symbol("flexlink_sin_cos", sin_cos as *const u8);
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
    let mut pair = module.make_signature();
    pair.params.push(AbiParam::new(types::F64));
    pair.params.push(AbiParam::new(ptr));
    let sin_cos_id = module
        .declare_function("flexlink_sin_cos", Linkage::Import, &pair)
        .map_err(|e| failed("sin_cos", &e))?;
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
            let calls = Calls {
                sin: module.declare_func_in_func(sin_id, b.func),
                cos: module.declare_func_in_func(cos_id, b.func),
                sin_cos: module.declare_func_in_func(sin_cos_id, b.func),
            };
            translate(&mut b, f, ptr, calls);
            b.finalize(module.target_config());
        }
        let dump = std::env::var(DUMP_VARIABLE).is_ok_and(|d| f.name.contains(&d));
        ctx.set_disasm(dump);
        module
            .define_function(id, &mut ctx)
            .map_err(|e| failed(&f.name, &e))?;
        if dump {
            if let Some(code) = ctx.compiled_code() {
                eprintln!("{}\n{}", f.name, code.vcode.as_deref().unwrap_or(""));
            }
        }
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

/// The body of one function: the argument pointers loaded once, the nodes, checks and stores
/// in the order of its [`Schedule`].
fn translate(b: &mut FunctionBuilder<'_>, f: &Function<'_>, ptr: types::Type, calls: Calls) {
    let schedule = Schedule::new(f);
    let entry = b.create_block();
    b.append_block_params_for_function_params(entry);
    b.switch_to_block(entry);
    b.seal_block(entry);
    let (ins, outs) = (b.block_params(entry)[0], b.block_params(entry)[1]);
    let flags = MemFlagsData::trusted();
    let slot = |offset: usize| (offset * 8) as i32;
    let mut in_ptr: [Option<Value>; MAX_ARGUMENTS] = [None; MAX_ARGUMENTS];
    let mut out_ptr: [Option<Value>; MAX_ARGUMENTS] = [None; MAX_ARGUMENTS];
    let nodes = f.dag.nodes();
    let mut values: Vec<Option<Value>> = vec![None; nodes.len()];
    // The two results of a `sincos` call, written by the callee.
    let mut pair_slot = None;
    let out_base = |b: &mut FunctionBuilder<'_>, out_ptr: &mut [Option<Value>], argument: usize| {
        *out_ptr[argument].get_or_insert_with(|| {
            b.ins()
                .load(ptr, flags, outs, (argument as i32) * (ptr.bytes() as i32))
        })
    };
    let zero = (!f.checks.is_empty()).then(|| b.ins().f64const(0.0));
    for (position, &i) in schedule.order.iter().enumerate() {
        if values[i].is_none() {
            // Children come first in the schedule, so their values exist.
            let v = |k: usize| values[k].unwrap_or_else(|| unreachable!("node {k} before {i}"));
            let value = match nodes[i] {
                Node::Input(k) => {
                    let p = f.inputs[k];
                    let base = *in_ptr[p.argument].get_or_insert_with(|| {
                        b.ins()
                            .load(ptr, flags, ins, (p.argument as i32) * (ptr.bytes() as i32))
                    });
                    b.ins().load(types::F64, flags, base, slot(p.offset))
                }
                Node::Const(c) => b.ins().f64const(c),
                Node::Add(x, y) => b.ins().fadd(v(x), v(y)),
                Node::Sub(x, y) => b.ins().fsub(v(x), v(y)),
                Node::Mul(x, y) => b.ins().fmul(v(x), v(y)),
                Node::Div(x, y) => b.ins().fdiv(v(x), v(y)),
                Node::Neg(x) => b.ins().fneg(v(x)),
                Node::Sin(x) | Node::Cos(x) => match schedule.partner[i] {
                    Some(other) => {
                        let slot = *pair_slot.get_or_insert_with(|| {
                            b.create_sized_stack_slot(StackSlotData::new(
                                StackSlotKind::ExplicitSlot,
                                16,
                                3,
                            ))
                        });
                        let address = b.ins().stack_addr(ptr, slot, 0);
                        b.ins().call(calls.sin_cos, &[v(x), address]);
                        let sin = b.ins().load(types::F64, flags, address, 0);
                        let cos = b.ins().load(types::F64, flags, address, 8);
                        let (mine, theirs) = match nodes[i] {
                            Node::Sin(_) => (sin, cos),
                            _ => (cos, sin),
                        };
                        values[other] = Some(theirs);
                        mine
                    }
                    None => {
                        let callee = match nodes[i] {
                            Node::Sin(_) => calls.sin,
                            _ => calls.cos,
                        };
                        let call = b.ins().call(callee, &[v(x)]);
                        b.inst_results(call)[0]
                    }
                },
            };
            values[i] = Some(value);
        }
        let output = |o: usize| {
            let node = f.dag.outputs()[o];
            values[node].unwrap_or_else(|| unreachable!("output {o} before its node {node}"))
        };
        for action in &schedule.after[position] {
            match *action {
                Action::Check(k) => {
                    let c = &f.checks[k];
                    let value = output(c.value);
                    let zero = zero.unwrap_or_else(|| unreachable!("a check without its zero"));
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
                Action::Store(k) => {
                    let s = &f.stores[k];
                    let base = out_base(b, &mut out_ptr, s.place.argument);
                    let mut v = output(s.output);
                    if s.kind == StoreKind::Add {
                        let old = b.ins().load(types::F64, flags, base, slot(s.place.offset));
                        v = b.ins().fadd(old, v);
                    }
                    b.ins().store(flags, v, base, slot(s.place.offset));
                }
            }
        }
    }
    let ok = b.ins().iconst(types::I32, 0);
    b.ins().return_(&[ok]);
}
