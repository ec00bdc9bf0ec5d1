use egui::{Rect, Vec2};

/// Greedy placement of plan labels: each label offers one or more
/// candidate screen rectangles, and gets the first that overlaps no label
/// placed before it, or none at all. Labels are offered most important
/// first (the selection, then operators, then the room), so a name that
/// matters is never pushed aside by one that matters less.
#[derive(Clone, Debug, Default)]
pub struct LabelPlacer {
    placed: Vec<Rect>,
}

impl LabelPlacer {
    /// Clear space kept around each label, points, so halos do not touch.
    pub const GAP_POINTS: f32 = 2.0;

    /// The first of `candidates` that is free, taken; `None` if all are
    /// covered by labels placed before.
    pub fn place(&mut self, candidates: &[Rect]) -> Option<Rect> {
        let free = candidates.iter().copied().find(|c| self.is_free(*c))?;
        self.placed.push(free);
        Some(free)
    }

    /// Takes `rect` whatever it covers: for a label that must show (the
    /// selected item's), so that later labels keep clear of it.
    pub fn force(&mut self, rect: Rect) {
        self.placed.push(rect);
    }

    /// Whether `rect` keeps clear of every label placed so far.
    pub fn is_free(&self, rect: Rect) -> bool {
        let grown = rect.expand2(Vec2::splat(0.5 * Self::GAP_POINTS));
        self.placed
            .iter()
            .all(|p| !p.expand2(Vec2::splat(0.5 * Self::GAP_POINTS)).intersects(grown))
    }

    /// The rectangles taken so far, in the order they were placed.
    pub fn placed(&self) -> &[Rect] {
        &self.placed
    }
}

#[cfg(test)]
mod tests {
    use egui::{Rect, pos2, vec2};

    use super::LabelPlacer;

    /// A dense crowd of labels: a 12 × 12 grid of points 20 points apart,
    /// each with a 60 × 14 label that may sit below, above, right or left.
    fn crowd() -> Vec<Vec<Rect>> {
        let size = vec2(60.0, 14.0);
        let mut out = Vec::new();
        for i in 0..12 {
            for j in 0..12 {
                // A little jitter, so that rows are not all aligned.
                let at = pos2(
                    20.0 * i as f32 + (j % 3) as f32 * 3.7,
                    20.0 * j as f32 + (i % 4) as f32 * 2.3,
                );
                out.push(
                    [vec2(0.0, 10.0), vec2(0.0, -10.0), vec2(35.0, 0.0), vec2(-35.0, 0.0)]
                        .map(|d| Rect::from_center_size(at + d, size))
                        .to_vec(),
                );
            }
        }
        out
    }

    #[test]
    fn placed_labels_never_overlap_in_a_dense_crowd() {
        let mut placer = LabelPlacer::default();
        let mut shown = 0;
        for candidates in crowd() {
            if let Some(r) = placer.place(&candidates) {
                assert!(candidates.contains(&r), "a placed label is one of its candidates");
                shown += 1;
            }
        }
        let placed = placer.placed();
        assert_eq!(placed.len(), shown);
        assert!(shown > 10 && shown < 144, "some but not all fit: {shown}");
        for (a, ra) in placed.iter().enumerate() {
            for rb in &placed[a + 1..] {
                assert!(!ra.intersects(*rb), "{ra:?} overlaps {rb:?}");
            }
        }
    }

    #[test]
    fn earlier_labels_win_and_later_ones_move_or_give_way() {
        let mut placer = LabelPlacer::default();
        let first = Rect::from_min_size(pos2(0.0, 0.0), vec2(50.0, 10.0));
        assert_eq!(placer.place(&[first]), Some(first));
        let below = first.translate(vec2(0.0, 14.0));
        // The same spot is taken; the next candidate, clear of it, is used.
        assert_eq!(placer.place(&[first.translate(vec2(10.0, 0.0)), below]), Some(below));
        // Nothing free: the label is not drawn.
        assert_eq!(placer.place(&[first, below]), None);
        // A forced label is kept even over others, and blocks later ones.
        let forced = first.translate(vec2(5.0, 5.0));
        placer.force(forced);
        assert!(!placer.is_free(forced.translate(vec2(0.0, 1.0))));
        assert!(placer.is_free(first.translate(vec2(0.0, 60.0))));
    }
}
