//! Stage 2, primitive assembly (OpenGL 1.5 §2.6.1): the ten glBegin modes turned into points,
//! lines and triangles over vertex indices, with OpenGL's provoking vertices for flat shading
//! (the last vertex of a line or triangle, the fourth of a quad, the first of a polygon) and
//! edge flags (the diagonals that split quads and polygons are not boundary edges; glEdgeFlag
//! marks the others). In: a mode, a vertex count and the vertices' edge flags; out:
//! [`Primitive`]s in order.

use super::{Mode, QuadSplit};

/// A primitive after assembly: vertex indices, the provoking vertex, and edge flags.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Primitive {
    Point(usize),
    /// (a, b, provoking, first segment of a strip/loop)
    Line(usize, usize, usize, bool),
    /// (vertices, provoking, boundary flags of the edges v0→v1, v1→v2, v2→v0)
    Triangle([usize; 3], usize, [bool; 3]),
}

impl Primitive {
    /// The primitive with each vertex index `i` replaced by `to(i)`.
    pub(super) fn renumber(&mut self, to: impl Fn(usize) -> usize) {
        match self {
            Primitive::Point(i) => *i = to(*i),
            Primitive::Line(a, b, provoking, _) => {
                (*a, *b, *provoking) = (to(*a), to(*b), to(*provoking));
            }
            Primitive::Triangle(v, provoking, _) => {
                *v = [to(v[0]), to(v[1]), to(v[2])];
                *provoking = to(*provoking);
            }
        }
    }
}

/// Primitive assembly (OpenGL 1.5 §2.6.1) for `n` vertices with edge flags `flag(i)`.
pub(super) fn assemble(
    mode: Mode,
    split: QuadSplit,
    n: usize,
    flag: impl Fn(usize) -> bool,
    out: &mut Vec<Primitive>,
) {
    use Primitive::*;
    match mode {
        Mode::Points => out.extend((0..n).map(Point)),
        Mode::Lines => out.extend((0..n / 2).map(|i| Line(2 * i, 2 * i + 1, 2 * i + 1, true))),
        Mode::LineStrip | Mode::LineLoop if n >= 2 => {
            out.extend((0..n - 1).map(|i| Line(i, i + 1, i + 1, i == 0)));
            if mode == Mode::LineLoop {
                out.push(Line(n - 1, 0, 0, false));
            }
        }
        Mode::LineStrip | Mode::LineLoop => {}
        Mode::Triangles => out.extend((0..n / 3).map(|i| {
            let v = [3 * i, 3 * i + 1, 3 * i + 2];
            Triangle(v, v[2], [flag(v[0]), flag(v[1]), flag(v[2])])
        })),
        Mode::TriangleStrip => out.extend((0..n.saturating_sub(2)).map(|i| {
            let v = if i % 2 == 0 {
                [i, i + 1, i + 2]
            } else {
                [i + 1, i, i + 2]
            };
            Triangle(v, i + 2, [true; 3])
        })),
        Mode::TriangleFan => out.extend(
            (0..n.saturating_sub(2)).map(|i| Triangle([0, i + 1, i + 2], i + 2, [true; 3])),
        ),
        Mode::Quads => {
            for q in 0..n / 4 {
                let v = [4 * q, 4 * q + 1, 4 * q + 2, 4 * q + 3];
                let [a, b] = match split {
                    QuadSplit::V0V2 => [
                        Triangle([v[0], v[1], v[2]], v[3], [flag(v[0]), flag(v[1]), false]),
                        Triangle([v[0], v[2], v[3]], v[3], [false, flag(v[2]), flag(v[3])]),
                    ],
                    QuadSplit::V1V3 => [
                        Triangle([v[0], v[1], v[3]], v[3], [flag(v[0]), false, flag(v[3])]),
                        Triangle([v[1], v[2], v[3]], v[3], [flag(v[1]), flag(v[2]), false]),
                    ],
                };
                out.push(a);
                out.push(b);
            }
        }
        Mode::QuadStrip => {
            for q in 0..(n / 2).saturating_sub(1) {
                let v = [2 * q, 2 * q + 1, 2 * q + 3, 2 * q + 2];
                out.push(Triangle([v[0], v[1], v[2]], v[2], [true, true, false]));
                out.push(Triangle([v[0], v[2], v[3]], v[2], [false, true, true]));
            }
        }
        Mode::Polygon if n >= 3 => {
            for i in 1..n - 1 {
                let flags = [
                    if i == 1 { flag(0) } else { false },
                    flag(i),
                    if i == n - 2 { flag(n - 1) } else { false },
                ];
                out.push(Triangle([0, i, i + 1], 0, flags));
            }
        }
        Mode::Polygon => {}
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn assembly_follows_the_specification() {
        let mut out = Vec::new();
        assemble(Mode::TriangleStrip, QuadSplit::V0V2, 5, |_| true, &mut out);
        assert_eq!(
            out,
            [
                Primitive::Triangle([0, 1, 2], 2, [true; 3]),
                Primitive::Triangle([2, 1, 3], 3, [true; 3]),
                Primitive::Triangle([2, 3, 4], 4, [true; 3])
            ]
        );
        out.clear();
        assemble(Mode::Polygon, QuadSplit::V0V2, 5, |_| true, &mut out);
        assert!(out
            .iter()
            .all(|p| matches!(p, Primitive::Triangle(_, 0, _))));
        assert_eq!(out.len(), 3);
        out.clear();
        assemble(Mode::LineLoop, QuadSplit::V0V2, 3, |_| true, &mut out);
        assert_eq!(out.last(), Some(&Primitive::Line(2, 0, 0, false)));
        out.clear();
        assemble(Mode::QuadStrip, QuadSplit::V0V2, 6, |_| true, &mut out);
        assert_eq!(out.len(), 4);
        out.clear();
        assemble(Mode::Triangles, QuadSplit::V0V2, 2, |_| true, &mut out);
        assert!(out.is_empty());
        // A quad's two triangles along either diagonal: the diagonal is never a boundary
        // edge, the others keep their vertices' flags, the fourth vertex provokes both.
        let flags = [true, false, true, true];
        for (split, want) in [
            (
                QuadSplit::V0V2,
                [
                    Primitive::Triangle([0, 1, 2], 3, [true, false, false]),
                    Primitive::Triangle([0, 2, 3], 3, [false, true, true]),
                ],
            ),
            (
                QuadSplit::V1V3,
                [
                    Primitive::Triangle([0, 1, 3], 3, [true, false, true]),
                    Primitive::Triangle([1, 2, 3], 3, [false, true, false]),
                ],
            ),
        ] {
            out.clear();
            assemble(Mode::Quads, split, 4, |i| flags[i], &mut out);
            assert_eq!(out, want, "{split:?}");
        }
    }
}
