//! Emission of the velocity kinematics: the `Jacobian` impl (base-frame and tool-frame geometric
//! Jacobians, the pose with the Jacobian) as straight-line code over the forward program's graph.

use proc_macro2::{Literal, TokenStream};
use quote::quote;

use super::straight_line;
use crate::symbolic::graph::Counts;
use crate::symbolic::plan::{Column, Velocity};

/// The emitted bodies of the three Jacobian functions, each complete (statements and the assembly
/// of the result): what the self-check interprets and what [`items`] emits.
#[derive(Clone)]
pub struct Bodies {
    /// `jacobian(q)`: a `SMatrix<f64, 6, N>`.
    pub jacobian: TokenStream,
    /// `jacobian_tool(q)`.
    pub jacobian_tool: TokenStream,
    /// `forward_with_jacobian(q)`: `(Isometry3<f64>, SMatrix<f64, 6, N>)`.
    pub forward_with_jacobian: TokenStream,
}

impl Bodies {
    /// Emits the bodies of `velocity`.
    pub fn new(velocity: &Velocity) -> Self {
        let matrix_body = |columns: &[Column]| {
            let roots = Velocity::entries(columns);
            let (statements, entries) = straight_line::roots_body(&velocity.graph, &roots);
            let matrix = matrix(&entries);
            quote! {
                #statements
                #matrix
            }
        };
        let mut roots: Vec<_> = velocity.pose.entries().to_vec();
        roots.extend(Velocity::entries(&velocity.base));
        let (statements, entries) = straight_line::roots_body(&velocity.graph, &roots);
        let [r00, r01, r02, px, r10, r11, r12, py, r20, r21, r22, pz] = &entries[..12] else {
            unreachable!("a pose has twelve entries")
        };
        let jacobian = matrix(&entries[12..]);
        Bodies {
            jacobian: matrix_body(&velocity.base),
            jacobian_tool: matrix_body(&velocity.tool),
            forward_with_jacobian: quote! {
                #statements
                (
                    Self::isometry(
                        ::dh_runtime::nalgebra::Matrix3::new(#r00, #r01, #r02, #r10, #r11, #r12, #r20, #r21, #r22),
                        ::dh_runtime::nalgebra::Vector3::new(#px, #py, #pz),
                    ),
                    #jacobian,
                )
            },
        }
    }
}

/// `SMatrix::from_array_storage(ArrayStorage([[column 0], [column 1], …]))` of column-major
/// `entries`, six a column: no copy, no bounds check.
fn matrix(entries: &[TokenStream]) -> TokenStream {
    let columns = entries.chunks(6).map(|column| quote! { [#(#column),*] });
    quote! {
        ::dh_runtime::nalgebra::SMatrix::from_array_storage(
            ::dh_runtime::nalgebra::ArrayStorage([#(#columns),*])
        )
    }
}

/// The `Jacobian` impl of `ident` and the `JACOBIAN_OP_COUNTS` constant.
pub fn items(ident: &syn::Ident, dof: usize, counts: &Counts, bodies: &Bodies) -> TokenStream {
    let n = Literal::usize_unsuffixed(dof);
    let [sin_cos, multiplications, additions] =
        [counts.sin_cos, counts.multiplications, counts.additions].map(Literal::usize_unsuffixed);
    let Bodies {
        jacobian,
        jacobian_tool,
        forward_with_jacobian,
    } = bodies;
    quote! {
        impl #ident {
            /// What one evaluation of the base-frame Jacobian (`Jacobian::jacobian`) costs, as
            /// emitted: the joint frames' and the tool point's arithmetic, shared with the pose
            /// wherever the expressions agree, and one cross product per revolute joint.
            pub const JACOBIAN_OP_COUNTS: ::dh_runtime::OpCounts = ::dh_runtime::OpCounts {
                sin_cos: #sin_cos,
                multiplications: #multiplications,
                additions: #additions,
            };
        }

        impl ::dh_runtime::Jacobian<#n> for #ident {
            #[inline]
            fn jacobian(&self, q: &[f64; #n]) -> ::dh_runtime::nalgebra::SMatrix<f64, 6, #n> {
                #jacobian
            }

            #[inline]
            fn jacobian_tool(&self, q: &[f64; #n]) -> ::dh_runtime::nalgebra::SMatrix<f64, 6, #n> {
                #jacobian_tool
            }

            #[inline]
            fn forward_with_jacobian(
                &self,
                q: &[f64; #n],
            ) -> (
                ::dh_runtime::nalgebra::Isometry3<f64>,
                ::dh_runtime::nalgebra::SMatrix<f64, 6, #n>,
            ) {
                #forward_with_jacobian
            }
        }
    }
}
