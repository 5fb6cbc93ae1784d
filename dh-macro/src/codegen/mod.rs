//! Emission of the forward-kinematics items: the `ForwardKinematics` impl, the inherent functions and
//! constants, their documentation, and the readable source of all generated code.

mod description;
mod docs;
mod straight_line;
mod velocity;

pub use straight_line::Body;

use dh_runtime::Description;
use proc_macro2::{Delimiter, Literal, TokenStream, TokenTree};
use quote::quote;

use crate::symbolic::model::Model;
use crate::symbolic::plan::Plan;
use crate::symbolic::render::latex_document;

/// What the forward-kinematics part of a derive emits.
pub struct Forward {
    /// The executable items: trait impl, functions, small constants.
    pub code: TokenStream,
    /// The reference constants: `DESCRIPTION`, `SYMBOLIC_TEXT`, `SYMBOLIC_LATEX` (an inherent impl
    /// block; `GENERATED_SOURCE` is added by [`source_const`]).
    pub reference: TokenStream,
}

/// Lints that literal-heavy generated code trips by design (`1.5707963267948966` is a folded
/// constant, not a hand-typed π/2; a straight-line pose is long).
const ALLOWED_LINTS: &str =
    "clippy::approx_constant, clippy::excessive_precision, clippy::unreadable_literal, \
     clippy::too_many_lines, clippy::many_single_char_names, clippy::similar_names";

/// `items` with `#[allow(...)]` of [`ALLOWED_LINTS`] on every item (ours and the inverse
/// kinematics'), so a user's `clippy -D warnings` is about their code only.
///
/// The attribute goes in front of each top-level item, found in the tokens without parsing them
/// (parsing all generated code with syn took a third of the expansion): an item runs to a `;` at
/// its top level, and `impl`, `fn`, `mod` and the like end at their `{ … }` body; a `const`,
/// `static` or `type` item (which may hold a `{ … }` struct literal) ends only at its `;`
/// ([`ItemEnd`]).
pub fn allow_generated_lints(items: TokenStream) -> TokenStream {
    let lints: TokenStream = ALLOWED_LINTS.parse().expect("lint list is valid tokens");
    let allow = quote! { #[allow(#lints)] };
    let mut out = TokenStream::new();
    let mut tokens = items.into_iter().peekable();
    while tokens.peek().is_some() {
        out.extend(allow.clone());
        let mut end = ItemEnd::Unknown;
        for token in tokens.by_ref() {
            let ends = match &token {
                TokenTree::Punct(p) => p.as_char() == ';',
                TokenTree::Group(g) => g.delimiter() == Delimiter::Brace && end == ItemEnd::Body,
                TokenTree::Ident(ident) => {
                    end = end.after(&ident.to_string());
                    false
                }
                TokenTree::Literal(_) => false,
            };
            out.extend([token]);
            if ends {
                break;
            }
        }
    }
    out
}

/// Where the item being read ends, as far as its leading keywords tell.
#[derive(Clone, Copy, PartialEq, Eq)]
enum ItemEnd {
    /// Only attributes and qualifiers (`pub`, `unsafe`) so far.
    Unknown,
    /// `const`: a constant, or a `const fn`.
    AfterConst,
    /// A `const`, `static` or `type`: at its `;`, after any `{ … }` in its value.
    Semicolon,
    /// Anything else: at its `{ … }` body, or at a `;` where it has none.
    Body,
}

impl ItemEnd {
    fn after(self, word: &str) -> ItemEnd {
        match (self, word) {
            (ItemEnd::Unknown, "pub" | "crate" | "unsafe" | "async" | "extern") => self,
            (ItemEnd::Unknown, "const") => ItemEnd::AfterConst,
            (ItemEnd::Unknown, "static" | "type") => ItemEnd::Semicolon,
            (ItemEnd::Unknown, _) => ItemEnd::Body,
            (ItemEnd::AfterConst, "fn" | "unsafe" | "async" | "extern") => ItemEnd::Body,
            (ItemEnd::AfterConst, _) => ItemEnd::Semicolon,
            (decided, _) => decided,
        }
    }
}

/// The emitted bodies of the three generated functions.
pub struct Bodies {
    /// `forward_parts`: one output, the tool pose.
    pub forward: Body,
    /// `frames`: base, each joint frame, tool.
    pub frames: Body,
    /// `link_transforms`: one output per DH row.
    pub links: Body,
    /// `forward_parts_sin_cos`: the tool pose from the joints' sines and cosines (`None` for an
    /// arm with a prismatic joint).
    pub forward_sin_cos: Option<Body>,
    /// The Jacobian functions, complete.
    pub velocity: velocity::Bodies,
}

impl Bodies {
    /// Emits the straight-line code of every program of `plan`.
    pub fn new(plan: &Plan) -> Self {
        Bodies {
            forward: straight_line::body(&plan.forward),
            frames: straight_line::body(&plan.frames),
            links: straight_line::body(&plan.links),
            forward_sin_cos: straight_line::body_from_sin_cos(&plan.forward),
            velocity: velocity::Bodies::new(&plan.velocity),
        }
    }
}

/// The complete bodies of the generated forward-kinematics functions, as emitted (the straight-line
/// statements and the assembly of their entries into `Matrix3`/`Vector3`/`Isometry3`): what the
/// self-check interprets and what [`forward`] emits.
pub struct Functions {
    /// `forward_parts(q)`.
    pub forward_parts: TokenStream,
    /// `forward_parts_sin_cos(sin_cos)`, for an arm of revolute joints.
    pub forward_parts_sin_cos: Option<TokenStream>,
    /// `frames(q)`.
    pub frames: TokenStream,
    /// `link_transforms(q)`.
    pub link_transforms: TokenStream,
    /// `jacobian(q)`, `jacobian_tool(q)`, `forward_with_jacobian(q)`.
    pub velocity: velocity::Bodies,
}

impl Functions {
    /// Assembles the bodies of `bodies`.
    pub fn new(bodies: &Bodies) -> Self {
        let parts = |entries: &[[TokenStream; 12]]| {
            let [r00, r01, r02, px, r10, r11, r12, py, r20, r21, r22, pz] = &entries[0];
            quote! {
                (
                    ::dh_runtime::nalgebra::Matrix3::new(#r00, #r01, #r02, #r10, #r11, #r12, #r20, #r21, #r22),
                    ::dh_runtime::nalgebra::Vector3::new(#px, #py, #pz),
                )
            }
        };
        let isometries = |entries: &[[TokenStream; 12]]| {
            let items = entries.iter().map(|e| {
                let [r00, r01, r02, px, r10, r11, r12, py, r20, r21, r22, pz] = e;
                quote! {
                    Self::isometry(
                        ::dh_runtime::nalgebra::Matrix3::new(#r00, #r01, #r02, #r10, #r11, #r12, #r20, #r21, #r22),
                        ::dh_runtime::nalgebra::Vector3::new(#px, #py, #pz),
                    )
                }
            });
            quote! { [#(#items),*] }
        };
        Functions {
            forward_parts: pose_body(&bodies.forward, parts),
            forward_parts_sin_cos: bodies
                .forward_sin_cos
                .as_ref()
                .map(|body| pose_body(body, parts)),
            frames: pose_body(&bodies.frames, isometries),
            link_transforms: pose_body(&bodies.links, isometries),
            velocity: bodies.velocity.clone(),
        }
    }
}

/// The forward-kinematics items of `ident`.
pub fn forward(
    description: &Description,
    model: &Model,
    plan: &Plan,
    functions: &Functions,
    ident: &syn::Ident,
    file: &str,
) -> Forward {
    let n = Literal::usize_unsuffixed(model.dof);
    let frame_count = Literal::usize_unsuffixed(model.dof + 2);
    let counts = plan.forward.counts();

    let names = description.joints.iter().map(|j| j.name.as_ref());
    let limits = description.joints.iter().map(|j| match &j.limits {
        Some(l) => {
            let l = description::limits(l);
            quote! { ::core::option::Option::Some(#l) }
        }
        None => quote! { ::core::option::Option::None },
    });
    let [sin_cos, multiplications, additions] =
        [counts.sin_cos, counts.multiplications, counts.additions].map(Literal::usize_unsuffixed);

    let forward_body = &functions.forward_parts;
    let forward_sin_cos = functions.forward_parts_sin_cos.as_ref().map(|body| {
        quote! {
            /// The tool pose as `forward_parts` computes it, but from each joint's
            /// `(sin qᵢ, cos qᵢ)` instead of `q`: sum angles by angle addition, so no
            /// trigonometric function is evaluated (the closed-form solver verifies its branches
            /// with it, from the sines and cosines it already has).
            #[inline]
            pub fn forward_parts_sin_cos(
                sin_cos: &[(f64, f64); #n],
            ) -> (::dh_runtime::nalgebra::Matrix3<f64>, ::dh_runtime::nalgebra::Vector3<f64>) {
                #body
            }
        }
    });
    let frames_body = &functions.frames;
    let links_body = &functions.link_transforms;
    let velocity_items = velocity::items(
        ident,
        model.dof,
        &plan.velocity.counts(),
        &functions.velocity,
    );

    let overview = docs::overview(&description.name, file, &counts);
    let rendered = docs::render(&model.shown);
    let links_doc = docs::link_transforms(&rendered);
    let frames_doc = docs::frames_doc(&rendered, model.dof, model.frames_omitted());
    let full_chain = model
        .full_chain()
        .and_then(|full| rendered.iter().find(|r| std::ptr::eq(r.named, full)));
    let parts_doc = docs::forward_parts(full_chain);
    let names_doc = "The joint names, base to tip.";
    let limits_doc =
        "The joint limits (radians or metres), base to tip; `None` where the file gives none.";

    let code = quote! {
        impl ::dh_runtime::ForwardKinematics<#n> for #ident {
            #[inline]
            fn forward(&self, q: &[f64; #n]) -> ::dh_runtime::nalgebra::Isometry3<f64> {
                let (rotation, translation) = Self::forward_parts(q);
                Self::isometry(rotation, translation)
            }
        }

        #[doc = #overview]
        impl #ident {
            /// The number of joints.
            pub const DOF: usize = #n;
            #[doc = #names_doc]
            pub const JOINT_NAMES: [&'static str; #n] = [#(#names),*];
            #[doc = #limits_doc]
            pub const LIMITS: [::core::option::Option<::dh_runtime::Limits>; #n] = [#(#limits),*];
            /// What one evaluation of the tool pose (`forward_parts`) costs, as emitted; the
            /// quaternion conversion in `forward` is not counted.
            pub const OP_COUNTS: ::dh_runtime::OpCounts = ::dh_runtime::OpCounts {
                sin_cos: #sin_cos,
                multiplications: #multiplications,
                additions: #additions,
            };

            #[doc = #parts_doc]
            #[inline]
            pub fn forward_parts(
                q: &[f64; #n],
            ) -> (::dh_runtime::nalgebra::Matrix3<f64>, ::dh_runtime::nalgebra::Vector3<f64>) {
                #forward_body
            }

            #forward_sin_cos

            #[doc = #frames_doc]
            pub fn frames(q: &[f64; #n]) -> [::dh_runtime::nalgebra::Isometry3<f64>; #frame_count] {
                #frames_body
            }

            #[doc = #links_doc]
            pub fn link_transforms(q: &[f64; #n]) -> [::dh_runtime::nalgebra::Isometry3<f64>; #n] {
                #links_body
            }

            /// A rotation matrix that is orthonormal to rounding, and a translation, as an isometry.
            #[inline]
            fn isometry(
                rotation: ::dh_runtime::nalgebra::Matrix3<f64>,
                translation: ::dh_runtime::nalgebra::Vector3<f64>,
            ) -> ::dh_runtime::nalgebra::Isometry3<f64> {
                ::dh_runtime::nalgebra::Isometry3::from_parts(
                    ::dh_runtime::nalgebra::Translation3::from(translation),
                    ::dh_runtime::nalgebra::UnitQuaternion::from_rotation_matrix(
                        &::dh_runtime::nalgebra::Rotation3::from_matrix_unchecked(rotation),
                    ),
                )
            }
        }

        #velocity_items
    };

    let description_tokens = description::tokens(description);
    // every shown matrix, separated by blank lines
    let mut text = rendered
        .iter()
        .map(|r| r.text.as_str())
        .collect::<Vec<_>>()
        .join("\n");
    if model.frames_omitted() {
        text.push('\n');
        text.push_str(&docs::omitted_note());
    }
    let mut latex = latex_document(&model.shown);
    if model.frames_omitted() {
        latex.push_str("% later frames and the full chain are left out: too many terms\n");
    }
    let description_doc = "The description the code was generated from, as a constant: \
         `dh_runtime::Chain::new(&Self::DESCRIPTION)` is the numeric reference to check it against.";
    let text_doc = format!(
        "The simplified symbolic matrices, as plain text: each link, the frames and the full chain.\n\n```text\n{text}```"
    );
    let latex_doc = "The same matrices as LaTeX (an `aligned` environment of `bmatrix`es).";
    let names: Vec<&str> = description.joints.iter().map(|j| j.name.as_ref()).collect();
    let (jacobian_text, jacobian_latex) = match &model.jacobian {
        Some(jacobian) => (jacobian.text(&names), jacobian.latex()),
        None => (
            "(the symbolic Jacobian is left out: too many terms)\n".to_string(),
            "% the symbolic Jacobian is left out: too many terms\n".to_string(),
        ),
    };
    let jacobian_text_doc = format!(
        "The geometric Jacobian of the tool point in the base frame (what `Jacobian::jacobian` \
         computes), symbolically, column by column, as plain text (checked against the numeric \
         chain's Jacobian at compile time):\n\n```text\n{jacobian_text}```"
    );
    let jacobian_latex_doc =
        "The same Jacobian as LaTeX (an `aligned` environment of column `bmatrix`es).";
    // The long texts are the value of a call (of `identity`), not a bare literal: rustdoc prints a
    // literal constant's whole value in the user's documentation, a call's not.
    let reference = quote! {
        impl #ident {
            #[doc = #description_doc]
            pub const DESCRIPTION: ::dh_runtime::Description = #description_tokens;
            #[doc = #text_doc]
            pub const SYMBOLIC_TEXT: &'static str = ::core::convert::identity(#text);
            #[doc = #latex_doc]
            pub const SYMBOLIC_LATEX: &'static str = ::core::convert::identity(#latex);
            #[doc = #jacobian_text_doc]
            pub const SYMBOLIC_JACOBIAN_TEXT: &'static str = ::core::convert::identity(#jacobian_text);
            #[doc = #jacobian_latex_doc]
            pub const SYMBOLIC_JACOBIAN_LATEX: &'static str = ::core::convert::identity(#jacobian_latex);
        }
    };
    Forward { code, reference }
}

/// A function body: the straight-line statements, then `finish` applied to the output entries.
fn pose_body(body: &Body, finish: impl Fn(&[[TokenStream; 12]]) -> TokenStream) -> TokenStream {
    let statements = &body.statements;
    let result = finish(&body.entries);
    quote! {
        #statements
        #result
    }
}

/// The generated `items`, parsed: once, for the self-check and for [`readable_source`].
pub fn parse(items: &TokenStream) -> Result<syn::File, String> {
    syn::parse2(items.clone()).map_err(|e| {
        format!("dh-macro generated code that does not parse ({e}); please report this")
    })
}

/// The generated items, as parsed, as readable Rust, doc comments left out (`GENERATED_SOURCE`).
pub fn readable_source(mut file: syn::File) -> String {
    let is_doc = |a: &syn::Attribute| a.path().is_ident("doc");
    for item in &mut file.items {
        if let syn::Item::Impl(block) = item {
            block.attrs.retain(|a| !is_doc(a));
            for inner in &mut block.items {
                match inner {
                    syn::ImplItem::Const(c) => c.attrs.retain(|a| !is_doc(a)),
                    syn::ImplItem::Fn(f) => f.attrs.retain(|a| !is_doc(a)),
                    _ => {}
                }
            }
        }
    }
    prettyplease::unparse(&file)
}

/// `impl Ident { pub const GENERATED_SOURCE: &str = "..."; }`.
pub fn source_const(ident: &syn::Ident, source: &str) -> TokenStream {
    let literal = Literal::string(source);
    let doc =
        "The generated code (forward and inverse kinematics) as readable Rust, doc comments left \
         out; `dh show <robot> --format rust` prints it.";
    quote! {
        impl #ident {
            #[doc = #doc]
            pub const GENERATED_SOURCE: &'static str = ::core::convert::identity(#literal);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_robots;

    fn generate(description: &Description) -> (Forward, String) {
        let model = Model::new(description);
        let plan = Plan::new(&model);
        let functions = Functions::new(&Bodies::new(&plan));
        let ident: syn::Ident = syn::parse_quote!(Robot);
        let forward = forward(description, &model, &plan, &functions, &ident, "robot.yaml");
        let source = readable_source(parse(&forward.code).unwrap());
        (forward, source)
    }

    #[test]
    fn items_have_the_documented_shape() {
        let (forward, source) = generate(&test_robots::kr210());
        assert!(source.contains("impl ::dh_runtime::ForwardKinematics<6> for Robot"));
        assert!(source.contains("pub const DOF: usize = 6;"));
        assert!(source.contains("-> [::dh_runtime::nalgebra::Isometry3<f64>; 8]"));
        assert!(source.contains("sin_cos: 6,"));
        let reference: syn::File = syn::parse2(forward.reference).unwrap();
        let text = quote! { #reference }.to_string();
        assert!(text.contains("pub const DESCRIPTION : :: dh_runtime :: Description"));
        assert!(text.contains("SYMBOLIC_LATEX"));
        // the texts stay out of the user's rustdoc: a call, not a literal
        assert!(text.contains(
            "pub const SYMBOLIC_TEXT : & 'static str = :: core :: convert :: identity (\"T_0_1 ="
        ));
        let source = source_const(&syn::parse_quote!(Robot), "fn f() {}").to_string();
        assert!(
            source.contains(":: core :: convert :: identity (\"fn f() {}\")"),
            "{source}"
        );
    }

    #[test]
    fn every_generated_item_allows_the_literal_lints() {
        let (forward, _) = generate(&test_robots::mixed());
        let file: syn::File = syn::parse2(allow_generated_lints(forward.code)).unwrap();
        for item in &file.items {
            let syn::Item::Impl(block) = item else {
                panic!("only impl blocks are generated here");
            };
            assert!(block.attrs.iter().any(|a| a.path().is_ident("allow")));
        }
    }

    /// Every kind of item the derive emits gets the attribute once, however its body is written.
    #[test]
    fn the_attribute_goes_before_each_item() {
        let items = quote! {
            const _: &str = ::core::include_str!("robot.yaml");
            #[doc = "A constant with a struct literal."]
            pub const D: ::dh_runtime::Limits = ::dh_runtime::Limits { lower: -1.0, upper: 1.0 };
            impl Robot { pub const fn f() -> u8 { 1 } }
            #[inline]
            pub fn g() -> [u8; 2] { [1, 2] }
            pub(crate) static S: [f64; 1] = [0.5];
            type T = u8;
            mod m { fn h() {} }
            pub const fn k() -> u8 { 2 }
        };
        let file: syn::File = syn::parse2(allow_generated_lints(items)).unwrap();
        assert_eq!(file.items.len(), 8);
        for item in &file.items {
            let text = quote! { #item }.to_string();
            assert_eq!(text.matches("allow").count(), 1, "{text}");
        }
    }
}
