//! Conversions at the boundary: values by name (a dict) or in declaration order (an array or a
//! sequence), NumPy arrays of any leading shape, scenario dicts as TOML, and panics kept on the
//! Rust side.

use std::panic::{catch_unwind, AssertUnwindSafe};

use numpy::{PyArrayDyn, PyArrayMethods, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::exceptions::{PyRuntimeError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};

use crate::error::InternalError;

/// `` `a`, `b` `` for messages.
pub(crate) fn listed(names: &[String]) -> String {
    names
        .iter()
        .map(|n| format!("`{n}`"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The values of `names` from a dict by name or a sequence in declaration order; `what` names
/// the argument in messages (`parameter`, `coordinate`). With `partial`, names a dict leaves out
/// are zero (the state of `linearize` and `eigen`, as the CLI's).
pub(crate) fn values(
    obj: &Bound<'_, PyAny>,
    names: &[String],
    what: &str,
    partial: bool,
) -> PyResult<Vec<f64>> {
    if let Ok(dict) = obj.cast::<PyDict>() {
        for (key, _) in dict.iter() {
            let key: String = key
                .extract()
                .map_err(|_| PyTypeError::new_err(format!("{what} names must be strings")))?;
            if !names.contains(&key) {
                let hint = flexlink::assign::did_you_mean(
                    &key,
                    &names.iter().map(String::as_str).collect::<Vec<_>>(),
                );
                return Err(PyValueError::new_err(format!(
                    "unknown {what} `{key}`; {hint}expected: {}",
                    listed(names)
                )));
            }
        }
        let mut out = Vec::with_capacity(names.len());
        let mut missing = Vec::new();
        for name in names {
            match dict.get_item(name)? {
                Some(v) => out.push(number(&v, what, name)?),
                None if partial => out.push(0.0),
                None => missing.push(name.clone()),
            }
        }
        if !missing.is_empty() {
            return Err(PyValueError::new_err(format!(
                "missing {what} {}; expected: {}",
                listed(&missing),
                listed(names)
            )));
        }
        return Ok(out);
    }
    let array = obj.cast::<numpy::PyArray1<f64>>().ok();
    let out: Vec<f64> = match array.and_then(|a| a.to_vec().ok()) {
        Some(v) => v,
        None => obj.extract::<Vec<f64>>().map_err(|_| {
            PyTypeError::new_err(format!(
                "{what} values must be a dict by name or a sequence of numbers in declaration order ({})",
                listed(names)
            ))
        })?,
    };
    if out.len() != names.len() {
        return Err(PyValueError::new_err(format!(
            "expected {} {what} value(s) ({}), got {}",
            names.len(),
            listed(names),
            out.len()
        )));
    }
    finite(&out, names, what)?;
    Ok(out)
}

fn number(v: &Bound<'_, PyAny>, what: &str, name: &str) -> PyResult<f64> {
    let x: f64 = v
        .extract()
        .map_err(|_| PyTypeError::new_err(format!("{what} `{name}` must be a number")))?;
    if x.is_finite() {
        Ok(x)
    } else {
        Err(PyValueError::new_err(format!(
            "{what} `{name}` = {x} must be finite"
        )))
    }
}

fn finite(values: &[f64], names: &[String], what: &str) -> PyResult<()> {
    match values.iter().position(|x| !x.is_finite()) {
        Some(i) => Err(PyValueError::new_err(format!(
            "{what} `{}` = {} must be finite",
            names.get(i).map_or("?", |s| s.as_str()),
            values[i]
        ))),
        None => Ok(()),
    }
}

/// The numbers of an array argument, with its shape: a copy for one state (cheaper than a
/// tracked borrow), a borrow for a batch (no copy, held while the GIL is released).
pub(crate) enum Numbers<'py> {
    Owned(Vec<f64>),
    Borrowed(PyReadonlyArrayDyn<'py, f64>),
}

impl Numbers<'_> {
    pub(crate) fn slice(&self) -> &[f64] {
        match self {
            Numbers::Owned(v) => v,
            // `array` only borrows C-contiguous arrays.
            Numbers::Borrowed(a) => a.as_slice().unwrap_or(&[]),
        }
    }
}

/// `obj` as float64 numbers in C order with its shape, converted by NumPy when it is
/// anything else (a list, integers, a strided view).
pub(crate) fn array<'py>(obj: &Bound<'py, PyAny>) -> PyResult<(Numbers<'py>, Vec<usize>)> {
    let converted;
    let a = match obj.cast::<PyArrayDyn<f64>>() {
        Ok(a) if a.is_c_contiguous() => a,
        _ => {
            let numpy = obj.py().import("numpy")?;
            converted = numpy
                .call_method1("ascontiguousarray", (obj, "float64"))?
                .cast_into::<PyArrayDyn<f64>>()?;
            &converted
        }
    };
    let shape = a.shape().to_vec();
    if shape.len() == 1 {
        let v = a
            .to_vec()
            .map_err(|e| PyValueError::new_err(e.to_string()))?;
        return Ok((Numbers::Owned(v), shape));
    }
    Ok((Numbers::Borrowed(a.try_readonly()?), shape))
}

/// Runs `f`, turning a panic into a `RuntimeError`: no panic crosses into Python.
pub(crate) fn shielded<T>(f: impl FnOnce() -> PyResult<T>) -> PyResult<T> {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or_else(|payload| Err(panic_error(payload)))
}

/// The `RuntimeError` for a caught panic's payload.
pub(crate) fn panic_error(payload: Box<dyn std::any::Any + Send>) -> PyErr {
    PyRuntimeError::new_err(InternalError::from_panic(payload).to_string())
}

/// A scenario dict as TOML text, for the scenario parser (which keeps every location).
pub(crate) fn toml_text(dict: &Bound<'_, PyDict>) -> PyResult<String> {
    let table = toml_table(dict, "")?;
    toml::to_string(&table)
        .map_err(|e| PyValueError::new_err(format!("the scenario is not valid TOML: {e}")))
}

fn toml_table(dict: &Bound<'_, PyDict>, at: &str) -> PyResult<toml::Table> {
    let mut table = toml::Table::new();
    for (key, value) in dict.iter() {
        let key: String = key
            .extract()
            .map_err(|_| PyTypeError::new_err("scenario keys must be strings"))?;
        let path = if at.is_empty() {
            key.clone()
        } else {
            format!("{at}.{key}")
        };
        if value.is_none() {
            continue;
        }
        table.insert(key, toml_value(&value, &path)?);
    }
    Ok(table)
}

fn toml_value(value: &Bound<'_, PyAny>, path: &str) -> PyResult<toml::Value> {
    if value.is_instance_of::<PyBool>() {
        return Ok(toml::Value::Boolean(value.extract()?));
    }
    if value.is_instance_of::<PyInt>() {
        return Ok(toml::Value::Integer(value.extract()?));
    }
    if value.is_instance_of::<PyFloat>() {
        return Ok(toml::Value::Float(value.extract()?));
    }
    if value.is_instance_of::<PyString>() {
        return Ok(toml::Value::String(value.extract()?));
    }
    if let Ok(d) = value.cast::<PyDict>() {
        return Ok(toml::Value::Table(toml_table(d, path)?));
    }
    if value.is_instance_of::<PyList>() || value.is_instance_of::<PyTuple>() {
        let items = value
            .try_iter()?
            .map(|v| toml_value(&v?, path))
            .collect::<PyResult<Vec<_>>>()?;
        return Ok(toml::Value::Array(items));
    }
    // NumPy scalars and anything else that converts to a float.
    if let Ok(x) = value.extract::<f64>() {
        return Ok(toml::Value::Float(x));
    }
    Err(PyTypeError::new_err(format!(
        "scenario key `{path}`: expected a number, string, bool, list or dict, found `{}`",
        value.get_type().name()?
    )))
}
