use super::{EditorApp, EditorOptions};

/// Opens the editor window and runs until it is closed.
pub fn run_editor(options: EditorOptions) -> anyhow::Result<()> {
    let screenshot = options.screenshot.is_some();
    let native = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_title("quakesway")
            .with_inner_size([1400.0, 860.0])
            .with_min_inner_size([800.0, 500.0]),
        ..eframe::NativeOptions::default()
    };
    let mut result = None;
    let app = EditorApp::new(options);
    let result_slot = app.screenshot.as_ref().map(|s| s.result.clone());
    eframe::run_native(
        "quakesway",
        native,
        Box::new(|_cc| Ok(Box::new(app) as Box<dyn eframe::App>)),
    )
    .map_err(|e| anyhow::anyhow!("cannot open the editor window: {e}"))?;
    if let Some(slot) = result_slot {
        result = slot.lock().ok().and_then(|mut s| s.take());
    }
    match (screenshot, result) {
        (true, Some(Err(e))) => anyhow::bail!("screenshot failed: {e}"),
        (true, None) => anyhow::bail!("the window closed before the screenshot was taken"),
        _ => Ok(()),
    }
}
