//! User files on disk: every vehicle, bump, profile and validation file is read through
//! [`read_text`] (regular files only, at most [`MAX_FILE_BYTES`]), and every file bumpsim writes
//! goes through [`save`] (a fresh temporary file, synced, renamed into place, never over an
//! existing file unless asked).

use std::fs::{File, OpenOptions};
use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::time::Duration;

use crate::error::{Error, Result};

/// The largest file bumpsim reads: 4 MiB. A vehicle or bump file is under 1 KiB and a measured
/// profile of 10⁵ points about 2 MiB, so anything larger is a mistake (a log, an image,
/// `/dev/zero` through a link) that would otherwise be read into memory whole.
pub const MAX_FILE_BYTES: u64 = 4 * 1024 * 1024;

/// Reads a user file as UTF-8 text. `what` names it in messages (`vehicle file`).
///
/// Only regular files are read (a symbolic link is followed to one): a named pipe would block
/// for ever and a device would never end. The check is made on the path before opening, so
/// that nothing else is opened at all, and again on the opened handle, which is opened without
/// blocking, so that a path swapped in between cannot block either. Every error names the file.
pub fn read_text(path: &Path, what: &str) -> Result<String> {
    let error = |message: String| Error::File {
        path: path.to_path_buf(),
        line: None,
        message: format!("cannot read the {what}: {message}"),
    };
    let metadata = std::fs::metadata(path).map_err(|e| error(e.to_string()))?;
    check_regular(&metadata).map_err(&error)?;
    let file = open_nonblocking(path).map_err(|e| error(e.to_string()))?;
    let metadata = file.metadata().map_err(|e| error(e.to_string()))?;
    check_regular(&metadata).map_err(&error)?;
    let limit = format!("the limit of {} MiB", MAX_FILE_BYTES / (1024 * 1024));
    if metadata.len() > MAX_FILE_BYTES {
        return Err(error(format!(
            "it is {}, more than {limit}",
            mebibytes(metadata.len())
        )));
    }
    // The file may grow while it is read: never take more than one byte past the limit.
    let mut bytes = Vec::with_capacity(usize::try_from(metadata.len()).unwrap_or(0));
    file.take(MAX_FILE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| error(e.to_string()))?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(error(format!("it grew past {limit} while being read")));
    }
    String::from_utf8(bytes).map_err(|e| {
        error(format!(
            "it is not UTF-8 text (invalid byte at offset {})",
            e.utf8_error().valid_up_to()
        ))
    })
}

/// A size in MiB with one decimal, rounded up: one byte over 4 MiB reads 4.1 MiB, not 4.0.
fn mebibytes(bytes: u64) -> String {
    let tenths = (bytes as f64 / (1024.0 * 1024.0) * 10.0).ceil();
    format!("{:.1} MiB", tenths / 10.0)
}

/// `Ok` for a regular file, else what the path is instead.
fn check_regular(metadata: &std::fs::Metadata) -> Result<(), String> {
    if metadata.is_file() {
        return Ok(());
    }
    let kind = if metadata.is_dir() {
        "a directory"
    } else {
        special_kind(metadata)
    };
    Err(format!("it is not a regular file ({kind})"))
}

#[cfg(unix)]
fn special_kind(metadata: &std::fs::Metadata) -> &'static str {
    use std::os::unix::fs::FileTypeExt;
    let kind = metadata.file_type();
    if kind.is_fifo() {
        "a named pipe"
    } else if kind.is_char_device() {
        "a character device"
    } else if kind.is_block_device() {
        "a block device"
    } else if kind.is_socket() {
        "a socket"
    } else {
        "a special file"
    }
}

#[cfg(not(unix))]
fn special_kind(_metadata: &std::fs::Metadata) -> &'static str {
    "a special file"
}

#[cfg(unix)]
fn open_nonblocking(path: &Path) -> std::io::Result<File> {
    use std::os::unix::fs::OpenOptionsExt;
    // Opening a named pipe for reading blocks until a writer appears; O_NONBLOCK returns at
    // once (and changes nothing for a regular file).
    OpenOptions::new()
        .read(true)
        .custom_flags(libc::O_NONBLOCK)
        .open(path)
}

#[cfg(not(unix))]
fn open_nonblocking(path: &Path) -> std::io::Result<File> {
    OpenOptions::new().read(true).open(path)
}

/// What [`save`] does when the file is already there.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum IfExists {
    /// Leave the existing file alone and report [`Saved::Exists`].
    Keep,
    /// Replace it (the user said so).
    Replace,
}

/// The outcome of [`save`].
#[derive(Debug, Clone, PartialEq, Eq)]
#[must_use]
pub enum Saved {
    /// The file was written at this path.
    Written(PathBuf),
    /// A file (or link, or anything else) of that name exists and [`IfExists::Keep`] was asked
    /// for: nothing was written.
    Exists(PathBuf),
}

/// Temporary files of [`save`] are named `.bumpsim-XXXXXX.tmp`: hidden, never `*.toml`.
const TEMPORARY_PREFIX: &str = ".bumpsim-";
const TEMPORARY_SUFFIX: &str = ".tmp";

/// A temporary file older than this was left by a save that was killed: no save takes this
/// long, so the next save in the directory removes it.
pub const STALE_TEMPORARY_AGE: Duration = Duration::from_secs(10 * 60);

/// Writes `text` to `dir/file_name` (the directory is created if needed) so that nothing is
/// lost and nothing outside `dir` is touched:
///
/// - the text goes to a new temporary file with a random name, created exclusively (a link
///   planted in the directory is never followed), written, synced to disk, then renamed into
///   place, and the directory is synced, so a reader or a crash sees the old file or the new
///   one, never half of one; on an error the temporary file is removed;
/// - with [`IfExists::Keep`] an existing name (a dangling link included) is reported as
///   [`Saved::Exists`], and the rename itself refuses to replace a file that appeared in the
///   meantime; with [`IfExists::Replace`] the name is replaced (a link there is replaced, not
///   followed);
/// - temporary files left by a save that was killed are removed (see [`STALE_TEMPORARY_AGE`]).
pub fn save(dir: &Path, file_name: &str, text: &str, if_exists: IfExists) -> Result<Saved> {
    let io_error = |path: &Path, what: &str, e: std::io::Error| Error::File {
        path: path.to_path_buf(),
        line: None,
        message: format!("cannot {what}: {e}"),
    };
    std::fs::create_dir_all(dir).map_err(|e| io_error(dir, "create the directory", e))?;
    let path = dir.join(file_name);
    if if_exists == IfExists::Keep && std::fs::symlink_metadata(&path).is_ok() {
        return Ok(Saved::Exists(path));
    }
    remove_stale_temporaries(dir);
    let mut builder = tempfile::Builder::new();
    builder.prefix(TEMPORARY_PREFIX).suffix(TEMPORARY_SUFFIX);
    #[cfg(unix)]
    {
        // As `std::fs::write` would create it (0666 less the umask), not tempfile's 0600.
        use std::os::unix::fs::PermissionsExt;
        builder.permissions(std::fs::Permissions::from_mode(0o666));
    }
    let mut temporary = builder
        .tempfile_in(dir)
        .map_err(|e| io_error(dir, "create a temporary file in the directory", e))?;
    temporary
        .write_all(text.as_bytes())
        .and_then(|()| temporary.as_file().sync_all())
        .map_err(|e| io_error(&path, "write the file", e))?;
    let persisted = match if_exists {
        IfExists::Keep => temporary.persist_noclobber(&path),
        IfExists::Replace => temporary.persist(&path),
    };
    match persisted {
        Ok(_) => {}
        Err(e) if e.error.kind() == std::io::ErrorKind::AlreadyExists => {
            return Ok(Saved::Exists(path));
        }
        Err(e) => return Err(io_error(&path, "move the file into place", e.error)),
    }
    sync_directory(dir);
    Ok(Saved::Written(path))
}

/// Makes the rename durable. Best effort: some systems cannot open or sync a directory, and the
/// file itself is already complete on disk.
fn sync_directory(dir: &Path) {
    #[cfg(unix)]
    if let Ok(handle) = File::open(dir) {
        let _ = handle.sync_all();
    }
    #[cfg(not(unix))]
    let _ = dir;
}

/// Removes this program's temporary files older than [`STALE_TEMPORARY_AGE`] from `dir`. Only
/// regular files with the temporary name are touched (a link of that name is left alone).
fn remove_stale_temporaries(dir: &Path) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let name = entry.file_name();
        let Some(name) = name.to_str() else { continue };
        if !(name.starts_with(TEMPORARY_PREFIX) && name.ends_with(TEMPORARY_SUFFIX)) {
            continue;
        }
        let Ok(metadata) = entry.path().symlink_metadata() else {
            continue;
        };
        let stale = metadata
            .modified()
            .ok()
            .and_then(|t| t.elapsed().ok())
            .is_some_and(|age| age > STALE_TEMPORARY_AGE);
        if metadata.is_file() && stale {
            let _ = std::fs::remove_file(entry.path());
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(dir: &Path) -> Vec<String> {
        let mut names: Vec<String> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        names
    }

    #[test]
    fn a_regular_file_is_read_and_anything_else_is_refused_by_name() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("v.toml");
        std::fs::write(&path, "name = \"x\"\n").unwrap();
        assert_eq!(read_text(&path, "vehicle file").unwrap(), "name = \"x\"\n");
        let err = read_text(dir.path(), "vehicle file")
            .unwrap_err()
            .to_string();
        assert!(
            err.contains("cannot read the vehicle file: it is not a regular file (a directory)"),
            "{err}"
        );
        assert!(err.starts_with(&dir.path().display().to_string()), "{err}");
        #[cfg(unix)]
        {
            let err = read_text(Path::new("/dev/zero"), "profile file")
                .unwrap_err()
                .to_string();
            assert_eq!(
                err,
                "/dev/zero: cannot read the profile file: it is not a regular file (a character device)"
            );
            // A link is followed to what it points at.
            let link = dir.path().join("zero.toml");
            std::os::unix::fs::symlink("/dev/zero", &link).unwrap();
            let err = read_text(&link, "bump file").unwrap_err().to_string();
            assert!(
                err.contains("not a regular file (a character device)"),
                "{err}"
            );
        }
    }

    #[test]
    fn a_file_over_the_limit_is_refused_with_its_size_and_the_limit() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("big.csv");
        let file = File::create(&path).unwrap();
        file.set_len(MAX_FILE_BYTES + 1).unwrap();
        let err = read_text(&path, "profile file").unwrap_err().to_string();
        assert!(
            err.ends_with(
                "cannot read the profile file: it is 4.1 MiB, more than the limit of 4 MiB"
            ),
            "{err}"
        );
        file.set_len(MAX_FILE_BYTES).unwrap();
        assert_eq!(
            read_text(&path, "profile file").unwrap().len() as u64,
            MAX_FILE_BYTES
        );
        file.set_len(10 * MAX_FILE_BYTES).unwrap();
        let err = read_text(&path, "profile file").unwrap_err().to_string();
        assert!(err.contains("it is 40.0 MiB"), "{err}");
    }

    #[test]
    fn text_that_is_not_utf8_names_the_offset() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("latin1.toml");
        std::fs::write(&path, b"name = \"Citro\xebn\"").unwrap();
        let err = read_text(&path, "vehicle file").unwrap_err().to_string();
        assert!(
            err.ends_with("it is not UTF-8 text (invalid byte at offset 13)"),
            "{err}"
        );
    }

    #[test]
    fn save_never_replaces_a_file_unless_asked() {
        let dir = tempfile::tempdir().unwrap();
        let saved = save(dir.path(), "a.toml", "one", IfExists::Keep).unwrap();
        let path = dir.path().join("a.toml");
        assert_eq!(saved, Saved::Written(path.clone()));
        let again = save(dir.path(), "a.toml", "two", IfExists::Keep).unwrap();
        assert_eq!(again, Saved::Exists(path.clone()));
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "one");
        let replaced = save(dir.path(), "a.toml", "two", IfExists::Replace).unwrap();
        assert_eq!(replaced, Saved::Written(path.clone()));
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "two");
        assert_eq!(names(dir.path()), ["a.toml"], "no temporary file is left");
        // A directory that does not exist yet is created.
        let nested = dir.path().join("x").join("y");
        assert!(matches!(
            save(&nested, "b.toml", "b", IfExists::Keep).unwrap(),
            Saved::Written(_)
        ));
    }

    #[cfg(unix)]
    #[test]
    fn a_planted_link_is_never_written_through() {
        let outside = tempfile::tempdir().unwrap();
        let victim = outside.path().join("victim");
        std::fs::write(&victim, "precious").unwrap();
        let dir = tempfile::tempdir().unwrap();
        // Links under the old fixed temporary name, and under the target's own name.
        std::os::unix::fs::symlink(&victim, dir.path().join(".C-custom.toml.tmp")).unwrap();
        std::os::unix::fs::symlink(&victim, dir.path().join("C-custom.toml")).unwrap();
        let dangling = outside.path().join("not-yet");
        std::os::unix::fs::symlink(&dangling, dir.path().join("D.toml")).unwrap();
        let target = dir.path().join("C-custom.toml");
        assert_eq!(
            save(dir.path(), "C-custom.toml", "new", IfExists::Keep).unwrap(),
            Saved::Exists(target.clone())
        );
        assert_eq!(
            save(dir.path(), "D.toml", "new", IfExists::Keep).unwrap(),
            Saved::Exists(dir.path().join("D.toml")),
            "a dangling link counts as an existing file"
        );
        assert!(!dangling.exists());
        // Replacing replaces the link itself.
        assert_eq!(
            save(dir.path(), "C-custom.toml", "new", IfExists::Replace).unwrap(),
            Saved::Written(target.clone())
        );
        assert!(std::fs::symlink_metadata(&target).unwrap().is_file());
        assert_eq!(std::fs::read_to_string(&target).unwrap(), "new");
        assert_eq!(std::fs::read_to_string(&victim).unwrap(), "precious");
        assert_eq!(names(outside.path()), ["victim"]);
    }

    #[test]
    fn a_temporary_file_left_by_a_killed_save_is_removed_by_the_next() {
        let dir = tempfile::tempdir().unwrap();
        let old = dir.path().join(".bumpsim-abc123.tmp");
        let recent = dir.path().join(".bumpsim-def456.tmp");
        let other = dir.path().join("notes.tmp");
        for path in [&old, &recent, &other] {
            std::fs::write(path, "half a fi").unwrap();
        }
        let long_ago = std::time::SystemTime::now() - 2 * STALE_TEMPORARY_AGE;
        for path in [&old, &other] {
            File::options()
                .write(true)
                .open(path)
                .unwrap()
                .set_modified(long_ago)
                .unwrap();
        }
        let _ = save(dir.path(), "a.toml", "a", IfExists::Keep).unwrap();
        assert_eq!(
            names(dir.path()),
            [".bumpsim-def456.tmp", "a.toml", "notes.tmp"],
            "only this program's own old temporary file goes"
        );
    }
}
