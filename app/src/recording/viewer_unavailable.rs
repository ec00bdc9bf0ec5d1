/// A live Rerun viewer could not be spawned or reached, or was lost during
/// the run. The run itself is not affected: callers report this, with
/// [`super::viewer_install_hint`], and carry on.
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct ViewerUnavailable(pub String);
