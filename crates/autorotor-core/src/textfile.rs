//! Reading input text files with a size cap: a directory, a device, a FIFO
//! or a socket is refused by kind before anything is read, and at most
//! `cap + 1` bytes are read, so `/dev/zero` or a huge file cannot make a
//! reader grow without bound.

use std::io::Read;
use std::path::Path;

/// 1 MiB in bytes.
pub const MIB: u64 = 1024 * 1024;

/// What kind of non-regular file `path` is, for "… is a directory" /
/// "… is not a regular file (…)" messages; `None` for a regular file (or a
/// symbolic link to one) and for a path that does not exist.
pub fn not_regular(path: &Path) -> Option<&'static str> {
    let meta = std::fs::metadata(path).ok()?;
    let t = meta.file_type();
    if t.is_file() {
        None
    } else if t.is_dir() {
        Some("is a directory")
    } else {
        Some("is not a regular file (a device, FIFO or socket)")
    }
}

/// A size in bytes as MiB when it is a whole number of them, e.g. "16 MiB".
pub fn fmt_size(bytes: u64) -> String {
    if bytes % MIB == 0 {
        format!("{} MiB", bytes / MIB)
    } else {
        format!("{bytes} bytes")
    }
}

/// Read the UTF-8 text of the regular file at `path`, refusing a file larger
/// than `cap` bytes. The errors say what is wrong in words ("is a
/// directory", "is larger than the limit of 16 MiB", …).
pub fn read_capped(path: &Path, cap: u64) -> std::io::Result<String> {
    use std::io::{Error, ErrorKind};
    if let Some(kind) = not_regular(path) {
        return Err(Error::new(ErrorKind::InvalidInput, kind));
    }
    let file = std::fs::File::open(path)?;
    let mut bytes = Vec::new();
    file.take(cap.saturating_add(1)).read_to_end(&mut bytes)?;
    if bytes.len() as u64 > cap {
        return Err(Error::new(
            ErrorKind::InvalidInput,
            format!("is larger than the limit of {}", fmt_size(cap)),
        ));
    }
    String::from_utf8(bytes)
        .map_err(|e| Error::new(ErrorKind::InvalidData, format!("is not UTF-8 text ({e})")))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn refuses_directories_devices_and_big_files() {
        let dir = std::env::temp_dir();
        let e = read_capped(&dir, MIB).unwrap_err();
        assert_eq!(e.to_string(), "is a directory");
        #[cfg(unix)]
        {
            let e = read_capped(Path::new("/dev/zero"), MIB).unwrap_err();
            assert!(e.to_string().contains("not a regular file"), "{e}");
        }
        let path = dir.join(format!("autorotor-textfile-{}.txt", std::process::id()));
        std::fs::write(&path, "x".repeat(11)).unwrap();
        assert_eq!(read_capped(&path, 11).unwrap().len(), 11);
        let e = read_capped(&path, 10).unwrap_err();
        assert_eq!(e.to_string(), "is larger than the limit of 10 bytes");
        let _ = std::fs::remove_file(&path);
        assert_eq!(fmt_size(16 * MIB), "16 MiB");
    }
}
