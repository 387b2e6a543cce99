//! GLU's polygon tessellator (GLU 1.3 §5) as an algorithm: contours in, triangles (or the
//! boundary) out, under a winding rule.
//!
//! 1. The contours are projected onto the plane of the normal (given, or Newell's normal of the
//!    contours): the two coordinates other than the normal's largest, signed so that a contour
//!    counter-clockwise about the normal winds +1.
//! 2. Coincident vertices are merged and every edge is split where another edge crosses or
//!    touches it; each crossing is a new vertex, whose coordinates and the weights of the four
//!    edge ends it lies between are what GLU's combine callback receives.
//! 3. The split edges make a planar graph; an edge traversed as often one way as the other is
//!    dropped (it separates nothing). Its faces are the cycles of half-edges that keep the face
//!    on their left (at each vertex the next edge is the first clockwise from the way back).
//! 4. A face's winding number is its neighbour's plus the edge's net direction, from the
//!    unbounded face (0) across the graph; a piece of the graph lying inside another's face takes
//!    that face's winding number (by the winding number of one of its vertices against the
//!    others' edges). The winding rule (ODD, NONZERO, POSITIVE, NEGATIVE, ABS_GEQ_TWO) decides
//!    which faces are inside.
//! 5. The inside faces (with the pieces inside them as holes, joined by bridges) are cut into
//!    triangles by ear clipping; an edge between inside and outside is a boundary edge (its edge
//!    flag is set). With BOUNDARY_ONLY the boundary loops are returned instead.

/// gluErrorString's text of the tessellator's errors GLU_TESS_MISSING_BEGIN_POLYGON …
/// GLU_TESS_NEED_COMBINE_CALLBACK (GLU_TESS_ERROR1 … 6, GLU's words).
pub fn error_string(code: u32) -> Option<&'static str> {
    const TEXT: [&str; 6] = [
        "gluTessBeginPolygon() must precede a gluTessEndPolygon()",
        "gluTessBeginContour() must precede a gluTessEndContour()",
        "gluTessEndPolygon() must follow a gluTessBeginPolygon()",
        "gluTessEndContour() must follow a gluTessBeginContour()",
        "a coordinate is too large",
        "need combine callback",
    ];
    let n = code.checked_sub(super::glu_consts::GLU_TESS_MISSING_BEGIN_POLYGON)? as usize;
    TEXT.get(n).copied()
}

/// GLU_TESS_WINDING_* rules.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Winding {
    /// GLU_TESS_WINDING_ODD.
    Odd,
    /// GLU_TESS_WINDING_NONZERO.
    NonZero,
    /// GLU_TESS_WINDING_POSITIVE.
    Positive,
    /// GLU_TESS_WINDING_NEGATIVE.
    Negative,
    /// GLU_TESS_WINDING_ABS_GEQ_TWO.
    AbsGeqTwo,
}

impl Winding {
    /// Whether a region of winding number `w` is inside.
    pub fn inside(self, w: i64) -> bool {
        match self {
            Winding::Odd => w % 2 != 0,
            Winding::NonZero => w != 0,
            Winding::Positive => w > 0,
            Winding::Negative => w < 0,
            Winding::AbsGeqTwo => w.abs() >= 2,
        }
    }
}

/// A vertex the tessellator made where edges cross: its coordinates and the (up to four)
/// input-or-made vertices it lies between, with their weights (GLU's combine callback).
#[derive(Clone, Debug, PartialEq)]
pub struct Combined {
    /// The new vertex's coordinates (in the input's 3D space).
    pub coords: [f64; 3],
    /// The vertices it combines (indices into the input vertices, then the combined ones).
    pub from: [usize; 4],
    /// Their weights (summing to 1).
    pub weights: [f32; 4],
}

/// What a tessellation gives.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Output {
    /// Triangles as vertex indices (input vertices first, then [`Output::combined`] ones), each
    /// corner with the edge flag of the edge that starts there (a boundary edge).
    pub triangles: Vec<[(usize, bool); 3]>,
    /// With boundary-only: the boundary loops.
    pub loops: Vec<Vec<usize>>,
    /// The vertices made at crossings, in the order made (index = input count + position).
    pub combined: Vec<Combined>,
}

/// The tessellator's settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings {
    /// The winding rule.
    pub winding: Winding,
    /// GLU_TESS_BOUNDARY_ONLY.
    pub boundary_only: bool,
    /// gluTessNormal (all zero: computed).
    pub normal: [f64; 3],
}

impl Default for Settings {
    fn default() -> Settings {
        Settings {
            winding: Winding::Odd,
            boundary_only: false,
            normal: [0.0; 3],
        }
    }
}

type P2 = [f64; 2];

fn cross(o: P2, a: P2, b: P2) -> f64 {
    (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
}

/// Newell's normal of the contours (zero for a degenerate polygon).
fn newell(vertices: &[[f64; 3]], contours: &[Vec<usize>]) -> [f64; 3] {
    let mut n = [0.0; 3];
    for c in contours {
        let c: Vec<usize> = c.iter().copied().filter(|&i| i < vertices.len()).collect();
        for (k, &i) in c.iter().enumerate() {
            let (a, b) = (vertices[i], vertices[c[(k + 1) % c.len()]]);
            n[0] += (a[1] - b[1]) * (a[2] + b[2]);
            n[1] += (a[2] - b[2]) * (a[0] + b[0]);
            n[2] += (a[0] - b[0]) * (a[1] + b[1]);
        }
    }
    n
}

/// The largest cross product (vᵢ − v₀) × (vⱼ − v₀): the plane of a polygon whose Newell normal
/// vanishes (zero for points on a line).
fn widest_corner(vertices: &[[f64; 3]]) -> [f64; 3] {
    let Some(&o) = vertices.first() else {
        return [0.0; 3];
    };
    let d = |p: [f64; 3]| [p[0] - o[0], p[1] - o[1], p[2] - o[2]];
    let mut best = [0.0f64; 3];
    let len = |n: [f64; 3]| n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
    let m = vertices.len().min(64);
    for i in 1..m {
        for j in i + 1..m {
            let (a, b) = (d(vertices[i]), d(vertices[j]));
            let n = [
                a[1] * b[2] - a[2] * b[1],
                a[2] * b[0] - a[0] * b[2],
                a[0] * b[1] - a[1] * b[0],
            ];
            if len(n) > len(best) {
                best = n;
            }
        }
    }
    best
}

/// The 2D coordinates of a point: the axes other than the normal's largest, ordered so that
/// counter-clockwise about the normal is counter-clockwise in 2D.
fn projector(n: [f64; 3]) -> impl Fn([f64; 3]) -> P2 {
    let a = (0..3)
        .max_by(|&i, &j| n[i].abs().total_cmp(&n[j].abs()))
        .unwrap_or(2);
    let (u, v) = ((a + 1) % 3, (a + 2) % 3);
    let flip = n[a] < 0.0;
    move |p: [f64; 3]| if flip { [p[v], p[u]] } else { [p[u], p[v]] }
}

/// The planar graph being built: points (2D, 3D) and directed edges with multiplicity.
struct Graph {
    /// Points closer than this (in each coordinate) are one: crossings computed from different
    /// pairs of overlapping edges may differ in their last bits.
    eps: f64,
    p2: Vec<P2>,
    p3: Vec<[f64; 3]>,
    combined: Vec<Combined>,
}

impl Graph {
    /// The point at `q` (an existing one with the same coordinates, or a new combined one).
    fn point(&mut self, q: P2, q3: [f64; 3], from: [usize; 4], weights: [f32; 4]) -> usize {
        let eps = self.eps;
        if let Some(i) = self
            .p2
            .iter()
            .position(|&p| (p[0] - q[0]).abs() <= eps && (p[1] - q[1]).abs() <= eps)
        {
            return i;
        }
        self.p2.push(q);
        self.p3.push(q3);
        self.combined.push(Combined {
            coords: q3,
            from,
            weights,
        });
        self.p2.len() - 1
    }
}

/// Tessellates `contours` (each a list of indices into `vertices`) under `settings`. `None`
/// when a crossing needs a new vertex and `may_combine` is false (GLU's
/// GLU_TESS_NEED_COMBINE_CALLBACK).
pub fn tessellate(
    vertices: &[[f64; 3]],
    contours: &[Vec<usize>],
    settings: &Settings,
    may_combine: bool,
) -> Option<Output> {
    let n = if settings.normal.iter().any(|&c| c != 0.0) {
        settings.normal
    } else {
        let n = newell(vertices, contours);
        if n.iter().all(|&c| c == 0.0) {
            // No net area (a bow tie): the plane of the widest corner instead.
            widest_corner(vertices)
        } else {
            n
        }
    };
    if n.iter().all(|&c| c == 0.0) || vertices.is_empty() {
        return Some(Output::default());
    }
    let project = projector(n);
    let extent = vertices
        .iter()
        .flat_map(|v| v.iter().map(|c| c.abs()))
        .fold(1.0f64, f64::max);
    let mut g = Graph {
        eps: extent * 1e-12,
        p2: Vec::with_capacity(vertices.len()),
        p3: Vec::with_capacity(vertices.len()),
        combined: Vec::new(),
    };
    // Input vertices keep their indices; a later one at an earlier one's place maps to it.
    let mut alias = Vec::with_capacity(vertices.len());
    for &v in vertices {
        let q = project(v);
        let same = g.p2.iter().position(|&p| p == q);
        g.p2.push(q);
        g.p3.push(v);
        alias.push(same.unwrap_or(g.p2.len() - 1));
    }
    // Directed edges between distinct points (indices past the vertices are ignored).
    let mut edges: Vec<(usize, usize)> = Vec::new();
    for c in contours {
        let c: Vec<usize> = c.iter().copied().filter(|&i| i < vertices.len()).collect();
        for k in 0..c.len() {
            let (a, b) = (alias[c[k]], alias[c[(k + 1) % c.len()]]);
            if a != b {
                edges.push((a, b));
            }
        }
    }
    // Split every edge at the points other edges put on it.
    let mut on_edge: Vec<Vec<(f64, usize)>> = vec![Vec::new(); edges.len()];
    let inputs_on = |g: &Graph, e: (usize, usize), i: usize| -> Option<f64> {
        let (a, b, p) = (g.p2[e.0], g.p2[e.1], g.p2[i]);
        if i == e.0 || i == e.1 || cross(a, b, p) != 0.0 {
            return None;
        }
        let d = [b[0] - a[0], b[1] - a[1]];
        let t = ((p[0] - a[0]) * d[0] + (p[1] - a[1]) * d[1]) / (d[0] * d[0] + d[1] * d[1]);
        (t > 0.0 && t < 1.0).then_some(t)
    };
    for (k, &e) in edges.iter().enumerate() {
        // Each point once: a repeated input vertex is its first copy.
        for i in (0..g.p2.len()).filter(|&i| alias[i] == i) {
            if let Some(t) = inputs_on(&g, e, i) {
                on_edge[k].push((t, i));
            }
        }
    }
    for k in 0..edges.len() {
        for m in k + 1..edges.len() {
            let ((a, b), (c, d)) = (edges[k], edges[m]);
            if a == c || a == d || b == c || b == d {
                continue;
            }
            let (pa, pb, pc, pd) = (g.p2[a], g.p2[b], g.p2[c], g.p2[d]);
            let (d1, d2) = (cross(pc, pd, pa), cross(pc, pd, pb));
            let (d3, d4) = (cross(pa, pb, pc), cross(pa, pb, pd));
            if !((d1 > 0.0 && d2 < 0.0 || d1 < 0.0 && d2 > 0.0)
                && (d3 > 0.0 && d4 < 0.0 || d3 < 0.0 && d4 > 0.0))
            {
                continue; // no proper crossing (touching points were found above)
            }
            if !may_combine {
                return None;
            }
            // Computed from the two segments in a canonical order, so the same pair of
            // segments (an edge drawn twice, either way) gives the very same point.
            let canon = |u: usize, v: usize| (u.min(v), u.max(v));
            let (e1, e2) = {
                let (x, y) = (canon(a, b), canon(c, d));
                if x <= y {
                    (x, y)
                } else {
                    (y, x)
                }
            };
            let (qa, qb, qc, qd) = (g.p2[e1.0], g.p2[e1.1], g.p2[e2.0], g.p2[e2.1]);
            let (c1, c2) = (cross(qc, qd, qa), cross(qc, qd, qb));
            let (c3, c4) = (cross(qa, qb, qc), cross(qa, qb, qd));
            let s = c1 / (c1 - c2); // along e1
            let t = c3 / (c3 - c4); // along e2
            let q = [qa[0] + s * (qb[0] - qa[0]), qa[1] + s * (qb[1] - qa[1])];
            let w = [(1.0 - s) / 2.0, s / 2.0, (1.0 - t) / 2.0, t / 2.0];
            let ends = [e1.0, e1.1, e2.0, e2.1];
            let src = ends.map(|i| g.p3[i]);
            let q3 = std::array::from_fn(|i| (0..4).map(|k| w[k] * src[k][i]).sum());
            let i = g.point(q, q3, ends, w.map(|v| v as f32));
            // Where the point lies along each edge, in the edge's own direction.
            let along = |g: &Graph, (u, v): (usize, usize)| {
                let (pu, pv) = (g.p2[u], g.p2[v]);
                let d = [pv[0] - pu[0], pv[1] - pu[1]];
                ((q[0] - pu[0]) * d[0] + (q[1] - pu[1]) * d[1]) / (d[0] * d[0] + d[1] * d[1])
            };
            on_edge[k].push((along(&g, (a, b)), i));
            on_edge[m].push((along(&g, (c, d)), i));
        }
    }
    // The split edges, with their net multiplicity per undirected pair.
    let mut net: std::collections::BTreeMap<(usize, usize), i64> = Default::default();
    for (k, &(a, b)) in edges.iter().enumerate() {
        let mut pts = std::mem::take(&mut on_edge[k]);
        pts.sort_by(|x, y| x.0.total_cmp(&y.0));
        let mut chain = vec![a];
        chain.extend(pts.iter().map(|&(_, i)| i));
        chain.push(b);
        chain.dedup();
        for w in chain.windows(2) {
            let (u, v) = (w[0], w[1]);
            if u < v {
                *net.entry((u, v)).or_default() += 1;
            } else {
                *net.entry((v, u)).or_default() -= 1;
            }
        }
    }
    net.retain(|_, w| *w != 0);
    Some(faces_and_output(&g, &net, settings))
}

/// Steps 3–5: faces, their winding numbers, the output.
fn faces_and_output(
    g: &Graph,
    net: &std::collections::BTreeMap<(usize, usize), i64>,
    settings: &Settings,
) -> Output {
    let np = g.p2.len();
    // Half-edges: 2k is u→v (u < v), 2k + 1 is v→u; weight of crossing from right to left.
    let pairs: Vec<((usize, usize), i64)> = net.iter().map(|(&k, &w)| (k, w)).collect();
    let he = |h: usize| -> (usize, usize) {
        let (u, v) = pairs[h / 2].0;
        if h % 2 == 0 {
            (u, v)
        } else {
            (v, u)
        }
    };
    let weight = |h: usize| -> i64 {
        let w = pairs[h / 2].1;
        if h % 2 == 0 {
            w
        } else {
            -w
        }
    };
    let nh = pairs.len() * 2;
    // Outgoing half-edges of each point, counter-clockwise by angle.
    let mut out: Vec<Vec<usize>> = vec![Vec::new(); np];
    for h in 0..nh {
        out[he(h).0].push(h);
    }
    let angle = |h: usize| {
        let (u, v) = he(h);
        (g.p2[v][1] - g.p2[u][1]).atan2(g.p2[v][0] - g.p2[u][0])
    };
    for o in &mut out {
        o.sort_by(|&a, &b| angle(a).total_cmp(&angle(b)));
    }
    // next(h): at h's end, the first outgoing edge clockwise from the way back.
    let next = |h: usize| -> usize {
        let (_, v) = he(h);
        let back = h ^ 1;
        let o = &out[v];
        let k = o.iter().position(|&x| x == back).expect("twin is outgoing");
        o[(k + o.len() - 1) % o.len()]
    };
    let mut face_of = vec![usize::MAX; nh];
    let mut faces: Vec<Vec<usize>> = Vec::new();
    for h in 0..nh {
        if face_of[h] != usize::MAX {
            continue;
        }
        let f = faces.len();
        let mut cycle = Vec::new();
        let mut x = h;
        while face_of[x] == usize::MAX {
            face_of[x] = f;
            cycle.push(x);
            x = next(x);
        }
        faces.push(cycle);
    }
    let area = |f: &[usize]| -> f64 {
        f.iter()
            .map(|&h| {
                let (u, v) = he(h);
                g.p2[u][0] * g.p2[v][1] - g.p2[v][0] * g.p2[u][1]
            })
            .sum::<f64>()
            / 2.0
    };
    // Connected pieces of the graph.
    let mut piece = vec![usize::MAX; np];
    let mut pieces = 0;
    for s in 0..np {
        if piece[s] != usize::MAX || out[s].is_empty() {
            continue;
        }
        let mut stack = vec![s];
        piece[s] = pieces;
        while let Some(u) = stack.pop() {
            for &h in &out[u] {
                let v = he(h).1;
                if piece[v] == usize::MAX {
                    piece[v] = pieces;
                    stack.push(v);
                }
            }
        }
        pieces += 1;
    }
    // Each piece's outer face (the cycle of negative area with the leftmost point) and the
    // winding number around the piece, against the other pieces' edges.
    let winding_at = |p: P2, skip: usize| -> i64 {
        let mut w = 0;
        for &((u, v), m) in &pairs {
            if piece[u] == skip {
                continue;
            }
            let (a, b) = (g.p2[u], g.p2[v]);
            if a[1] <= p[1] {
                if b[1] > p[1] && cross(a, b, p) > 0.0 {
                    w += m;
                }
            } else if b[1] <= p[1] && cross(a, b, p) < 0.0 {
                w -= m;
            }
        }
        w
    };
    let mut winding = vec![i64::MIN; faces.len()];
    let mut outer_of_piece = vec![usize::MAX; pieces];
    for (f, cycle) in faces.iter().enumerate() {
        if area(cycle) < 0.0 {
            let k = piece[he(cycle[0]).0];
            let leftmost = |c: &[usize]| {
                c.iter()
                    .map(|&h| g.p2[he(h).0][0])
                    .fold(f64::INFINITY, f64::min)
            };
            let better = outer_of_piece[k] == usize::MAX
                || leftmost(cycle) < leftmost(&faces[outer_of_piece[k]]);
            if better {
                outer_of_piece[k] = f;
            }
        }
    }
    for (k, &f) in outer_of_piece.iter().enumerate() {
        if f == usize::MAX {
            continue;
        }
        let p = g.p2[he(faces[f][0]).0];
        winding[f] = winding_at(p, k);
    }
    // Across the edges: the face left of h has the winding of the face right of it + weight.
    let mut queue: std::collections::VecDeque<usize> = outer_of_piece
        .iter()
        .copied()
        .filter(|&f| f != usize::MAX)
        .collect();
    while let Some(f) = queue.pop_front() {
        for &h in &faces[f] {
            let other = face_of[h ^ 1];
            if winding[other] == i64::MIN {
                // h has face f on its left; h^1 has `other` on its left, f on its right.
                winding[other] = winding[f] + weight(h ^ 1);
                queue.push_back(other);
            }
        }
    }
    // Inside regions: the faces whose winding number the rule takes (a piece's outer face
    // included: it is part of the region around the piece); only the bounded ones are filled.
    let inside: Vec<bool> = (0..faces.len())
        .map(|f| winding[f] != i64::MIN && settings.winding.inside(winding[f]))
        .collect();
    let filled: Vec<bool> = faces
        .iter()
        .enumerate()
        .map(|(f, c)| inside[f] && area(c) > 0.0)
        .collect();
    // A piece whose outer face lies in an inside face is a hole of that face (found by the
    // containing face's cycle winding around one of the piece's points).
    let mut holes: Vec<Vec<usize>> = vec![Vec::new(); faces.len()];
    for (k, &of) in outer_of_piece.iter().enumerate() {
        if of == usize::MAX || !settings.winding.inside(winding[of]) {
            continue;
        }
        let p = g.p2[he(faces[of][0]).0];
        let container = (0..faces.len())
            .filter(|&f| filled[f] && piece[he(faces[f][0]).0] != k)
            .find(|&f| {
                let mut w = 0i64;
                for &h in &faces[f] {
                    let (a, b) = (g.p2[he(h).0], g.p2[he(h).1]);
                    if a[1] <= p[1] {
                        if b[1] > p[1] && cross(a, b, p) > 0.0 {
                            w += 1;
                        }
                    } else if b[1] <= p[1] && cross(a, b, p) < 0.0 {
                        w -= 1;
                    }
                }
                w != 0
            });
        if let Some(c) = container {
            holes[c].push(of);
        }
    }
    let boundary = |h: usize| inside[face_of[h]] != inside[face_of[h ^ 1]];
    let mut output = Output {
        combined: g.combined.clone(),
        ..Output::default()
    };
    if settings.boundary_only {
        // The boundary loops: the half-edges with the inside on their left.
        let mut used = vec![false; nh];
        for h in 0..nh {
            if used[h] || !inside[face_of[h]] || !boundary(h) {
                continue;
            }
            let mut lp = Vec::new();
            let mut x = h;
            while !used[x] {
                used[x] = true;
                lp.push(he(x).0);
                // The next boundary half-edge with the inside on its left.
                let mut y = next(x);
                let mut guard = 0;
                while !(inside[face_of[y]] && boundary(y)) && guard < nh {
                    y = next(y ^ 1);
                    guard += 1;
                }
                x = y;
            }
            output.loops.push(lp);
        }
        return output;
    }
    for (f, cycle) in faces.iter().enumerate() {
        if !filled[f] {
            continue;
        }
        // The face's polygon (counter-clockwise) with its holes bridged in; each corner
        // carries whether the edge starting there is a boundary edge.
        let mut poly: Vec<(usize, bool)> = cycle.iter().map(|&h| (he(h).0, boundary(h))).collect();
        let hole_polys: Vec<Vec<(usize, bool)>> = holes[f]
            .iter()
            .map(|&hf| faces[hf].iter().map(|&h| (he(h).0, boundary(h))).collect())
            .collect();
        for hole in &hole_polys {
            poly = bridge(g, &poly, hole, &hole_polys);
        }
        ear_clip(g, &poly, &mut output.triangles);
    }
    output
}

/// `outer` with `hole` joined in through a bridge from the hole's rightmost point to the
/// nearest point of `outer` that the bridge reaches without crossing an edge of `outer` or of
/// any of the face's `holes` (the bridge's two edges are not boundary edges).
fn bridge(
    g: &Graph,
    outer: &[(usize, bool)],
    hole: &[(usize, bool)],
    holes: &[Vec<(usize, bool)>],
) -> Vec<(usize, bool)> {
    let hk = (0..hole.len())
        .max_by(|&a, &b| g.p2[hole[a].0][0].total_cmp(&g.p2[hole[b].0][0]))
        .expect("a hole has points");
    let m = g.p2[hole[hk].0];
    // The nearest outer point to the right of m that no outer edge blocks.
    let mut edges: Vec<(usize, usize)> = Vec::new();
    for ring in std::iter::once(outer).chain(holes.iter().map(|h| h.as_slice())) {
        edges.extend((0..ring.len()).map(|e| (ring[e].0, ring[(e + 1) % ring.len()].0)));
    }
    let visible = |k: usize| -> bool {
        let p = g.p2[outer[k].0];
        edges.iter().all(|&(a, b)| {
            let ends = [outer[k].0, hole[hk].0];
            if ends.contains(&a) || ends.contains(&b) {
                return true;
            }
            let (pa, pb) = (g.p2[a], g.p2[b]);
            let (d1, d2) = (cross(m, p, pa), cross(m, p, pb));
            let (d3, d4) = (cross(pa, pb, m), cross(pa, pb, p));
            !((d1 > 0.0) != (d2 > 0.0)
                && d1 != 0.0
                && d2 != 0.0
                && (d3 > 0.0) != (d4 > 0.0)
                && d3 != 0.0
                && d4 != 0.0)
        })
    };
    let dist = |k: usize| {
        let p = g.p2[outer[k].0];
        (p[0] - m[0]).powi(2) + (p[1] - m[1]).powi(2)
    };
    let mut candidates: Vec<usize> = (0..outer.len()).collect();
    candidates.sort_by(|&a, &b| dist(a).total_cmp(&dist(b)));
    let ok = candidates
        .iter()
        .copied()
        .find(|&k| visible(k))
        .unwrap_or(0);
    let mut out = Vec::with_capacity(outer.len() + hole.len() + 2);
    out.extend_from_slice(&outer[..=ok]);
    out.last_mut().expect("ok is in range").1 = false; // outer point → hole
    for i in 0..=hole.len() {
        let mut c = hole[(hk + i) % hole.len()];
        if i == hole.len() {
            c.1 = false; // hole point → back to the outer point
        }
        out.push(c);
    }
    out.push((outer[ok].0, outer[ok].1));
    out.extend_from_slice(&outer[ok + 1..]);
    out
}

/// Ear clipping of a counter-clockwise polygon (possibly touching itself at bridge points).
fn ear_clip(g: &Graph, poly: &[(usize, bool)], tris: &mut Vec<[(usize, bool); 3]>) {
    // Each corner with the flag of its outgoing edge; clipping ear (a, b, c) adds the diagonal
    // a→c, which is not a boundary edge.
    let mut v: Vec<(usize, bool)> = poly.to_vec();
    let p = |i: usize| g.p2[i];
    let mut guard = 0;
    while v.len() > 3 && guard < 10 * poly.len() * poly.len() + 100 {
        guard += 1;
        let n = v.len();
        let mut clipped = false;
        for k in 0..n {
            let (a, b, c) = (v[(k + n - 1) % n], v[k], v[(k + 1) % n]);
            let turn = cross(p(a.0), p(b.0), p(c.0));
            if turn <= 0.0 {
                continue;
            }
            let blocked = v.iter().any(|&(q, _)| {
                if q == a.0 || q == b.0 || q == c.0 {
                    return false;
                }
                let x = p(q);
                cross(p(a.0), p(b.0), x) >= 0.0
                    && cross(p(b.0), p(c.0), x) >= 0.0
                    && cross(p(c.0), p(a.0), x) >= 0.0
            });
            if blocked {
                continue;
            }
            tris.push([a, b, (c.0, false)]);
            let ka = (k + n - 1) % n;
            v[ka].1 = false; // a → c is a diagonal now
            v.remove(k);
            clipped = true;
            break;
        }
        if !clipped {
            // Only collinear or degenerate corners are left: drop one.
            let k = (0..v.len())
                .find(|&k| {
                    let n = v.len();
                    cross(p(v[(k + n - 1) % n].0), p(v[k].0), p(v[(k + 1) % n].0)) == 0.0
                })
                .unwrap_or(0);
            v.remove(k);
        }
    }
    if v.len() == 3 && cross(p(v[0].0), p(v[1].0), p(v[2].0)) > 0.0 {
        tris.push([v[0], v[1], v[2]]);
    }
}

#[cfg(test)]
mod tests;
