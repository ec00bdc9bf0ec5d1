use std::cmp::Ordering;
use std::path::{Path, PathBuf};

use quakesway_sim::contact::PairKind;
use quakesway_sim::runner::Summary;

use super::{ContactColumn, ContactEpisode};

/// The contacts table of the Results tab without its drawing: the episodes
/// of the last run, the sort, the filters and the selected row.
#[derive(Clone, Debug)]
pub struct ContactTable {
    /// The run the episodes are of (its folder), to rebuild them for a new run.
    run: Option<PathBuf>,
    episodes: Vec<ContactEpisode>,
    sort: ContactColumn,
    descending: bool,
    /// Only the contacts this operator is a party to.
    pub operator: Option<String>,
    /// Only contacts of this kind.
    pub kind: Option<PairKind>,
    /// Only contacts whose parties or kind contain this, ignoring case.
    pub text: String,
    /// Index into the episodes.
    selected: Option<usize>,
}

impl Default for ContactTable {
    /// Sorted by peak force, largest first: the worst contacts on top.
    fn default() -> Self {
        Self {
            run: None,
            episodes: Vec::new(),
            sort: ContactColumn::PeakForce,
            descending: true,
            operator: None,
            kind: None,
            text: String::new(),
            selected: None,
        }
    }
}

impl ContactTable {
    /// Takes in the contacts of the run in folder `run`, unless they are in
    /// already; a new run drops the selection and keeps sort and filters,
    /// since a rerun is usually of the same scenario.
    pub fn sync(&mut self, run: &Path, summary: &Summary) {
        if self.run.as_deref() != Some(run) {
            self.load(run, ContactEpisode::from_summary(summary));
        }
    }

    /// Replaces the episodes with those of the run in folder `run`.
    pub fn load(&mut self, run: &Path, episodes: Vec<ContactEpisode>) {
        self.run = Some(run.to_owned());
        self.episodes = episodes;
        self.selected = None;
    }

    /// Every episode of the run, in start order; [`Self::rows`] indexes it.
    pub fn episodes(&self) -> &[ContactEpisode] {
        &self.episodes
    }

    /// The column sorted by, and whether largest (or last) first.
    pub fn sort(&self) -> (ContactColumn, bool) {
        (self.sort, self.descending)
    }

    /// A click on a column's header: sort by it, or reverse it if sorted by
    /// it already.
    pub fn sort_by(&mut self, column: ContactColumn) {
        if self.sort == column {
            self.descending = !self.descending;
        } else {
            self.sort = column;
            self.descending = column.descending_first();
        }
    }

    /// The episodes the filters let through, in sort order, as indices into
    /// [`Self::episodes`]. Unknown values (the peak of a contact still on at
    /// the end, most closing speeds) go last either way; ties keep start order.
    pub fn rows(&self) -> Vec<usize> {
        let needle = self.text.trim().to_lowercase();
        let mut rows: Vec<usize> = (0..self.episodes.len())
            .filter(|&i| {
                let e = &self.episodes[i];
                self.operator.as_deref().is_none_or(|o| e.involves(o))
                    && self.kind.is_none_or(|k| e.pair == k)
                    && e.matches_text(&needle)
            })
            .collect();
        rows.sort_by(|&a, &b| self.compare(&self.episodes[a], &self.episodes[b]));
        rows
    }

    fn compare(&self, a: &ContactEpisode, b: &ContactEpisode) -> Ordering {
        let directed = |o: Ordering| if self.descending { o.reverse() } else { o };
        let numbers = |x: Option<f64>, y: Option<f64>| match (x, y) {
            (Some(x), Some(y)) => directed(x.total_cmp(&y)),
            (Some(_), None) => Ordering::Less,
            (None, Some(_)) => Ordering::Greater,
            (None, None) => Ordering::Equal,
        };
        let by_column = match self.sort {
            ContactColumn::Start => directed(a.started_secs.total_cmp(&b.started_secs)),
            // Names in dictionary order: `Desk-3` next to `desk-4`.
            ContactColumn::Party => directed(a.party_label().to_lowercase().cmp(&b.party_label().to_lowercase())),
            ContactColumn::Other => directed(a.other_label().to_lowercase().cmp(&b.other_label().to_lowercase())),
            ContactColumn::PeakForce => numbers(a.peak_force_n, b.peak_force_n),
            ContactColumn::Duration => numbers(a.duration_secs(), b.duration_secs()),
            ContactColumn::ClosingSpeed => numbers(a.closing_speed_m_s, b.closing_speed_m_s),
        };
        by_column.then(a.started_secs.total_cmp(&b.started_secs))
    }

    /// Selects the episode at `index` into [`Self::episodes`], or none.
    pub fn select(&mut self, index: Option<usize>) {
        self.selected = index.filter(|&i| i < self.episodes.len());
    }

    /// The index of the selected episode.
    pub fn selected_index(&self) -> Option<usize> {
        self.selected
    }

    /// The selected episode.
    pub fn selected(&self) -> Option<&ContactEpisode> {
        self.selected.and_then(|i| self.episodes.get(i))
    }

    /// The operators that are a party to some contact, in first-contact order.
    pub fn operators(&self) -> Vec<String> {
        let mut names: Vec<String> = Vec::new();
        for e in &self.episodes {
            let other = match &e.other {
                quakesway_sim::injury::Hit::Operator { operator, .. } => Some(operator),
                _ => None,
            };
            for name in std::iter::once(&e.operator).chain(other) {
                if !names.contains(name) {
                    names.push(name.clone());
                }
            }
        }
        names
    }
}

#[cfg(test)]
mod tests {
    use quakesway_sim::injury::Hit;
    use quakesway_sim::operator::ParticleKind;

    use super::*;

    fn episode(operator: &str, other: Hit, started_secs: f64, peak_force_n: Option<f64>) -> ContactEpisode {
        let pair = match other {
            Hit::Operator { .. } => PairKind::BodyBody,
            Hit::Obstacle { .. } => PairKind::BodyObstacle,
            Hit::Floor => PairKind::BodyFloor,
        };
        ContactEpisode {
            operator: operator.to_owned(),
            particle: ParticleKind::Head,
            pair,
            other,
            started_secs,
            ended_secs: peak_force_n.map(|_| started_secs + 0.1),
            peak_force_n,
            peak_secs: peak_force_n.map(|_| started_secs + 0.05),
            closing_speed_m_s: None,
        }
    }

    fn table() -> ContactTable {
        let b_hip = Hit::Operator {
            operator: "b".to_owned(),
            particle: ParticleKind::Hip,
        };
        let desk = Hit::Obstacle {
            obstacle: "Desk-3".to_owned(),
        };
        let mut t = ContactTable::default();
        t.load(
            Path::new("run"),
            vec![
                episode("a", b_hip, 1.0, Some(500.0)),
                episode("a", desk, 2.0, Some(3000.0)),
                episode("c", Hit::Floor, 3.0, Some(8000.0)),
                // Still on at the end: its peak is unknown.
                episode("c", Hit::Floor, 4.0, None),
                episode("b", Hit::Floor, 5.0, Some(1000.0)),
            ],
        );
        t
    }

    #[test]
    fn the_strongest_contact_comes_first_and_a_header_click_reverses_or_resorts() {
        let mut t = table();
        assert_eq!(t.rows(), [2, 1, 4, 0, 3], "peak force, largest first, unknown last");
        t.sort_by(ContactColumn::PeakForce);
        assert_eq!(t.rows(), [0, 4, 1, 2, 3], "smallest first, unknown still last");
        t.sort_by(ContactColumn::Start);
        assert_eq!(t.sort(), (ContactColumn::Start, false));
        assert_eq!(t.rows(), [0, 1, 2, 3, 4]);
        t.sort_by(ContactColumn::Other);
        t.sort_by(ContactColumn::Other);
        assert_eq!(t.sort(), (ContactColumn::Other, true));
        assert_eq!(t.rows(), [2, 3, 4, 1, 0], "floor ×3 in start order, Desk-3, b.hip");
    }

    #[test]
    fn filters_by_party_kind_and_text_combine() {
        let mut t = table();
        t.operator = Some("b".to_owned());
        assert_eq!(t.rows(), [4, 0], "b's own floor contact and a's contact with b");
        t.kind = Some(PairKind::BodyFloor);
        assert_eq!(t.rows(), [4]);
        t.operator = None;
        assert_eq!(t.rows(), [2, 4, 3]);
        t.kind = None;
        t.text = " desk ".to_owned();
        assert_eq!(t.rows(), [1], "text ignores case and surrounding blanks");
        t.text = "body–body".to_owned();
        assert_eq!(t.rows(), [0]);
        assert_eq!(t.operators(), ["a", "b", "c"]);
    }

    #[test]
    fn a_new_run_drops_the_selection() {
        let mut t = table();
        t.select(Some(2));
        assert_eq!(t.selected().map(|e| e.started_secs), Some(3.0));
        t.select(Some(99));
        assert_eq!(t.selected_index(), None, "no selection past the end");
        t.select(Some(1));
        let episodes = t.episodes().to_vec();
        t.load(Path::new("other run"), episodes);
        assert_eq!(t.selected_index(), None);
    }
}
