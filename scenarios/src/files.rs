//! File names and whole-file writes shared by every crate that writes a run folder.
//!
//! - [`check_id`]: the rules a scenario id (or a config name) must follow before anything is
//!   named after it: 1 to [`MAX_ID_LEN`] bytes, no `/` or `\`, no `..`, no control characters.
//! - [`file_stem`]: the one map from an id to a file stem. It keeps `[A-Za-z0-9_-]` and writes
//!   every other byte as `%XX` (upper-case hex), so two different ids never share a stem and a
//!   stem is always a single plain path component.
//! - [`write_atomic`]: writes a whole file through a temporary name and a rename, so a reader
//!   never sees half a file.
//! - [`read_text_bounded`]: reads a whole text input, refusing one longer than
//!   [`MAX_INPUT_BYTES`] (a device such as `/dev/zero` would otherwise fill the memory).

use std::fs::File;
use std::io::{Read, Write};
use std::path::Path;

/// The longest id, in bytes, that [`check_id`] accepts (its escaped stem is at most three times
/// as long, well inside common file-name limits with a suffix).
pub const MAX_ID_LEN: usize = 64;

/// Checks `id` against the id rules; the error says which rule it breaks (the caller names the
/// file and field).
pub fn check_id(id: &str) -> Result<(), String> {
    if id.is_empty() {
        return Err("must not be empty".into());
    }
    if id.len() > MAX_ID_LEN {
        return Err(format!(
            "is {} bytes long, more than the {MAX_ID_LEN} allowed",
            id.len()
        ));
    }
    if id.contains(['/', '\\']) {
        return Err(format!("{id:?} contains a path separator (`/` or `\\`)"));
    }
    if id.contains("..") {
        return Err(format!("{id:?} contains `..`"));
    }
    if id.chars().any(char::is_control) {
        return Err(format!("{id:?} contains a control character or line break"));
    }
    Ok(())
}

/// The file stem of `id`: bytes in `[A-Za-z0-9_-]` kept, every other byte as `%XX`. Injective
/// (`%` itself is escaped), and never empty for a non-empty id, never `.` or `..`, never holding
/// a path separator.
pub fn file_stem(id: &str) -> String {
    let mut stem = String::with_capacity(id.len());
    for b in id.bytes() {
        if b.is_ascii_alphanumeric() || b == b'_' || b == b'-' {
            stem.push(b as char);
        } else {
            stem.push_str(&format!("%{b:02X}"));
        }
    }
    stem
}

/// The largest text input (scenario, map, config, query or polygon file) a reader accepts, in
/// bytes: far above any real map (a 100-million-cell grid as a MovingAI file is about 100 MB).
pub const MAX_INPUT_BYTES: u64 = 1 << 30;

/// Reads `path` as UTF-8 text. Fails with [`std::io::ErrorKind::FileTooLarge`] when it holds
/// more than [`MAX_INPUT_BYTES`] bytes, without reading past that bound.
pub fn read_text_bounded(path: &Path) -> std::io::Result<String> {
    read_text_within(path, MAX_INPUT_BYTES)
}

/// [`read_text_bounded`] with the bound `limit` bytes.
fn read_text_within(path: &Path, limit: u64) -> std::io::Result<String> {
    let mut text = String::new();
    File::open(path)?
        .take(limit + 1)
        .read_to_string(&mut text)?;
    if text.len() as u64 > limit {
        return Err(std::io::Error::new(
            std::io::ErrorKind::FileTooLarge,
            format!("holds more than {limit} bytes, the limit of a text input"),
        ));
    }
    Ok(text)
}

/// Writes `bytes` to `path` through a temporary file beside it (`<name>.tmp`), synced, then
/// renamed over `path`; on error the temporary file is removed and `path` is left as it was.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let mut name = path.file_name().unwrap_or_default().to_os_string();
    name.push(".tmp");
    let tmp = path.with_file_name(name);
    let result = File::create(&tmp)
        .and_then(|mut f| f.write_all(bytes).and_then(|()| f.sync_all()))
        .and_then(|()| std::fs::rename(&tmp, path));
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_text_input_past_the_bound_is_refused_without_reading_it_all() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("t.txt");
        std::fs::write(&p, "0123456789").unwrap();
        assert_eq!(read_text_within(&p, 10).unwrap(), "0123456789");
        let err = read_text_within(&p, 9).unwrap_err();
        assert_eq!(err.kind(), std::io::ErrorKind::FileTooLarge);
        assert!(err.to_string().contains("more than 9 bytes"), "{err}");
        let err = read_text_within(Path::new("/dev/zero"), 1 << 20).unwrap_err();
        assert_eq!(err.kind(), std::io::ErrorKind::FileTooLarge);
    }

    #[test]
    fn ids_follow_the_rules() {
        for ok in [
            "mixed-n10-s1",
            "movingai-m.1",
            "é",
            "a b",
            "x".repeat(MAX_ID_LEN).as_str(),
        ] {
            assert!(check_id(ok).is_ok(), "{ok}");
        }
        let long = "x".repeat(MAX_ID_LEN + 1);
        for bad in [
            "",
            "/abs/dir/package",
            "../../x",
            "a\\b",
            "..",
            "a\nb",
            "t\tab",
            &long,
        ] {
            assert!(check_id(bad).is_err(), "{bad:?}");
        }
    }

    #[test]
    fn stems_are_injective_and_plain() {
        let ids = ["m.1", "m_1", "m%2E1", "é", "è", "a b", "a_b", "-", "%", "."];
        let stems: std::collections::HashSet<String> = ids.iter().map(|i| file_stem(i)).collect();
        assert_eq!(stems.len(), ids.len(), "{stems:?}");
        assert_eq!(file_stem("mixed-n10-s1"), "mixed-n10-s1");
        assert_eq!(file_stem("m.1"), "m%2E1");
        for s in &stems {
            let mut parts = Path::new(s).components();
            assert!(
                matches!(parts.next(), Some(std::path::Component::Normal(_))),
                "{s}"
            );
            assert!(parts.next().is_none(), "{s}");
        }
    }

    #[test]
    fn atomic_write_leaves_no_temp() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("m.json");
        write_atomic(&p, b"{}").unwrap();
        write_atomic(&p, b"[]").unwrap();
        assert_eq!(std::fs::read(&p).unwrap(), b"[]");
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
        assert!(write_atomic(&dir.path().join("no/such/f"), b"x").is_err());
    }
}
