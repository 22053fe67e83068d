//! Writing output files: directories created on demand, every file written
//! whole (to a temporary name, then renamed), so that a reader never sees a
//! half-written file and an interrupted run never leaves one behind.

use std::path::{Path, PathBuf};

use crate::error::AppError;

/// Create `dir` (and its parents) if missing.
pub fn ensure_dir(dir: &Path) -> Result<(), AppError> {
    std::fs::create_dir_all(dir).map_err(|e| {
        AppError::io(
            format!("cannot create the output directory {}", dir.display()),
            e,
        )
    })
}

/// Write `text` to `dir/name` atomically; returns the path.
pub fn write(dir: &Path, name: &str, text: &str) -> Result<PathBuf, AppError> {
    let path = dir.join(name);
    let tmp = dir.join(format!(".{name}.{}.tmp", std::process::id()));
    std::fs::write(&tmp, text)
        .and_then(|()| std::fs::rename(&tmp, &path))
        .map_err(|e| {
            let _ = std::fs::remove_file(&tmp);
            AppError::io(format!("cannot write {}", path.display()), e)
        })?;
    Ok(path)
}

/// Remove `dir/name` if it exists (a stale output must not outlive a failed run).
pub fn remove_stale(dir: &Path, name: &str) -> Result<(), AppError> {
    let path = dir.join(name);
    match std::fs::remove_file(&path) {
        Err(e) if e.kind() != std::io::ErrorKind::NotFound => Err(AppError::io(
            format!("cannot replace {}", path.display()),
            e,
        )),
        _ => Ok(()),
    }
}

/// The file names of `paths`, comma-separated (for messages).
pub fn names(paths: &[PathBuf]) -> String {
    let names: Vec<String> = paths
        .iter()
        .filter_map(|f| f.file_name().map(|n| n.to_string_lossy().into_owned()))
        .collect();
    names.join(", ")
}
