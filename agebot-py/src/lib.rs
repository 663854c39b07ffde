//! The Python package `agebot`: the library's facade (agebot-model `facade`) for Python.
//!
//! `agebot.Robot.from_path(path)`, `robot.parts`, `robot.part(name)`, `robot.simulate(path)`,
//! `part.kind`,
//! `part.actuated_names` and `part.evaluate(...)`, which returns the object `agebot eval
//! --json` prints as a dict: the same keys in the same order, vectors and matrices as numpy
//! float64 arrays, the rest as Python scalars, strings, booleans, lists and dicts. The numbers
//! are the command line's (one code path). Errors raise `agebot.ModelError`, a `ValueError`
//! whose message is the command line's. Loading and evaluating run with the GIL released.
//!
//! `agebot.Sweep.from_path(path)` reads a sweep file as `agebot sweep` does, and
//! `sweep.rows(start, end)` evaluates designs `start..end`, returning their rows as
//! `designs.csv` has them: the pieces a distributed scheduler (Dask) runs in chunks
//! (docs/distributed-sweeps.md).

use agebot_model::facade::json::{Object, check_finite};
use agebot_model::{Elbow, Error, PartKind, State, UrdfChain};
use numpy::{PyArray1, PyArray2};
use pyo3::create_exception;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use serde_json::Value;
use std::sync::Arc;

create_exception!(
    agebot,
    ModelError,
    PyValueError,
    "A robot file that cannot be loaded, or a request a part cannot answer. The message is the \
     command line's: `file:line:column` and the field for a description, the file and the \
     value for a request."
);

fn model_error(e: Error) -> PyErr {
    ModelError::new_err(e.to_string())
}

fn chain(base: Option<String>, tip: Option<String>, gravity: Option<[f64; 3]>) -> UrdfChain {
    let mut chain = UrdfChain::default();
    chain.base = base;
    chain.tip = tip;
    chain.gravity = gravity;
    chain
}

/// A validated robot description (YAML, or a URDF chain imported as `agebot import` does).
#[pyclass(module = "agebot", frozen)]
struct Robot {
    inner: Arc<agebot_model::Robot>,
}

#[pymethods]
impl Robot {
    /// Reads and validates the robot file at `path`: YAML, or a URDF file (by its `.urdf`
    /// extension), whose chain `base`, `tip` and `gravity` choose as `agebot eval --base --tip
    /// --gravity` do. Raises ModelError with every problem found, each at its file:line:column.
    #[staticmethod]
    #[pyo3(signature = (path, *, base=None, tip=None, gravity=None))]
    fn from_path(
        py: Python<'_>,
        path: std::path::PathBuf,
        base: Option<String>,
        tip: Option<String>,
        gravity: Option<[f64; 3]>,
    ) -> PyResult<Self> {
        let chain = chain(base, tip, gravity);
        let robot = py
            .detach(|| agebot_model::Robot::from_path_with(&path, &chain))
            .map_err(model_error)?;
        Ok(Self {
            inner: Arc::new(robot),
        })
    }

    /// Validates the description `text`; `origin` names it in messages. The text is a URDF
    /// when `origin` ends in `.urdf` or the text starts with `<`.
    #[staticmethod]
    #[pyo3(signature = (origin, text, *, base=None, tip=None, gravity=None))]
    fn from_str(
        py: Python<'_>,
        origin: String,
        text: String,
        base: Option<String>,
        tip: Option<String>,
        gravity: Option<[f64; 3]>,
    ) -> PyResult<Self> {
        let chain = chain(base, tip, gravity);
        let robot = py
            .detach(|| agebot_model::Robot::from_str_with(&origin, &text, &chain))
            .map_err(model_error)?;
        Ok(Self {
            inner: Arc::new(robot),
        })
    }

    /// The robot's name.
    #[getter]
    fn name(&self) -> String {
        self.inner.name().to_string()
    }

    /// The parts' names, as the description lists them.
    #[getter]
    fn parts(&self) -> Vec<String> {
        self.inner.parts().into_iter().map(String::from).collect()
    }

    /// The part `name` (serial or parallel), or `"all"`: the whole robot, every part mounted
    /// on its parent (`agebot eval --part all`). Raises ModelError for a name the robot has
    /// no part of.
    fn part(&self, name: &str) -> PyResult<Part> {
        let part = self.inner.part(name).map_err(model_error)?;
        Ok(Part {
            robot: Arc::clone(&self.inner),
            name: name.to_string(),
            kind: part.kind(),
            actuated_names: part.actuated_names(),
        })
    }

    /// Runs the scenario file at `scenario` on this robot (the interpreter), as `agebot
    /// simulate` does, and returns its samples as a dict: `scenario`, `part`, `coordinates`
    /// and `coordinate_units` (the task's), `actuators`, `force_units`, `position_units`
    /// (lists), `t` (n), `segment` (n), `x`, `xd`, `xdd` (n x task), `q`, `qd`, `qdd`,
    /// `static_forces`, `total_forces` (n x actuators): numpy float64 arrays, SI units,
    /// radians; the columns of the CSV `agebot simulate` writes. Raises ModelError for a
    /// scenario that cannot be loaded or a sample that cannot be evaluated (with its time and
    /// segment).
    fn simulate<'py>(
        &self,
        py: Python<'py>,
        scenario: std::path::PathBuf,
    ) -> PyResult<Bound<'py, PyDict>> {
        let sim = py
            .detach(|| self.inner.simulate(&scenario))
            .map_err(model_error)?;
        let dict = PyDict::new(py);
        dict.set_item("scenario", &sim.scenario)?;
        dict.set_item("part", &sim.part)?;
        dict.set_item("coordinates", &sim.coordinates)?;
        dict.set_item("coordinate_units", &sim.coordinate_units)?;
        let names: Vec<&str> = sim.actuators.iter().map(|a| a.name.as_str()).collect();
        dict.set_item("actuators", names)?;
        let units: Vec<&str> = sim.actuators.iter().map(|a| a.force_unit).collect();
        dict.set_item("force_units", units)?;
        let units: Vec<&str> = sim.actuators.iter().map(|a| a.position_unit).collect();
        dict.set_item("position_units", units)?;
        let t: Vec<f64> = sim.samples.iter().map(|s| s.motion.t).collect();
        dict.set_item("t", PyArray1::from_vec(py, t))?;
        let segment: Vec<usize> = sim.samples.iter().map(|s| s.motion.segment).collect();
        dict.set_item("segment", PyArray1::from_vec(py, segment))?;
        let columns: [(&str, SampleColumn); 8] = [
            ("x", |s| &s.motion.x),
            ("xd", |s| &s.motion.xd),
            ("xdd", |s| &s.motion.xdd),
            ("q", |s| &s.q),
            ("qd", |s| &s.qd),
            ("qdd", |s| &s.qdd),
            ("static_forces", |s| &s.static_forces),
            ("total_forces", |s| &s.total_forces),
        ];
        for (key, column) in columns {
            let rows: Vec<Vec<f64>> = sim.samples.iter().map(|s| column(s).clone()).collect();
            let array = PyArray2::from_vec2(py, &rows)
                .map_err(|e| PyValueError::new_err(e.to_string()))?;
            dict.set_item(key, array)?;
        }
        Ok(dict)
    }

    fn __repr__(&self) -> String {
        format!(
            "agebot.Robot({:?}, parts={:?})",
            self.inner.name(),
            self.inner.parts()
        )
    }
}

/// One per-sample vector of a simulation (`q`, `static_forces`, ...).
type SampleColumn = fn(&agebot_model::simulation::Sample) -> &Vec<f64>;

/// A part of a robot: `evaluate` gives every quantity of `agebot eval --json`.
#[pyclass(module = "agebot", frozen)]
struct Part {
    robot: Arc<agebot_model::Robot>,
    name: String,
    kind: PartKind,
    actuated_names: Vec<String>,
}

#[pymethods]
impl Part {
    /// The part's name.
    #[getter]
    fn name(&self) -> String {
        self.name.clone()
    }

    /// `"serial"`, `"parallel"` or `"robot"` (the whole robot, `part("all")`).
    #[getter]
    fn kind(&self) -> &'static str {
        self.kind.name()
    }

    /// The actuated joints in the order of `q`: a serial part's joints, a parallel part's
    /// actuated joints as `chain.joint`.
    #[getter]
    fn actuated_names(&self) -> Vec<String> {
        self.actuated_names.clone()
    }

    /// Evaluates the part, as `agebot eval --json` does with the same values (SI units,
    /// radians):
    ///
    /// - serial: `q` (with `qd`, `qdd`), or `x` (with `xd`, `xdd`, `elbow`, `seed`) through
    ///   the IGM; `tau` adds `forward_dynamics`, `wrench` adds `joint_forces`,
    ///   `all_solutions=True` (with `x`) adds `solutions`;
    /// - parallel: `x` (with `xd`, `xdd`), or `q` (with `seed`) through the DGM, which adds
    ///   `converged_in` and `assembly_modes`; `tau` adds `forward_dynamics`;
    /// - the whole robot (`"all"`): `x` (every task group's coordinates; with `xd` the
    ///   whole IIGM and the velocity terms) or `q` (every actuator's, the whole DGM); `tau`
    ///   adds `forward_dynamics` over every actuator.
    ///
    /// Returns a dict with the JSON contract's keys (docs/eval-json.md). Raises ModelError
    /// with the command line's message for a value of the wrong length, a value that does not
    /// apply to the part, an unreachable pose.
    #[pyo3(signature = (*, q=None, qd=None, qdd=None, x=None, xd=None, xdd=None, tau=None, wrench=None, seed=None, elbow=None, all_solutions=false))]
    #[allow(clippy::too_many_arguments)]
    fn evaluate<'py>(
        &self,
        py: Python<'py>,
        q: Option<Vec<f64>>,
        qd: Option<Vec<f64>>,
        qdd: Option<Vec<f64>>,
        x: Option<Vec<f64>>,
        xd: Option<Vec<f64>>,
        xdd: Option<Vec<f64>>,
        tau: Option<Vec<f64>>,
        wrench: Option<Vec<f64>>,
        seed: Option<Vec<f64>>,
        elbow: Option<String>,
        all_solutions: bool,
    ) -> PyResult<Bound<'py, PyDict>> {
        let elbow = match elbow.as_deref() {
            None => None,
            Some("positive") => Some(Elbow::Positive),
            Some("negative") => Some(Elbow::Negative),
            Some(other) => {
                return Err(ModelError::new_err(format!(
                    "elbow is \"positive\" or \"negative\", not {other:?}"
                )));
            }
        };
        let object = py
            .detach(|| -> Result<Object, Error> {
                let mut state = State::default();
                state.q = q.as_deref();
                state.qd = qd.as_deref();
                state.qdd = qdd.as_deref();
                state.x = x.as_deref();
                state.xd = xd.as_deref();
                state.xdd = xdd.as_deref();
                state.tau = tau.as_deref();
                state.wrench = wrench.as_deref();
                state.seed = seed.as_deref();
                state.elbow = elbow;
                state.all_solutions = all_solutions;
                let object = self.robot.part(&self.name)?.evaluate(&state)?.to_json();
                check_finite(&object).map_err(|message| Error::Request {
                    file: self.robot.file().to_string(),
                    message,
                })?;
                Ok(object)
            })
            .map_err(model_error)?;
        to_dict(py, &object)
    }

    fn __repr__(&self) -> String {
        format!("agebot.Part({:?}, kind={:?})", self.name, self.kind.name())
    }
}

/// The keys whose values are lists in Python (of names, flags, violations), even when empty.
const LIST_KEYS: [&str; 6] = [
    "limit_violations",
    "joint_names",
    "task_names",
    "actuated_names",
    "x_names",
    "solutions_within_limits",
];

/// The evaluation as a dict. An empty list of solutions or assembly modes is a 0 x n array,
/// with n the length of `q` or `x`.
fn to_dict<'py>(py: Python<'py>, object: &Object) -> PyResult<Bound<'py, PyDict>> {
    let dict = PyDict::new(py);
    let width = |key: &str| {
        object
            .get(key)
            .and_then(Value::as_array)
            .map_or(0, Vec::len)
    };
    for (key, value) in object {
        let py_value = match (key.as_str(), value) {
            ("solutions", Value::Array(rows)) if rows.is_empty() => {
                PyArray2::<f64>::zeros(py, [0, width("q")], false).into_any()
            }
            ("assembly_modes", Value::Array(rows)) if rows.is_empty() => {
                PyArray2::<f64>::zeros(py, [0, width("x")], false).into_any()
            }
            (key, Value::Array(items)) if LIST_KEYS.contains(&key) => {
                let list = PyList::empty(py);
                for item in items {
                    list.append(to_py(py, item)?)?;
                }
                list.into_any()
            }
            _ => to_py(py, value)?,
        };
        dict.set_item(key, py_value)?;
    }
    Ok(dict)
}

/// A JSON value as Python: an array of numbers is a float64 vector, an array of such arrays of
/// one length a float64 matrix; other arrays are lists.
fn to_py<'py>(py: Python<'py>, value: &Value) -> PyResult<Bound<'py, PyAny>> {
    Ok(match value {
        Value::Null => py.None().into_bound(py),
        Value::Bool(b) => b.into_pyobject(py)?.to_owned().into_any(),
        Value::Number(n) => match (n.as_u64(), n.as_i64()) {
            (Some(u), _) if !n.is_f64() => u.into_pyobject(py)?.into_any(),
            (_, Some(i)) if !n.is_f64() => i.into_pyobject(py)?.into_any(),
            _ => n.as_f64().unwrap_or(f64::NAN).into_pyobject(py)?.into_any(),
        },
        Value::String(s) => s.into_pyobject(py)?.into_any(),
        Value::Array(items) => {
            if let Some(v) = numbers(items) {
                PyArray1::from_vec(py, v).into_any()
            } else if let Some(rows) = matrix(items) {
                PyArray2::from_vec2(py, &rows)
                    .map_err(|e| PyValueError::new_err(e.to_string()))?
                    .into_any()
            } else {
                let list = PyList::empty(py);
                for item in items {
                    list.append(to_py(py, item)?)?;
                }
                list.into_any()
            }
        }
        Value::Object(map) => {
            let dict = PyDict::new(py);
            for (k, v) in map {
                dict.set_item(k, to_py(py, v)?)?;
            }
            dict.into_any()
        }
    })
}

/// The values of an array of floats (an empty array is an empty vector).
fn numbers(items: &[Value]) -> Option<Vec<f64>> {
    items
        .iter()
        .map(|v| {
            v.as_number()
                .filter(|n| n.is_f64())
                .and_then(|n| n.as_f64())
        })
        .collect()
}

/// The rows of a non-empty array of float arrays of one length.
fn matrix(items: &[Value]) -> Option<Vec<Vec<f64>>> {
    let rows: Vec<Vec<f64>> = items
        .iter()
        .map(|row| row.as_array().and_then(|r| numbers(r)))
        .collect::<Option<_>>()?;
    let width = rows.first()?.len();
    rows.iter().all(|r| r.len() == width).then_some(rows)
}

/// The Python module `agebot._agebot`, re-exported by the package `agebot`.
/// A sweep file (docs/sweep-format.md), read and checked as `agebot sweep` reads it: its base
/// robot, scenarios, parameters and designs (in the command line's order, deterministic for a
/// seed).
#[pyclass(module = "agebot", frozen)]
struct Sweep {
    inner: Arc<agebot_model::sweep::Sweep>,
    path: std::path::PathBuf,
}

#[pymethods]
impl Sweep {
    /// Reads and checks the sweep file at `path`, its robot and its scenarios (relative paths
    /// resolved against the sweep file's directory). Raises ModelError with every problem
    /// found, each at its file:line:column.
    #[staticmethod]
    fn from_path(py: Python<'_>, path: std::path::PathBuf) -> PyResult<Self> {
        let sweep = py
            .detach(|| agebot_model::sweep::Sweep::from_path(&path))
            .map_err(|e| ModelError::new_err(e.to_string()))?;
        Ok(Self {
            inner: Arc::new(sweep),
            path,
        })
    }

    /// The number of designs (rows of `designs.csv`).
    #[getter]
    fn design_count(&self) -> usize {
        self.inner.designs.len()
    }

    fn __len__(&self) -> usize {
        self.inner.designs.len()
    }

    /// The header of `designs.csv`: `design`, the parameters, `status`, the objectives,
    /// `margin:NAME` per constraint, `reason`.
    #[getter]
    fn header(&self) -> Vec<String> {
        agebot_model::sweep::rows::header(&self.inner)
    }

    /// Evaluates designs `start..end` (0-based, `end` excluded) one after the other, with the
    /// GIL released, and returns their rows as `designs.csv` has them: lists of strings, the
    /// numbers in their shortest round-trip form, a failed design's reason last. Raises
    /// ModelError for a range outside `0..=len(sweep)` or with `start > end`.
    fn rows(&self, py: Python<'_>, start: usize, end: usize) -> PyResult<Vec<Vec<String>>> {
        let n = self.inner.designs.len();
        if start > end || end > n {
            return Err(ModelError::new_err(format!(
                "`{}`: designs {start}..{end} are not a range of its {n} designs (0 <= start <= end <= {n})",
                self.path.display()
            )));
        }
        let sweep = Arc::clone(&self.inner);
        Ok(py.detach(move || {
            (start..end)
                .map(|i| {
                    let outcome = sweep.evaluate(&sweep.designs[i]);
                    agebot_model::sweep::rows::row(&sweep, i, &outcome)
                })
                .collect()
        }))
    }

    fn __repr__(&self) -> String {
        format!(
            "agebot.Sweep({:?}, designs={})",
            self.path.display().to_string(),
            self.inner.designs.len()
        )
    }
}

#[pymodule]
fn _agebot(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Robot>()?;
    m.add_class::<Part>()?;
    m.add_class::<Sweep>()?;
    m.add("ModelError", m.py().get_type::<ModelError>())?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
