//! `fmuResourceLocation`: a `file:` URI (RFC 8089) to a local directory.
//!
//! Accepted everywhere: `file:///abs/path`, `file://localhost/abs/path`,
//! `file:/abs/path`, with or without a trailing `/`, percent-encoded bytes
//! (`%20`, `%7B`, UTF-8 sequences) and, leniently, literal spaces.
//!
//! On Windows the path is a drive path or a UNC share, in the forms tools pass
//! (RFC 8089, appendix E): `file:///C:/dir`, `file:/C:/dir`, `file:C:/dir`,
//! `file://localhost/C:/dir`, `file:///C|/dir` (the old form), and the shares
//! `file://server/share/dir` and `file:////server/share/dir`; the result uses
//! backslashes (`C:\dir`, `\\server\share\dir`).
//!
//! Anything else (another scheme, a relative path, a remote host on Unix, a
//! bad escape) is an error that says what was given.

use std::path::PathBuf;

/// How the local file system spells a path: the platform's own with
/// [`Flavour::NATIVE`]; both are parsed on every platform, so both are tested
/// on every platform.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Flavour {
    /// `/abs/path`.
    Unix,
    /// `C:\abs\path` or `\\server\share\path`.
    Windows,
}

impl Flavour {
    /// The flavour of the platform this is compiled for.
    pub const NATIVE: Flavour = if cfg!(windows) {
        Flavour::Windows
    } else {
        Flavour::Unix
    };
}

/// A resource location that is no usable `file:` URI: the URI, and why.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("resource location '{uri}' {why}")]
pub struct UriError {
    /// The URI as given.
    pub uri: String,
    /// What is wrong with it.
    pub why: Why,
}

/// What is wrong with a resource location.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Why {
    /// Another scheme.
    #[error("is not a file: URI")]
    NotFile,
    /// A `%` not followed by two hex digits.
    #[error("has a bad percent escape at byte {0}")]
    PercentEscape(usize),
    /// Percent escapes that decode to bytes that are not UTF-8.
    #[error("decodes to a path that is not UTF-8")]
    NotUtf8,
    /// A host other than localhost (Unix).
    #[error("names the remote host '{0}'")]
    RemoteHost(String),
    /// A relative path (Unix).
    #[error("is not an absolute path")]
    NotAbsolute,
    /// A UNC share without a server or share name (Windows).
    #[error("names the share '{0}' without a server and a share name")]
    BadShare(String),
    /// Neither a drive path nor a share (Windows).
    #[error("is not a drive path (C:/...) or a share (//server/share/...)")]
    NotDrive,
}

/// Parses a resource-location URI into a directory path of this platform.
pub fn resource_dir(uri: &str) -> Result<PathBuf, UriError> {
    resource_path(uri, Flavour::NATIVE).map(PathBuf::from)
}

/// Parses a resource-location URI into a directory path spelt in `flavour`.
pub fn resource_path(uri: &str, flavour: Flavour) -> Result<String, UriError> {
    let error = |why| UriError {
        uri: uri.to_string(),
        why,
    };
    let rest = uri
        .get(..5)
        .filter(|scheme| scheme.eq_ignore_ascii_case("file:"))
        .map(|_| &uri[5..])
        .ok_or(error(Why::NotFile))?;
    let decoded = percent_decode(rest).map_err(error)?;
    match flavour {
        Flavour::Unix => unix_path(&decoded),
        Flavour::Windows => windows_path(&decoded),
    }
    .map_err(error)
}

/// The part after `file:`, decoded, as a Unix path.
fn unix_path(rest: &str) -> Result<String, Why> {
    let path = match rest.strip_prefix("//") {
        // An authority: empty or localhost, then the absolute path.
        Some(after) => {
            let slash = after.find('/').unwrap_or(after.len());
            let host = &after[..slash];
            if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
                return Err(Why::RemoteHost(host.to_string()));
            }
            &after[slash..]
        }
        None => rest,
    };
    if !path.starts_with('/') {
        return Err(Why::NotAbsolute);
    }
    Ok(trim_separators(path, '/').to_string())
}

/// The part after `file:`, decoded, as a Windows drive or UNC path.
fn windows_path(rest: &str) -> Result<String, Why> {
    let unc = |share: &str| -> Result<String, Why> {
        let share = share.trim_start_matches('/');
        match share.split_once('/') {
            Some((server, path)) if !server.is_empty() && !path.is_empty() => Ok(format!(
                "\\\\{server}\\{}",
                trim_separators(&path.replace('/', "\\"), '\\')
            )),
            _ => Err(Why::BadShare(share.to_string())),
        }
    };
    let local = match rest.strip_prefix("//") {
        Some(after) if after.starts_with('/') => {
            let path = &after[1..];
            // file://// + server: a UNC share written as a path.
            if path.starts_with('/') {
                return unc(path);
            }
            path
        }
        Some(after) => {
            let slash = after.find('/').unwrap_or(after.len());
            let host = &after[..slash];
            if host.eq_ignore_ascii_case("localhost") {
                after[slash..].trim_start_matches('/')
            } else if drive(after).is_some() {
                // file://C:/dir, a common misspelling of file:///C:/dir.
                after
            } else {
                return unc(after);
            }
        }
        None => rest.strip_prefix('/').unwrap_or(rest),
    };
    let Some(letter) = drive(local) else {
        return Err(Why::NotDrive);
    };
    let tail = trim_separators(&local[2..].replace('/', "\\"), '\\').to_string();
    Ok(if tail.is_empty() {
        format!("{letter}:\\")
    } else {
        format!("{letter}:{tail}")
    })
}

/// The drive letter of `C:`, `C:/...`, `C|/...` (uppercased).
fn drive(path: &str) -> Option<char> {
    let b = path.as_bytes();
    let letter = *b.first()?;
    let ok = letter.is_ascii_alphabetic()
        && matches!(b.get(1), Some(b':' | b'|'))
        && matches!(b.get(2), None | Some(b'/' | b'\\'));
    ok.then(|| letter.to_ascii_uppercase() as char)
}

/// Without trailing separators, but the root keeps its own.
fn trim_separators(path: &str, sep: char) -> &str {
    let t = path.trim_end_matches(sep);
    if t.is_empty() && path.starts_with(sep) {
        &path[..1]
    } else {
        t
    }
}

fn percent_decode(s: &str) -> Result<String, Why> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            let hex = b
                .get(i + 1..i + 3)
                .and_then(|h| std::str::from_utf8(h).ok())
                .and_then(|h| u8::from_str_radix(h, 16).ok())
                .ok_or(Why::PercentEscape(i))?;
            out.push(hex);
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    String::from_utf8(out).map_err(|_| Why::NotUtf8)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn forms_tools_pass() {
        let want = PathBuf::from("/tmp/a b/{x}/resources");
        for uri in [
            "file:///tmp/a%20b/%7Bx%7D/resources",
            "file:///tmp/a%20b/%7bx%7d/resources/",
            "file:/tmp/a%20b/%7Bx%7D/resources",
            "file://localhost/tmp/a%20b/%7Bx%7D/resources",
            "file:///tmp/a b/{x}/resources",
        ] {
            assert_eq!(resource_dir(uri).unwrap(), want, "{uri}");
        }
        assert_eq!(resource_dir("file:///").unwrap(), PathBuf::from("/"));
        assert_eq!(
            resource_dir("file:///t/%C3%A9").unwrap(),
            PathBuf::from("/t/é")
        );
    }

    #[test]
    fn refusals_say_why() {
        assert!(
            resource_dir("http://x/y")
                .unwrap_err()
                .to_string()
                .contains("not a file: URI")
        );
        assert!(
            resource_dir("file://server/share")
                .unwrap_err()
                .to_string()
                .contains("remote host")
        );
        assert!(
            resource_dir("file:relative/x")
                .unwrap_err()
                .to_string()
                .contains("absolute")
        );
        assert!(
            resource_dir("file:///a%2")
                .unwrap_err()
                .to_string()
                .contains("percent")
        );
        assert!(
            resource_dir("file:///a%ff")
                .unwrap_err()
                .to_string()
                .contains("UTF-8")
        );
    }

    fn windows(uri: &str) -> Result<String, UriError> {
        resource_path(uri, Flavour::Windows)
    }

    #[test]
    fn windows_drive_forms_tools_pass() {
        for uri in [
            "file:///C:/Users/a%20b/fmu/resources",
            "file:///C:/Users/a%20b/fmu/resources/",
            "file:/C:/Users/a b/fmu/resources",
            "file:C:/Users/a%20b/fmu/resources",
            "file://localhost/C:/Users/a%20b/fmu/resources",
            "file://C:/Users/a%20b/fmu/resources",
            "file:///c|/Users/a%20b/fmu/resources",
            "FILE:///C:/Users/a%20b/fmu/resources",
        ] {
            assert_eq!(
                windows(uri).unwrap(),
                r"C:\Users\a b\fmu\resources",
                "{uri}"
            );
        }
        assert_eq!(windows("file:///D:/").unwrap(), r"D:\");
        assert_eq!(windows("file:///D:").unwrap(), r"D:\");
        assert_eq!(windows("file:///Z:/t/%C3%A9").unwrap(), r"Z:\t\é");
    }

    #[test]
    fn windows_shares() {
        for uri in [
            "file://server/share/fmu/resources",
            "file://server/share/fmu/resources/",
            "file:////server/share/fmu/resources",
        ] {
            assert_eq!(
                windows(uri).unwrap(),
                r"\\server\share\fmu\resources",
                "{uri}"
            );
        }
        assert_eq!(windows("file://srv/s").unwrap(), r"\\srv\s");
        assert!(
            windows("file://server")
                .unwrap_err()
                .to_string()
                .contains("share")
        );
        assert!(
            windows("file://server/")
                .unwrap_err()
                .to_string()
                .contains("share")
        );
    }

    #[test]
    fn windows_refusals_say_why() {
        for uri in [
            "file:///tmp/x",
            "file:relative/x",
            "file:///",
            "file:///CC:/x",
            "file:///1:/x",
        ] {
            let e = windows(uri).unwrap_err().to_string();
            assert!(e.contains("drive path") && e.contains(uri), "{uri}: {e}");
        }
        assert!(
            windows("http://x/C:/y")
                .unwrap_err()
                .to_string()
                .contains("not a file: URI")
        );
        assert!(
            windows("file:///C:/a%2")
                .unwrap_err()
                .to_string()
                .contains("percent")
        );
        // A Unix path keeps its meaning where it belongs.
        assert_eq!(
            resource_path("file:///C:/x", Flavour::Unix).unwrap(),
            "/C:/x"
        );
    }
}
