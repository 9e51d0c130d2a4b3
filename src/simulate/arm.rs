//! The arm at chosen instants: the model's `shape` items evaluated at the sampled rows, what
//! the strobe picture and the animation draw (in the inertial plane, or for shapes in space
//! as a top view and a side view). Deflections may be
//! exaggerated about the rigid arm (the same configuration with every elastic coordinate at
//! zero), so that a stiff beam's bending shows; the factor is stated on the pictures.

use super::figure::ShapeError;
use super::scenario::{ArmSpec, Instants};
use crate::model::{Allocator, DefaultAllocator, Dim, Evaluation, Model, ShapeInfo, Vector};

/// Most frames an animation holds; longer runs are subsampled evenly.
const MAX_FRAMES: usize = 240;

/// Most positions on the traced path of a point; longer runs are subsampled evenly.
const MAX_PATH: usize = 2000;

/// The shapes of a model at one instant: per shape, its positions `[x, y, z]` (`z` zero for
/// a shape in the plane).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Frame {
    /// The time.
    pub t: f64,
    /// One list of positions per shape, in [`ArmFrames::shapes`] order.
    pub shapes: Vec<Vec<[f64; 3]>>,
}

/// What one panel of a picture shows: two axes of the positions, horizontal then vertical.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct View {
    /// How the panel is captioned (empty for the one view of a planar arm).
    pub name: &'static str,
    /// The indices of the horizontal and vertical axes in a position (`0` x, `1` y, `2` z).
    pub axes: [usize; 2],
}

impl View {
    /// The names of the two axes, e.g. `["x", "z"]`.
    pub fn axis_names(&self) -> [&'static str; 2] {
        self.axes.map(|i| ["x", "y", "z"][i.min(2)])
    }
}

/// The one view of an arm in the plane.
const PLANE: [View; 1] = [View {
    name: "",
    axes: [0, 1],
}];

/// The views of an arm in space (z up): from above, and from the side along -y.
const SPACE: [View; 2] = [
    View {
        name: "top view",
        axes: [0, 1],
    },
    View {
        name: "side view",
        axes: [0, 2],
    },
];

/// The arm at the instants of a run's pictures.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ArmFrames {
    /// The model's shapes; none for a model without `shape` items (then nothing is drawn).
    pub shapes: Vec<ShapeInfo>,
    /// The instants of the strobe picture.
    pub strobe: Vec<Frame>,
    /// Evenly spaced frames over the whole run, for the animation.
    pub frames: Vec<Frame>,
    /// The path of each point shape (or, without points, of each curve's far end) over the
    /// run.
    pub paths: Vec<(String, Vec<[f64; 3]>)>,
    /// The factor the deflections are drawn with (1: to scale).
    pub exaggeration: f64,
    /// Why the shapes could not be evaluated, when they could not.
    pub error: Option<String>,
}

impl ArmFrames {
    /// The panels a picture of these shapes has: one for an arm in the plane, a top and a side
    /// view when a shape is in space.
    pub fn views(&self) -> &'static [View] {
        if self.shapes.iter().any(|s| s.dimension == 3) {
            &SPACE
        } else {
            &PLANE
        }
    }
}

/// The frames of a run's rows (time, then the coordinates, as the CSV holds them).
pub(super) fn arm_frames<D: Dim, M: Model<D> + ?Sized>(
    model: &M,
    rows: &[Vec<f64>],
    spec: &ArmSpec,
) -> ArmFrames
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    let shapes = model.shapes().to_vec();
    let mut arm = ArmFrames {
        exaggeration: spec.exaggeration,
        ..ArmFrames::default()
    };
    if shapes.is_empty() || rows.is_empty() {
        arm.shapes = shapes;
        return arm;
    }
    let elastic = elastic_coordinates(model);
    let eval = Evaluator {
        model,
        shapes: &shapes,
        elastic: &elastic,
        exaggeration: spec.exaggeration,
    };
    let result = (|| -> Result<(), ShapeError> {
        for i in strobe_rows(rows, &spec.instants) {
            arm.strobe.push(eval.frame(&rows[i])?);
        }
        let stride = rows.len().div_ceil(MAX_FRAMES).max(1);
        for row in rows.iter().step_by(stride) {
            arm.frames.push(eval.frame(row)?);
        }
        if let Some(last) = rows.last() {
            if arm.frames.last().map(|f| f.t) != last.first().copied() {
                arm.frames.push(eval.frame(last)?);
            }
        }
        let stride = rows.len().div_ceil(MAX_PATH).max(1);
        let traced = traced_ends(&shapes);
        arm.paths = traced
            .iter()
            .map(|(s, _)| (shapes[*s].name.clone(), Vec::new()))
            .collect();
        for row in rows.iter().step_by(stride).chain(rows.last()) {
            let frame = eval.frame(row)?;
            for (path, (s, k)) in arm.paths.iter_mut().zip(&traced) {
                if let Some(p) = frame.shapes[*s].get(*k) {
                    path.1.push(*p);
                }
            }
        }
        Ok(())
    })();
    if let Err(e) = result {
        arm.error = Some(e.to_string());
        arm.strobe.clear();
        arm.frames.clear();
        arm.paths.clear();
    }
    arm.shapes = shapes;
    arm
}

/// The position each path traces: every point shape, or without one the far end of every
/// curve; `(shape, position index)`.
fn traced_ends(shapes: &[ShapeInfo]) -> Vec<(usize, usize)> {
    let points: Vec<(usize, usize)> = shapes
        .iter()
        .enumerate()
        .filter(|(_, s)| !s.curve)
        .map(|(i, _)| (i, 0))
        .collect();
    if !points.is_empty() {
        return points;
    }
    shapes
        .iter()
        .enumerate()
        .map(|(i, s)| (i, s.points.saturating_sub(1)))
        .collect()
}

/// The rows nearest the chosen instants, in time order, without repeats.
fn strobe_rows(rows: &[Vec<f64>], instants: &Instants) -> Vec<usize> {
    let time = |i: usize| rows[i].first().copied().unwrap_or(f64::NAN);
    let (t0, t1) = (time(0), time(rows.len() - 1));
    let times: Vec<f64> = match instants {
        Instants::Count(1) => vec![t1],
        Instants::Count(n) => (0..*n)
            .map(|k| t0 + (t1 - t0) * k as f64 / (*n - 1) as f64)
            .collect(),
        Instants::Times(ts) => {
            // A time past the end of a run that stopped early is left out.
            let step = if rows.len() > 1 {
                (t1 - t0) / (rows.len() - 1) as f64
            } else {
                0.0
            };
            ts.iter()
                .copied()
                .filter(|t| *t <= t1 + step / 2.0)
                .collect()
        }
    };
    let mut out: Vec<usize> = times
        .iter()
        .map(|t| {
            let i = rows.partition_point(|r| r.first().is_some_and(|x| x < t));
            match i {
                0 => 0,
                i if i >= rows.len() => rows.len() - 1,
                i if (time(i) - t).abs() < (t - time(i - 1)).abs() => i,
                i => i - 1,
            }
        })
        .collect();
    out.sort_unstable();
    out.dedup();
    out
}

/// The coordinates the elastic stiffness acts on (a nonzero diagonal of the constant `K`): a
/// beam's deflections and slopes, the amplitudes of its modes; the others (angles, a
/// particle's position) move the arm rigidly.
fn elastic_coordinates<D: Dim, M: Model<D> + ?Sized>(model: &M) -> Vec<bool>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    let dim = model.dimension();
    // On a mesh the field's coordinates are the elastic ones, known without forming K.
    if let Some(s) = model.mass_structure() {
        let band = s.band_start..s.band_start + s.band_len;
        return (0..dim.value()).map(|i| band.contains(&i)).collect();
    }
    let zero = Vector::zeros_generic(dim, nalgebra::Const::<1>);
    let inputs = vec![0.0; model.inputs().len()];
    let mut e = Evaluation::with_dimension(dim);
    match model.eval(&zero, &zero, &inputs, &mut e) {
        Ok(()) => (0..dim.value())
            .map(|i| e.stiffness[(i, i)] != 0.0)
            .collect(),
        Err(_) => vec![false; dim.value()],
    }
}

struct Evaluator<'a, M: ?Sized> {
    model: &'a M,
    shapes: &'a [ShapeInfo],
    elastic: &'a [bool],
    exaggeration: f64,
}

impl<M: ?Sized> Evaluator<'_, M> {
    /// The shapes at one row: `rigid + k (actual - rigid)` for an exaggeration `k`.
    fn frame<D: Dim>(&self, row: &[f64]) -> Result<Frame, ShapeError>
    where
        M: Model<D>,
        DefaultAllocator: Allocator<D> + Allocator<D, D>,
    {
        let dim = self.model.dimension();
        let n = dim.value();
        let coordinates = row.get(1..1 + n).ok_or(ShapeError::ShortRow)?;
        let q =
            Vector::from_iterator_generic(dim, nalgebra::Const::<1>, coordinates.iter().copied());
        let total: usize = self.shapes.iter().map(|s| s.dimension * s.points).sum();
        let mut values = vec![0.0; total];
        self.model.eval_shapes(&q, &mut values)?;
        if self.exaggeration != 1.0 && self.elastic.iter().any(|e| *e) {
            let mut rigid = q.clone();
            for (r, e) in rigid.iter_mut().zip(self.elastic) {
                if *e {
                    *r = 0.0;
                }
            }
            let mut base = vec![0.0; total];
            self.model.eval_shapes(&rigid, &mut base)?;
            for (v, b) in values.iter_mut().zip(&base) {
                *v = b + self.exaggeration * (*v - b);
            }
        }
        let mut shapes = Vec::with_capacity(self.shapes.len());
        let mut rest = values.as_slice();
        for s in self.shapes {
            let (own, after) = rest.split_at((s.dimension * s.points).min(rest.len()));
            rest = after;
            let position = |c: &[f64]| [0, 1, 2].map(|i| c.get(i).copied().unwrap_or(0.0));
            shapes.push(own.chunks_exact(s.dimension.max(1)).map(position).collect());
        }
        Ok(Frame {
            t: row.first().copied().unwrap_or(f64::NAN),
            shapes,
        })
    }
}
