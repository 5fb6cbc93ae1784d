//! The pipeline: attribute → description → symbolic model → self-check → code.

use std::path::Path;

use proc_macro2::TokenStream;
use quote::quote;

use crate::symbolic::model::Model;
use crate::symbolic::plan::Plan;
use crate::{attr, codegen, fallback, ik, input, self_check};

/// Environment variable naming a directory: when set, each derive writes its generated code there as
/// `<struct name in snake case>.rs` (the same text as `GENERATED_SOURCE`).
pub const DUMP_DIR: &str = "DH_MACRO_DUMP";

/// Expands `#[derive(Kinematics)]` on `input`; errors become `compile_error!` plus stubs.
pub fn derive(input: &syn::DeriveInput) -> TokenStream {
    try_derive(input).unwrap_or_else(|error| fallback::emit(input, error))
}

fn try_derive(input: &syn::DeriveInput) -> Result<TokenStream, syn::Error> {
    let attr = attr::parse(input)?;
    let loaded = input::load(&attr)?;
    let on_file = |message: String| syn::Error::new(attr.file.span(), message);
    let description = &loaded.description;
    let ident = &input.ident;
    if description.joints.is_empty() {
        return Err(on_file(format!(
            "`{}` has no joints; list at least one under `joints:`",
            attr.file.value()
        )));
    }

    let model = Model::new(description);
    let plan = Plan::new(&model);
    let bodies = codegen::Bodies::new(&plan);
    self_check::run(description, &model, &bodies).map_err(on_file)?;
    let forward = codegen::forward(
        description,
        &model,
        &plan,
        &bodies,
        ident,
        &attr.file.value(),
    );
    let inverse = ik::emit(description, ident).map_err(on_file)?;

    let code = forward.code;
    let executable = quote! {
        #code
        #inverse
    };
    let source = codegen::readable_source(&executable).map_err(on_file)?;
    if let Some(dir) = std::env::var_os(DUMP_DIR) {
        dump(Path::new(&dir), ident, &source).map_err(on_file)?;
    }
    let source_const = codegen::source_const(ident, &source);
    let reference = forward.reference;
    let path = loaded.path.to_string_lossy().into_owned();
    let dump_var = DUMP_DIR;
    codegen::allow_generated_lints(quote! {
        // Editing the YAML file rebuilds the crate, and so does setting or changing the dump
        // directory (rustc records the variables `option_env!` reads).
        const _: &str = ::core::include_str!(#path);
        const _: ::core::option::Option<&str> = ::core::option_env!(#dump_var);
        #executable
        #reference
        #source_const
    })
    .map_err(on_file)
}

fn dump(dir: &Path, ident: &syn::Ident, source: &str) -> Result<(), String> {
    let file = dir.join(format!("{}.rs", snake_case(&ident.to_string())));
    std::fs::create_dir_all(dir)
        .and_then(|()| std::fs::write(&file, source))
        .map_err(|e| {
            format!(
                "{DUMP_DIR} is set, but writing `{}` failed: {e}",
                file.display()
            )
        })
}

/// `Kr210` → `kr210`, `AbbIrb2400` → `abb_irb2400`.
fn snake_case(name: &str) -> String {
    let mut out = String::new();
    for (i, c) in name.chars().enumerate() {
        if c.is_uppercase() {
            if i > 0 {
                out.push('_');
            }
            out.extend(c.to_lowercase());
        } else {
            out.push(c);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn struct_names_become_file_names() {
        assert_eq!(snake_case("Kr210"), "kr210");
        assert_eq!(snake_case("AbbIrb2400"), "abb_irb2400");
    }
}
