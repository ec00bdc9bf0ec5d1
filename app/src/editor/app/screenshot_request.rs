use std::path::PathBuf;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// `--screenshot FILE`: render until the editor has settled, save the
/// window as a PNG and quit.
#[derive(Debug)]
pub struct ScreenshotRequest {
    /// Where the PNG goes.
    pub path: PathBuf,
    frames: u32,
    started: Instant,
    requested: bool,
    /// The outcome, filled in by the renderer's callback.
    pub result: Arc<Mutex<Option<Result<(), String>>>>,
}

impl ScreenshotRequest {
    /// Frames drawn before the shot, so that panels have settled their sizes.
    const MIN_FRAMES: u32 = 10;
    /// The shot is taken by then even if the ground motion is still loading.
    const MAX_WAIT: Duration = Duration::from_secs(20);

    /// A request for `path`.
    pub fn new(path: PathBuf) -> Self {
        Self {
            path,
            frames: 0,
            started: Instant::now(),
            requested: false,
            result: Arc::new(Mutex::new(None)),
        }
    }

    /// Called every frame; takes the shot once ready (`busy` says whether
    /// something the picture shows is still loading).
    pub fn tick(&mut self, ctx: &egui::Context, busy: bool) {
        self.frames += 1;
        ctx.request_repaint();
        if self.requested {
            return;
        }
        if self.frames < Self::MIN_FRAMES || (busy && self.started.elapsed() < Self::MAX_WAIT) {
            return;
        }
        self.requested = true;
        let path = self.path.clone();
        let result = self.result.clone();
        let ctx2 = ctx.clone();
        ctx.request_screenshot(move |image| {
            let saved = save_png(&path, &image);
            if let Ok(mut slot) = result.lock() {
                *slot = Some(saved);
            }
            ctx2.send_viewport_cmd(egui::ViewportCommand::Close);
            ctx2.request_repaint();
        });
    }
}

/// Writes an egui image as an RGBA PNG.
pub fn save_png(path: &std::path::Path, image: &egui::ColorImage) -> Result<(), String> {
    let [w, h] = image.size;
    let mut bytes = Vec::with_capacity(w * h * 4);
    for c in &image.pixels {
        bytes.extend_from_slice(&c.to_srgba_unmultiplied());
    }
    let buffer = image::RgbaImage::from_raw(w as u32, h as u32, bytes)
        .ok_or_else(|| "the screenshot has the wrong size".to_owned())?;
    buffer
        .save_with_format(path, image::ImageFormat::Png)
        .map_err(|e| format!("cannot write {}: {e}", path.display()))
}
