//! Atomic file writes: a temporary name in the same folder, then a rename.

use crate::io::Format;
use anyhow::{Context, Result};
use std::io::Write;
use std::path::Path;

/// Writes each (name, text) into `dir` atomically (creating it), and appends a "wrote …" line
/// to `out` for the table format.
pub fn write_files(
    dir: &Path,
    files: &[(&str, String)],
    mut out: String,
    format: Format,
) -> Result<String> {
    std::fs::create_dir_all(dir)
        .with_context(|| format!("creating output folder {}", dir.display()))?;
    for (name, text) in files {
        write_atomic(&dir.join(name), text.as_bytes())?;
    }
    if format == Format::Table {
        out.push_str(&format!(
            "\nwrote {} files to {}/: {}\n",
            files.len(),
            dir.display(),
            files.iter().map(|f| f.0).collect::<Vec<_>>().join(", ")
        ));
    }
    Ok(out)
}

/// Writes `contents` to `path` through a temporary file in the same folder and a rename, so a
/// failed run never leaves half a file.
pub fn write_atomic(path: &Path, contents: &[u8]) -> Result<()> {
    let dir = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let name = path
        .file_name()
        .context("output path has no file name")?
        .to_string_lossy();
    let tmp = dir.join(format!(".{name}.tmp{}", std::process::id()));
    let result = (|| -> Result<()> {
        let mut f =
            std::fs::File::create(&tmp).with_context(|| format!("creating {}", tmp.display()))?;
        f.write_all(contents)?;
        f.sync_all()?;
        std::fs::rename(&tmp, path).with_context(|| format!("renaming to {}", path.display()))?;
        Ok(())
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}
