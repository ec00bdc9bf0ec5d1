use super::Simulation;
use crate::runner::operator_step::OperatorStep;

/// The contacts of the operators that take their windows apart from
/// everyone (docs/step-control.md): lent to them at a window start, joined
/// to everyone else's at each step inside the window, and given back.
impl Simulation {
    /// At a window start, after its search: those apart from everyone
    /// resolve their own contacts through the window, from the histories as
    /// the search left them.
    pub(super) fn lend_own_contacts(&mut self) {
        if self.control.apart().is_empty() {
            return;
        }
        let plan = self.control.plan();
        let apart = |i: usize| plan[i] == OperatorStep::Apart;
        self.contacts
            .lend_records(&mut self.advanced, apart, |a| a.own.get_or_insert_default());
    }

    /// Inside a window, after its search: the contacts of those apart at
    /// this step, found as they took the window, join everyone else's for
    /// the sinks and the observers, in key order.
    pub(super) fn splice_own_contacts(&mut self) {
        if self.control.apart().is_empty() {
            return;
        }
        self.apart_forward.resize(self.operators.len(), None);
        for &i in self.control.apart() {
            if let Some(own) = &mut self.advanced[i as usize].own {
                self.apart_forward[i as usize] = own.splice_into(i as usize, self.step, &mut self.forces);
            }
        }
        self.forces.sort();
    }

    /// At a window start, before its search, and at the end of a run: the
    /// last window's operators apart are back in step with everyone, and
    /// their contacts' histories go back to the set.
    pub(super) fn take_back_own_contacts(&mut self) {
        for &i in self.control.apart() {
            if let Some(own) = &mut self.advanced[i as usize].own {
                self.contacts.take_back(own);
            }
            // In step with everyone again: its state is the step's.
            if let Some(forward) = self.apart_forward.get_mut(i as usize) {
                *forward = None;
            }
        }
    }
}
