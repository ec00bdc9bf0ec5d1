use egui::{Align2, FontId, PointerButton, Sense, Ui};
use glam::DVec2;
use quakesway_sim::scenario::{Door, Wall};

use super::hit_test::{Hit, closest_on_segment, distance_to_segment, handles, hit_test, items_in_box};
use super::paint_grid::{paint_floor_and_grid, paint_rulers};
use super::paint_layout::paint_layout;
use super::paint_marks::{
    paint_handles, paint_hover_note, paint_issue_markers, paint_marquee, paint_placement_preview,
};
use super::paint_operators::{paint_design_operators, paint_frame};
use super::paint_risk_map::paint_risk_map;
use super::plan_labels::PlanLabels;
use super::{DragKind, PlacementPreview, PlanDrag, PlanStyle, Tool};
use crate::editor::EditorApp;
use crate::editor::document::{FurnitureTemplate, ItemId};

/// The plan view: draws the room, the operators and the run, and turns
/// clicks and drags into edits according to the tool.
pub fn plan_view_ui(ui: &mut Ui, app: &mut EditorApp) {
    let rect = ui.available_rect_before_wrap();
    let response = ui
        .allocate_rect(rect, Sense::click_and_drag())
        .on_hover_cursor(match app.tool {
            Tool::Select => egui::CursorIcon::Default,
            _ => egui::CursorIcon::Crosshair,
        });
    response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Canvas, true, "Plan view"));
    app.camera.rect = rect;
    if !app.camera.fitted {
        app.camera.fit(app.doc.layout.floor_size_m);
    }
    navigate(ui, app, &response);
    let hover = response.hover_pos();
    app.pointer_m = hover.map(|p| app.camera.to_floor(p));
    match app.tool {
        Tool::Select => select_tool(ui, app, &response),
        tool => place_tool(app, &response, tool),
    }
    paint(ui, app, &response);
}

/// Wheel zooms about the pointer; a right or middle drag pans.
fn navigate(ui: &Ui, app: &mut EditorApp, response: &egui::Response) {
    if let Some(at) = response.hover_pos() {
        let (scroll, zoom) = ui.input(|i| (i.smooth_scroll_delta.y, i.zoom_delta()));
        let factor = f64::from(zoom) * (f64::from(scroll) / 300.0).exp();
        if (factor - 1.0).abs() > 1e-6 {
            app.camera.zoom_at(factor, at);
        }
    }
    if response.dragged_by(PointerButton::Secondary) || response.dragged_by(PointerButton::Middle) {
        app.camera.pan(response.drag_delta());
    }
}

fn select_tool(ui: &Ui, app: &mut EditorApp, response: &egui::Response) {
    let (modifiers, press) = ui.input(|i| (i.modifiers, i.pointer.press_origin()));
    if response.drag_started_by(PointerButton::Primary)
        && let Some(origin) = press
    {
        let start_m = app.camera.to_floor(origin);
        let hit = hit_test(start_m, &app.doc, &app.check, &app.selection, &app.camera);
        let kind = match hit {
            Some(Hit::Handle(h)) => DragKind::Handle(h),
            Some(Hit::Item(item)) => {
                if !app.selection.contains(item) {
                    if !(modifiers.shift || modifiers.command) {
                        app.selection.clear();
                    }
                    app.selection.add(item);
                }
                DragKind::Move {
                    lead: item,
                    items: app.selection.items().collect(),
                }
            }
            None => DragKind::Marquee,
        };
        app.drag = Some(PlanDrag {
            kind,
            before: app.doc.clone(),
            selection_before: app.selection.clone(),
            start_m,
        });
    }
    if let Some(drag) = &app.drag
        && let Some(now) = response.interact_pointer_pos().or(response.hover_pos())
    {
        let now_m = app.camera.to_floor(now);
        if drag.kind != DragKind::Marquee {
            app.doc = drag.apply(now_m, &app.settings.snap);
        }
    }
    if response.drag_stopped_by(PointerButton::Primary)
        && let Some(drag) = app.drag.take()
    {
        match drag.kind {
            DragKind::Marquee => {
                if let Some(end) = response.interact_pointer_pos().or(response.hover_pos()) {
                    let end_m = app.camera.to_floor(end);
                    if !(modifiers.shift || modifiers.command) {
                        app.selection.clear();
                    }
                    for item in items_in_box(&app.doc, drag.start_m, end_m) {
                        app.selection.add(item);
                    }
                }
            }
            _ => {
                if app.doc != drag.before {
                    let label = drag.label();
                    app.history.record(label, drag.before, drag.selection_before);
                }
            }
        }
    }
    if response.clicked_by(PointerButton::Primary)
        && let Some(at) = response.interact_pointer_pos()
    {
        let p = app.camera.to_floor(at);
        match hit_test(p, &app.doc, &app.check, &app.selection, &app.camera) {
            Some(Hit::Item(item)) if modifiers.shift || modifiers.command => app.selection.toggle(item),
            Some(Hit::Item(item)) => app.selection.set(item),
            Some(Hit::Handle(_)) => {}
            None if !(modifiers.shift || modifiers.command) => app.selection.clear(),
            None => {}
        }
    }
}

fn place_tool(app: &mut EditorApp, response: &egui::Response, tool: Tool) {
    if response.double_clicked() && tool == Tool::Wall {
        app.wall_chain = None;
        return;
    }
    if response.clicked_by(PointerButton::Secondary) {
        app.wall_chain = None;
        app.tool = Tool::Select;
        return;
    }
    if !response.clicked_by(PointerButton::Primary) {
        return;
    }
    let Some(at) = response.interact_pointer_pos() else {
        return;
    };
    let raw = app.camera.to_floor(at);
    let snap = app.settings.snap;
    let p = snap.point(raw);
    match tool {
        Tool::Select => {}
        Tool::Wall => match app.wall_chain {
            None => app.wall_chain = Some(p),
            Some(from) if from.distance(p) > 1e-3 => {
                app.edit("Draw wall", |doc, selection| {
                    let name = doc.unique_wall_name("wall");
                    doc.layout.walls.push(Wall::new(name, from.to_array(), p.to_array()));
                    selection.set(ItemId::Wall(doc.layout.walls.len() - 1));
                });
                app.wall_chain = Some(p);
            }
            Some(_) => {}
        },
        Tool::Door => {
            let nearest = app
                .doc
                .layout
                .walls
                .iter()
                .map(|w| (DVec2::from(w.from_m), DVec2::from(w.to_m)))
                .min_by(|a, b| distance_to_segment(raw, a.0, a.1).total_cmp(&distance_to_segment(raw, b.0, b.1)));
            match nearest {
                Some((a, b)) if distance_to_segment(raw, a, b) < 0.6 => {
                    // Snap along the wall, then back onto its centre line.
                    let on = closest_on_segment(app.settings.snap.point(closest_on_segment(raw, a, b)), a, b);
                    app.edit("Place door", |doc, selection| {
                        let name = doc.unique_door_name("door");
                        doc.layout.doors.push(Door {
                            name,
                            centre_m: [crate::editor::document::tidy(on.x), crate::editor::document::tidy(on.y)],
                            width_m: 1.0,
                        });
                        selection.set(ItemId::Door(doc.layout.doors.len() - 1));
                    });
                    app.tool = Tool::Select;
                }
                _ => app.notice = Some("click on a wall to place a door in it".to_owned()),
            }
        }
        Tool::Furniture(kind) => {
            let template = FurnitureTemplate::of_kind(kind);
            app.edit(format!("Place {}", template.label.to_lowercase()), |doc, selection| {
                let name = doc.unique_furniture_name(kind.name());
                doc.layout
                    .furniture
                    .push(PlacementPreview::furniture(kind, name, raw, &snap));
                selection.set(ItemId::Furniture(doc.layout.furniture.len() - 1));
            });
            app.tool = Tool::Select;
        }
        Tool::Operator => {
            app.edit("Place operator", |doc, selection| {
                let name = doc.unique_operator_name("operator");
                doc.scenario
                    .operators
                    .push(PlacementPreview::operator(name, raw, &snap));
                selection.set(ItemId::Operator(doc.scenario.operators.len() - 1));
            });
            app.tool = Tool::Select;
        }
        Tool::Waypoint | Tool::Goal => {
            let Some(ItemId::Operator(i)) = app.selection.single() else {
                app.notice = Some("select one operator first".to_owned());
                return;
            };
            let label = if tool == Tool::Goal {
                "Set goal of"
            } else {
                "Add waypoint to"
            };
            let label = format!("{label} {}", app.doc.item_name(ItemId::Operator(i)));
            app.edit(label, |doc, _| {
                if let Some(op) = doc.operator_mut(i) {
                    if tool == Tool::Goal {
                        op.goal_m = Some(p.to_array());
                    } else {
                        op.waypoints_m.push(p.to_array());
                    }
                }
            });
            if tool == Tool::Goal {
                app.tool = Tool::Select;
            }
        }
    }
}

fn paint(ui: &Ui, app: &mut EditorApp, response: &egui::Response) {
    let painter = ui.painter_at(app.camera.rect);
    let camera = app.camera;
    paint_floor_and_grid(&painter, &camera, app.doc.layout.floor_size_m);
    app.risk_map_drawn = app
        .study
        .as_ref()
        .filter(|s| s.overlay)
        .and_then(|study| paint_risk_map(&painter, &camera, study));
    let mut labels = PlanLabels::default();
    paint_layout(&painter, &camera, &app.doc, &app.check, &app.selection, &mut labels);
    let frame = app.run.frame_to_show().cloned();
    paint_design_operators(
        &painter,
        &camera,
        &app.doc,
        &app.check,
        &app.selection,
        frame.is_some(),
        &mut labels,
    );
    if let Some(frame) = &frame {
        let severities = app.run.severities_to_show();
        paint_frame(
            &painter,
            &camera,
            &app.doc,
            &app.check,
            frame,
            severities.as_deref(),
            &mut labels,
        );
    }
    app.plan_labels = labels.paint(&painter);
    app.placement_preview = app
        .pointer_m
        .and_then(|p| PlacementPreview::of(app.tool, p, &app.settings.snap));
    if let Some(preview) = &app.placement_preview {
        paint_placement_preview(&painter, &camera, preview);
    }
    let hs = handles(&app.doc, &app.selection, &app.check.hip_radius_m);
    let anchor = app.selection.single().and_then(|i| app.doc.anchor_m(i));
    paint_handles(&painter, &camera, &hs, anchor);
    let hover = response.hover_pos();
    let hovered_issue = paint_issue_markers(&painter, &camera, &app.check, hover);
    if let (Some(drag), Some(now)) = (&app.drag, hover.or(response.interact_pointer_pos()))
        && drag.kind == DragKind::Marquee
    {
        paint_marquee(&painter, camera.to_screen(drag.start_m), now);
    }
    if let (Tool::Wall, Some(from), Some(now)) = (app.tool, app.wall_chain, app.pointer_m) {
        let to = app.settings.snap.point(now);
        painter.line_segment(
            [camera.to_screen(from), camera.to_screen(to)],
            egui::Stroke::new(2.0, PlanStyle::SELECTED),
        );
        painter.text(
            camera.to_screen(0.5 * (from + to)),
            Align2::LEFT_BOTTOM,
            format!("{:.2} m", from.distance(to)),
            FontId::proportional(12.0),
            PlanStyle::SELECTED,
        );
    }
    paint_rulers(&painter, &camera);
    if let Some(p) = app.pointer_m {
        painter.text(
            camera.rect.left_top() + egui::vec2(26.0, 24.0),
            Align2::LEFT_TOP,
            format!("x {:.2} m, y {:.2} m", p.x, p.y),
            FontId::monospace(11.0),
            PlanStyle::TEXT_WEAK,
        );
    }
    if app.settings.show_debug_overlay {
        paint_debug_overlay(&painter, app);
    }
    if let (Some(text), Some(at)) = (hovered_issue, hover) {
        paint_hover_note(&painter, at, &text);
    }
}

/// Frame time (the UI code's CPU time in the last frame), the frame
/// interval while animating, and the run's snapshot count, top right.
fn paint_debug_overlay(painter: &egui::Painter, app: &EditorApp) {
    let mut text = format!("ui {:.1} ms/frame", app.frame_time_secs * 1e3);
    let animating = app.run.status.is_active() || app.run.playing;
    if animating && app.frame_interval_secs > 0.0 {
        let dt = app.frame_interval_secs;
        text.push_str(&format!("\nframe every {:.1} ms ({:.0} fps)", dt * 1e3, 1.0 / dt));
    }
    if app.run.status.is_active() {
        text.push_str(&format!("\nsnapshots {}", app.run.snapshots));
    }
    if let Some(latency) = app.run.cancel_latency_secs {
        text.push_str(&format!("\nlast cancel {:.0} ms", latency * 1e3));
    }
    let rect = app.camera.rect;
    let galley = painter.layout_no_wrap(text, FontId::monospace(11.0), PlanStyle::TEXT_WEAK);
    let at = rect.right_top() + egui::vec2(-galley.size().x - 10.0, 24.0);
    painter.rect_filled(
        egui::Rect::from_min_size(at - egui::vec2(4.0, 2.0), galley.size() + egui::vec2(8.0, 4.0)),
        3.0,
        egui::Color32::from_black_alpha(160),
    );
    painter.galley(at, galley, PlanStyle::TEXT_WEAK);
}
