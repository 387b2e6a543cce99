//! Picking: what a traversed primitive's path is, the nearest one a ray hits, and the same pick
//! through GL selection mode.

use crate::error::Result;
use crate::scene::camera::Ray;
use crate::scene::Surface;

use super::{invalid, StructureId};

/// One level of a pick path: the structure, the element's index in it (0-based) and the
/// names in effect there.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct PickLevel {
    /// The structure.
    pub structure: StructureId,
    /// The structure's name.
    pub structure_name: Option<String>,
    /// The element: an EXECUTE STRUCTURE on the way down, the primitive at the end.
    pub element: usize,
}

/// Where a traversed primitive came from: from the posted structure down to the primitive,
/// and the pick name in effect at the primitive.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct PickPath {
    /// The levels, outermost first.
    pub levels: Vec<PickLevel>,
    /// The primitive's pick name.
    pub name: Option<String>,
}

impl PickPath {
    /// The structure and element of the primitive itself.
    pub fn target(&self) -> (StructureId, usize) {
        let last = self.levels.last().expect("a path has a level");
        (last.structure, last.element)
    }

    /// The name a user knows the primitive by: its pick name, else the innermost structure
    /// name on the path, else "unnamed".
    pub fn display_name(&self) -> String {
        self.name
            .clone()
            .or_else(|| {
                self.levels
                    .iter()
                    .rev()
                    .find_map(|l| l.structure_name.clone())
            })
            .unwrap_or_else(|| "unnamed".into())
    }
}

impl std::fmt::Display for PickPath {
    /// `robot-arm/hand` style: the named structures, then the pick name, then the element
    /// numbers, e.g. `robot-arm > ball (structure 2, element 3)`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let mut names: Vec<String> = self
            .levels
            .iter()
            .filter_map(|l| l.structure_name.clone())
            .collect();
        if let Some(n) = &self.name {
            names.push(n.clone());
        }
        if names.is_empty() {
            names.push("unnamed".into());
        }
        let (s, e) = self.target();
        write!(
            f,
            "{} (structure {}, element {})",
            names.join(" > "),
            s.0,
            e
        )
    }
}

/// The nearest surface `ray` hits among `surfaces` (t > 1e-6), and its distance.
pub fn pick(surfaces: &[Surface], ray: &Ray) -> Option<(usize, f64)> {
    let mut best: Option<(usize, f64)> = None;
    for (k, s) in surfaces.iter().enumerate() {
        if let Some((t, _)) = s.intersect(ray, 1e-6) {
            if best.is_none_or(|(_, b)| t < b) {
                best = Some((k, t));
            }
        }
    }
    best
}

/// The surface GL selection mode picks at window pixel (x, y) (top-left origin, as GLUT's mouse
/// callback gives it) of a `view.width × view.height` window: the surfaces' facets drawn in
/// GL_SELECT mode with their index as the name, through gluPickMatrix of 1/100 pixel around the
/// pixel's centre and the camera's projection, the hit with the least depth.
pub fn pick_by_selection(
    surfaces: &[Surface],
    view: &crate::scene::camera::View,
    x: i32,
    y: i32,
) -> Result<Option<usize>> {
    use crate::gl;
    let (w, h) = (view.width, view.height);
    let mut c = gl::Context::new(w.max(1), h.max(1))?;
    let facets = crate::scene::tessellate::facets(surfaces, view);
    let scale = crate::scene::tessellate::scene_scale(surfaces, view.eye).max(1e-9);
    // (the facets of a plane reach 10⁴ scales out)
    let (near, far) = (scale * 1e-3, scale * 3e4);
    c.select_buffer(4 * (facets.len() as i32 + 1));
    c.render_mode(gl::SELECT);
    c.init_names();
    c.push_name(0);
    c.matrix_mode(gl::PROJECTION);
    c.load_identity();
    let viewport = [0, 0, w as i32, h as i32];
    // (a pick region of 1/100 pixel: what the pixel centre's ray meets)
    c.glu_pick_matrix(
        f64::from(x) + 0.5,
        f64::from(h as i32 - y) - 0.5,
        0.01,
        0.01,
        viewport,
    );
    if view.perspective {
        c.frustum(
            -view.sx * near,
            view.sx * near,
            -view.sy * near,
            view.sy * near,
            near,
            far,
        );
    } else {
        c.ortho(-view.sx, view.sx, -view.sy, view.sy, 0.0, far);
    }
    c.matrix_mode(gl::MODELVIEW);
    c.load_identity();
    let (e, f, u) = (view.eye, view.eye + view.f, view.u);
    c.glu_look_at(e.x, e.y, e.z, f.x, f.y, f.z, u.x, u.y, u.z);
    for facet in &facets {
        c.load_name(facet.surface);
        c.begin(gl::POLYGON);
        for p in &facet.vertices {
            c.vertex3(p.x, p.y, p.z);
        }
        c.end();
    }
    let hits = c.render_mode(gl::RENDER);
    if hits < 0 {
        return Err(invalid("the selection buffer overflowed".into()));
    }
    let records = c.select_records();
    let mut best: Option<(u32, usize)> = None;
    let mut k = 0;
    for _ in 0..hits {
        let n = records[k] as usize;
        let zmin = records[k + 1];
        if n > 0 {
            let name = records[k + 3 + n - 1] as usize;
            if best.is_none_or(|(z, _)| zmin < z) {
                best = Some((zmin, name));
            }
        }
        k += 3 + n;
    }
    Ok(best.map(|(_, name)| name))
}
