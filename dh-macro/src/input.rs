//! Resolving the description's path and loading it (YAML, or a chain imported from a URDF), with
//! errors on the path literal.
//!
//! The path in `#[dh(file = "...")]` is relative to the directory of the invoking crate's
//! `Cargo.toml`: `CARGO_MANIFEST_DIR`, or [`MANIFEST_DIR_OVERRIDE`] for the crates cargo was asked to
//! build (see there). Every error is
//! attached to the `file = "..."` literal, and names the file as the user wrote it, so messages are
//! the same on every machine.

use std::io;
use std::panic::{self, AssertUnwindSafe};
use std::path::{Path, PathBuf};

use dh_runtime::loader::suggest::closest;
use dh_runtime::urdf::{self, ImportOptions};
use dh_runtime::{LoadError, Located};

use crate::attr::{DhAttr, Source};

/// Environment variable that, when set, replaces `CARGO_MANIFEST_DIR` as the directory `file` is
/// relative to, in the crates cargo was asked to build (those with `CARGO_PRIMARY_PACKAGE` set).
///
/// Test harnesses that build code in a scratch crate (trybuild moves `CARGO_MANIFEST_DIR` to its own
/// project under `target/`) set it to the real crate's directory, as dtolnay suggests in trybuild
/// issue #202. Dependencies of the scratch crate that derive `Kinematics` themselves (`robots`) keep
/// resolving against their own directory.
pub const MANIFEST_DIR_OVERRIDE: &str = "DH_MANIFEST_DIR";

/// A loaded, validated description and where it came from.
pub struct Loaded {
    /// The validated description, with where its rows are written.
    pub located: Located,
    /// Absolute path of the file (for `include_str!`, so editing it rebuilds the crate).
    pub path: PathBuf,
}

/// Resolves `attr.file` against the manifest directory and loads it.
pub fn load(attr: &DhAttr) -> Result<Loaded, syn::Error> {
    let literal = &attr.file;
    let written = literal.value();
    let error = |message: String| syn::Error::new(literal.span(), message);

    let relative = check_relative(&written).map_err(error)?;
    let manifest_dir = manifest_dir().map_err(error)?;
    let path = manifest_dir.join(relative);
    let source =
        std::fs::read_to_string(&path).map_err(|e| error(read_error(&written, &path, &e)))?;
    let description = match &attr.source {
        Source::Yaml => parse_description(&source, &written),
        Source::Urdf { base, tip } => {
            let options = ImportOptions {
                base: base.as_ref().map(syn::LitStr::value),
                tip: tip.as_ref().map(syn::LitStr::value),
                ..ImportOptions::default()
            };
            import_urdf(&source, &written, &options)
        }
    };
    let description = description.map_err(|messages| {
        // One compile error per problem, each shown like rustc's own, all on the literal.
        let mut errors = messages.into_iter().map(&error);
        let mut combined = errors
            .next()
            .unwrap_or_else(|| error(format!("`{written}` is not a valid robot description")));
        errors.for_each(|next| combined.combine(next));
        combined
    })?;
    Ok(Loaded {
        located: description,
        path,
    })
}

/// The path as written, if it is a usable relative path.
fn check_relative(written: &str) -> Result<&Path, String> {
    let path = Path::new(written);
    if written.trim().is_empty() {
        return Err(
            "expected a path to the robot's YAML file, relative to the crate's Cargo.toml \
             (like `\"robot.yaml\"`), found an empty string"
                .to_owned(),
        );
    }
    // `has_root` also catches `\robot.yaml` on Windows, which is not `is_absolute` there.
    if path.is_absolute() || path.has_root() {
        return Err(format!(
            "`{written}` is an absolute path; write the path relative to the crate's Cargo.toml \
             (like `\"robots/kr210.yaml\"`), so the crate builds on every machine"
        ));
    }
    Ok(path)
}

/// The directory relative paths start from.
fn manifest_dir() -> Result<PathBuf, String> {
    let primary = std::env::var_os("CARGO_PRIMARY_PACKAGE").is_some();
    let candidates: &[&str] = if primary {
        &[MANIFEST_DIR_OVERRIDE, "CARGO_MANIFEST_DIR"]
    } else {
        &["CARGO_MANIFEST_DIR"]
    };
    candidates
        .iter()
        .find_map(|name| std::env::var_os(name).filter(|dir| !dir.is_empty()))
        .map(PathBuf::from)
        .ok_or_else(|| {
            format!(
                "cannot tell which directory the path is relative to: neither `{MANIFEST_DIR_OVERRIDE}` \
                 nor `CARGO_MANIFEST_DIR` is set; build with cargo, or set `{MANIFEST_DIR_OVERRIDE}` \
                 to the crate's directory"
            )
        })
}

/// What went wrong reading the file, naming it as written and as resolved.
fn read_error(written: &str, resolved: &Path, error: &io::Error) -> String {
    let resolved = resolved.display();
    match error.kind() {
        io::ErrorKind::NotFound => {
            let hint = match similar_file(written) {
                Some(similar) => format!("; did you mean `{similar}`?"),
                None => String::new(),
            };
            format!(
                "cannot find the robot description `{written}`: there is no file at `{resolved}` \
                 (the path is relative to the crate's Cargo.toml){hint}"
            )
        }
        io::ErrorKind::InvalidData => {
            format!("cannot read `{written}` (at `{resolved}`): the file is not UTF-8 text")
        }
        _ => format!("cannot read `{written}` (at `{resolved}`): {error}"),
    }
}

/// A file beside the missing one whose name is a likely typo of it, as the user would write it.
fn similar_file(written: &str) -> Option<String> {
    let written_path = Path::new(written);
    let wanted = written_path.file_name()?.to_str()?;
    let parent = written_path.parent().unwrap_or(Path::new(""));
    let directory = manifest_dir().ok()?.join(parent);
    let mut names: Vec<String> = std::fs::read_dir(directory)
        .ok()?
        .filter_map(|entry| entry.ok()?.file_name().into_string().ok())
        .collect();
    // the directory's order is the file system's: sort, so that a tie always goes the same way
    names.sort_unstable();
    let similar = closest(wanted, &names)?;
    Some(parent.join(similar).to_string_lossy().into_owned())
}

/// Parses and validates the YAML text; `written` names it in the loader's rendered errors.
///
/// Each error message is one diagnostic as the loader renders it (`--> file:line:column`, the
/// source line, a caret, notes), without its leading `error: `, which rustc adds itself.
fn parse_description(source: &str, written: &str) -> Result<Located, Vec<String>> {
    // The loader is written never to panic; should it ever, the user still gets a compile error
    // on the literal instead of "proc-macro derive panicked".
    let outcome = panic::catch_unwind(AssertUnwindSafe(|| Located::from_yaml_str(source, written)));
    match outcome {
        Ok(Ok(description)) => Ok(description),
        Ok(Err(load_error)) => Err(render_each(&load_error)),
        Err(payload) => {
            let reason = payload
                .downcast_ref::<&str>()
                .map(|s| (*s).to_owned())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown cause".to_owned());
            Err(vec![format!(
                "internal error in the dh-runtime loader while reading `{written}`: {reason}; \
                 please report this with the YAML file"
            )])
        }
    }
}

/// Imports the chain of the URDF text as the derive's description; errors as for
/// [`parse_description`], located in the URDF file.
fn import_urdf(
    source: &str,
    written: &str,
    options: &ImportOptions,
) -> Result<Located, Vec<String>> {
    let outcome = panic::catch_unwind(AssertUnwindSafe(|| urdf::import(source, written, options)));
    match outcome {
        // An imported description has no YAML rows to point at: errors about its joints name
        // them in the message.
        Ok(Ok(imported)) => Ok(Located {
            description: imported.description,
            origin: written.to_string(),
            rows: Vec::new(),
            ik: None,
            free: None,
        }),
        Ok(Err(load_error)) => Err(render_each(&load_error)),
        Err(_) => Err(vec![format!(
            "internal error in the dh-runtime URDF importer while reading `{written}`; \
             please report this with the URDF file"
        )]),
    }
}

/// Every diagnostic of `load_error` rendered on its own.
pub fn render_each(load_error: &LoadError) -> Vec<String> {
    load_error
        .diagnostics
        .iter()
        .map(|diagnostic| {
            let single = LoadError {
                origin: load_error.origin.clone(),
                diagnostics: vec![diagnostic.clone()],
            };
            let rendered = single.to_string();
            let rendered = rendered.trim_end();
            rendered
                .strip_prefix("error: ")
                .unwrap_or(rendered)
                .to_owned()
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn accepts_relative_paths() {
        assert_eq!(
            check_relative("robots/kr210.yaml"),
            Ok(Path::new("robots/kr210.yaml"))
        );
        assert_eq!(
            check_relative("../shared/a.yaml"),
            Ok(Path::new("../shared/a.yaml"))
        );
    }

    #[test]
    fn rejects_absolute_and_empty_paths() {
        let message = check_relative("/etc/robot.yaml").unwrap_err();
        assert!(
            message.starts_with("`/etc/robot.yaml` is an absolute path"),
            "{message}"
        );
        let message = check_relative("  ").unwrap_err();
        assert!(message.contains("found an empty string"), "{message}");
    }

    #[test]
    fn missing_file_names_the_written_and_resolved_path() {
        let error = io::Error::from(io::ErrorKind::NotFound);
        let message = read_error("arm.yaml", Path::new("/crate/arm.yaml"), &error);
        assert!(message.contains("`arm.yaml`"), "{message}");
        assert!(
            message.contains("no file at `/crate/arm.yaml`"),
            "{message}"
        );
    }

    #[test]
    fn each_problem_is_its_own_message_naming_the_file_as_written() {
        let source = "name: x\njoints:\n  - { alpah: 0, a: 0, d: 0, theta: q1 }\n  - { alpha: 0, a: 0, d: 0, theta: q3 }\n";
        let messages = parse_description(source, "ui/arm.yaml").unwrap_err();
        assert_eq!(messages.len(), 2, "{messages:#?}");
        assert!(
            messages[0].contains("--> ui/arm.yaml:3:"),
            "{}",
            messages[0]
        );
        assert!(
            messages[1].contains("--> ui/arm.yaml:4:"),
            "{}",
            messages[1]
        );
        assert!(
            messages.iter().all(|m| !m.starts_with("error: ")),
            "{messages:#?}"
        );
    }
}
