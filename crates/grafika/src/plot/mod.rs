//! Plots of functions `y = f(x, z)` (slides 295–305, issue 15). So far: [`expr`], the
//! expressions the functions are written in. The horizon-line (floating horizon) algorithm that
//! draws them, and `grafika plot`, are not built yet.

pub mod expr;
