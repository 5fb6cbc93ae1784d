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
    let description = &loaded.located.description;
    let ident = &input.ident;
    if description.joints.is_empty() {
        return Err(on_file(format!(
            "`{}` has no joints; list at least one under `joints:`",
            attr.file.value()
        )));
    }

    let model = Model::new(description);
    let plan = Plan::new(&model);
    let functions = codegen::Functions::new(&codegen::Bodies::new(&plan));
    let forward = codegen::forward(
        description,
        &model,
        &plan,
        &functions,
        ident,
        &attr.file.value(),
    );
    // The self-check reads the emitted bodies from the tokens themselves.
    self_check::run(description, &model, &forward.code).map_err(on_file)?;
    let sin_cos_forward = functions.forward_parts_sin_cos.is_some();
    let inverse =
        ik::emit(description, ident, sin_cos_forward).map_err(|refusal| match refusal {
            ik::Refusal::NotClosedForm(reason) => {
                syn::Error::new(attr.file.span(), located_refusal(&loaded.located, &reason))
            }
            ik::Refusal::SelfCheck(message) => on_file(message),
        })?;

    // The readable source parses all the generated code with syn: only when it is asked for (the
    // `generated_source` flag, or the dump directory).
    let dump_dir = std::env::var_os(DUMP_DIR);
    let mut source_const = TokenStream::new();
    if attr.generated_source || dump_dir.is_some() {
        let mut items = codegen::parse(&forward.code).map_err(on_file)?;
        items
            .items
            .extend(codegen::parse(&inverse).map_err(on_file)?.items);
        let source = codegen::readable_source(items);
        if let Some(dir) = dump_dir {
            dump(Path::new(&dir), ident, &source).map_err(on_file)?;
        }
        if attr.generated_source {
            source_const = codegen::source_const(ident, &source);
        }
    }
    let code = forward.code;
    let executable = quote! {
        #code
        #inverse
    };
    let reference = forward.reference;
    let path = loaded.path.to_string_lossy().into_owned();
    let dump_var = DUMP_DIR;
    Ok(codegen::allow_generated_lints(quote! {
        // Editing the YAML file rebuilds the crate, and so does setting or changing the dump
        // directory (rustc records the variables `option_env!` reads).
        const _: &str = ::core::include_str!(#path);
        const _: ::core::option::Option<&str> = ::core::option_env!(#dump_var);
        #executable
        #reference
        #source_const
    }))
}

/// The refusal of the closed form, rendered like the loader's errors: at the row of the first joint
/// involved (or the `ik:` line), the other rows named, and what to do.
fn located_refusal(
    located: &dh_runtime::Located,
    reason: &dh_runtime::ik::NotClosedForm,
) -> String {
    let joints = reason.joints();
    let message = format!("robot `{}`: {reason}", located.description.name);
    // A refused `free:` joint is pointed at where `free:` names it.
    let free = match reason {
        dh_runtime::ik::NotClosedForm::FreeJointInMiddle { .. }
        | dh_runtime::ik::NotClosedForm::FreeJointPrismatic { .. }
        | dh_runtime::ik::NotClosedForm::ArmAngleNotSrs { .. } => located.free.as_ref(),
        _ => None,
    };
    let span = free
        .or_else(|| joints.first().and_then(|&j| located.rows.get(j - 1)))
        .or(located.ik.as_ref())
        .or(located.rows.first());
    let mut diagnostic = match span {
        Some(span) => span.diagnostic(message),
        None => dh_runtime::Diagnostic::new(0, 0, message),
    };
    if let Some(&first) = joints.first() {
        diagnostic = diagnostic.with_label(format!("joint {first}"));
    }
    let keys: Vec<String> = joints
        .iter()
        .filter_map(|&j| {
            located
                .rows
                .get(j - 1)
                .map(|row| format!("joint {j} on line {}", row.line))
        })
        .collect();
    if !keys.is_empty() {
        diagnostic = diagnostic.with_key(keys.join(", "));
    }
    let error = dh_runtime::LoadError {
        origin: located.origin.clone(),
        diagnostics: vec![diagnostic.with_help(reason.help())],
    };
    input::render_each(&error).join("\n")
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
