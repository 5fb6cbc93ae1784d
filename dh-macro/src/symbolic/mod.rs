//! The symbolic engine: angles, polynomials in sin/cos of the joint variables, transforms of them, the
//! kinematic model, and the expression graph that code is emitted from.

pub mod angle;
pub mod frame;
pub mod graph;
pub mod jacobian;
pub mod matrix;
pub mod model;
pub mod plan;
pub mod poly;
pub mod render;
