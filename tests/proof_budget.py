"""The suite's Z3 budget: a resource limit, so that a proof's verdict does not depend on load."""

from __future__ import annotations

from control.proofs.obligation import Obligation, ObligationResult, discharge

PROOF_RLIMIT = 70_000_000
"""Z3's resource limit per check, in its own steps (the same count on any machine at any load).
Ten times the most any obligation or mutant of the suite takes (lever-arm-reduction, 6.6 M
with z3-solver 5.5.0). A wall-clock limit instead turned that proof (seconds alone) into
``unknown`` on a saturated 2-core CI machine."""


def prove(obligation: Obligation) -> ObligationResult:
    """Discharge ``obligation`` within the suite's resource budget, with no time limit."""
    return discharge(obligation, timeout_ms=None, rlimit=PROOF_RLIMIT)
