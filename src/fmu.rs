//! Functional Mock-up Units (FMI 2.0 and 3.0, Model Exchange and Co-Simulation in one FMU)
//! over a model's C99 kernels, for Simulink, Modelica tools and FMPy.
//!
//! An FMU is a zip of `modelDescription.xml`, `sources/` (the kernels `NAME.h`/`NAME.c`, the
//! model-independent implementation `flexlink_fmu.h` with `flexlink_fmi2.c` or
//! `flexlink_fmi3.c`, and the generated `flexlink_fmu_model.h`) and the shared library
//! `binaries/<platform>/NAME.<ext>` compiled from them. The description and the C table are
//! both written from one [`variables::Variables`], so they cannot disagree.
//!
//! - [`variables`] holds the variable table (names as `simulate`'s CSV columns, units, starts).
//! - [`description`] writes `modelDescription.xml`.
//! - [`table`] writes `flexlink_fmu_model.h`.
//! - [`compile`] builds the shared library with the system C compiler.
//! - [`zip`] writes the archive.

pub mod compile;
pub mod description;
pub mod table;
pub mod variables;
mod version;
pub mod zip;

pub use version::FmiVersion;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use flexlink_codegen::{printers::c_files, EquationsOfMotion};

use crate::assign::did_you_mean;
use crate::fmu::compile::CompileError;
use crate::fmu::description::{model_description, Header};
use crate::fmu::variables::Variables;

/// The model-independent C of every FMU.
const FMU_H: &str = include_str!("fmu/c/flexlink_fmu.h");
/// The FMI 2.0 functions.
const FMI2_C: &str = include_str!("fmu/c/flexlink_fmi2.c");
/// The FMI 3.0 functions.
const FMI3_C: &str = include_str!("fmu/c/flexlink_fmi3.c");

/// What to export.
#[derive(Clone, Debug)]
pub struct ExportOptions {
    /// The model file.
    pub model: PathBuf,
    /// The `.fmu` to write.
    pub out: PathBuf,
    /// The standard's version.
    pub version: FmiVersion,
    /// Start values of parameters (the others start at 0).
    pub params: BTreeMap<String, f64>,
    /// Ship the sources only, compile nothing.
    pub source_only: bool,
}

/// What an export wrote.
#[derive(Clone, Debug)]
pub struct Exported {
    /// The model's name, the FMU's model identifier.
    pub name: String,
    /// The GUID or instantiation token.
    pub guid: String,
    /// The path of the shared library inside the FMU, unless `source_only`.
    pub binary: Option<String>,
    /// The number of variables.
    pub variables: usize,
}

/// Why an FMU was not written; nothing is left at the output path then.
#[derive(Debug, thiserror::Error)]
pub enum FmuError {
    /// The model file cannot be read.
    #[error("cannot read model `{path}`: {source}")]
    Read {
        /// The path as given.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The model has errors: the rendered diagnostics.
    #[error("{0}")]
    Model(String),
    /// The C kernels cannot be emitted (a name C reserves, ...).
    #[error("{0}")]
    Emit(#[from] flexlink_codegen::EmitError),
    /// `--param` names something that is not a parameter of the model.
    #[error("`{name}` is not a parameter of model `{model}`; {hint}its parameters are {known}")]
    UnknownParameter {
        /// The name given.
        name: String,
        /// The model.
        model: String,
        /// A did-you-mean hint, or nothing.
        hint: String,
        /// The parameters, listed.
        known: String,
    },
    /// The model's name is one of the implementation's own files.
    #[error("a model named `{name}` clashes with the FMU's own C files; rename the model")]
    ReservedName {
        /// The name.
        name: String,
    },
    /// The shared library cannot be built.
    #[error(transparent)]
    Compile(#[from] CompileError),
    /// The archive cannot be assembled.
    #[error(transparent)]
    Zip(#[from] zip::ZipError),
    /// The `.fmu` cannot be written.
    #[error("cannot write `{path}`: {source}")]
    Write {
        /// The output path.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
}

/// A GUID from the model's text and the start values: FNV-1a, 128 bits, as `{8-4-4-4-12}`.
pub fn guid(text: &str, params: &BTreeMap<String, f64>, version: FmiVersion) -> String {
    let mut h: u128 = 0x6c62_272e_07bb_0142_62b8_2175_6295_c58d;
    let prime: u128 = 0x0000_0000_0100_0000_0000_0000_0000_013B;
    let mut feed = |bytes: &[u8]| {
        for &b in bytes {
            h ^= u128::from(b);
            h = h.wrapping_mul(prime);
        }
    };
    feed(text.as_bytes());
    for (k, v) in params {
        feed(k.as_bytes());
        feed(&v.to_bits().to_le_bytes());
    }
    feed(if version == FmiVersion::Two {
        b"2"
    } else {
        b"3"
    });
    feed(env!("CARGO_PKG_VERSION").as_bytes());
    let hex = format!("{h:032x}");
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    )
}

/// The files of an FMU but its binary.
#[derive(Clone, Debug)]
pub struct FmuFiles {
    /// Each file's path inside the archive and its contents.
    pub files: Vec<(String, Vec<u8>)>,
    /// The GUID or instantiation token.
    pub guid: String,
    /// The number of variables.
    pub variables: usize,
}

/// The files of an FMU of `eom` (derived from `text`, read from `file`); the binary is not
/// among them.
pub fn fmu_files(
    eom: &EquationsOfMotion,
    file: &str,
    text: &str,
    params: &BTreeMap<String, f64>,
    version: FmiVersion,
) -> Result<FmuFiles, FmuError> {
    let known = eom.parameter_names();
    if let Some(name) = params.keys().find(|k| !known.contains(&k.as_str())) {
        return Err(FmuError::UnknownParameter {
            name: name.clone(),
            model: eom.name.clone(),
            hint: did_you_mean(name, &known),
            known: known
                .iter()
                .map(|k| format!("`{k}`"))
                .collect::<Vec<_>>()
                .join(", "),
        });
    }
    if eom.name.starts_with("flexlink_fmu") || eom.name.starts_with("flexlink_fmi") {
        return Err(FmuError::ReservedName {
            name: eom.name.clone(),
        });
    }
    let kernels = c_files(eom, file)?;
    let vars = Variables::of(eom, params);
    let guid = guid(text, params, version);
    let name = &eom.name;
    let implementation = match version {
        FmiVersion::Two => ("flexlink_fmi2.c", FMI2_C),
        FmiVersion::Three => ("flexlink_fmi3.c", FMI3_C),
    };
    let sources = vec![format!("{name}.c"), implementation.0.to_string()];
    let description = eom
        .doc
        .as_deref()
        .and_then(|d| d.split("\n\n").next())
        .map(|d| d.split_whitespace().collect::<Vec<_>>().join(" "));
    let header = Header {
        name,
        guid: &guid,
        description: description.as_deref(),
        sources: &sources,
    };
    let xml = model_description(&header, &vars, version);
    let model_h = table::model_header(name, file, &guid, &vars);
    let files = vec![
        ("modelDescription.xml".to_string(), xml.into_bytes()),
        (format!("sources/{name}.h"), kernels.header.into_bytes()),
        (format!("sources/{name}.c"), kernels.source.into_bytes()),
        ("sources/flexlink_fmu.h".into(), FMU_H.as_bytes().to_vec()),
        ("sources/flexlink_fmu_model.h".into(), model_h.into_bytes()),
        (
            format!("sources/{}", implementation.0),
            implementation.1.as_bytes().to_vec(),
        ),
    ];
    Ok(FmuFiles {
        files,
        guid,
        variables: vars.list.len(),
    })
}

/// Writes the FMU `options` describe: derives the model, emits the C, compiles it (unless
/// `source_only`) and writes the archive to a temporary file renamed into place, so an error
/// leaves no partial `.fmu` behind.
pub fn export(options: &ExportOptions) -> Result<Exported, FmuError> {
    let text = std::fs::read_to_string(&options.model).map_err(|source| FmuError::Read {
        path: options.model.clone(),
        source,
    })?;
    let file = options.model.display().to_string();
    let eom = EquationsOfMotion::from_source_for_kernels(&text)
        .map_err(|d| FmuError::Model(d.render(&file, &text)))?;
    let FmuFiles {
        mut files,
        guid,
        variables,
    } = fmu_files(&eom, &file, &text, &options.params, options.version)?;
    let mut binary = None;
    if !options.source_only {
        let sources: Vec<(String, &[u8])> = files
            .iter()
            .filter_map(|(path, data)| {
                path.strip_prefix("sources/")
                    .map(|p| (p.to_string(), data.as_slice()))
            })
            .collect();
        let platform = compile::Platform::host();
        let library = compile::shared_library(&eom.name, &sources, &platform)?;
        let path = format!(
            "binaries/{}/{}.{}",
            platform.folder(options.version),
            eom.name,
            platform.extension
        );
        files.push((path.clone(), library));
        binary = Some(path);
    }
    let archive = zip::archive(&files)?;
    write_atomically(&options.out, &archive)?;
    Ok(Exported {
        name: eom.name.clone(),
        guid,
        binary,
        variables,
    })
}

/// Writes `bytes` to a temporary file beside `path` and renames it into place.
fn write_atomically(path: &Path, bytes: &[u8]) -> Result<(), FmuError> {
    let error = |source| FmuError::Write {
        path: path.to_path_buf(),
        source,
    };
    let file_name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "out.fmu".into());
    let tmp = path.with_file_name(format!(".{file_name}.{}.tmp", std::process::id()));
    if let Err(e) = std::fs::write(&tmp, bytes) {
        let _ = std::fs::remove_file(&tmp);
        return Err(error(e));
    }
    std::fs::rename(&tmp, path).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        error(e)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_guid_follows_the_text_and_the_start_values() {
        let none = BTreeMap::new();
        let one = BTreeMap::from([("k".to_string(), 1.0)]);
        let a = guid("model m;", &none, FmiVersion::Two);
        assert_eq!(a, guid("model m;", &none, FmiVersion::Two));
        assert_ne!(a, guid("model n;", &none, FmiVersion::Two));
        assert_ne!(a, guid("model m;", &one, FmiVersion::Two));
        assert_ne!(a, guid("model m;", &none, FmiVersion::Three));
        assert_eq!(a.len(), 38);
        assert!(a.starts_with('{') && a.ends_with('}'));
    }
}
