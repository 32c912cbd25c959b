//! User files on disk: every vehicle, bump, profile and validation file is read through
//! [`read_text`] (regular files only, at most [`MAX_FILE_BYTES`]).

use std::fs::{File, OpenOptions};
use std::io::Read;
use std::path::Path;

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

#[cfg(test)]
mod tests {
    use super::*;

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
}
