use std::path::{Component, Path, PathBuf};

/// `path` made absolute against the current directory, with `.` and `..`
/// folded away lexically (symlinks are not resolved, so the result names
/// the path the user chose).
pub fn normalised(path: &Path) -> PathBuf {
    let absolute = std::path::absolute(path).unwrap_or_else(|_| path.to_owned());
    let mut out = PathBuf::new();
    for c in absolute.components() {
        match c {
            Component::CurDir => {}
            Component::ParentDir => {
                out.pop();
            }
            other => out.push(other),
        }
    }
    out
}

/// How a file that sits in folder `from_dir` refers to `to`: a relative
/// path with `/` separators (as shipped scenarios write it), or `to` itself
/// when the two share no root.
pub fn relative_path(from_dir: &Path, to: &Path) -> String {
    let from = normalised(from_dir);
    let to = normalised(to);
    let from_parts: Vec<_> = from.components().collect();
    let to_parts: Vec<_> = to.components().collect();
    let common = from_parts.iter().zip(&to_parts).take_while(|(a, b)| a == b).count();
    if common == 0 {
        return to.to_string_lossy().into_owned();
    }
    let mut parts: Vec<String> = vec!["..".to_owned(); from_parts.len() - common];
    parts.extend(
        to_parts[common..]
            .iter()
            .map(|c| c.as_os_str().to_string_lossy().into_owned()),
    );
    parts.join("/")
}

#[cfg(test)]
mod tests {
    use std::path::Path;

    use super::relative_path;

    #[test]
    fn relative_paths_climb_to_the_common_folder() {
        assert_eq!(
            relative_path(Path::new("/a/scenarios"), Path::new("/a/layouts/room.ron")),
            "../layouts/room.ron"
        );
        assert_eq!(relative_path(Path::new("/a/b"), Path::new("/a/b/c.ron")), "c.ron");
        assert_eq!(
            relative_path(Path::new("/a/b/./c/.."), Path::new("/a/x/../b/y.ron")),
            "y.ron"
        );
    }
}
