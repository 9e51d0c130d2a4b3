//! The reader of scenario files: TOML parsed with the span of every value, each value checked
//! and converted into a [`Scenario`], every error naming its key and location.

use std::ops::Range;
use std::path::{Path, PathBuf};

use toml::de::{DeTable, DeValue};
use toml::Spanned;

use super::{
    line_column, ArmSpec, Instants, IntegratorSpec, Location, Method, Scenario, ScenarioError,
    Value, MAX_ROWS,
};

/// The top-level keys, for "did you mean" hints.
const KEYS: &[&str] = &[
    "model",
    "t_end",
    "output_interval",
    "stop_when",
    "record_when",
    "plot",
    "params",
    "initial",
    "initial_velocity",
    "inputs",
    "prescribed",
    "integrator",
    "record",
    "arm",
];

/// The keys of `[integrator]`.
const INTEGRATOR_KEYS: &[&str] = &[
    "method",
    "rtol",
    "atol",
    "step",
    "alpha",
    "max_step",
    "newton_rtol",
    "newton_atol",
    "jacobian",
    "linear_solve",
    "velocity_error",
];

struct Reader<'a> {
    text: &'a str,
    file: String,
}

impl Reader<'_> {
    fn at(&self, span: Range<usize>, key: &str) -> Location {
        let (line, column) = line_column(self.text, span.start);
        Location {
            file: self.file.clone(),
            line,
            column,
            key: key.to_string(),
        }
    }

    /// The file as a whole, for a key it lacks: there is no place to point at.
    fn whole_file(&self, key: &str) -> Location {
        Location {
            file: self.file.clone(),
            line: 0,
            column: 0,
            key: key.to_string(),
        }
    }

    fn err(&self, span: Range<usize>, key: &str, message: impl Into<String>) -> ScenarioError {
        ScenarioError {
            location: self.at(span, key),
            message: message.into(),
        }
    }

    fn number(&self, v: &Spanned<DeValue<'_>>, key: &str) -> Result<f64, ScenarioError> {
        let parsed = match v.get_ref() {
            DeValue::Integer(i) if i.radix() == 10 => {
                i.as_str().replace('_', "").parse::<f64>().ok()
            }
            DeValue::Integer(i) => i64::from_str_radix(&i.as_str().replace('_', ""), i.radix())
                .ok()
                .map(|x| x as f64),
            DeValue::Float(f) => f.as_str().replace('_', "").parse::<f64>().ok(),
            other => {
                return Err(self.err(
                    v.span(),
                    key,
                    format!("expected a number, found a {}", other.type_str()),
                ))
            }
        };
        match parsed {
            Some(x) if x.is_finite() => Ok(x),
            Some(x) => Err(self.err(v.span(), key, format!("`{key}` = {x} must be finite"))),
            None => Err(self.err(v.span(), key, "expected a number")),
        }
    }

    fn string(&self, v: &Spanned<DeValue<'_>>, key: &str) -> Result<String, ScenarioError> {
        match v.get_ref() {
            DeValue::String(s) => Ok(s.to_string()),
            other => Err(self.err(
                v.span(),
                key,
                format!("expected a string, found a {}", other.type_str()),
            )),
        }
    }

    /// One of a fixed set of spellings, each naming a value. The first spelling of each entry is
    /// the one the error lists; the others are accepted aliases.
    fn choice<T: Copy>(
        &self,
        v: &Spanned<DeValue<'_>>,
        key: &str,
        what: &str,
        options: &[(&[&str], T)],
    ) -> Result<T, ScenarioError> {
        let given = self.string(v, key)?;
        if let Some((_, value)) = options
            .iter()
            .find(|(names, _)| names.contains(&given.as_str()))
        {
            return Ok(*value);
        }
        let known: Vec<String> = options
            .iter()
            .map(|(names, _)| format!("`{}`", names[0]))
            .collect();
        Err(self.err(
            v.span(),
            key,
            format!("unknown {what} `{given}`; known: {}", known.join(", ")),
        ))
    }

    fn table<'t, 'i>(
        &self,
        v: &'t Spanned<DeValue<'i>>,
        key: &str,
    ) -> Result<&'t DeTable<'i>, ScenarioError> {
        match v.get_ref() {
            DeValue::Table(t) => Ok(t),
            other => Err(self.err(
                v.span(),
                key,
                format!("expected a table `[{key}]`, found a {}", other.type_str()),
            )),
        }
    }

    /// A string value's location shifted to the start of its text (past the quote).
    fn string_at(&self, v: &Spanned<DeValue<'_>>, key: &str) -> Location {
        let mut at = self.at(v.span(), key);
        at.column += 1;
        at
    }

    /// The entries of table `table`, each read by `read` and located by `locate`.
    fn values<T>(
        &self,
        v: &Spanned<DeValue<'_>>,
        table: &str,
        read: impl Fn(&Self, &Spanned<DeValue<'_>>, &str) -> Result<T, ScenarioError>,
        locate: impl Fn(&Self, &Spanned<DeValue<'_>>, &str) -> Location,
    ) -> Result<Vec<Value<T>>, ScenarioError> {
        let mut out = Vec::new();
        for (k, v) in self.table(v, table)?.iter() {
            let key = format!("{table}.{}", k.get_ref());
            out.push(Value {
                name: k.get_ref().to_string(),
                value: read(self, v, &key)?,
                at: locate(self, v, &key),
            });
        }
        Ok(out)
    }

    fn numbers(
        &self,
        v: &Spanned<DeValue<'_>>,
        table: &str,
    ) -> Result<Vec<Value<f64>>, ScenarioError> {
        self.values(v, table, Self::number, |r, v, key| r.at(v.span(), key))
    }

    fn strings(
        &self,
        v: &Spanned<DeValue<'_>>,
        table: &str,
    ) -> Result<Vec<Value<String>>, ScenarioError> {
        self.values(v, table, Self::string, Self::string_at)
    }

    fn string_list(
        &self,
        v: &Spanned<DeValue<'_>>,
        key: &str,
    ) -> Result<Vec<Value<String>>, ScenarioError> {
        let DeValue::Array(items) = v.get_ref() else {
            return Err(self.err(v.span(), key, "expected an array of strings"));
        };
        let mut out = Vec::new();
        for (i, item) in items.iter().enumerate() {
            let k = format!("{key}[{i}]");
            out.push(Value {
                name: k.clone(),
                value: self.string(item, &k)?,
                at: self.string_at(item, &k),
            });
        }
        Ok(out)
    }
}

impl Reader<'_> {
    /// `plot = ["theta", ["q1", "q2"]]`: a string is a panel of one column, an array of
    /// strings a panel of several.
    fn panels(
        &self,
        v: &Spanned<DeValue<'_>>,
        key: &str,
    ) -> Result<Vec<Vec<Value<String>>>, ScenarioError> {
        let DeValue::Array(items) = v.get_ref() else {
            return Err(self.err(
                v.span(),
                key,
                "expected an array of columns, e.g. `[\"theta\", [\"q1\", \"q2\"]]`",
            ));
        };
        let mut out = Vec::new();
        for (i, item) in items.iter().enumerate() {
            let k = format!("{key}[{i}]");
            match item.get_ref() {
                DeValue::Array(_) => {
                    let panel = self.string_list(item, &k)?;
                    if panel.is_empty() {
                        return Err(self.err(item.span(), &k, "a panel names at least one column"));
                    }
                    out.push(panel);
                }
                _ => out.push(vec![Value {
                    name: k.clone(),
                    value: self.string(item, &k)?,
                    at: self.string_at(item, &k),
                }]),
            }
        }
        Ok(out)
    }
}

impl Scenario {
    /// Parses a scenario. `file` names it in messages; `base` is the directory that a relative
    /// `model` path is resolved against.
    pub fn parse(text: &str, file: &str, base: &Path) -> Result<Scenario, ScenarioError> {
        let r = Reader {
            text,
            file: file.to_string(),
        };
        let doc = DeTable::parse(text).map_err(|e| {
            let span = e.span().unwrap_or(0..0);
            let message = e.message().trim_end_matches('\n');
            let key = text.get(span.clone()).unwrap_or("").trim();
            if message == "duplicate key" && !key.is_empty() {
                let key = key.trim_matches(['"', '\'']);
                return r.err(
                    span,
                    key,
                    format!("duplicate key `{key}`: each key is given once"),
                );
            }
            r.err(span, "", format!("invalid TOML: {message}"))
        })?;
        let mut model = None;
        let mut s = Scenario {
            model: PathBuf::new(),
            model_at: r.at(0..0, "model"),
            params: Vec::new(),
            params_at: r.whole_file("params"),
            initial: Vec::new(),
            initial_velocity: Vec::new(),
            inputs: Vec::new(),
            record: Vec::new(),
            prescribed: Vec::new(),
            integrator: IntegratorSpec {
                method: Method::Dopri5,
                rtol: None,
                atol: None,
                step: None,
                alpha: None,
                max_step: None,
                newton_rtol: None,
                newton_atol: None,
                finite_differences: false,
                dense_solve: false,
                velocity_error_per_step: false,
            },
            t_end: f64::NAN,
            output_interval: f64::NAN,
            stop_when: Vec::new(),
            record_when: Vec::new(),
            plot: Vec::new(),
            arm: ArmSpec::default(),
            file: file.to_string(),
        };
        let mut seen_t_end = false;
        let (mut t_end_at, mut interval_at) = (0..0, None);
        for (k, v) in doc.get_ref().iter() {
            let key = k.get_ref().as_ref();
            match key {
                "model" => {
                    let path = r.string(v, key)?;
                    s.model_at = r.string_at(v, key);
                    if path.trim().is_empty() {
                        return Err(r.err(v.span(), key, "`model` is empty: give the model file's path"));
                    }
                    let p = PathBuf::from(&path);
                    model = Some(if p.is_absolute() { p } else { base.join(p) });
                }
                "t_end" => {
                    t_end_at = v.span();
                    s.t_end = r.number(v, key)?;
                    seen_t_end = true;
                    if s.t_end <= 0.0 {
                        return Err(r.err(v.span(), key, format!("`t_end` = {} must be positive", s.t_end)));
                    }
                }
                "output_interval" => {
                    interval_at = Some(v.span());
                    s.output_interval = r.number(v, key)?;
                    if s.output_interval <= 0.0 {
                        return Err(r.err(
                            v.span(),
                            key,
                            format!("`output_interval` = {} must be positive", s.output_interval),
                        ));
                    }
                }
                "params" => {
                    s.params = r.numbers(v, key)?;
                    s.params_at = r.at(k.span(), key);
                }
                "initial" => s.initial = r.numbers(v, key)?,
                "initial_velocity" => s.initial_velocity = r.numbers(v, key)?,
                "inputs" => s.inputs = r.strings(v, key)?,
                "record" => s.record = r.strings(v, key)?,
                "stop_when" => s.stop_when = r.string_list(v, key)?,
                "record_when" => s.record_when = r.string_list(v, key)?,
                "prescribed" => s.prescribed = r.strings(v, key)?,
                "plot" => s.plot = r.panels(v, key)?,
                "arm" => s.arm = Self::arm(&r, v)?,
                "integrator" => s.integrator = Self::integrator(&r, v)?,
                other => {
                    return Err(r.err(
                        k.span(),
                        other,
                        format!(
                            "unknown key `{other}`; {}known: model, t_end, output_interval, stop_when, record_when, plot, [params], [initial], [initial_velocity], [inputs], [prescribed], [integrator], [record], [arm]",
                            crate::assign::did_you_mean(other, KEYS)
                        ),
                    ))
                }
            }
        }
        // Every key the file lacks, in one message about the file.
        let mut missing = Vec::new();
        if model.is_none() {
            missing.push(("model", "`model = \"path/to/model.flex\"`"));
        }
        if !seen_t_end {
            missing.push(("t_end", "`t_end` (the end time, positive)"));
        }
        if !missing.is_empty() {
            let keys: Vec<&str> = missing.iter().map(|(k, _)| *k).collect();
            let what: Vec<&str> = missing.iter().map(|(_, w)| *w).collect();
            return Err(ScenarioError {
                location: r.whole_file(&keys.join(", ")),
                message: format!("missing {}", what.join(" and ")),
            });
        }
        s.model = model.unwrap_or_default();
        if s.output_interval.is_nan() {
            s.output_interval = s.t_end / 500.0;
        }
        let rows = s.t_end / s.output_interval;
        if rows > MAX_ROWS {
            let span = interval_at.unwrap_or(t_end_at);
            return Err(r.err(span, "output_interval", format!("`t_end` = {:e} over `output_interval` = {:e} is {rows:.3e} rows, above the limit of {MAX_ROWS:e}: raise `output_interval` or shorten `t_end`", s.t_end, s.output_interval)));
        }
        Ok(s)
    }

    fn arm(r: &Reader<'_>, v: &Spanned<DeValue<'_>>) -> Result<ArmSpec, ScenarioError> {
        let mut spec = ArmSpec::default();
        for (k, v) in r.table(v, "arm")?.iter() {
            let name = k.get_ref().as_ref();
            let key = format!("arm.{name}");
            match name {
                "instants" => {
                    spec.instants = match v.get_ref() {
                        DeValue::Array(items) => {
                            let mut times = Vec::new();
                            for (i, item) in items.iter().enumerate() {
                                let t = r.number(item, &format!("{key}[{i}]"))?;
                                if t < 0.0 {
                                    return Err(r.err(
                                        item.span(),
                                        &key,
                                        format!("the instant {t} must not be negative"),
                                    ));
                                }
                                times.push(t);
                            }
                            Instants::Times(times)
                        }
                        _ => {
                            let n = r.number(v, &key)?;
                            if n.fract() != 0.0 || !(1.0..=1000.0).contains(&n) {
                                return Err(r.err(v.span(), &key, format!("`{key}` = {n} must be a whole number of instants from 1 to 1000, or a list of times")));
                            }
                            Instants::Count(n as usize)
                        }
                    }
                }
                "exaggeration" => {
                    let x = r.number(v, &key)?;
                    if x <= 0.0 {
                        return Err(r.err(
                            v.span(),
                            &key,
                            format!("`{key}` = {x} must be positive"),
                        ));
                    }
                    spec.exaggeration = x;
                }
                other => {
                    return Err(r.err(
                        k.span(),
                        &key,
                        format!("unknown arm setting `{other}`; known: instants, exaggeration"),
                    ))
                }
            }
        }
        Ok(spec)
    }

    fn integrator(
        r: &Reader<'_>,
        v: &Spanned<DeValue<'_>>,
    ) -> Result<IntegratorSpec, ScenarioError> {
        let mut spec = IntegratorSpec {
            method: Method::Dopri5,
            rtol: None,
            atol: None,
            step: None,
            alpha: None,
            max_step: None,
            newton_rtol: None,
            newton_atol: None,
            finite_differences: false,
            dense_solve: false,
            velocity_error_per_step: false,
        };
        for (k, v) in r.table(v, "integrator")?.iter() {
            let name = k.get_ref().as_ref();
            let key = format!("integrator.{name}");
            let positive = |x: f64| -> Result<Option<f64>, ScenarioError> {
                if x > 0.0 {
                    Ok(Some(x))
                } else {
                    Err(r.err(v.span(), &key, format!("`{key}` = {x} must be positive")))
                }
            };
            match name {
                "method" => {
                    spec.method = r.choice(
                        v,
                        &key,
                        "method",
                        &[
                            (&["rk4"], Method::Rk4),
                            (&["dopri5"], Method::Dopri5),
                            (&["hht", "hht-alpha"], Method::Hht),
                            (&["radau", "radau5"], Method::Radau),
                        ],
                    )?
                }
                "rtol" => spec.rtol = positive(r.number(v, &key)?)?,
                "atol" => spec.atol = positive(r.number(v, &key)?)?,
                "step" => spec.step = positive(r.number(v, &key)?)?,
                "max_step" => spec.max_step = positive(r.number(v, &key)?)?,
                "newton_rtol" => spec.newton_rtol = positive(r.number(v, &key)?)?,
                "newton_atol" => spec.newton_atol = positive(r.number(v, &key)?)?,
                "alpha" => {
                    let a = r.number(v, &key)?;
                    if !(-1.0 / 3.0..=0.0).contains(&a) {
                        return Err(r.err(v.span(), &key, format!("`alpha` = {a} must lie in [-1/3, 0]")));
                    }
                    spec.alpha = Some(a);
                }
                "linear_solve" => {
                    spec.dense_solve = r.choice(
                        v,
                        &key,
                        "linear_solve",
                        &[(&["structured"], false), (&["dense"], true)],
                    )?
                }
                "velocity_error" => {
                    spec.velocity_error_per_step = r.choice(
                        v,
                        &key,
                        "velocity_error",
                        &[(&["full"], false), (&["per-step"], true)],
                    )?
                }
                "jacobian" => {
                    spec.finite_differences = r.choice(
                        v,
                        &key,
                        "jacobian",
                        &[(&["exact"], false), (&["finite-differences"], true)],
                    )?
                }
                other => {
                    return Err(r.err(
                        k.span(),
                        &key,
                        format!(
                            "unknown integrator setting `{other}`; {}known: method, rtol, atol, step, alpha, max_step, newton_rtol, newton_atol, jacobian, linear_solve, velocity_error",
                            crate::assign::did_you_mean(other, INTEGRATOR_KEYS)
                        ),
                    ))
                }
            }
        }
        Ok(spec)
    }
}
